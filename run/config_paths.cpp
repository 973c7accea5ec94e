#include "run/config_paths.hpp"

#include <cstdlib>

#ifndef OMTSCAN_SOURCE_CONFIG_DIR
#define OMTSCAN_SOURCE_CONFIG_DIR ""
#endif
#ifndef OMTSCAN_INSTALL_CONFIG_DIR
#define OMTSCAN_INSTALL_CONFIG_DIR ""
#endif

namespace omtscan {

std::vector<std::filesystem::path> config_search_paths(const std::string& extra) {
  std::vector<std::filesystem::path> paths;
  if (!extra.empty()) paths.emplace_back(extra);
  if (const char* env = std::getenv("OMTSCAN_CONFIG_DIR"); env && *env) paths.emplace_back(env);
  for (const char* p : {OMTSCAN_SOURCE_CONFIG_DIR, OMTSCAN_INSTALL_CONFIG_DIR}) {
    if (*p && std::filesystem::is_directory(p)) paths.emplace_back(p);
  }
  return paths;
}

}  // namespace omtscan
