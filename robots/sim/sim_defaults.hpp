// Placeholder until the simulated-sensing issue lands its scene and camera code here.
#pragma once

namespace omtscan::sim {
inline constexpr double kDefaultStepS = 0.05;
}  // namespace omtscan::sim
