// Every sequencer back-end is registered here, explicitly, in one place, with its fallback chain:
// every sequencer but nearest falls back to nearest (default parameters) when its result is not
// usable (applied by Registry::create_with_fallbacks).
#include "solvers/registries.hpp"
#include "solvers/routing/christofides.hpp"
#include "solvers/routing/nearest.hpp"

namespace omtscan {

const Registry<Sequencer>& sequencer_registry() {
  static const Registry<Sequencer> registry = [] {
    Registry<Sequencer> r("sequencer", "order of one robot's tasks (open path from the robot)");
    r.add(
        christofides_backend_info(),
        [](const ParamSet& p) { return make_christofides_sequencer(p); },
        FallbackChain{{"nearest"}, {}});
    r.add(
        nearest_backend_info(), [](const ParamSet& p) { return make_nearest_sequencer(p); },
        FallbackChain{});  // the last resort: no fallback
    return r;
  }();
  return registry;
}

}  // namespace omtscan
