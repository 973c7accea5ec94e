#include "solvers/routing/nearest.hpp"

#include "solvers/routing/sequencer_base.hpp"

namespace omtscan {

namespace {

class NearestSequencer final : public routing_detail::SequencerBase {
 public:
  using SequencerBase::SequencerBase;

 protected:
  std::vector<int> construct(const routing_detail::LocalRoute& r,
                             std::string& note) const override {
    const int m = r.size();
    std::vector<char> used(static_cast<std::size_t>(m), 0);
    std::vector<int> order{0};
    used[0] = 1;
    if (r.end >= 0) used[r.end] = 1;
    const int free_count = m - 1 - (r.end >= 0 ? 1 : 0);
    for (int step = 0; step < free_count; ++step) {
      const int here = order.back();
      int best = -1;
      for (int v = 1; v < m; ++v) {
        if (!used[v] && (best < 0 || r(here, v) < r(here, best))) best = v;  // ties: lowest index
      }
      used[best] = 1;
      order.push_back(best);
    }
    if (r.end >= 0) order.push_back(r.end);
    note = "nearest neighbour";
    return order;
  }
};

}  // namespace

BackendInfo nearest_backend_info() {
  return {"nearest", "closest remaining task first (NoTSP ablation)", polish_param_specs()};
}

std::unique_ptr<Sequencer> make_nearest_sequencer(const ParamSet& params) {
  return std::make_unique<NearestSequencer>("nearest", polish_options_from(params));
}

}  // namespace omtscan
