// Every dispatcher back-end is registered here, explicitly, in one place. No dispatcher declares a
// fallback (an empty chain): a failed joint solve leaves the interval without a plan.
#include "solvers/registries.hpp"
#include "solvers/routing/amtsp.hpp"
#include "solvers/routing/genetic_mtsp.hpp"

namespace omtscan {

const Registry<Dispatcher>& dispatcher_registry() {
  static const Registry<Dispatcher> registry = [] {
    Registry<Dispatcher> r("dispatcher", "joint assignment and routing for all robots");
    r.add(
        genetic_mtsp_backend_info(),
        [](const ParamSet& p) { return make_genetic_mtsp_dispatcher(p); }, FallbackChain{});
    r.add(
        amtsp_backend_info(), [](const ParamSet& p) { return make_amtsp_dispatcher(p); },
        FallbackChain{});
    return r;
  }();
  return registry;
}

}  // namespace omtscan
