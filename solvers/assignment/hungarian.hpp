// Minimum-cost assignment of rows to distinct columns (Kuhn-Munkres with potentials, O(n^2 m)).
// Used by lloyd_capacity to match robot-seeded clusters to robots.
#pragma once

#include <vector>

namespace omtscan {

/// cost is rows x cols, row-major, rows <= cols, all entries finite (encode "forbidden" as a large
/// finite value). Returns the column of every row; the sum of the chosen costs is minimal.
/// Throws InvalidArgument for rows > cols, a wrong size or a non-finite entry.
std::vector<int> hungarian(const std::vector<double>& cost, int rows, int cols);

}  // namespace omtscan
