// Every assigner back-end is registered here, explicitly, in one place.
#include "solvers/registries.hpp"

namespace omtscan {

const Registry<Assigner>& assigner_registry() {
  static const Registry<Assigner> registry = [] {
    Registry<Assigner> r("assigner", "how tasks are split among robots");
    return r;
  }();
  return registry;
}

}  // namespace omtscan
