// Small text helpers shared by the file readers (OBJ, PLY, SDFormat, TSPLIB), the CLI and the ROS
// programs. Written once here; nobody keeps a copy.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace omtscan {

/// ASCII lower case ("Model.DAE" -> "model.dae"); other bytes unchanged.
std::string to_lower(std::string_view s);

/// The words of a line split at spaces, tabs, CR, VT and FF (empty words dropped).
std::vector<std::string_view> split_blanks(std::string_view line);

/// `s` without leading and trailing blanks (space, tab, LF, CR, VT, FF).
std::string_view trim(std::string_view s);

/// True when `s` starts with `prefix_lower` ignoring ASCII case (`prefix_lower` in lower case).
bool starts_with_ci(std::string_view s, std::string_view prefix_lower);

/// The names in a list separated by commas and/or spaces ("tb0,tb1 tb2"), empty ones dropped.
std::vector<std::string> split_names(std::string_view s);

/// `v` with `decimals` digits after the point, or in %g form where fixed point would print dozens
/// of digits (|v| >= 1e9; a user's 1e300 is printed as 1e+300).
std::string fixed(double v, int decimals);

}  // namespace omtscan
