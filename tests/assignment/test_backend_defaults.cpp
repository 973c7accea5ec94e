// Every declared default of every assigner equals the field of its options struct.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "solvers/assignment/greedy.hpp"
#include "solvers/assignment/lloyd_capacity.hpp"
#include "solvers/assignment/min_cost_flow.hpp"
#include "solvers/assignment/power_diagram.hpp"
#include "solvers/registries.hpp"
#include "tests/support/backend_defaults.hpp"

namespace omtscan {
namespace {

std::int64_t i(int v) {
  return v;
}

TEST(AssignerDefaults, EveryDeclaredDefaultIsTheOptionsDefault) {
  const LloydCapacityOptions lloyd;
  const PowerDiagramOptions power;
  const GreedyOptions greedy;
  const MinCostFlowOptions flow;
  const test::OptionDefaults options{
      {"lloyd_capacity",
       {{"delta", lloyd.delta},
        {"refine", lloyd.refine},
        {"strategy", lloyd_strategy_names().name(lloyd.strategy)},
        {"max_iterations", i(lloyd.max_iterations)}}},
      {"power_diagram",
       {{"max_iterations", i(power.max_iterations)},
        {"max_weight_steps", i(power.max_weight_steps)}}},
      {"greedy", {{"targets", i(greedy.targets)}}},
      {"voronoi_segments", {}},
      {"min_cost_flow",
       {{"cost", flow_cost_names().name(flow.cost)}, {"max_iterations", i(flow.max_iterations)}}},
  };
  test::ExpectDefaultsMatchOptions(assigner_registry().info(), options, {});
}

}  // namespace
}  // namespace omtscan
