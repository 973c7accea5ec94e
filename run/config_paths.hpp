// Where `base:` presets and method files are looked up, written once for every program.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace omtscan {

/// `extra` (if not empty), then $OMTSCAN_CONFIG_DIR, the source tree's configs/ and the installed
/// share/omtscan/configs (each only when it is a directory).
std::vector<std::filesystem::path> config_search_paths(const std::string& extra = {});

}  // namespace omtscan
