// Every declared default of every sequencer and dispatcher equals the field of its options struct.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "solvers/registries.hpp"
#include "solvers/routing/amtsp.hpp"
#include "solvers/routing/christofides.hpp"
#include "solvers/routing/genetic_mtsp.hpp"
#include "solvers/routing/route_polish.hpp"
#include "tests/support/backend_defaults.hpp"

namespace omtscan {
namespace {

std::vector<std::string> move_names(const std::vector<PolishMove>& moves) {
  std::vector<std::string> out;
  for (PolishMove m : moves) out.push_back(polish_move_names().name(m));
  return out;
}

TEST(SequencerDefaults, EveryDeclaredDefaultIsTheOptionsDefault) {
  const PolishOptions polish;
  const std::map<std::string, ParamValue> polished{
      {"polish", move_names(polish.moves)},
      {"polish_neighbors", static_cast<std::int64_t>(polish.neighbors)}};
  test::OptionDefaults options{{"nearest", polished}, {"christofides", polished}};
  // Christofides has no options struct: its variant when none is given is the paper's rule.
  options["christofides"]["variant"] =
      christofides_variant_names().name(ChristofidesVariant::kPaper);
  test::ExpectDefaultsMatchOptions(sequencer_registry().info(), options, {});
}

TEST(DispatcherDefaults, EveryDeclaredDefaultIsTheOptionsDefault) {
  const GeneticMtspOptions ga;
  const AmtspOptions am;
  const test::OptionDefaults options{
      {"genetic_mtsp",
       {{"population", std::int64_t{ga.population}},
        {"generations", std::int64_t{ga.generations}},
        {"stall_generations", std::int64_t{ga.stall_generations}},
        {"seed", static_cast<std::int64_t>(ga.seed)}}},
      {"amtsp",
       {{"restarts", std::int64_t{am.restarts}},
        {"kmeans_iterations", std::int64_t{am.kmeans_iterations}},
        {"sequencer", am.sequencer},
        {"seed", static_cast<std::int64_t>(am.seed)}}},
  };
  // The objective belongs to the problem the planner poses (MultiRoutingProblem{}.objective).
  // The polish parameters fill GeneticMtspOptions::polish (PolishOptions, checked with the
  // sequencers').
  test::ExpectDefaultsMatchOptions(dispatcher_registry().info(), options,
                                   {"objective", "polish", "polish_neighbors"});
  EXPECT_TRUE(ga.polish.moves.empty());
  for (const char* name : {"genetic_mtsp", "amtsp"}) {
    EXPECT_EQ(
        format_value(dispatcher_registry().info().find(name)->find("objective")->default_value),
        format_value(multi_objective_names().name(MultiRoutingProblem{}.objective)))
        << name;
  }
}

}  // namespace
}  // namespace omtscan
