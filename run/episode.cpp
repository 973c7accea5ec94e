#include "run/episode.hpp"

#include <fmt/format.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/rng.hpp"
#include "core/version.hpp"
#include "formulations/grid/distance_field.hpp"
#include "io/atomic_file.hpp"
#include "robots/sim/ground_truth.hpp"
#include "robots/sim/scene_plan.hpp"
#include "robots/sim/scene_spec.hpp"
#include "robots/sim/sim_team.hpp"
#include "robots/sim/start_positions.hpp"
#include "run/episode_outputs.hpp"
#include "run/metrics.hpp"
#include "scanner/mapping/map_options.hpp"
#include "scanner/mapping/planning_maps.hpp"

namespace omtscan {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

std::vector<Vec3> surface_positions(const ScanMaps& maps) {
  return maps.state().tsdf().surface_positions();
}

// The scan region of a simulated scene: the xy bounds of everything that rises above the band's
// floor (walls, furniture) plus a margin, so that a ground plane reaching past an open door is not
// explored.
std::array<double, 4> scene_region(const Scene& scene, double band_min) {
  std::array<double, 4> r{1e300, 1e300, -1e300, -1e300};
  for (const auto& t : scene.mesh.triangles) {
    double top = -1e300;
    for (std::uint32_t v : t) top = std::max(top, scene.mesh.vertices[v].z);
    if (top < scene.floor_z + band_min) continue;
    for (std::uint32_t v : t) {
      const Vec3& p = scene.mesh.vertices[v];
      r = {std::min(r[0], p.x), std::min(r[1], p.y), std::max(r[2], p.x), std::max(r[3], p.y)};
    }
  }
  constexpr double kMargin = 0.3;
  return {r[0] - kMargin, r[1] - kMargin, r[2] + kMargin, r[3] + kMargin};
}

// The scene's floor (floor geometry, or the inside of its walls when it has too little) grown by
// kMargin: the scan region of maps.scene_region = floor. Null when the scene has no floor cells.
std::shared_ptr<const Grid2D<std::uint8_t>> scene_floor_cells(const Scene& scene) {
  constexpr double kMargin = 0.3;
  const ScenePlan plan = rasterize_plan(scene);
  const Grid2D<std::uint8_t>& floor = plan.floor;
  bool any = false;
  for (std::size_t i = 0; i < floor.size() && !any; ++i) any = floor[i] != 0;
  if (!any) return nullptr;
  const Grid2D<double> to_floor = euclidean_distance_transform(floor);  // 0 on the floor
  auto out = std::make_shared<Grid2D<std::uint8_t>>(floor.geometry(), 0);
  for (std::size_t i = 0; i < floor.size(); ++i) (*out)[i] = to_floor[i] <= kMargin;
  return out;
}

MapOptions episode_map_options(const ResolvedConfig& cfg, const Scene* scene) {
  MapOptions mo = map_options_from_config(cfg);
  if (scene) {
    const std::array<double, 4> r = scene_region(*scene, mo.band_min);
    if (r[0] < r[2] && r[1] < r[3]) mo.region = r;
    if (cfg.params("maps").get_string("scene_region") == "floor")
      mo.region_cells = scene_floor_cells(*scene);
  }
  return mo;
}

// Reference maps of the whole scene for the known_scene task source (UB): noise-free frames from a
// lattice of reachable poses, 12 yaws each, fused like any other frames.
std::unique_ptr<ScanMaps> build_reference(const ResolvedConfig& cfg,
                                          const sim::DepthCamera& clean_camera,
                                          const sim::ReachableArea& reach,
                                          const MapOptions& map_options) {
  auto ref = std::make_unique<ScanMaps>(scan_state_options_from_config(cfg), map_options);
  const GridGeometry& g = reach.centres.geometry();
  const int step = std::max(1, static_cast<int>(std::lround(1.5 / g.resolution)));
  int frames = 0;
  for (int y = step / 2; y < g.height; y += step) {
    for (int x = step / 2; x < g.width; x += step) {
      if (!reach.centres[Cell{x, y}]) continue;
      const Point2 p = g.cell_center({x, y});
      ref->mark_footprint(p, 0.18);
      for (int k = 0; k < 12; ++k) {
        sim::CaptureRequest req;
        req.pose = {p.x, p.y, kTwoPi * k / 12};
        ref->integrate(clean_camera.capture(req).frame);
        ++frames;
      }
    }
  }
  log::info("known scene: reference maps from {} noise-free frames", frames);
  return ref;
}

OracleOptions oracle_options_from_config(const ResolvedConfig& cfg) {
  const ParamSet& t = cfg.params("tasks");
  const ParamSet& maps = cfg.params("maps");
  OracleOptions o;
  o.target_pct = t.get_double("target_pct");
  o.spacing = t.get_double("spacing");
  o.yaws = static_cast<int>(t.get_int("yaws"));
  o.max_angle_deg = t.get_double("max_angle_deg");
  o.min_gain = t.get_double("min_gain");
  o.cover_by_metric = t.get_string("cover_by") == "metric";
  o.d_min = maps.get_double("d_min");
  o.d_max = maps.get_double("d_max");
  o.inlier_distance = QualityOptions{}.inlier_distance;
  return o;
}

// The planning maps of a complete scene, owning the ScanMaps they point into.
std::shared_ptr<const PlanningMaps> known_scene_maps(std::unique_ptr<ScanMaps> scan) {
  struct Owner {
    std::unique_ptr<ScanMaps> scan;
    PlanningMaps maps;
  };
  auto owner = std::make_shared<Owner>();
  owner->maps = scan->planning_maps();
  owner->scan = std::move(scan);
  return std::shared_ptr<const PlanningMaps>(owner, &owner->maps);
}

class EpisodeObserver : public LoopObserver {
 public:
  EpisodeObserver(const EpisodeOptions& opt, const ScanMaps& maps,
                  const sim::SurfaceSamples& scannable, const sim::SurfaceSamples& all,
                  const sim::RayCaster& caster, std::vector<TimelinePoint>& timeline,
                  IntervalDumper* dumper, SurfaceDistanceCache& distances)
      : opt_(opt),
        maps_(maps),
        scannable_(scannable),
        all_(all),
        caster_(caster),
        timeline_(timeline),
        dumper_(dumper),
        distances_(distances) {}

  void on_plan(const IntervalRecord& rec, const IntervalPlan& plan,
               const PlanningMaps& maps) override {
    if (dumper_) dumper_->dump(rec, plan, maps);
  }

  ~EpisodeObserver() noexcept override {
    try {
      finish();
    } catch (...) {  // a metric that failed while the scan itself failed: the scan's error wins
    }
  }

  // The interval's reconstruction is copied now; its completeness and accuracy are measured in
  // the background while the team drives on (they read only the copy and the ground truth).
  void on_interval(const IntervalRecord& rec) override {
    finish();
    std::vector<Vec3> pts = surface_positions(maps_);
    const std::size_t slot = timeline_.size();
    timeline_.push_back({rec.index, rec.t_end, rec.frames_total, 0.0, 0.0, 0.0});
    background_.run([this, slot, rec, pts = std::move(pts)] {
      const ReconstructionQuality q =
          reconstruction_quality(scannable_, all_, pts, caster_, QualityOptions{}, &distances_);
      timeline_[slot].completeness_pct = q.completeness_pct;
      timeline_[slot].accuracy_m = q.accuracy_m;
      timeline_[slot].accuracy_rms_m = q.accuracy_rms_m;
      if (opt_.progress) {
        log::info(
            "interval {:3d} | t {:6.1f} s | {:5d} frames | {:3d} tasks ({} assigned) | "
            "completeness {:5.1f}% | PT {:.0f} ms",
            rec.index, rec.t_end, rec.frames_total, rec.tasks, rec.assigned, q.completeness_pct,
            rec.times.total_ms());
      }
    });
  }

  /// Waits for the last interval's metrics (rethrows what they threw).
  void finish() { background_.wait(); }

  bool should_stop() override { return opt_.should_stop && opt_.should_stop(); }

 private:
  const EpisodeOptions& opt_;
  const ScanMaps& maps_;
  const sim::SurfaceSamples& scannable_;
  const sim::SurfaceSamples& all_;
  const sim::RayCaster& caster_;
  std::vector<TimelinePoint>& timeline_;
  IntervalDumper* dumper_;
  SurfaceDistanceCache& distances_;
  tbb::task_group background_;
};

}  // namespace

json metrics_json(const EpisodeMetrics& m) {
  return {
      {"completeness_pct", m.completeness_pct},
      {"completeness_all_pct", m.completeness_all_pct},
      {"accuracy_m", m.accuracy_m},
      {"accuracy_rms_m", m.accuracy_rms_m},
      {"energy_m", m.energy_m},
      {"energy_per_m2", m.energy_per_m2},
      {"load_balance_cov", m.load_balance_cov},
      {"frames", m.frames},
      {"sim_time_s", m.sim_time_s},
      {"wall_time_s", m.wall_time_s},
      {"intervals", m.intervals},
      {"collisions", m.collisions},
      {"robot_contacts", m.robot_contacts},
      {"coordination_wait_s", m.coordination_wait_s},
      {"planned_wait_s", m.planned_wait_s},
      {"safety_hold_s", m.safety_hold_s},
      {"coordination_replans", m.coordination_replans},
      {"planned_waits", m.planned_waits},
      {"deadlocks_resolved", m.deadlocks_resolved},
      {"teammate_pixels_dropped", m.teammate_pixels_dropped},
      {"teammate_hits_dropped", m.teammate_hits_dropped},
      {"blocked_replans", m.blocked_replans},
      {"covered_view_stops", m.covered_view_stops},
      {"unseen_looks", m.unseen_looks},
      {"fallbacks", m.fallbacks},
      {"stale_events", m.stale_events},
      {"planning_time_ms_mean", m.planning_ms_mean},
      {"planning_time_ms_max", m.planning_ms_max},
      {"interval_duration_s_mean", m.interval_s_mean},
      {"omt_objective_mean",
       std::isfinite(m.omt_objective_mean) ? json(m.omt_objective_mean) : json(nullptr)},
      {"omt_objective_intervals", m.omt_objective_intervals},
      {"observable_pct", std::isfinite(m.observable_pct) ? json(m.observable_pct) : json(nullptr)},
      {"completeness_observable_pct", std::isfinite(m.completeness_observable_pct)
                                          ? json(m.completeness_observable_pct)
                                          : json(nullptr)},
      {"waste_taken_m", m.waste_taken_m},
      {"waste_abandoned_m", m.waste_abandoned_m},
      {"waste_revisit_m", m.waste_revisit_m},
      {"waste_other_m", m.waste_other_m},
      {"views_planned", m.views_planned},
      {"views_taken", m.views_taken},
      {"views_abandoned", m.views_abandoned},
      {"idle_robot_s", m.idle_robot_s},
      {"driven_off_floor_m",
       std::isfinite(m.driven_off_floor_m) ? json(m.driven_off_floor_m) : json(nullptr)},
      {"termination_reason", m.termination_reason}};
}

sim::RangeSensorOptions range_sensor_options(const ResolvedConfig& cfg) {
  const ParamSet& range = cfg.params("range_sensor");
  sim::RangeSensorOptions o;
  o.enabled = range.get_bool("enabled");
  o.height = range.get_double("height");
  o.rings = static_cast<int>(range.get_int("rings"));
  o.vertical_fov_deg = range.get_double("vertical_fov_deg");
  o.beams = static_cast<int>(range.get_int("beams"));
  o.max_range = range.get_double("max_range");
  o.trigger_distance = range.get_double("trigger_distance");
  return o;
}

EpisodeWorld load_episode_world(const ResolvedConfig& cfg, const std::string& scene_spec,
                                bool with_samples) {
  const ParamSet& robots = cfg.params("robots");
  const ParamSet& sensor = cfg.params("sensor");
  const ParamSet& maps_p = cfg.params("maps");
  const auto seed = static_cast<std::uint64_t>(cfg.params("run").get_int("seed"));
  const Rng rng(seed);
  const int count = static_cast<int>(robots.get_int("count"));
  const double radius = robots.get_double("radius");
  EpisodeWorld w;

  // Scene, with the floor moved to z = 0 (the maps measure heights from there).
  SceneSpecOptions so;
  so.plan.robot_radius = radius;
  w.scene = load_scene(scene_spec, so);
  if (w.scene.floor_z != 0.0) {
    for (Vec3& v : w.scene.mesh.vertices) v.z -= w.scene.floor_z;
    w.scene.floor_z = 0.0;
  }
  w.caster = std::make_shared<const sim::RayCaster>(w.scene.mesh);
  sim::DepthCameraOptions& co = w.camera;
  co.camera = camera_model_from_config(cfg);
  co.mount_height = sensor.get_double("mount_height");
  co.min_range = sensor.get_double("min_range");
  co.max_range = sensor.get_double("max_range");
  co.noise.enabled = sensor.get_bool("noise");

  sim::GroundTruthMapOptions mo;
  mo.band_lo = maps_p.get_double("band_min");
  mo.band_hi = maps_p.get_double("band_max");
  w.gt_map = sim::ground_truth_map(w.scene, *w.caster, mo);
  const Point2 start = w.scene.start_points.at(0);
  w.reach = sim::reachable_free_area(w.gt_map, start, radius);
  w.collider = std::make_shared<const sim::MeshDiscCollider>(w.caster, w.scene.floor_z, mo.band_lo,
                                                             mo.band_hi);
  sim::StartPlacementOptions po;
  po.spread = robots.get_double("start_spread");
  po.robot_radius = radius;
  po.clearance_radius = std::max(radius, robots.get_double("start_clearance"));
  po.min_clearance_radius = std::min(po.clearance_radius, 1.5 * radius);  // crowded starts
  Rng start_rng = rng.split("starts");
  w.starts = sim::place_robots(count, start, w.gt_map, *w.collider, po, start_rng);

  if (with_samples) {
    Rng sample_rng = rng.split("gt_samples");
    sim::SurfaceSampleOptions scannable_opt;
    w.scannable = sim::sample_surface(w.scene, scannable_opt, sample_rng);
    sim::SurfaceSampleOptions all_opt;
    all_opt.floor_ceiling = sim::FloorCeilingRule::kKeep;
    w.all = sim::sample_surface(w.scene, all_opt, sample_rng);
  }
  return w;
}

namespace {

// What a run reads from files: its results must not be written over them.
std::vector<fs::path> episode_inputs(const ResolvedConfig& cfg, const EpisodeOptions& opt) {
  std::vector<fs::path> in(cfg.sources.begin(), cfg.sources.end());
  if (!opt.scene.empty()) in.emplace_back(opt.scene);
  return in;
}

}  // namespace

EpisodeReport run_episode(const ResolvedConfig& cfg, const EpisodeOptions& opt) {
  const ParamSet& robots = cfg.params("robots");
  const ParamSet& loop = cfg.params("loop");
  check_dispatch_combination(cfg);
  if (!opt.out_dir.empty())  // before the world is loaded
    prepare_episode_out(opt.out_dir, episode_inputs(cfg, opt));
  const EpisodeWorld world = load_episode_world(cfg, opt.scene);
  const sim::DepthCamera camera(world.caster, world.scene.floor_z, world.camera);
  sim::SimTeamOptions to;
  to.motion.speed = robots.get_double("speed");
  to.motion.max_yaw_rate = robots.get_double("max_yaw_rate_deg") * kPi / 180.0;
  to.motion.dt = loop.get_double("dt");
  to.motion.radius = robots.get_double("radius");
  to.motion.trigger_distance = loop.get_double("trigger_distance");
  to.motion.trigger_angle = loop.get_double("trigger_angle_deg") * kPi / 180.0;
  to.range_sensor = range_sensor_options(cfg);
  to.physical = robots.get_bool("physical");
  to.body_height = robots.get_double("height");
  to.stop_gap = robots.get_double("stop_gap");
  // With the coordination stage the reservations keep robots apart in time; the safety layer then
  // stops only for contact close ahead.
  if (to.physical && cfg.has("coordination") && cfg.section("coordination").backend != "none")
    to.moving_lead_s = 0.0;
  to.speeds = robots.get_reals("speeds");  // one per robot (the schema checks the count)
  to.stale_robot = static_cast<int>(cfg.params("faults").get_int("stale_robot"));
  to.stale_after_s = cfg.params("faults").get_double("stale_after_s");
  const Rng rng(static_cast<std::uint64_t>(cfg.params("run").get_int("seed")));
  sim::SimTeam team(world.starts, camera, *world.collider, to, rng.split("team"));
  return run_episode_with_team(cfg, opt, team, &world);
}

namespace {

// Forwards the loop's hooks to the episode's own observer and the caller's (if any).
class ObserverPair : public LoopObserver {
 public:
  ObserverPair(LoopObserver* a, LoopObserver* b) : a_(a), b_(b) {}
  void on_plan(const IntervalRecord& rec, const IntervalPlan& plan,
               const PlanningMaps& maps) override {
    for (LoopObserver* o : {a_, b_})
      if (o) o->on_plan(rec, plan, maps);
  }
  void on_interval(const IntervalRecord& rec) override {
    for (LoopObserver* o : {a_, b_})
      if (o) o->on_interval(rec);
  }
  bool should_stop() override { return (a_ && a_->should_stop()) || (b_ && b_->should_stop()); }

 private:
  LoopObserver* a_;
  LoopObserver* b_;
};

// Progress lines and stopping for a team without ground truth.
class ProgressObserver : public LoopObserver {
 public:
  explicit ProgressObserver(const EpisodeOptions& opt) : opt_(opt) {}
  void on_interval(const IntervalRecord& rec) override {
    if (opt_.progress) {
      log::info(
          "interval {:3d} | t {:6.1f} s | {:5d} frames | {:3d} tasks ({} assigned) | PT {:.0f} ms",
          rec.index, rec.t_end, rec.frames_total, rec.tasks, rec.assigned, rec.times.total_ms());
    }
  }
  bool should_stop() override { return opt_.should_stop && opt_.should_stop(); }

 private:
  const EpisodeOptions& opt_;
};

// The scanned floor in the ground-truth map's encoding (unknown = outside), for paths.png.
sim::GroundTruthMap scanned_floor_map(ScanMaps& maps) {
  const PlanningMaps pm = maps.planning_maps();
  return pm.floor
      .floor;  // FloorState {unknown, free, occupied} = MapCell {outside, free, occupied}
}

}  // namespace

EpisodeReport run_episode_with_team(const ResolvedConfig& cfg, const EpisodeOptions& opt,
                                    RobotTeam& team, const EpisodeWorld* world) {
  const auto wall0 = Clock::now();
  check_dispatch_combination(cfg);
  if (!opt.out_dir.empty()) prepare_episode_out(opt.out_dir, episode_inputs(cfg, opt));
  EpisodeReport report;
  for (int i = 0; i < team.size(); ++i) report.starts.push_back(team.state(i).pose);
  report.config_hash = cfg.hash();

  const MapOptions map_options = episode_map_options(cfg, world ? &world->scene : nullptr);
  ScanMaps maps(scan_state_options_from_config(cfg), map_options);
  // The sources that know the scene (UB's known_scene, the oracle) navigate on the maps of the
  // complete scene, made from noise-free frames; the oracle also chooses its views from it.
  std::shared_ptr<const PlanningMaps> reference;
  std::shared_ptr<const std::vector<TaskView>> oracle_views;
  std::shared_ptr<const OracleTruth> oracle_truth;
  const std::string tasks = cfg.section("tasks").backend;
  if (tasks == "known_scene" || tasks == "oracle") {
    if (!world)
      throw InvalidArgument(fmt::format("the {} task source needs the scene's ground truth",
                                        tasks == "oracle" ? "oracle" : "known_scene (method ub)"));
    sim::DepthCameraOptions clean = world->camera;
    clean.noise.enabled = false;
    const sim::DepthCamera clean_camera(world->caster, world->scene.floor_z, clean);
    reference = known_scene_maps(build_reference(cfg, clean_camera, world->reach, map_options));
    if (tasks == "oracle") {
      const OracleOptions oo = oracle_options_from_config(cfg);
      report.oracle = oracle_cover(world->scannable, clean_camera, world->reach.centres, oo);
      log::info("oracle: {}", report.oracle->summary.message);
      oracle_views = std::make_shared<const std::vector<TaskView>>(report.oracle->views);
      // The ground truth is copied for the re-scoring that reads it only.
      if (cfg.params("tasks").get_string("rescore") == "ground_truth") {
        auto truth = std::make_shared<OracleTruth>();
        for (const sim::SurfaceSample& s : world->scannable.samples) {
          truth->samples.push_back(s.point);
          truth->areas.push_back(s.area);
        }
        truth->target_area = oo.target_pct / 100.0 * world->scannable.total_area;
        truth->inlier_distance = oo.inlier_distance;
        truth->view_samples = report.oracle->view_samples;
        oracle_truth = std::move(truth);
      }
    }
  }
  const auto seed = static_cast<std::uint64_t>(cfg.params("run").get_int("seed"));
  Planner planner(PlannerOptions::from_config(cfg),
                  planner_backends_from_config(cfg, seed, reference, oracle_views, oracle_truth));

  std::unique_ptr<IntervalDumper> dumper;
  if (opt.dump_intervals && !opt.out_dir.empty())
    dumper = std::make_unique<IntervalDumper>(opt.out_dir / "intervals");
  std::unique_ptr<LoopObserver> own;
  // Each interval's accuracy asks only for the points that changed since the last.
  SurfaceDistanceCache distances;
  if (world) {
    own = std::make_unique<EpisodeObserver>(opt, maps, world->scannable, world->all, *world->caster,
                                            report.timeline, dumper.get(), distances);
  } else {
    own = std::make_unique<ProgressObserver>(opt);
  }
  ObserverPair observer(own.get(), opt.observer);
  ScanLoop scan_loop(ScanLoopOptions::from_config(cfg), planner, team, maps, &observer);
  report.result = scan_loop.run();
  if (auto* episode = dynamic_cast<EpisodeObserver*>(own.get())) episode->finish();
  const EpisodeResult& r = report.result;

  // Metrics.
  EpisodeMetrics& m = report.metrics;
  if (world) {
    const std::vector<Vec3> pts = surface_positions(maps);
    const ReconstructionQuality q = reconstruction_quality(
        world->scannable, world->all, pts, *world->caster, QualityOptions{}, &distances);
    m.completeness_pct = q.completeness_pct;
    m.completeness_all_pct = q.completeness_all_pct;
    m.accuracy_m = q.accuracy_m;
    m.accuracy_rms_m = q.accuracy_rms_m;
    m.area_m2 = world->reach.area_m2;
    m.driven_off_floor_m = driven_off_floor_m(r.driven, world->reach.covered);
    if (report.oracle) {
      m.observable_pct = report.oracle->observable_pct;
      m.completeness_observable_pct = observable_completeness_pct(
          world->scannable, report.oracle->observable, pts, QualityOptions{}.inlier_distance);
    }
  }
  const sim::GroundTruthMap floor = world ? sim::GroundTruthMap{} : scanned_floor_map(maps);
  if (!world) {
    const double cell = floor.geometry().resolution * floor.geometry().resolution;
    for (int y = 0; y < floor.height(); ++y)
      for (int x = 0; x < floor.width(); ++x)
        if (floor[Cell{x, y}] == static_cast<std::uint8_t>(sim::MapCell::kFree)) m.area_m2 += cell;
  }
  for (int i = 0; i < team.size(); ++i) report.path_lengths.push_back(team.state(i).odometer_m);
  const EnergyMetrics e = energy_metrics(report.path_lengths, m.area_m2);
  m.energy_m = e.energy_m;
  m.energy_per_m2 = e.energy_per_m2;
  m.load_balance_cov = e.load_balance_cov;
  m.frames = r.frames;
  m.intervals = static_cast<int>(r.intervals.size());
  m.collisions = r.collisions();
  m.robot_contacts = r.robot_contacts();
  m.deadlocks_resolved = r.count(RobotEvent::Kind::kDeadlock);
  m.teammate_pixels_dropped = r.teammate_pixels_dropped;
  m.teammate_hits_dropped = r.teammate_hits_dropped;
  for (int i = 0; i < team.size(); ++i) m.safety_hold_s += team.state(i).wait_s;
  m.planned_wait_s = r.planned_wait_s;
  m.coordination_wait_s = m.safety_hold_s + m.planned_wait_s;
  m.coordination_replans = r.coordination_replans;
  m.planned_waits = static_cast<int>(r.waits.size());
  m.blocked_replans = r.blocked_replans();
  m.covered_view_stops = r.covered_view_stops;
  m.unseen_looks = r.unseen_looks;
  m.stale_events = r.count(RobotEvent::Kind::kStale);
  double objective_sum = 0.0;
  for (const auto& rec : r.intervals) {
    m.fallbacks += static_cast<int>(rec.fallbacks.size());
    m.planning_ms_max = std::max(m.planning_ms_max, rec.times.total_ms());
    m.interval_s_mean += rec.t_end - rec.t_start;
    if (rec.objective && std::isfinite(rec.objective->total())) {
      objective_sum += rec.objective->total();
      ++m.omt_objective_intervals;
    }
  }
  if (m.omt_objective_intervals > 0)
    m.omt_objective_mean = objective_sum / m.omt_objective_intervals;
  if (!r.intervals.empty()) {
    m.planning_ms_mean = r.planning_time_ms / static_cast<double>(r.intervals.size());
    m.interval_s_mean /= static_cast<double>(r.intervals.size());
  }
  m.sim_time_s = r.sim_time_s;
  m.termination_reason = to_string(r.termination);
  {
    std::vector<std::pair<double, double>> curve;
    for (const TimelinePoint& p : report.timeline) curve.emplace_back(p.t, p.completeness_pct);
    if (world) curve.emplace_back(r.sim_time_s, m.completeness_pct);
    report.waste = account_waste(r, team.size(), curve);
    const WasteTotals& w = report.waste.total;
    m.waste_taken_m = w.taken_m;
    m.waste_abandoned_m = w.abandoned_m;
    m.waste_revisit_m = w.revisit_m;
    m.waste_other_m = w.other_m;
    m.views_planned = w.views_planned;
    m.views_taken = w.views_taken;
    m.views_abandoned = w.views_abandoned;
    m.idle_robot_s = w.idle_s;
  }
  m.wall_time_s = std::chrono::duration<double>(Clock::now() - wall0).count();

  if (!opt.out_dir.empty()) {
    Scene no_scene;
    no_scene.name = "scanned (no ground truth)";
    EpisodeFiles files{cfg,    opt, world ? world->scene : no_scene, world ? world->gt_map : floor,
                       report, maps};
    write_episode_files(files);
  }
  return report;
}

}  // namespace omtscan
