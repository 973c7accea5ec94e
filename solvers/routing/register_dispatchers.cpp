// Every dispatcher back-end is registered here, explicitly, in one place.
#include "solvers/registries.hpp"

namespace omtscan {

const Registry<Dispatcher>& dispatcher_registry() {
  static const Registry<Dispatcher> registry = [] {
    Registry<Dispatcher> r("dispatcher", "joint assignment and routing for all robots");
    return r;
  }();
  return registry;
}

}  // namespace omtscan
