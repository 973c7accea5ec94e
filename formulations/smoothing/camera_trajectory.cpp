#include "formulations/smoothing/camera_trajectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace omtscan {

const EnumNames<YawInterpolation>& yaw_interpolation_names() {
  static const EnumNames<YawInterpolation> names(
      "yaw interpolation", {{YawInterpolation::kHermite, "hermite"},
                            {YawInterpolation::kLinear, "linear"},
                            {YawInterpolation::kTurnInPlace, "turn_in_place"}});
  return names;
}

TrajectoryPoint TimedTrajectory::at(double t) const {
  if (points.empty()) return {};
  if (t <= points.front().t)
    return {points.front().t, points.front().x, points.front().y, points.front().yaw, -1};
  if (t >= points.back().t)
    return {points.back().t, points.back().x, points.back().y, points.back().yaw, -1};
  const auto it = std::upper_bound(points.begin(), points.end(), t,
                                   [](double v, const TrajectoryPoint& p) { return v < p.t; });
  const TrajectoryPoint& b = *it;
  const TrajectoryPoint& a = *(it - 1);
  const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  return {t, a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.yaw + u * (b.yaw - a.yaw), -1};
}

namespace {

struct Key {
  std::size_t sample;
  double yaw;  // unwrapped
  int task;    // -1 for the start
};

// Cubic Hermite on [0, T] from (y0, m0) to (y1, m1).
struct Hermite {
  double y0, y1, m0, m1, T;
  double value(double tau) const {
    const double u = tau / T, u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * y0 + (u3 - 2 * u2 + u) * T * m0 + (-2 * u3 + 3 * u2) * y1 +
           (u3 - u2) * T * m1;
  }
  // max |dy/dtau| on [0, T]: the derivative is the quadratic a u^2 + b u + m0 in u = tau / T.
  double max_rate() const {
    const double s = (y1 - y0) / T;
    const double a = -6 * s + 3 * m0 + 3 * m1, b = 6 * s - 4 * m0 - 2 * m1;
    double r = std::max(std::abs(m0), std::abs(m1));
    if (std::abs(a) > 1e-300) {
      const double u = -b / (2 * a);
      if (u > 0 && u < 1) r = std::max(r, std::abs(a * u * u + b * u + m0));
    }
    return r;
  }
};

// One stretch between two keys: the base drives the arc [s0, s1] during [0, drive], then stands
// still until `total` (turn in place); yaw(tau) over [0, total].
struct Stretch {
  std::size_t first, last;  // samples at both ends
  double drive = 0.0, total = 0.0;
  YawInterpolation mode = YawInterpolation::kHermite;
  Hermite h{};
  double yaw0 = 0.0, yaw1 = 0.0;
  double yaw(double tau) const {
    switch (mode) {
      case YawInterpolation::kHermite:
        return total > 0 ? h.value(tau) : yaw1;
      case YawInterpolation::kLinear:
        return total > 0 ? yaw0 + (yaw1 - yaw0) * tau / total : yaw1;
      case YawInterpolation::kTurnInPlace: {
        const double turn = total - drive;
        if (tau <= drive || turn <= 0) return tau >= total ? yaw1 : yaw0;
        return yaw0 + (yaw1 - yaw0) * (tau - drive) / turn;
      }
    }
    return yaw1;
  }
};

void check_options(std::span<const Point2> path, std::span<const SmoothingTask> tasks,
                   double start_yaw, const CameraOptions& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(o.speed))
    throw InvalidArgument(fmt::format("CameraOptions.speed: must be > 0, got {}", o.speed));
  if (!positive(o.max_yaw_rate)) {
    throw InvalidArgument(
        fmt::format("CameraOptions.max_yaw_rate: must be > 0, got {}", o.max_yaw_rate));
  }
  if (!positive(o.max_time_step)) {
    throw InvalidArgument(
        fmt::format("CameraOptions.max_time_step: must be > 0, got {}", o.max_time_step));
  }
  if (!std::isfinite(start_yaw))
    throw InvalidArgument("plan_camera_trajectory: start_yaw is not finite");
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    if (tasks[k].sample >= path.size() || (k > 0 && tasks[k].sample < tasks[k - 1].sample) ||
        !std::isfinite(tasks[k].theta)) {
      throw InvalidArgument(
          fmt::format("plan_camera_trajectory: task {} (sample {}) is out of order or "
                      "beyond the path's {} samples",
                      k, tasks[k].sample, path.size()));
    }
  }
}

}  // namespace

TimedTrajectory plan_camera_trajectory(std::span<const Point2> path,
                                       std::span<const SmoothingTask> tasks, double start_yaw,
                                       const CameraOptions& options,
                                       std::span<const CameraLook> looks) {
  check_options(path, tasks, start_yaw, options);
  for (std::size_t j = 0; j < looks.size(); ++j) {
    if (looks[j].sample >= path.size() || (j > 0 && looks[j].sample < looks[j - 1].sample) ||
        !std::isfinite(looks[j].yaw))
      throw InvalidArgument(fmt::format(
          "plan_camera_trajectory: look {} (sample {}) is out of order or beyond the path's {} "
          "samples",
          j, looks[j].sample, path.size()));
  }
  if (options.interpolation == YawInterpolation::kTurnInPlace) looks = {};
  TimedTrajectory out;
  if (path.empty()) return out;
  const double rate = options.max_yaw_rate;
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    arc[i] = arc[i - 1] + distance(path[i - 1], path[i]);

  // Keys: the start, each task and each look, yaw unwrapped along the sequence; a task that needs
  // neither distance nor turning from the previous key merges into it; a look on the sample of a
  // task or of the previous key is left out.
  std::vector<Key> keys{{0, start_yaw, -1}};
  std::size_t next_look = 0;
  const auto add_looks_before = [&](std::size_t sample) {
    for (; next_look < looks.size() && looks[next_look].sample < sample; ++next_look) {
      const CameraLook& l = looks[next_look];
      if (l.sample <= keys.back().sample) continue;
      keys.push_back({l.sample, keys.back().yaw + angle_diff(l.yaw, keys.back().yaw), -1});
    }
    while (next_look < looks.size() && looks[next_look].sample == sample) ++next_look;
  };
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    add_looks_before(tasks[k].sample);
    const Key& prev = keys.back();
    const double yaw = prev.yaw + angle_diff(tasks[k].theta, prev.yaw);
    if (arc[tasks[k].sample] == arc[prev.sample] && yaw == prev.yaw) {
      keys.back().task = static_cast<int>(k);
      continue;
    }
    keys.push_back({tasks[k].sample, yaw, static_cast<int>(k)});
  }
  add_looks_before(path.size());
  // A tail after the last task (none when the path ends at it) keeps the yaw.
  if (keys.back().sample + 1 < path.size() && arc.back() > arc[keys.back().sample]) {
    keys.push_back({path.size() - 1, keys.back().yaw, -1});
  }

  const std::size_t nk = keys.size();
  std::vector<Stretch> st(nk > 0 ? nk - 1 : 0);
  for (std::size_t j = 0; j + 1 < nk; ++j) {
    Stretch& s = st[j];
    s.first = keys[j].sample;
    s.last = keys[j + 1].sample;
    s.mode = options.interpolation;
    s.yaw0 = keys[j].yaw;
    s.yaw1 = keys[j + 1].yaw;
    const double base = (arc[s.last] - arc[s.first]) / options.speed;
    const double turn = std::abs(s.yaw1 - s.yaw0) / rate;
    switch (options.interpolation) {
      case YawInterpolation::kTurnInPlace:
        s.drive = base;
        s.total = base + turn;
        break;
      case YawInterpolation::kLinear:
        s.total = s.drive = std::max(base, turn);
        break;
      case YawInterpolation::kHermite:
        s.total = s.drive =
            std::max(base, 1.5 * turn);  // 1.5: peak of a Hermite with zero tangents
        break;
    }
  }

  if (options.interpolation == YawInterpolation::kHermite && !st.empty()) {
    // Catmull-Rom tangents on the key times; stretch every stretch whose peak rate is too high
    // (slowing the base there) until none is.
    auto set_tangents = [&] {
      std::vector<double> t(nk, 0.0);
      for (std::size_t j = 0; j + 1 < nk; ++j) t[j + 1] = t[j] + st[j].total;
      std::vector<double> m(nk, 0.0);  // the camera starts and ends at rest
      for (std::size_t j = 1; j + 1 < nk; ++j)
        m[j] = (keys[j + 1].yaw - keys[j - 1].yaw) / (t[j + 1] - t[j - 1]);
      for (std::size_t j = 0; j + 1 < nk; ++j)
        st[j].h = {keys[j].yaw, keys[j + 1].yaw, m[j], m[j + 1], st[j].total};
    };
    bool ok = false;
    for (int iter = 0; iter < 200 && !ok; ++iter) {
      set_tangents();
      ok = true;
      for (Stretch& s : st) {
        const double r = s.h.max_rate();
        if (r > rate) {
          s.total = s.drive = s.total * (r / rate) * 1.01;
          ok = false;
        }
      }
    }
    if (!ok) {
      // Secant slopes of at most rate / 4 bound the Hermite rate by 3.5 / 4 of the limit.
      for (Stretch& s : st)
        s.total = s.drive = std::max(s.total, 4.0 * std::abs(s.yaw1 - s.yaw0) / rate);
    }
    set_tangents();
  }

  // Emit: every path sample, the end of each drive, and extra points every max_time_step.
  auto emit = [&](double t, Point2 p, double yaw, int task) {
    if (!out.points.empty() && t <= out.points.back().t + 1e-12 &&
        distance(p, {out.points.back().x, out.points.back().y}) < 1e-12) {
      TrajectoryPoint& last = out.points.back();
      last.yaw = yaw;
      if (task >= 0) last.task = task;
      return;
    }
    out.points.push_back({t, p.x, p.y, yaw, task});
  };
  emit(0.0, path[0], keys[0].yaw, keys[0].task);
  double t0 = 0.0;
  for (std::size_t j = 0; j < st.size(); ++j) {
    const Stretch& s = st[j];
    const double dist = arc[s.last] - arc[s.first];
    const double v = s.drive > 0 ? dist / s.drive : 0.0;
    auto position = [&](double tau) {  // on the path, at arc length arc[first] + v tau
      const double a = arc[s.first] + std::min(v * tau, dist);
      std::size_t i = std::upper_bound(arc.begin() + static_cast<std::ptrdiff_t>(s.first),
                                       arc.begin() + static_cast<std::ptrdiff_t>(s.last) + 1, a) -
                      arc.begin();
      if (i > s.last) return path[s.last];
      const double len = arc[i] - arc[i - 1];
      const double u = len > 0 ? (a - arc[i - 1]) / len : 1.0;
      return path[i - 1] + (path[i] - path[i - 1]) * u;
    };
    // Event times within the stretch: sample arrivals, end of the drive, the end.
    std::vector<std::pair<double, std::size_t>> events;  // (tau, sample or npos)
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    for (std::size_t i = s.first + 1; i < s.last; ++i) {
      if (v > 0) events.push_back({(arc[i] - arc[s.first]) / v, i});
    }
    if (s.total > s.drive) events.push_back({s.drive, s.last});
    events.push_back({s.total, kNone});
    double prev = 0.0;
    for (const auto& [tau, sample] : events) {
      const int extra =
          static_cast<int>(std::ceil((tau - prev) / options.max_time_step - 1e-9)) - 1;
      for (int e = 1; e <= extra; ++e) {
        const double te = prev + (tau - prev) * e / (extra + 1);
        emit(t0 + te, position(te), s.yaw(te), -1);
      }
      if (sample == kNone) {
        emit(t0 + s.total, path[s.last], keys[j + 1].yaw, keys[j + 1].task);
      } else {
        emit(t0 + tau, path[sample], s.yaw(tau), -1);
      }
      prev = tau;
    }
    t0 += s.total;
  }
  return out;
}

std::vector<CameraLook> look_ahead_keys(std::span<const Point2> path,
                                        std::span<const SmoothingTask> tasks,
                                        const Grid2D<std::uint8_t>& unseen, double distance) {
  std::vector<CameraLook> out;
  if (path.size() < 2 || !(distance > 0.0)) return out;
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    arc[i] = arc[i - 1] + omtscan::distance(path[i - 1], path[i]);
  constexpr double kSpacing = 0.5;  // m of unseen path per look
  constexpr double kKeepOff = 0.3;  // m of path around a task sample (and the start) left alone
  std::size_t first = 1;            // the first sample off the start
  while (first + 1 < path.size() && arc[first] < kKeepOff) ++first;
  const auto near_task = [&](std::size_t s) {
    for (const SmoothingTask& t : tasks)
      if (std::abs(arc[t.sample] - arc[s]) < kKeepOff) return true;
    return false;
  };
  double last_target = -1e18;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (unseen.value_at(path[i], 0) == 0 || arc[i] - last_target < kSpacing) continue;
    last_target = arc[i];
    // The sample `distance` before i (the first one after the start when i is closer).
    std::size_t a = i;
    while (a > first && arc[i] - arc[a] < distance) --a;
    if (a >= i || near_task(a)) continue;
    const Point2 d = path[i] - path[a];
    if (d.norm() < 1e-6) continue;
    const double yaw = std::atan2(d.y, d.x);
    if (!out.empty() && out.back().sample >= a) {
      out.back().yaw = yaw;  // the later target wins the sample
      continue;
    }
    out.push_back({a, yaw});
  }
  return out;
}

}  // namespace omtscan
