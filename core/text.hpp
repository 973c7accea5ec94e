// Small text helpers shared by the file readers (OBJ, PLY, SDFormat) and the CLI.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace omtscan {

/// ASCII lower case ("Model.DAE" -> "model.dae"); other bytes unchanged.
std::string to_lower(std::string_view s);

/// The words of a line split at spaces, tabs, CR, VT and FF (empty words dropped).
std::vector<std::string_view> split_blanks(std::string_view line);

}  // namespace omtscan
