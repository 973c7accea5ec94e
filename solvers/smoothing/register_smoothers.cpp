// Every smoother back-end is registered here, explicitly, in one place.
#include "solvers/registries.hpp"

namespace omtscan {

const Registry<Smoother>& smoother_registry() {
  static const Registry<Smoother> registry = [] {
    Registry<Smoother> r("smoother", "path optimisation of a route");
    return r;
  }();
  return registry;
}

}  // namespace omtscan
