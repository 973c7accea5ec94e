// Fuzzes the saved assignment problem reader: any input must parse or throw omtscan::Error, never
// crash, hang or leak. A parsed problem must survive its YAML and JSON round trips unchanged, and
// small ones must get a valid partition from every assigner (only reachable tasks, capacities
// where claimed).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "io/assignment_io.hpp"
#include "solvers/assignment/assigner.hpp"
#include "solvers/registries.hpp"

namespace {

bool same(const omtscan::SavedAssignmentProblem& a, const omtscan::SavedAssignmentProblem& b) {
  if (!(a.grid.geometry() == b.grid.geometry()) || a.grid.data() != b.grid.data()) return false;
  if (a.snap_radius != b.snap_radius || a.capacities != b.capacities) return false;
  if (a.robots.size() != b.robots.size() || a.tasks.size() != b.tasks.size()) return false;
  for (std::size_t i = 0; i < a.robots.size(); ++i)
    if (!(a.robots[i].pose == b.robots[i].pose) || a.robots[i].speed != b.robots[i].speed)
      return false;
  for (std::size_t i = 0; i < a.tasks.size(); ++i)
    if (!(a.tasks[i].view == b.tasks[i].view) || a.tasks[i].importance != b.tasks[i].importance)
      return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace omtscan;
  const std::string text(reinterpret_cast<const char*>(data), size);
  SavedAssignmentProblem p;
  try {
    p = parse_assignment_problem(text, "fuzz.yaml");
  } catch (const Error&) {
    return 0;
  }
  if (!same(p, parse_assignment_problem(format_assignment_problem_yaml(p), "round.yaml")))
    __builtin_trap();
  if (!same(p, parse_assignment_problem(format_assignment_problem_json(p), "round.json")))
    __builtin_trap();
  if (p.grid.size() > 4000 || p.tasks.size() > 12 || p.robots.size() > 4) return 0;
  const GeodesicOracle oracle(p.grid, std::min(p.snap_radius, 2.0));
  const AssignmentProblem problem = p.problem(oracle);
  for (const std::string& name : assigner_registry().names()) {
    const AssignmentResult r = assigner_registry().create(name)->assign(problem);
    if (!check_partition(r.assignment, problem.robots.size(), problem.tasks.size()).empty())
      __builtin_trap();
    if (r.summary.status == SolveStatus::kInvalidInput) continue;
    if (!r.summary.usable()) __builtin_trap();
    const std::vector<double> caps = problem.resolved_capacities();
    for (std::size_t i = 0; i < problem.robots.size(); ++i) {
      const auto& set = r.assignment.tasks_of_robot[i];
      if (r.respects_capacities && static_cast<int>(set.size()) > capacity_limit(caps[i]))
        __builtin_trap();
      for (int t : set) {
        if (!std::isfinite(
                oracle.distance(problem.robots[i].pose.position(),
                                problem.tasks[static_cast<std::size_t>(t)].view.position()))) {
          __builtin_trap();
        }
      }
    }
  }
  return 0;
}
