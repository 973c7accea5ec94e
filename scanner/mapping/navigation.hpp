// What the robots navigate on in one interval: the grid the routes and their geodesics use and the
// outside distance field (eta) the smoother keeps its clearance from. Normally the scanned floor;
// for a scene known up front (the UB method) the complete scene's floor, given when the source is
// created, less what the robots bumped into or their range sensors hit since.
#pragma once

#include <memory>

#include "scanner/mapping/planning_maps.hpp"

namespace omtscan {

/// Blocks (0) the cells of `grid` whose offset from the cell containing `centre` is within
/// `reach` (the rule both UB's reference navigation and the physical team's routes use).
void block_around(TraversableGrid& grid, Point2 centre, double reach);

class NavigationSource {
 public:
  virtual ~NavigationSource() = default;
  /// The traversability whose eta the smoother reads (and whose grid `free_cells` starts from).
  virtual const Traversability2D& floor(const PlanningMaps& maps) const = 0;
  /// The traversable grid (cost factors; 0 = blocked) for robots of radius `radius`.
  virtual TraversableGrid free_cells(const PlanningMaps& maps, double radius) const = 0;
};

/// The scanned floor of the interval's maps (every method but UB).
class ScannedFloorNavigation final : public NavigationSource {
 public:
  const Traversability2D& floor(const PlanningMaps& maps) const override { return maps.floor; }
  TraversableGrid free_cells(const PlanningMaps& maps, double radius) const override;
};

/// The complete scene's floor (`reference`, built from the ground truth by the caller), with the
/// cells near the robots' contacts and range hits of the interval's maps blocked: the reference,
/// made at camera height, misses low furniture, and a robot stuck at a contact would replan into
/// it.
class KnownSceneNavigation final : public NavigationSource {
 public:
  explicit KnownSceneNavigation(std::shared_ptr<const PlanningMaps> reference);
  const Traversability2D& floor(const PlanningMaps& maps) const override;
  TraversableGrid free_cells(const PlanningMaps& maps, double radius) const override;

 private:
  std::shared_ptr<const PlanningMaps> reference_;
};

}  // namespace omtscan
