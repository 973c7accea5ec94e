// Internal: what every sequencer shares. Validates the problem, handles routes of one or two nodes,
// renumbers to local ids, runs the back-end's construction, applies the declared polish, measures.
#pragma once

#include <string>
#include <vector>

#include "solvers/routing/local_route.hpp"
#include "solvers/routing/route_polish.hpp"
#include "solvers/routing/sequencer.hpp"

namespace omtscan::routing_detail {

class SequencerBase : public Sequencer {
 public:
  SequencerBase(std::string name, PolishOptions polish)
      : name_(std::move(name)), polish_(std::move(polish)) {}
  RoutingResult sequence(const RoutingProblem& problem) const final;

 protected:
  /// A valid route in local ids (0 first; fixed end last) for a route of at least 3 nodes, and a
  /// note on how it was found for the summary message.
  virtual std::vector<int> construct(const LocalRoute& route, std::string& note) const = 0;

 private:
  std::string name_;
  PolishOptions polish_;
};

}  // namespace omtscan::routing_detail
