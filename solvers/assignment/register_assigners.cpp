// Every assigner back-end is registered here, explicitly, in one place, with its fallback chain:
// every assigner but greedy falls back to greedy (default parameters) when its result is not usable
// or assigns no task of a problem with tasks (applied by Registry::create_with_fallbacks).
#include <memory>

#include "solvers/assignment/greedy.hpp"
#include "solvers/assignment/lloyd_capacity.hpp"
#include "solvers/assignment/min_cost_flow.hpp"
#include "solvers/assignment/power_diagram.hpp"
#include "solvers/assignment/voronoi_segments.hpp"
#include "solvers/registries.hpp"

namespace omtscan {

namespace {
const FallbackChain kToGreedy{{"greedy"}, {}};
}  // namespace

const Registry<Assigner>& assigner_registry() {
  static const Registry<Assigner> registry = [] {
    Registry<Assigner> r("assigner", "how tasks are split among robots");
    // Every default is the one of the back-end's options struct (tests/assignment check it).
    const LloydCapacityOptions lloyd;
    const PowerDiagramOptions power;
    const GreedyOptions greedy;
    const MinCostFlowOptions flow;
    r.add(
        {"lloyd_capacity",
         "OMT: capacity-constrained geodesic Lloyd with Balzer swaps and clustering refinement",
         {ParamSpec::real("delta", lloyd.delta, 0.0, 100.0,
                          "refinement distance (m): a task farther from its cluster centre seeds "
                          "a new cluster"),
          ParamSpec::boolean("refine", lloyd.refine,
                             "clustering refinement (false = NoRefine ablation)"),
          ParamSpec::text(
              "strategy", lloyd_strategy_names().name(lloyd.strategy),
              lloyd_strategy_names().names(),
              "energy: leftover clusters stay unassigned; time: K = R, every robot gets work"),
          ParamSpec::integer("max_iterations", lloyd.max_iterations, 1, 100000,
                             "cap on Lloyd iterations over all refinement rounds")}},
        [](const ParamSet& p) {
          LloydCapacityOptions o;
          o.delta = p.get_double("delta");
          o.refine = p.get_bool("refine");
          o.strategy = lloyd_strategy_names().parse(p.get_string("strategy"));
          o.max_iterations = static_cast<int>(p.get_int("max_iterations"));
          return std::make_unique<LloydCapacityAssigner>(o);
        },
        kToGreedy);
    r.add(
        {"power_diagram",
         "NoLloyd baseline: capacity-constrained centroidal power diagram (CGAL), Euclidean",
         {ParamSpec::integer("max_iterations", power.max_iterations, 1, 10000,
                             "cap on centroid iterations"),
          ParamSpec::integer("max_weight_steps", power.max_weight_steps, 1, 10000000,
                             "cap on auction steps when the exact weights need polishing")}},
        [](const ParamSet& p) {
          PowerDiagramOptions o;
          o.max_iterations = static_cast<int>(p.get_int("max_iterations"));
          o.max_weight_steps = static_cast<int>(p.get_int("max_weight_steps"));
          return std::make_unique<PowerDiagramAssigner>(o);
        },
        kToGreedy);
    r.add(
        {"greedy",
         "GRD baseline: best importance per geodesic distance, one target per robot per step",
         {ParamSpec::integer("targets", greedy.targets, 1, 1000,
                             "targets per robot (greedy steps)")}},
        [](const ParamSet& p) {
          GreedyOptions o;
          o.targets = static_cast<int>(p.get_int("targets"));
          return std::make_unique<GreedyAssigner>(o);
        },
        FallbackChain{});  // the last resort: no fallback
    r.add(
        {"voronoi_segments",
         "SEG baseline: geodesic Voronoi regions of the robots (multi-source Dijkstra)",
         {}},
        [](const ParamSet&) { return std::make_unique<VoronoiSegmentsAssigner>(); }, kToGreedy);
    r.add(
        {"min_cost_flow",
         "exact capacitated transportation optimum (LEMON network simplex); reference for "
         "optimality gaps",
         {ParamSpec::text(
              "cost", flow_cost_names().name(flow.cost), flow_cost_names().names(),
              "robot: gamma(robot, task) once; centroid: gamma(task, centroid), iterated"),
          ParamSpec::integer("max_iterations", flow.max_iterations, 1, 10000,
                             "cap on centroid iterations")}},
        [](const ParamSet& p) {
          MinCostFlowOptions o;
          o.cost = flow_cost_names().parse(p.get_string("cost"));
          o.max_iterations = static_cast<int>(p.get_int("max_iterations"));
          return std::make_unique<MinCostFlowAssigner>(o);
        },
        kToGreedy);
    return r;
  }();
  return registry;
}

}  // namespace omtscan
