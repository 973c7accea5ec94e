// `omtscan tsp FILE.tsp`: solve a TSPLIB instance as a closed tour with a registered sequencer and
// report n, length, time and the gap to the optimum when one is known (--optima FILE, a sibling
// NAME.opt.tour, or an optima.txt next to the instance); optionally write the tour and a picture.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "io/atomic_file.hpp"
#include "io/output_path.hpp"
#include "io/tsplib.hpp"
#include "run/topview.hpp"
#include "solvers/registries.hpp"
#include "solvers/routing/sequencer.hpp"

namespace omtscan::app {

namespace {

namespace fs = std::filesystem;

struct TspOptions {
  std::string file;
  std::string solver = "christofides";
  std::vector<std::string> polish;
  std::string variant;
  std::string tour_out;
  std::string optima;
  std::string png;
  double max_memory_gb = 2.0;
};

// The routing problem is a dense n x n matrix of doubles, and the sequencers hold about three of
// them at once (measured with /usr/bin/time at 4000 EUC_2D nodes: christofides 410 MB = 3.2
// matrices, nearest 273 MB = 2.1). Above the limit the command refuses at once instead of running
// into bad_alloc or swap (issue 20: 20,000 nodes passed 8.5 GB).
constexpr double kMatricesHeld = 3.5;

double dense_memory_gb(int n) {
  return kMatricesHeld * 8.0 * static_cast<double>(n) * static_cast<double>(n) / 1e9;
}

void check_memory(int n, const TspOptions& o) {
  const double need = dense_memory_gb(n);
  if (need <= o.max_memory_gb) return;
  int largest = 0;
  while (dense_memory_gb(largest + 100) <= o.max_memory_gb) largest += 100;
  throw InputError({o.file},
                   fmt::format("{} nodes need a dense {} x {} distance matrix: about {:.1f} GB "
                               "for {} (above --max-memory-gb {:g}); up to about {} nodes "
                               "fit",
                               n, n, n, need, o.solver, o.max_memory_gb, largest));
}

struct KnownOptimum {
  double value = 0.0;
  std::string source;
};

std::optional<KnownOptimum> lookup_optimum(const TspOptions& o, const TsplibInstance& inst,
                                           const std::string& name) {
  const fs::path file(o.file);
  if (!o.optima.empty()) {
    const auto table =
        read_optima(o.optima);  // the user asked for this file: its faults are errors
    if (auto it = table.find(name); it != table.end()) return KnownOptimum{it->second, o.optima};
    log::warn("{} has no optimum for '{}'", o.optima, name);
  }
  for (const fs::path& tour :
       {file.parent_path() / (name + ".opt.tour"), fs::path(file).replace_extension(".opt.tour")}) {
    if (!fs::exists(tour)) continue;
    try {
      const std::vector<int> t = read_tsplib_tour(tour, inst.dimension);
      return KnownOptimum{tsplib_tour_length(inst, t), tour.string()};
    } catch (const InputError& e) {
      log::warn("ignoring optimal tour: {}", e.what());
    }
  }
  const fs::path table_file = file.parent_path() / "optima.txt";
  if (fs::exists(table_file)) {
    try {
      const auto table = read_optima(table_file);
      if (auto it = table.find(name); it != table.end())
        return KnownOptimum{it->second, table_file.string()};
    } catch (const InputError& e) {
      log::warn("ignoring optima table: {}", e.what());
    }
  }
  return std::nullopt;
}

// The tour over the instance's coordinates, about 800 pixels across.
void draw_tour(const TsplibInstance& inst, const std::vector<int>& order, const std::string& title,
               const fs::path& png) {
  if (inst.coords.empty())
    throw Error("tsp: --png needs coordinates, and " + inst.name + " has none");
  Point2 lo = inst.coords[0], hi = inst.coords[0];
  for (const Point2& p : inst.coords) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, 1e-9});
  TopView view(lo, hi, 800.0 / extent, 0.04 * extent);
  view.fill_background({1, 1, 1});
  std::vector<Point2> ring;
  for (int v : order) ring.push_back(inst.coords[v]);
  ring.push_back(ring.front());
  view.draw_polyline(ring, palette_color(0), 0.003 * extent);
  for (const Point2& p : inst.coords) view.draw_circle(p, 0.004 * extent, {0.2, 0.2, 0.2}, true);
  view.draw_circle(inst.coords[order.front()], 0.01 * extent, palette_color(1), true);
  view.draw_text_px(10, 20, title, {0, 0, 0}, 14);
  view.write_png(png);
}

void run_tsp(const TspOptions& o) {
  using Clock = std::chrono::steady_clock;
  // Where the results go is checked before the work that makes them.
  if (!o.tour_out.empty())
    check_output_file(o.tour_out, "--tour-out", {".tour"}, {o.file, o.optima});
  if (!o.png.empty()) check_output_file(o.png, "--png", {".png"}, {o.file, o.optima});
  const auto t0 = Clock::now();
  const TsplibInstance inst = read_tsplib(o.file);
  check_memory(inst.dimension, o);
  const std::string name = inst.name.empty() ? fs::path(o.file).stem().string() : inst.name;
  RoutingProblem problem;
  problem.start = 0;
  problem.end_rule = EndRule::kClosed;
  problem.distances = inst.distance_matrix();
  for (int i = 1; i < inst.dimension; ++i) problem.tasks.push_back(i);
  const auto t1 = Clock::now();

  ParamSet params;
  if (!o.polish.empty()) params.set("polish", o.polish);
  if (!o.variant.empty()) params.set("variant", o.variant);
  const auto sequencer = sequencer_registry().create(o.solver, params);
  const auto t2 = Clock::now();
  RoutingResult result = sequencer->sequence(problem);
  const auto t3 = Clock::now();
  result.summary.time_s = std::chrono::duration<double>(t3 - t2).count();
  if (!result.summary.usable()) throw Error("tsp: " + result.summary.brief());
  const double read_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double solve_ms = result.summary.time_s * 1e3;

  fmt::print("instance: {} ({}, {})\n", name, inst.weight_type_name, o.file);
  fmt::print("n: {}\n", inst.dimension);
  fmt::print("solver: {}{}\n", o.solver, o.polish.empty() ? "" : " + " + join_names(o.polish));
  fmt::print("length: {}\n", result.length);
  fmt::print("time: {:.1f} ms (read {:.1f} ms, solve {:.1f} ms)\n", read_ms + solve_ms, read_ms,
             solve_ms);
  if (const auto opt = lookup_optimum(o, inst, name)) {
    fmt::print("optimum: {} ({})\n", opt->value, opt->source);
    if (opt->value > 0)
      fmt::print("gap: {:.2f}%\n", 100.0 * (result.length - opt->value) / opt->value);
    else
      fmt::print("gap: undefined (the optimum is 0)\n");
  } else {
    fmt::print("gap: unknown (no optimum found)\n");
  }
  log::info("{}", result.summary.brief());
  if (!o.tour_out.empty()) {
    write_file_atomic(o.tour_out, format_tsplib_tour(name, result.order,
                                                     fmt::format("length {} by omtscan {}",
                                                                 result.length, o.solver)));
    fmt::print("tour: {}\n", o.tour_out);
  }
  if (!o.png.empty()) {
    draw_tour(
        inst, result.order,
        fmt::format("{}: {} ({}), length {}", name, o.solver, join_names(o.polish), result.length),
        o.png);
    fmt::print("picture: {}\n", o.png);
  }
}

}  // namespace

void add_tsp_command(CLI::App& app) {
  auto opts = std::make_shared<TspOptions>();
  auto* cmd = app.add_subcommand(
      "tsp", "solve a TSPLIB instance (closed tour) and report length, time and gap");
  cmd->add_option("file", opts->file, "TSPLIB .tsp file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--solver", opts->solver, "sequencer back-end (see `omtscan list`)")
      ->capture_default_str();
  cmd->add_option("--polish", opts->polish, "local search after construction: two_opt, or_opt")
      ->delimiter(',');
  cmd->add_option("--variant", opts->variant, "christofides open-path variant (paper, hoogeveen)");
  cmd->add_option("--tour-out", opts->tour_out, "write the tour in TSPLIB .tour format");
  cmd->add_option("--optima", opts->optima, "file of 'name optimum' lines");
  cmd->add_option("--png", opts->png, "draw the tour over the coordinates (PNG)");
  cmd->add_option("--max-memory-gb", opts->max_memory_gb,
                  "refuse an instance whose dense distance matrices would need more, GB")
      ->check(CLI::Range(0.01, 1024.0))
      ->capture_default_str();
  cmd->callback([opts] { run_tsp(*opts); });
}

}  // namespace omtscan::app
