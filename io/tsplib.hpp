// TSPLIB95 reader (symmetric TSP instances and .opt.tour files) with the exact TSPLIB95 distance
// rules: EUC_2D (nearest integer), CEIL_2D, MAN_2D, MAX_2D, ATT (pseudo-Euclidean), GEO (PI =
// 3.141592, RRR = 6378.388, degrees.minutes truncated) and EXPLICIT matrices (FULL_MATRIX,
// UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, LOWER_DIAG_ROW and their _COL twins). Every fault in a file
// is an InputError naming the file, the line and what was expected.
#pragma once

#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.hpp"
#include "formulations/routing/distance_matrix.hpp"

namespace omtscan {

enum class TsplibWeightType { kEuc2d, kCeil2d, kMan2d, kMax2d, kAtt, kGeo, kExplicit };

/// Instances above this many nodes are refused (a dense matrix would not fit anyway).
inline constexpr int kTsplibMaxDimension = 100000;

struct TsplibInstance {
  std::string source;  // file name used in messages
  std::string name;
  std::string comment;
  int dimension = 0;
  TsplibWeightType weight_type = TsplibWeightType::kEuc2d;
  std::string weight_type_name;  // as written, e.g. "EUC_2D"
  std::string weight_format;     // EXPLICIT only, e.g. "UPPER_ROW"
  std::vector<Point2> coords;    // NODE_COORD_SECTION, or DISPLAY_DATA_SECTION of EXPLICIT ones
  std::vector<double> explicit_weights;  // EXPLICIT only: full n x n row-major

  /// The exact TSPLIB distance between nodes i and j (0-based); 0 on the diagonal.
  double distance(int i, int j) const;
  /// All distances as a dense matrix (n^2 doubles).
  DistanceMatrix distance_matrix() const;
};

/// The TSPLIB95 distance of two coordinate pairs under a coordinate-based weight type.
double tsplib_distance(TsplibWeightType type, Point2 a, Point2 b);

/// Parses the text of a .tsp file; `source` names it in errors.
TsplibInstance parse_tsplib(std::string_view text, const std::string& source);
TsplibInstance read_tsplib(const std::filesystem::path& file);

/// Parses a .tour / .opt.tour file: the node order, 0-based. When expected_dimension > 0 the tour
/// must be a permutation of that many nodes (and its DIMENSION, if present, must agree).
std::vector<int> parse_tsplib_tour(std::string_view text, const std::string& source,
                                   int expected_dimension = 0);
std::vector<int> read_tsplib_tour(const std::filesystem::path& file, int expected_dimension = 0);

/// Closed tour length of a 0-based order.
double tsplib_tour_length(const TsplibInstance& instance, std::span<const int> tour);

/// A .tour file (TSPLIB format, 1-based, -1, EOF) for a 0-based closed order.
std::string format_tsplib_tour(const std::string& name, std::span<const int> tour,
                               const std::string& comment = {});

/// `name value` lines (blank lines and # comments allowed), e.g. ../shared/data/tsplib/optima.txt.
std::map<std::string, double> parse_optima(std::string_view text, const std::string& source);
std::map<std::string, double> read_optima(const std::filesystem::path& file);

}  // namespace omtscan
