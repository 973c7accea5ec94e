#include "run/episode_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "io/output_path.hpp"
#include "run/episode.hpp"
#include "run/ply_writer.hpp"
#include "run/topview.hpp"
#include "scanner/mapping/uncertainty_map.hpp"

namespace omtscan {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

template <class T, class F>
std::string grid_csv(const Grid2D<T>& g, F value) {
  std::string s;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (x) s += ',';
      s += value(g[Cell{x, y}]);
    }
    s += '\n';
  }
  return s;
}

json geometry_json(const GridGeometry& g) {
  return {{"origin", {g.origin.x, g.origin.y}},
          {"resolution", g.resolution},
          {"width", g.width},
          {"height", g.height}};
}

json objective_json(const std::optional<ObjectiveTerms>& o) {
  if (!o || !std::isfinite(o->total()))
    return nullptr;  // joint dispatch, or a task nobody can reach
  return {{"compactness", o->compactness},
          {"approach", o->approach},
          {"balance", o->balance},
          {"total", o->total()}};
}

json totals_json(const WasteTotals& w) {
  return {{"driven_m", w.driven_m},
          {"towards_taken_m", w.taken_m},
          {"towards_abandoned_m", w.abandoned_m},
          {"revisit_m", w.revisit_m},
          {"revisit_found_later_m", w.revisit_found_later_m},
          {"revisit_known_m", w.revisit_known_m},
          {"other_m", w.other_m},
          {"planned_m", w.planned_m},
          {"views_planned", w.views_planned},
          {"views_taken", w.views_taken},
          {"views_abandoned", w.views_abandoned},
          {"idle_s", w.idle_s}};
}

// Where the metres went: per run, per robot, per interval and robot, and the completeness gained
// per metre (pairs of team metres and share of the final completeness).
json waste_json(const WasteReport& w) {
  json robots = json::array();
  for (const WasteTotals& r : w.robots) robots.push_back(totals_json(r));
  json rows = json::array();
  for (const IntervalWaste& i : w.intervals) {
    rows.push_back({{"interval", i.interval},
                    {"robot", i.robot},
                    {"planned_m", i.planned_m},
                    {"driven_m", i.driven_m},
                    {"views_planned", i.views_planned},
                    {"views_taken", i.views_taken},
                    {"views_abandoned", i.views_abandoned},
                    {"idle_s", i.idle_s}});
  }
  json curve = json::array();
  for (const MetreCurvePoint& p : w.curve) curve.push_back({p.metres, p.share});
  return {{"total", totals_json(w.total)},
          {"robots", robots},
          {"intervals", rows},
          {"completeness_per_metre", curve}};
}

}  // namespace

void draw_paths_png(const fs::path& path, const sim::GroundTruthMap& gt, const EpisodeResult& r,
                    const std::vector<Pose2>& starts, const std::string& title) {
  const GridGeometry& g = gt.geometry();
  const Point2 lo = g.origin;
  const Point2 hi = g.origin + Point2{g.width * g.resolution, g.height * g.resolution};
  TopView view(lo, hi, 60.0, 0.2);
  view.fill_background({0.85, 0.85, 0.85});
  view.draw_grid(gt, [](std::uint8_t v) -> std::optional<Rgb> {
    if (v == static_cast<std::uint8_t>(sim::MapCell::kFree)) return Rgb{1, 1, 1};
    if (v == static_cast<std::uint8_t>(sim::MapCell::kOccupied)) return Rgb{0.25, 0.25, 0.25};
    return std::nullopt;
  });
  const int robots = static_cast<int>(starts.size());
  std::vector<std::vector<Point2>> lines(static_cast<std::size_t>(robots));
  for (const PathSample& s : r.driven) {
    auto& l = lines[static_cast<std::size_t>(s.robot)];
    if (l.empty() || distance(l.back(), {s.x, s.y}) > 0.02) l.push_back({s.x, s.y});
  }
  for (const DispatchedView& d : r.dispatched) {
    view.draw_arrow(d.view.view.position(), d.view.view.theta, 0.3, palette_color(d.robot), 0.025);
  }
  for (int i = 0; i < robots; ++i) {
    const Rgb c = palette_color(i);
    view.draw_polyline(lines[static_cast<std::size_t>(i)], c, 0.05, 0.9);
    view.draw_circle(starts[static_cast<std::size_t>(i)].position(), 0.18, c, false, 0.04);
    if (!lines[static_cast<std::size_t>(i)].empty())
      view.draw_circle(lines[static_cast<std::size_t>(i)].back(), 0.09, c, true);
  }
  // A ring per planned wait of the coordination stage, in the robot's colour.
  for (const CoordinationWait& w : r.waits) {
    view.draw_circle(w.where, 0.14, {0, 0, 0}, false, 0.03);
    view.draw_circle(w.where, 0.1, palette_color(w.robot), false, 0.03);
  }
  view.draw_text_px(8, 18, title, {0, 0, 0}, 14);
  view.write_png(path);
}

void IntervalDumper::dump(const IntervalRecord& rec, const IntervalPlan& plan,
                          const PlanningMaps& maps) const {
  const fs::path d = dir_ / fmt::format("{:03d}", rec.index);
  std::string tasks = "task,x,y,theta,importance,validness,robot\n";
  for (std::size_t k = 0; k < plan.tasks.tasks.size(); ++k) {
    const TaskView& t = plan.tasks.tasks[k];
    tasks +=
        fmt::format("{},{},{},{},{},{},{}\n", k, t.view.x, t.view.y, t.view.theta, t.importance,
                    t.validness, k < plan.robot_of_task.size() ? plan.robot_of_task[k] : -1);
  }
  write_file_atomic(d / "tasks.csv", tasks);
  std::string routes = "robot,kind,seq,x,y\n";
  for (const RobotPlan& p : plan.plans) {
    for (std::size_t i = 0; i < p.raw_route.size(); ++i) {
      routes += fmt::format("{},raw,{},{},{}\n", p.robot, i, p.raw_route[i].x, p.raw_route[i].y);
    }
    for (std::size_t i = 0; i < p.smoothing.path.size(); ++i) {
      routes += fmt::format("{},smooth,{},{},{}\n", p.robot, i, p.smoothing.path[i].x,
                            p.smoothing.path[i].y);
    }
  }
  write_file_atomic(d / "routes.csv", routes);
  if (plan.coordination) {
    // The reservations: every robot's timed footprint as it was handed to the robot.
    std::string res = "robot,t,x,y,yaw,task\n";
    for (const RobotPlan& p : plan.plans)
      for (const TrajectoryPoint& q : p.smoothing.trajectory.points)
        res += fmt::format("{},{:.3f},{:.4f},{:.4f},{:.4f},{}\n", p.robot, q.t, q.x, q.y, q.yaw,
                           q.task);
    write_file_atomic(d / "reservations.csv", res);
  }
  write_file_atomic(d / "floor.csv",
                    grid_csv(maps.floor.floor, [](std::uint8_t v) { return std::to_string(v); }));
  json meta{{"interval", rec.index},
            {"t_start", rec.t_start},
            {"frames", rec.frames_total},
            {"floor_geometry", geometry_json(maps.floor.geometry())},
            {"floor_states", {"unknown", "free", "occupied"}}};
  json robots = json::array();
  for (const PlannerRobot& r : rec.robots)
    robots.push_back({{"id", r.id}, {"x", r.pose.x}, {"y", r.pose.y}, {"theta", r.pose.theta}});
  meta["robots"] = robots;
  if (plan.coordination) {
    const CoordinationRecord& c = *plan.coordination;
    json waits = json::array();
    for (const RobotPlan& p : plan.plans)
      for (const CoordinationWait& w : p.waits)
        waits.push_back({{"robot", w.robot},
                         {"x", w.where.x},
                         {"y", w.where.y},
                         {"t", w.t},
                         {"duration", w.duration}});
    meta["coordination"] = {{"summary", c.summary},
                            {"conflicts_before", c.conflicts_before},
                            {"conflicts_left", c.conflicts},
                            {"detours", c.replans},
                            {"wait_s", c.wait_s},
                            {"priority_order", c.order},
                            {"waits", waits},
                            {"reservations", "reservations.csv"}};
  }
  if (maps.state) {
    // The 2D uncertainty map (the paper's Fig. 4): mean voxel uncertainty of each column in the
    // band.
    const Grid2D<float> u =
        UncertaintyMap(*maps.state).mean_projection(maps.options.band_min, maps.options.band_max);
    write_file_atomic(d / "uncertainty.csv",
                      grid_csv(u, [](float v) { return fmt::format("{:.3f}", v); }));
    meta["uncertainty"] = {{"file", "uncertainty.csv"},
                           {"geometry", geometry_json(u.geometry())},
                           {"projection", "mean over the voxels in the height band"},
                           {"band_m", {maps.options.band_min, maps.options.band_max}}};
  }
  if (maps.validness) {
    const int bins = maps.validness->bins();
    json slices = json::array();
    for (int q = 0; q < 4; ++q) {
      const int bin = q * bins / 4;
      const Grid2D<float> s = maps.validness->slice(bin);
      const std::string name = fmt::format("validness_{:03d}.csv", q * 90);
      write_file_atomic(d / name, grid_csv(s, [](float v) { return fmt::format("{:.3f}", v); }));
      slices.push_back({{"file", name}, {"yaw_deg", q * 90}, {"bin", bin}});
      meta["validness_geometry"] = geometry_json(s.geometry());
    }
    meta["validness"] = slices;
  }
  write_file_atomic(d / "meta.json", meta.dump(2) + "\n");
}

void write_episode_files(const EpisodeFiles& f) {
  const fs::path& out = f.options.out_dir;
  const EpisodeReport& rep = f.report;
  const EpisodeResult& r = rep.result;
  std::string csv = "t,robot,x,y,yaw\n";
  for (const PathSample& s : r.driven)
    csv += fmt::format("{:.3f},{},{:.4f},{:.4f},{:.4f}\n", s.t, s.robot, s.x, s.y, s.yaw);
  write_file_atomic(out / "paths.csv", csv);
  write_file_atomic(out / "map.bt", f.maps.state().occupancy().to_bt());
  write_ply(out / "reconstruction.ply", f.maps.state().tsdf().mesh());
  draw_paths_png(out / "paths.png", f.gt_map, r, rep.starts,
                 fmt::format("{} on {}: {} robots, {:.1f}% complete, {:.1f} m", f.options.method,
                             f.options.scene, rep.starts.size(), rep.metrics.completeness_pct,
                             rep.metrics.energy_m));

  json run;
  run["status"] = "complete";
  run["omtscan_version"] = kVersion;
  run["method"] = f.options.method;
  run["seed"] = f.config.params("run").get_int("seed");
  run["config_hash"] = rep.config_hash;
  run["config"] = f.config.to_yaml();
  run["config_sources"] = f.config.sources;
  run["scene"] = {{"spec", f.options.scene},
                  {"name", f.scene.name},
                  {"area_m2", rep.metrics.area_m2},
                  {"triangles", f.scene.mesh.triangle_count()}};
  run["metrics"] = metrics_json(rep.metrics);
  json starts = json::array();
  for (const Pose2& p : rep.starts) starts.push_back({p.x, p.y, p.theta});
  run["robots"] = {{"count", rep.starts.size()},
                   {"starts", starts},
                   {"path_length_m", rep.path_lengths},
                   {"frames", r.frames_per_robot}};
  json timeline = json::array();
  for (const TimelinePoint& t : rep.timeline) {
    timeline.push_back({{"interval", t.interval},
                        {"t", t.t},
                        {"frames", t.frames},
                        {"completeness_pct", t.completeness_pct},
                        {"accuracy_m", t.accuracy_m},
                        {"accuracy_rms_m", t.accuracy_rms_m}});
  }
  run["timeline"] = timeline;
  json intervals = json::array();
  for (const IntervalRecord& i : r.intervals) {
    intervals.push_back({{"index", i.index},
                         {"t_start", i.t_start},
                         {"t_end", i.t_end},
                         {"active_robots", i.active_robots},
                         {"tasks", i.tasks},
                         {"assigned", i.assigned},
                         {"unreachable", i.unreachable},
                         {"importance_sum", i.importance_sum},
                         {"tasks_per_robot", i.tasks_per_robot},
                         {"frames_total", i.frames_total},
                         {"planning_ms",
                          {{"maps", i.times.maps_ms},
                           {"tasks", i.times.tasks_ms},
                           {"assign", i.times.assign_ms},
                           {"route", i.times.route_ms},
                           {"smooth", i.times.smooth_ms},
                           {"coordinate", i.times.coordinate_ms},
                           {"total", i.times.total_ms()}}},
                         {"objective", objective_json(i.objective)},
                         {"fallbacks", i.fallbacks},
                         {"notes", i.notes}});
    if (i.coordination)
      intervals.back()["coordination"] = {{"conflicts_before", i.coordination->conflicts_before},
                                          {"conflicts_left", i.coordination->conflicts},
                                          {"detours", i.coordination->replans},
                                          {"wait_s", i.coordination->wait_s},
                                          {"summary", i.coordination->summary}};
  }
  run["intervals"] = intervals;
  run["waste"] = waste_json(rep.waste);
  json waits = json::array();
  for (const CoordinationWait& w : r.waits)
    waits.push_back(
        {{"robot", w.robot}, {"t", w.t}, {"x", w.where.x}, {"y", w.where.y}, {"s", w.duration}});
  run["waits"] = waits;
  json events = json::array();
  for (const RobotEvent& e : r.events) {
    json ev = {{"kind", to_string(e.kind)},
               {"robot", e.robot},
               {"t", e.t},
               {"x", e.where.x},
               {"y", e.where.y},
               {"what", e.what}};
    if (e.other >= 0) ev["other"] = e.other;
    events.push_back(std::move(ev));
  }
  run["events"] = events;
  run["termination"] = {{"reason", to_string(r.termination)}, {"detail", r.termination_detail}};
  // An interrupted run keeps what it has, but never under the name that means "completed".
  const bool complete = r.termination != Termination::kStopped;
  run["status"] = complete ? "complete" : "interrupted";
  write_file_atomic(out / run_file_name(r.termination), run.dump(2) + "\n");
}

const char* run_file_name(Termination t) {
  return t == Termination::kStopped ? "run.interrupted.json" : "run.json";
}

int prepare_episode_out(const fs::path& out, const std::vector<fs::path>& inputs) {
  prepare_output_dir(out, "--out");
  int removed = 0;
  for (const char* name : {"run.json", "run.interrupted.json", "paths.csv", "paths.png", "map.bt",
                           "reconstruction.ply", "intervals"}) {
    std::error_code ec;
    const fs::path p = out / name;
    if (!fs::exists(fs::symlink_status(p, ec))) continue;
    for (const fs::path& in : inputs) {
      std::error_code eq;
      if (fs::equivalent(p, in, eq))
        throw InputError({in.string()}, "is an input of this run and a result file name in --out " +
                                            out.string() + "; it would be overwritten");
    }
    const auto n = fs::remove_all(p, ec);
    if (ec)
      throw InputError({p.string()}, "cannot remove an earlier run's result: " + ec.message());
    removed += n > 0 ? 1 : 0;
  }
  if (removed > 0)
    log::info("{}: removed {} result file(s) of an earlier run", out.string(), removed);
  return removed;
}

}  // namespace omtscan
