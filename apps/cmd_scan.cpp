// `omtscan scan`: one simulated multi-robot scan of a scene with a method preset or config file.
#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>

#include "apps/cli_checks.hpp"
#include "apps/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "io/output_path.hpp"
#include "run/config_paths.hpp"
#include "run/episode.hpp"
#include "run/episode_outputs.hpp"
#include "run/run_spec.hpp"
#include "scanner/loop/run_config.hpp"

namespace omtscan::app {

namespace {

std::atomic<int> g_signal{0};  // the signal that asked the scan to stop (0: none)
extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
}

struct ScanArgs {
  std::string scene = "builtin:suncg1_like";
  std::string method = "full";
  std::string config;
  int robots = 0;
  std::int64_t seed = 0;
  std::string out = "out/scan";
  std::vector<std::string> overrides;
  bool dump_intervals = false;
  int stale_robot = -1;
  double stale_after = 0.0;
  std::vector<double> speeds;
};

void print_metrics(const EpisodeReport& r, const std::string& out, bool physical) {
  const std::string run_file = run_file_name(r.result.termination);
  const EpisodeMetrics& m = r.metrics;
  fmt::print("\n{:<28} {}\n", "termination", m.termination_reason);
  fmt::print("{:<28} {:.1f} %  (with floor/ceiling {:.1f} %)\n", "completeness", m.completeness_pct,
             m.completeness_all_pct);
  fmt::print("{:<28} {:.4f} m  (RMS {:.4f} m)\n", "accuracy (mean distance)", m.accuracy_m,
             m.accuracy_rms_m);
  fmt::print("{:<28} {:.1f} m  ({:.3f} m per m^2 of {:.1f} m^2)\n", "total energy", m.energy_m,
             m.energy_per_m2, m.area_m2);
  const double driven = m.waste_taken_m + m.waste_abandoned_m + m.waste_revisit_m + m.waste_other_m;
  if (driven > 0.0) {
    const auto pct = [&](double v) { return 100.0 * v / driven; };
    fmt::print(
        "{:<28} {:.0f} % towards task views taken, {:.0f} % towards views abandoned, {:.0f} % "
        "over floor driven before, {:.0f} % with no view ahead\n",
        "  where the metres went", pct(m.waste_taken_m), pct(m.waste_abandoned_m),
        pct(m.waste_revisit_m), pct(m.waste_other_m));
    const WasteTotals& w = r.waste.total;
    if (w.revisit_m > 0.0)
      fmt::print(
          "{:<28} {:.0f} % towards views found after that floor was driven, {:.0f} % towards "
          "views known then, {:.0f} % with no view ahead\n",
          "  of the returns", 100.0 * w.revisit_found_later_m / w.revisit_m,
          100.0 * w.revisit_known_m / w.revisit_m,
          100.0 * (w.revisit_m - w.revisit_found_later_m - w.revisit_known_m) / w.revisit_m);
    if (std::isfinite(m.driven_off_floor_m) && m.driven_off_floor_m > 0.0)
      fmt::print("{:<28} {:.1f} m ({:.0f} %) off the scene's floor\n", "  driven",
                 m.driven_off_floor_m, pct(m.driven_off_floor_m));
    fmt::print("{:<28} {} handed out, {} taken, {} abandoned; {:.0f} robot-s idle\n",
               "  task views", m.views_planned, m.views_taken, m.views_abandoned, m.idle_robot_s);
  }
  fmt::print("{:<28} {:.3f}\n", "load balance (COV)", m.load_balance_cov);
  fmt::print("{:<28} {}\n", "frames (redundancy)", m.frames);
  fmt::print("{:<28} {}  (mean {:.1f} s each)\n", "intervals", m.intervals, m.interval_s_mean);
  fmt::print("{:<28} {:.1f} ms mean, {:.1f} ms max\n", "planning time per interval",
             m.planning_ms_mean, m.planning_ms_max);
  fmt::print("{:<28} {:.1f} s simulated, {:.1f} s wall\n", "time", m.sim_time_s, m.wall_time_s);
  fmt::print("{:<28} {} collisions, {} blocked-path replans, {} fallbacks, {} stale robots\n",
             "faults", m.collisions, m.blocked_replans, m.fallbacks, m.stale_events);
  if (physical) {
    fmt::print("{:<28} {} (a robot stopped by another)\n", "robot-robot contacts",
               m.robot_contacts);
    fmt::print(
        "{:<28} {:.1f} robot-s waiting: {} planned waits ({:.1f} s, o in paths.png), {:.1f} s "
        "held by the safety layer; {} space-time detours, {} deadlocks stopped to replan\n",
        "coordination", m.coordination_wait_s, m.planned_waits, m.planned_wait_s, m.safety_hold_s,
        m.coordination_replans, m.deadlocks_resolved);
    fmt::print("{:<28} {} depth pixels, {} lidar hits on teammates not fused\n", "teammate filter",
               m.teammate_pixels_dropped, m.teammate_hits_dropped);
  } else {
    fmt::print(
        "{:<28} {} (discs overlapping; robots pass through each other: robots.physical "
        "is off)\n",
        "robot-robot contacts", m.robot_contacts);
  }
  if (!out.empty())
    fmt::print(
        "\nresults in {}/ ({}, paths.csv, map.bt, reconstruction.ply)\npaths picture: "
        "{}/paths.png\n",
        out, run_file, out);
}

}  // namespace

void add_scan_command(CLI::App& app) {
  auto a = std::make_shared<ScanArgs>();
  auto* cmd =
      app.add_subcommand("scan", "run one simulated multi-robot scan and write its results");
  cmd->add_option("--scene", a->scene,
                  "scene spec: builtin:NAME, apartment:SEED:AREA, a mesh or a .world")
      ->capture_default_str();
  cmd->add_option("--method", a->method, "method preset (configs/methods/NAME.yaml)")
      ->capture_default_str();
  cmd->add_option("--config", a->config, "a config file instead of a preset")
      ->check(CLI::ExistingFile);
  cmd->add_option("--robots", a->robots, "number of robots (default: the config's robots.count)")
      ->check(CLI::Range(1, 1000));
  add_seed_option(cmd, a->seed, "seed of every random stream, in [0, 2^63)");
  cmd->add_option("--out", a->out, "result folder")->capture_default_str();
  cmd->add_option("--set", a->overrides, "override section.key=value (repeatable)");
  cmd->add_flag("--dump-intervals", a->dump_intervals,
                "write per-interval maps, tasks and paths for the figures");
  cmd->add_option("--stale-robot", a->stale_robot,
                  "fault injection: this robot's pose stops updating (sets faults.stale_robot)")
      ->check(CLI::Range(0, 999))
      ->group("");
  cmd->add_option("--stale-after", a->stale_after, "... from this simulated time on, s")
      ->check(finite_number())
      ->group("");
  cmd->add_option("--speeds", a->speeds,
                  "per-robot speeds, m/s (heterogeneous team; sets robots.speeds)")
      ->delimiter(',')
      ->check(finite_number());
  cmd->callback([a] {
    RunSpec spec;
    spec.method = a->config.empty() ? a->method : a->config;
    spec.scene = a->scene;
    spec.robots = a->robots;
    spec.seed = static_cast<std::uint64_t>(a->seed);
    spec.overrides = a->overrides;
    // Fault injection lands in the config too (faults.*): a run with it is another run.
    if (a->stale_robot >= 0) {
      spec.overrides.push_back(fmt::format("faults.stale_robot={}", a->stale_robot));
      spec.overrides.push_back(fmt::format("faults.stale_after_s={}", a->stale_after));
    }
    if (!a->speeds.empty()) {
      // In the resolved config (and so in run.json and the config hash) like any other setting.
      std::string list;
      for (double v : a->speeds) list += (list.empty() ? "" : ",") + fmt::format("{}", v);
      spec.overrides.push_back("robots.speeds=[" + list + "]");
    }
    const ResolvedConfig cfg = resolve_run_config(spec, run_config_schema(), config_search_paths());
    prepare_output_dir(a->out, "--out");  // before any work: results must have somewhere to go
    EpisodeOptions opt;
    opt.scene = a->scene;
    opt.method = a->config.empty() ? a->method : std::filesystem::path(a->config).stem().string();
    opt.out_dir = a->out;
    opt.dump_intervals = a->dump_intervals;
    opt.should_stop = [] { return g_signal.load() != 0; };
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    log::info("scan: {} on {} with {} robots, seed {} (config {})", opt.method, a->scene,
              cfg.params("robots").get_int("count"), a->seed, cfg.hash());
    const EpisodeReport r = run_episode(cfg, opt);
    print_metrics(r, a->out, cfg.params("robots").get_bool("physical"));
    if (const int sig = g_signal.load(); sig != 0) {
      log::warn("scan stopped by signal {}: {}/{} holds what it had", sig, a->out,
                run_file_name(r.result.termination));
      throw CLI::RuntimeError(128 +
                              sig);  // the shell's convention: 130 for SIGINT, 143 for SIGTERM
    }
    if (r.metrics.frames == 0)
      throw Error(fmt::format("the scan fused no depth frame ({}): nothing was scanned",
                              r.metrics.termination_reason));
  });
}

}  // namespace omtscan::app
