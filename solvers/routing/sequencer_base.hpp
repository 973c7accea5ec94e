// Internal: what every sequencer back-end shares (Sequencer::sequence validates, checks and falls
// back). Handles routes of one or two nodes, renumbers to local ids, runs the back-end's
// construction and applies the declared polish.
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
  std::string_view name() const final { return name_; }

 protected:
  RoutingResult solve(const RoutingProblem& problem) const final;

  /// A valid route in local ids (0 first; fixed end last) for a route of at least 3 nodes, and a
  /// note on how it was found for the summary message.
  virtual std::vector<int> construct(const LocalRoute& route, std::string& note) const = 0;

 private:
  std::string name_;
  PolishOptions polish_;
};

}  // namespace omtscan::routing_detail
