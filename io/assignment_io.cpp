#include "io/assignment_io.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "core/file_text.hpp"
#include "io/atomic_file.hpp"

namespace omtscan {

namespace {

// Sanity bounds that keep every cell index representable.
constexpr double kMinResolution = 1e-4;
constexpr double kMaxResolution = 100.0;
constexpr double kMaxAssignmentCoordinate = 1e6;

class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const {
    const YAML::Mark m = n.Mark();
    throw InputError({name_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0}, what);
  }

  YAML::Node require(const YAML::Node& map, const char* key, const std::string& where) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, where + ": missing key '" + key + "'");
    return n;
  }

  double real(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + ": expected a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, what + ": expected a finite number");
      return v;
    } catch (const YAML::BadConversion&) {
      fail(n, what + ": expected a number, got '" + n.Scalar() + "'");
    }
  }

  std::vector<double> reals(const YAML::Node& n, std::size_t count, const std::string& what) const {
    if (!n.IsSequence() || n.size() != count) {
      fail(n, what + ": expected a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < count; ++i)
      v.push_back(real(n[i], what + "[" + std::to_string(i) + "]"));
    return v;
  }

  // [x, y, theta] with x and y within kMaxAssignmentCoordinate of 0.
  std::vector<double> position(const YAML::Node& n, const std::string& what) const {
    std::vector<double> v = reals(n, 3, what);
    if (std::abs(v[0]) > kMaxAssignmentCoordinate || std::abs(v[1]) > kMaxAssignmentCoordinate) {
      fail(n, fmt::format("{}: x and y must be within {} m of 0", what, kMaxAssignmentCoordinate));
    }
    return v;
  }

  void check_keys(const YAML::Node& map, std::initializer_list<const char*> keys,
                  const std::string& where) const {
    if (!map.IsMap()) fail(map, where + ": expected a mapping");
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, where + ": keys must be plain words");
      const std::string k = kv.first.Scalar();
      bool known = false;
      std::string valid;
      for (const char* key : keys) {
        known = known || k == key;
        valid += (valid.empty() ? "" : ", ") + std::string(key);
      }
      if (!known) fail(kv.first, where + ": unknown key '" + k + "'; valid: " + valid);
    }
  }

  SavedAssignmentProblem read(const YAML::Node& root) const {
    SavedAssignmentProblem out;
    check_keys(root, {"grid", "snap_radius", "robots", "tasks", "capacities"}, "problem");
    const YAML::Node grid = require(root, "grid", "problem");
    check_keys(grid, {"origin", "resolution", "rows"}, "grid");
    const std::vector<double> origin = reals(require(grid, "origin", "grid"), 2, "grid.origin");
    const YAML::Node res_node = require(grid, "resolution", "grid");
    const double res = real(res_node, "grid.resolution");
    if (!(res >= kMinResolution && res <= kMaxResolution)) {
      fail(res_node,
           fmt::format("grid.resolution: must be in [{}, {}] m", kMinResolution, kMaxResolution));
    }
    for (double o : origin) {
      if (std::abs(o) > kMaxAssignmentCoordinate)
        fail(grid["origin"],
             fmt::format("grid.origin: must be within {} m of 0", kMaxAssignmentCoordinate));
    }
    const YAML::Node rows = require(grid, "rows", "grid");
    if (!rows.IsSequence() || rows.size() == 0)
      fail(rows, "grid.rows: expected a non-empty list of strings");
    const int height = static_cast<int>(rows.size());
    int width = -1;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (!rows[i].IsScalar())
        fail(rows[i], "grid.rows[" + std::to_string(i) + "]: expected a string");
      const int w = static_cast<int>(rows[i].Scalar().size());
      if (width < 0) width = w;
      if (w != width || w == 0) {
        fail(rows[i],
             fmt::format("grid.rows[{}]: expected {} characters like the first row, got {}", i,
                         width, w));
      }
    }
    out.grid = TraversableGrid(GridGeometry{{origin[0], origin[1]}, res, width, height}, 0);
    for (int i = 0; i < height; ++i) {
      const std::string& row = rows[static_cast<std::size_t>(i)].Scalar();
      for (int x = 0; x < width; ++x) {
        const char ch = row[static_cast<std::size_t>(x)];
        if (ch != '.' && ch != '#') {
          fail(rows[static_cast<std::size_t>(i)],
               fmt::format(
                   "grid.rows[{}]: character {} is '{}'; expected '.' (free) or '#' (blocked)", i,
                   x + 1, ch));
        }
        out.grid[Cell{x, height - 1 - i}] = ch == '.' ? 1 : 0;
      }
    }
    if (const YAML::Node n = root["snap_radius"]) {
      out.snap_radius = real(n, "snap_radius");
      if (out.snap_radius < 0.0) fail(n, "snap_radius: must be >= 0");
    }
    const YAML::Node robots = require(root, "robots", "problem");
    if (!robots.IsSequence()) fail(robots, "robots: expected a list");
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::string where = "robots[" + std::to_string(i) + "]";
      const YAML::Node r = robots[i];
      check_keys(r, {"pose", "speed"}, where);
      const auto pose = position(require(r, "pose", where), where + ".pose");
      AssignmentRobot robot{{pose[0], pose[1], pose[2]}, 0.3};
      if (const YAML::Node s = r["speed"]) {
        robot.speed = real(s, where + ".speed");
        if (!(robot.speed > 0.0)) fail(s, where + ".speed: must be > 0");
      }
      out.robots.push_back(robot);
    }
    if (out.robots.empty()) fail(robots, "robots: at least one robot is needed");
    const YAML::Node tasks = require(root, "tasks", "problem");
    if (!tasks.IsSequence()) fail(tasks, "tasks: expected a list");
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const std::string where = "tasks[" + std::to_string(i) + "]";
      const YAML::Node t = tasks[i];
      check_keys(t, {"view", "importance"}, where);
      const auto view = position(require(t, "view", where), where + ".view");
      AssignmentTask task{{view[0], view[1], view[2]}, 1.0};
      if (const YAML::Node s = t["importance"]) {
        task.importance = real(s, where + ".importance");
        if (task.importance < 0.0) fail(s, where + ".importance: must be >= 0");
      }
      out.tasks.push_back(task);
    }
    if (const YAML::Node c = root["capacities"]) {
      out.capacities = reals(c, out.robots.size(), "capacities");
      for (std::size_t i = 0; i < out.capacities.size(); ++i) {
        if (out.capacities[i] < 0.0)
          fail(c[i], "capacities[" + std::to_string(i) + "]: must be >= 0");
      }
    }
    return out;
  }

 private:
  std::string name_;
};

std::vector<std::string> grid_rows(const TraversableGrid& g) {
  std::vector<std::string> rows;
  for (int y = g.height() - 1; y >= 0; --y) {
    std::string row(static_cast<std::size_t>(g.width()), '#');
    for (int x = 0; x < g.width(); ++x)
      if (g[Cell{x, y}] != 0) row[static_cast<std::size_t>(x)] = '.';
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

AssignmentProblem SavedAssignmentProblem::problem(const GeodesicOracle& oracle) const {
  AssignmentProblem p;
  p.robots = robots;
  p.tasks = tasks;
  p.capacities = capacities;
  p.geodesic = &oracle;
  return p;
}

SavedAssignmentProblem parse_assignment_problem(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({name, e.mark.line + 1, e.mark.column + 1}, "syntax error: " + e.msg);
  }
  if (!root.IsMap())
    throw InputError({name, 1, 1}, "expected a mapping with grid, robots and tasks");
  try {
    return Reader(name).read(root);
  } catch (const YAML::Exception& e) {  // a shape the checks above did not foresee
    throw InputError({name, e.mark.line + 1, e.mark.column + 1}, "unexpected structure: " + e.msg);
  }
}

SavedAssignmentProblem read_assignment_problem(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext != ".yaml" && ext != ".yml" && ext != ".json") {
    throw InputError({file.string()}, "expected a .yaml, .yml or .json file");
  }
  return parse_assignment_problem(read_file_text(file, "assignment problem"), file.string());
}

std::string format_assignment_problem_yaml(const SavedAssignmentProblem& p) {
  const GridGeometry& g = p.grid.geometry();
  std::string s = "# omtscan assignment problem\n";
  s += fmt::format("grid:\n  origin: [{}, {}]\n  resolution: {}\n  rows:\n", g.origin.x, g.origin.y,
                   g.resolution);
  for (const std::string& row : grid_rows(p.grid)) s += fmt::format("    - \"{}\"\n", row);
  s += fmt::format("snap_radius: {}\n", p.snap_radius);
  s += "robots:\n";
  for (const auto& r : p.robots) {
    s += fmt::format("  - {{pose: [{}, {}, {}], speed: {}}}\n", r.pose.x, r.pose.y, r.pose.theta,
                     r.speed);
  }
  s += p.tasks.empty() ? "tasks: []\n" : "tasks:\n";
  for (const auto& t : p.tasks) {
    s += fmt::format("  - {{view: [{}, {}, {}], importance: {}}}\n", t.view.x, t.view.y,
                     t.view.theta, t.importance);
  }
  if (!p.capacities.empty()) s += fmt::format("capacities: [{}]\n", fmt::join(p.capacities, ", "));
  return s;
}

std::string format_assignment_problem_json(const SavedAssignmentProblem& p) {
  const GridGeometry& g = p.grid.geometry();
  nlohmann::ordered_json j;
  j["grid"]["origin"] = {g.origin.x, g.origin.y};
  j["grid"]["resolution"] = g.resolution;
  j["grid"]["rows"] = grid_rows(p.grid);
  j["snap_radius"] = p.snap_radius;
  j["robots"] = nlohmann::ordered_json::array();
  for (const auto& r : p.robots)
    j["robots"].push_back({{"pose", {r.pose.x, r.pose.y, r.pose.theta}}, {"speed", r.speed}});
  j["tasks"] = nlohmann::ordered_json::array();
  for (const auto& t : p.tasks) {
    j["tasks"].push_back(
        {{"view", {t.view.x, t.view.y, t.view.theta}}, {"importance", t.importance}});
  }
  if (!p.capacities.empty()) j["capacities"] = p.capacities;
  return j.dump(2) + "\n";
}

void write_assignment_problem(const std::filesystem::path& file, const SavedAssignmentProblem& p) {
  const std::string ext = file.extension().string();
  if (ext == ".json") {
    write_file_atomic(file, format_assignment_problem_json(p));
  } else if (ext == ".yaml" || ext == ".yml") {
    write_file_atomic(file, format_assignment_problem_yaml(p));
  } else {
    throw Error("write_assignment_problem: " + file.string() +
                ": expected a .yaml, .yml or .json name");
  }
}

}  // namespace omtscan
