#include "robots/sim/sim_defaults.hpp"
