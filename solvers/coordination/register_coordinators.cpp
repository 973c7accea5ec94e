// Every coordinator back-end is registered here, explicitly, in one place, with its fallback
// chain: with `fallback: true` (the default) a failed priority_reservations run falls back to
// none (the trajectories as planned, left to the reactive safety layer), recorded in the summary.
#include <memory>

#include "solvers/coordination/coordinator.hpp"
#include "solvers/coordination/none_coordinator.hpp"
#include "solvers/coordination/priority_reservations.hpp"
#include "solvers/registries.hpp"

namespace omtscan {

const Registry<Coordinator>& coordinator_registry() {
  static const Registry<Coordinator> registry = [] {
    using P = ParamSpec;
    Registry<Coordinator> r("coordinator", "execution of the team's timed paths in time");
    // Every default is the one of the back-end's options struct (tests/coordination check it).
    const PriorityReservationsOptions pr;
    r.add({"priority_reservations",
           "prioritised planning over space-time: still robots reserve their discs, moving ones "
           "in priority order are retimed along their paths (waits) or, when waiting cannot "
           "help, detoured in space-time",
           {P::boolean("fallback", true, "on failure fall back to none (recorded in the summary)"),
            P::text("priority", coordination_priority_names().name(pr.priority),
                    coordination_priority_names().names(),
                    "who reserves first: the longest trajectory, or the lowest team id"),
            P::boolean("replan", pr.replan,
                       "detour in space-time when no schedule along the path stays clear"),
            P::integer("restarts", pr.restarts, 0, 1000,
                       "orders tried after a robot needed a detour (it goes first)"),
            P::integer("max_expansions", pr.max_expansions, 1, 100000000,
                       "cap on the space-time search's nodes per robot")}},
          [](const ParamSet& p) {
            PriorityReservationsOptions o;
            o.priority = coordination_priority_names().parse(p.get_string("priority"));
            o.replan = p.get_bool("replan");
            o.restarts = static_cast<int>(p.get_int("restarts"));
            o.max_expansions = static_cast<int>(p.get_int("max_expansions"));
            return std::make_unique<PriorityReservations>(o);
          },
          {{"none"}, "fallback"});
    r.add({"none", "no coordination (ablation): the paths as planned, the safety layer alone", {}},
          [](const ParamSet&) { return std::make_unique<NoneCoordinator>(); });
    return r;
  }();
  return registry;
}

}  // namespace omtscan
