#include "formulations/assignment/assignment.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace omtscan {

Assignment Assignment::empty(std::size_t robots, std::size_t tasks) {
  return from_labels(std::vector<int>(tasks, -1), robots);
}

Assignment Assignment::from_labels(const std::vector<int>& robot_of_task, std::size_t robots) {
  Assignment a;
  a.tasks_of_robot.resize(robots);
  for (std::size_t t = 0; t < robot_of_task.size(); ++t) {
    const int r = robot_of_task[t];
    if (r < -1 || r >= static_cast<int>(robots)) {
      throw InvalidArgument("Assignment::from_labels: task " + std::to_string(t) + " has robot " +
                            std::to_string(r) + " of " + std::to_string(robots));
    }
    if (r < 0) {
      a.unassigned.push_back(static_cast<int>(t));
    } else {
      a.tasks_of_robot[static_cast<std::size_t>(r)].push_back(static_cast<int>(t));
    }
  }
  return a;  // built in increasing task order, hence sorted
}

std::vector<int> Assignment::labels(std::size_t tasks) const {
  std::vector<int> out(tasks, -1);
  for (std::size_t r = 0; r < tasks_of_robot.size(); ++r) {
    for (int t : tasks_of_robot[r]) {
      if (t >= 0 && static_cast<std::size_t>(t) < tasks)
        out[static_cast<std::size_t>(t)] = static_cast<int>(r);
    }
  }
  return out;
}

std::size_t Assignment::assigned_count() const {
  std::size_t n = 0;
  for (const auto& s : tasks_of_robot) n += s.size();
  return n;
}

std::string check_partition(const Assignment& a, std::size_t robots, std::size_t tasks) {
  if (a.tasks_of_robot.size() != robots) {
    return "has " + std::to_string(a.tasks_of_robot.size()) + " robot sets for " +
           std::to_string(robots) + " robots";
  }
  std::vector<int> seen(tasks, 0);
  auto visit = [&](int t, const std::string& where) -> std::string {
    if (t < 0 || static_cast<std::size_t>(t) >= tasks) {
      return where + " holds task " + std::to_string(t) + " outside 0.." + std::to_string(tasks);
    }
    if (seen[static_cast<std::size_t>(t)]++ != 0)
      return "task " + std::to_string(t) + " appears twice";
    return {};
  };
  for (std::size_t r = 0; r < robots; ++r) {
    for (int t : a.tasks_of_robot[r]) {
      if (auto e = visit(t, "robot " + std::to_string(r)); !e.empty()) return e;
    }
  }
  for (int t : a.unassigned) {
    if (auto e = visit(t, "the unassigned list"); !e.empty()) return e;
  }
  for (std::size_t t = 0; t < tasks; ++t) {
    if (seen[t] == 0) return "task " + std::to_string(t) + " is neither assigned nor unassigned";
  }
  return {};
}

}  // namespace omtscan
