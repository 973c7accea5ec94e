// The maps one planning interval reads, derived from the ScanState: the 2D traversability (built
// now), the validness map (kept up to date incrementally by whoever owns it), and their options.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "scanner/mapping/map_options.hpp"
#include "scanner/mapping/scan_state.hpp"
#include "scanner/mapping/traversability.hpp"
#include "scanner/mapping/validness_map.hpp"

namespace omtscan {

struct PlanningMaps {
  const ScanState* state = nullptr;
  const ValidnessMap* validness = nullptr;  // must be up to date with *state
  Traversability2D floor;
  MapOptions options;

  /// Builds the 2D maps. Throws InvalidArgument when the validness map's grid does not match the
  /// state's (it was not updated after the last change).
  static PlanningMaps build(const ScanState& state, const ValidnessMap& validness,
                            const MapOptions& options);
};

/// A ScanState with its validness map kept in sync: frames and footprints are collected and
/// applied incrementally, all at once, at sync() (which planning_maps() calls). The usual owner of
/// the maps in a scanning loop.
class ScanMaps {
 public:
  explicit ScanMaps(ScanStateOptions state_options = {}, MapOptions map_options = {});

  MapChange integrate(const DepthFrame& frame);
  void mark_footprint(Point2 centre, double radius);
  void mark_path(const std::vector<Point2>& path, double radius);
  void mark_contact(Point2 at);
  /// A range-sensor hit (ScanState::mark_obstacle); returns whether its cell is newly marked.
  bool mark_obstacle(Point2 at);
  /// Applies every change since the last sync() to the validness map.
  void sync();

  const ScanState& state() const { return state_; }
  /// The validness map as of the last sync().
  const ValidnessMap& validness() const { return validness_; }
  const MapOptions& options() const { return options_; }
  const ValidnessStats& last_validness_stats() const { return last_stats_; }
  /// sync() and build the interval's maps.
  PlanningMaps planning_maps();

 private:
  ScanState state_;
  MapOptions options_;
  ValidnessMap validness_;
  static constexpr std::size_t kCompactAt = 1u << 20;  // pending entries before deduplicating
  MapChange pending_;
  ValidnessStats last_stats_;
};

}  // namespace omtscan
