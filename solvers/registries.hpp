// The registries of every solver family. Each is filled explicitly in its family's
// register_*.cpp (no static self-registration); creating a back-end by an unknown name throws
// UnknownNameError listing the valid names.
#pragma once

#include "core/registry.hpp"

namespace omtscan {

class Assigner;     // solvers/assignment/assigner.hpp
class Coordinator;  // solvers/coordination/coordinator.hpp
class Sequencer;    // solvers/routing/sequencer.hpp
class Dispatcher;   // solvers/routing/dispatcher.hpp
class Smoother;     // solvers/smoothing/smoother.hpp

const Registry<Assigner>& assigner_registry();
const Registry<Sequencer>& sequencer_registry();
const Registry<Dispatcher>& dispatcher_registry();
const Registry<Smoother>& smoother_registry();
const Registry<Coordinator>& coordinator_registry();

}  // namespace omtscan
