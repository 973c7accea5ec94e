// Every declared default of every coordinator equals the field of its options struct.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "solvers/coordination/priority_reservations.hpp"
#include "solvers/registries.hpp"
#include "tests/support/backend_defaults.hpp"

namespace omtscan {
namespace {

TEST(CoordinatorDefaults, EveryDeclaredDefaultIsTheOptionsDefault) {
  const PriorityReservationsOptions pr;
  const test::OptionDefaults options{
      {"priority_reservations",
       {{"priority", coordination_priority_names().name(pr.priority)},
        {"replan", pr.replan},
        {"restarts", static_cast<std::int64_t>(pr.restarts)},
        {"max_expansions", static_cast<std::int64_t>(pr.max_expansions)}}},
      {"none", {}},
  };
  test::ExpectDefaultsMatchOptions(coordinator_registry().info(), options, {"fallback"});
}

TEST(CoordinatorDefaults, UnknownPriorityIsRejectedWithTheValidNames) {
  try {
    coordination_priority_names().parse("random");
    FAIL() << "no exception";
  } catch (const UnknownNameError& e) {
    EXPECT_NE(std::string(e.what()).find("longest_first, id"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace omtscan
