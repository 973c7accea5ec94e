// Every sequencer back-end is registered here, explicitly, in one place.
#include "solvers/registries.hpp"

namespace omtscan {

const Registry<Sequencer>& sequencer_registry() {
  static const Registry<Sequencer> registry = [] {
    Registry<Sequencer> r("sequencer", "order of one robot's tasks (open path from the robot)");
    return r;
  }();
  return registry;
}

}  // namespace omtscan
