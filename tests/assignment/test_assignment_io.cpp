#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/assignment_io.hpp"
#include "solvers/registries.hpp"
#include "tests/support/assignment_checks.hpp"
#include "tests/support/shared_data.hpp"

namespace omtscan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

SavedAssignmentProblem sample() {
  SavedAssignmentProblem p;
  p.grid = TraversableGrid(GridGeometry{{-1.0, 2.0}, 0.25, 6, 4}, 1);
  p.grid[Cell{2, 1}] = 0;
  p.grid[Cell{5, 3}] = 0;
  p.snap_radius = 0.3;
  p.robots = {{{-0.5, 2.3, 0.1}, 0.3}, {{0.1, 2.9, -3.0}, 0.45}};
  p.tasks = {{{0.2, 2.4, 1.0 / 3.0}, 2.5}, {{0.0, 2.2, 0.0}, 0.0}};
  return p;
}

void expect_same(const SavedAssignmentProblem& a, const SavedAssignmentProblem& b) {
  EXPECT_EQ(a.grid.geometry(), b.grid.geometry());
  EXPECT_EQ(a.grid.data(), b.grid.data());
  EXPECT_EQ(a.snap_radius, b.snap_radius);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].pose, b.robots[i].pose);
    EXPECT_EQ(a.robots[i].speed, b.robots[i].speed);
  }
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    EXPECT_EQ(a.tasks[i].view, b.tasks[i].view);  // exact: shortest round-trip doubles
    EXPECT_EQ(a.tasks[i].importance, b.tasks[i].importance);
  }
  EXPECT_EQ(a.capacities, b.capacities);
}

TEST(AssignmentIo, YamlAndJsonRoundTripExactly) {
  const fs::path dir =
      fs::temp_directory_path() / ("omtscan_assignment_io_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  SavedAssignmentProblem p = sample();
  for (bool with_caps : {false, true}) {
    if (with_caps) p.capacities = {1.5, 0.5};
    for (const char* name : {"p.yaml", "p.json"}) {
      write_assignment_problem(dir / name, p);
      expect_same(p, read_assignment_problem(dir / name));
    }
  }
  EXPECT_THROW(write_assignment_problem(dir / "p.txt", p), Error);
  fs::remove_all(dir);
}

TEST(AssignmentIo, RowsAreTopFirst) {
  const SavedAssignmentProblem p = parse_assignment_problem(
      "grid: {origin: [0, 0], resolution: 1, rows: ['#..', '...']}\nrobots: [{pose: [0.5, 0.5, "
      "0]}]\ntasks: []\n",
      "t");
  EXPECT_EQ((p.grid[Cell{0, 1}]), 0);  // top-left '#'
  EXPECT_EQ((p.grid[Cell{0, 0}]), 1);
  EXPECT_EQ(p.robots[0].speed, 0.3);
}

InputError parse_error(const std::string& text) {
  try {
    parse_assignment_problem(text, "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError({}, "");
}

TEST(AssignmentIo, ErrorsNameFileLineAndWhat) {
  const std::string grid = "grid:\n  origin: [0, 0]\n  resolution: 0.5\n  rows: ['....', '....']\n";
  InputError e = parse_error(grid + "robots:\n  - {pose: [1, 1, 0], speed: -1}\ntasks: []\n");
  EXPECT_EQ(e.where().file, "bad.yaml");
  EXPECT_EQ(e.where().line, 6);
  EXPECT_THAT(e.what(), HasSubstr("robots[0].speed"));
  e = parse_error(grid + "robots:\n  - {pose: [1, 1]}\ntasks: []\n");
  EXPECT_THAT(e.what(), HasSubstr("robots[0].pose: expected a list of 3 numbers"));
  e = parse_error(grid + "robots:\n  - {pose: [1, 1, 0]}\ntasks:\n  - {view: [1, x, 0]}\n");
  EXPECT_EQ(e.where().line, 8);
  EXPECT_THAT(e.what(), HasSubstr("tasks[0].view[1]"));
  e = parse_error(grid + "robots:\n  - {pose: [1, 1, 0]}\ntasks: []\ncolour: red\n");
  EXPECT_THAT(e.what(), HasSubstr("unknown key 'colour'"));
  e = parse_error(
      "grid:\n  origin: [0, 0]\n  resolution: 0.5\n  rows: ['....', '...']\nrobots: []\ntasks: "
      "[]\n");
  EXPECT_THAT(e.what(), HasSubstr("grid.rows[1]: expected 4 characters"));
  e = parse_error(
      "grid:\n  origin: [0, 0]\n  resolution: 0.5\n  rows: ['..x.']\nrobots: []\ntasks: []\n");
  EXPECT_THAT(e.what(), HasSubstr("'x'"));
  e = parse_error(grid + "tasks: []\n");
  EXPECT_THAT(e.what(), HasSubstr("missing key 'robots'"));
  e = parse_error(grid + "robots: []\ntasks: []\n");
  EXPECT_THAT(e.what(), HasSubstr("at least one robot"));
  e = parse_error(
      "grid: {origin: [0, 0], resolution: 0, rows: ['.']}\nrobots: [{pose: [0, 0, 0]}]\ntasks: "
      "[]\n");
  EXPECT_THAT(e.what(), HasSubstr("grid.resolution: must be in"));
  e = parse_error(grid + "robots:\n  - {pose: [1e300, 1, 0]}\ntasks: []\n");
  EXPECT_THAT(e.what(), HasSubstr("robots[0].pose: x and y must be within"));
  e = parse_error(
      grid + "robots:\n  - {? [1, 2] : 3, pose: [1, 1, 0]}\ntasks: []\n");  // found by the fuzzer
  EXPECT_THAT(e.what(), HasSubstr("keys must be plain words"));
  e = parse_error("grid: [unclosed\n");
  EXPECT_THAT(e.what(), HasSubstr("syntax error"));
  EXPECT_THROW(read_assignment_problem("/nonexistent/p.yaml"), InputError);
  EXPECT_THROW(read_assignment_problem("/nonexistent/p.txt"), InputError);
}

TEST(AssignmentIo, ShippedExampleSolvesWithEveryBackend) {
  const SavedAssignmentProblem saved =
      read_assignment_problem(test::test_data_dir() / "example_problem.yaml");
  EXPECT_EQ(saved.robots.size(), 3u);
  EXPECT_EQ(saved.tasks.size(), 20u);
  const GeodesicOracle oracle(saved.grid, saved.snap_radius);
  const AssignmentProblem problem = saved.problem(oracle);
  for (const std::string& name : assigner_registry().names()) {
    const AssignmentResult r = assigner_registry().create(name)->assign(problem);
    test::ExpectValidAssignment(problem, r);
  }
}

}  // namespace
}  // namespace omtscan
