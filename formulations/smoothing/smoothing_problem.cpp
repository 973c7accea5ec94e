#include "formulations/smoothing/smoothing_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace omtscan {

namespace {

bool finite(Point2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

std::string smoothing_broken(const std::string& field, const std::string& why) {
  return "SmoothingProblem." + field + ": " + why;
}

std::string require_positive(double v, const char* field) {
  if (!(std::isfinite(v) && v > 0.0))
    return smoothing_broken(field, fmt::format("must be finite and > 0, got {}", v));
  return {};
}

std::string require_non_negative(double v, const char* field) {
  if (!(std::isfinite(v) && v >= 0.0))
    return smoothing_broken(field, fmt::format("must be finite and >= 0, got {}", v));
  return {};
}

}  // namespace

std::string SmoothingProblem::validate() const {
  if (polyline.empty())
    return smoothing_broken("polyline", "is empty (needs at least the robot position)");
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    if (!finite(polyline[i]))
      return smoothing_broken(fmt::format("polyline[{}]", i), "is not finite");
  }
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const SmoothingTask& t = tasks[k];
    if (t.sample >= polyline.size()) {
      return smoothing_broken(
          fmt::format("tasks[{}].sample", k),
          fmt::format("{} is beyond the last sample {}", t.sample, polyline.size() - 1));
    }
    if (k > 0 && t.sample < tasks[k - 1].sample) {
      return smoothing_broken(fmt::format("tasks[{}].sample", k),
                              fmt::format("{} comes before the previous task's sample {}", t.sample,
                                          tasks[k - 1].sample));
    }
    if (!finite(t.anchor))
      return smoothing_broken(fmt::format("tasks[{}].anchor", k), "is not finite");
    if (!std::isfinite(t.theta))
      return smoothing_broken(fmt::format("tasks[{}].theta", k), "is not finite");
  }
  if (!eta) return smoothing_broken("eta", "is missing");
  if (eta->grid().width() == 0 || eta->grid().height() == 0)
    return smoothing_broken("eta", "has an empty grid");
  if (traversable && !(traversable->geometry() == eta->grid().geometry())) {
    return smoothing_broken("traversable", "must have the same grid geometry as eta");
  }
  for (const std::string& e :
       {require_non_negative(lambda, "lambda"), require_positive(eta_floor, "eta_floor"),
        require_non_negative(clearance, "clearance"),
        require_non_negative(clearance_margin, "clearance_margin"),
        require_positive(speed, "speed"), require_positive(max_yaw_rate, "max_yaw_rate"),
        require_non_negative(look_ahead, "look_ahead")}) {
    if (!e.empty()) return e;
  }
  if (!std::isfinite(start_yaw)) return smoothing_broken("start_yaw", "is not finite");
  return {};
}

void SmoothingProblem::require_valid() const {
  if (std::string e = validate(); !e.empty()) throw InvalidArgument(e);
}

std::vector<Point2> resample_polyline(std::span<const Point2> line, double spacing) {
  if (!(spacing > 0.0)) throw InvalidArgument("resample_polyline: spacing must be > 0");
  std::vector<Point2> out;
  if (line.empty()) return out;
  std::vector<double> cum(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i)
    cum[i] = cum[i - 1] + distance(line[i - 1], line[i]);
  const double length = cum.back();
  out.push_back(line.front());
  if (!(length > 0.0)) return out;
  const auto pieces =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(length / spacing)));
  std::size_t seg = 1;
  for (std::size_t j = 1; j < pieces; ++j) {
    const double s = length * static_cast<double>(j) / static_cast<double>(pieces);
    while (seg + 1 < line.size() && cum[seg] < s) ++seg;
    const double len = cum[seg] - cum[seg - 1];
    const double u = len > 0.0 ? std::clamp((s - cum[seg - 1]) / len, 0.0, 1.0) : 0.0;
    out.push_back(line[seg - 1] + (line[seg] - line[seg - 1]) * u);
  }
  out.push_back(line.back());
  return out;
}

namespace {

// A shortest grid path hugs corners and door jambs at the least clearance the grid allows (cell
// centres 0.2 m from an occupied centre, so the surface itself can be 0.15 m away). Each interior
// point moves up the eta gradient towards `want`, by at most one cell and only onto traversable
// cells, so that the raw route (and the clearance bounds the smoothers take from it) keeps off the
// walls wherever there is room. The two ends (the robot, a task view) stay.
void push_off_obstacles(std::vector<Point2>& leg, const DistanceField& eta,
                        const TraversableGrid* traversable, double want) {
  const double max_push = eta.grid().resolution();
  for (std::size_t i = 1; i + 1 < leg.size(); ++i) {
    const FieldSample s = eta.sample(leg[i]);
    const double g = s.gradient.norm();
    if (!(s.value < want) || !(g > 1e-9)) continue;
    const Point2 q = leg[i] + s.gradient * (std::min(want - s.value, max_push) / g);
    if (!(eta.value(q) > s.value)) continue;
    if (traversable && !traversable->value_at(q, 0)) continue;
    leg[i] = q;
  }
}

}  // namespace

SmoothingProblem build_smoothing_problem(const Pose2& robot, std::span<const Pose2> views,
                                         const GeodesicOracle& oracle,
                                         std::shared_ptr<const DistanceField> eta,
                                         const SmoothingSettings& settings) {
  if (!eta) throw InvalidArgument("build_smoothing_problem: eta is missing");
  if (!(settings.spacing > 0.0))
    throw InvalidArgument("build_smoothing_problem: spacing must be > 0");
  SmoothingProblem p;
  p.lambda = settings.lambda;
  p.eta_floor = settings.eta_floor;
  p.clearance = settings.clearance;
  p.clearance_margin = settings.clearance_margin.value_or(0.9 * eta->grid().resolution());
  p.speed = settings.speed;
  p.max_yaw_rate = settings.max_yaw_rate;
  p.start_yaw = robot.theta;
  if (settings.traversable) {
    p.traversable = settings.traversable;
  } else if (oracle.grid().geometry() == eta->grid().geometry()) {
    p.traversable = std::make_shared<const TraversableGrid>(oracle.grid());
  }
  p.eta = std::move(eta);
  p.polyline.push_back(robot.position());
  Point2 from = robot.position();
  for (std::size_t k = 0; k < views.size(); ++k) {
    const Point2 to = views[k].position();
    std::vector<Point2> leg = oracle.path(from, to);
    if (leg.empty()) {
      throw InvalidArgument(
          fmt::format("build_smoothing_problem: view {} at ({:.3f}, {:.3f}) is unreachable from "
                      "({:.3f}, {:.3f})",
                      k, to.x, to.y, from.x, from.y));
    }
    // The grid path joins cell centres; the exact start and view positions close it.
    leg.insert(leg.begin(), from);
    leg.push_back(to);
    leg.erase(std::unique(leg.begin(), leg.end()), leg.end());
    push_off_obstacles(leg, *p.eta, p.traversable.get(), p.clearance + p.clearance_margin);
    const std::vector<Point2> samples = resample_polyline(leg, settings.spacing);
    p.polyline.insert(p.polyline.end(), samples.begin() + 1, samples.end());
    p.tasks.push_back({p.polyline.size() - 1, to, views[k].theta});
    from = to;
  }
  p.require_valid();
  return p;
}

std::vector<double> clearance_bounds(const SmoothingProblem& problem) {
  std::vector<double> b(problem.size());
  const double want = problem.clearance + problem.clearance_margin;
  for (std::size_t i = 0; i < b.size(); ++i)
    b[i] = std::min(want, problem.eta->value(problem.polyline[i]));
  return b;
}

}  // namespace omtscan
