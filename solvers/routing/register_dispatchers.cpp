// Every dispatcher back-end is registered here, explicitly, in one place.
#include "solvers/registries.hpp"
#include "solvers/routing/amtsp.hpp"
#include "solvers/routing/genetic_mtsp.hpp"

namespace omtscan {

const Registry<Dispatcher>& dispatcher_registry() {
  static const Registry<Dispatcher> registry = [] {
    Registry<Dispatcher> r("dispatcher", "joint assignment and routing for all robots");
    r.add(genetic_mtsp_backend_info(),
          [](const ParamSet& p) { return make_genetic_mtsp_dispatcher(p); });
    r.add(amtsp_backend_info(), [](const ParamSet& p) { return make_amtsp_dispatcher(p); });
    return r;
  }();
  return registry;
}

}  // namespace omtscan
