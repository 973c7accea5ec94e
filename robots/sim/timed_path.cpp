#include "robots/sim/timed_path.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace omtscan::sim {

void TimedPath::validate() const {
  if (samples.empty()) throw InvalidArgument("TimedPath.samples is empty");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    if (!std::isfinite(s.t) || !std::isfinite(s.x) || !std::isfinite(s.y) ||
        !std::isfinite(s.yaw)) {
      throw InvalidArgument("TimedPath.samples[" + std::to_string(i) + "] is not finite");
    }
    if (i > 0 && !(s.t > samples[i - 1].t)) {
      throw InvalidArgument("TimedPath.samples[" + std::to_string(i) + "].t = " +
                            std::to_string(s.t) + " does not increase over the previous sample");
    }
  }
}

std::vector<double> unwrapped_yaws(const TimedPath& path) {
  std::vector<double> out(path.samples.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = i == 0 ? path.samples[0].yaw
                    : out[i - 1] + angle_diff(path.samples[i].yaw, path.samples[i - 1].yaw);
  }
  return out;
}

std::vector<double> cumulative_lengths(const TimedPath& path) {
  std::vector<double> out(path.samples.size(), 0.0);
  for (std::size_t i = 1; i < out.size(); ++i) {
    out[i] = out[i - 1] + distance(path.samples[i].position(), path.samples[i - 1].position());
  }
  return out;
}

}  // namespace omtscan::sim
