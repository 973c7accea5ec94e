#include "scanner/tasks/termination.hpp"

#include <algorithm>
#include <cmath>

#include "scanner/tasks/view_search.hpp"

namespace omtscan {

TerminationCheck termination_test(std::span<const TaskView> tasks, const Traversability2D& floor,
                                  std::span<const Pose2> robots, double threshold) {
  TerminationCheck out;
  const Grid2D<std::uint8_t> reach = reachable_cells(floor, robots, 0.5);
  for (const TaskView& t : tasks) {
    if (!(t.importance > threshold)) continue;
    const auto c = nearest_free_cell(floor.traversable, t.view.position(), 0.5);
    if (!c || !reach[*c]) continue;
    ++out.reachable_tasks;
    out.best_importance = std::max(out.best_importance, t.importance);
  }
  out.terminate = out.reachable_tasks == 0;
  return out;
}

}  // namespace omtscan
