#include "run/run_spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace omtscan {
namespace fs = std::filesystem;

std::vector<std::string> RunSpec::scan_args(const fs::path& out_dir) const {
  std::vector<std::string> a{"--scene", scene,           "--method",
                             method,    "--seed",        std::to_string(seed),
                             "--out",   out_dir.string()};
  if (robots > 0) {
    a.push_back("--robots");
    a.push_back(std::to_string(robots));
  }
  for (const auto& o : overrides) {
    a.push_back("--set");
    a.push_back(o);
  }
  return a;
}

fs::path find_method_file(const std::string& method, const std::vector<fs::path>& search_paths) {
  if (method.ends_with(".yaml") || method.ends_with(".yml") ||
      method.find('/') != std::string::npos) {
    if (fs::is_regular_file(method)) return method;
    throw InputError({method}, "method config file not found");
  }
  for (const auto& dir : search_paths) {
    const fs::path p = dir / "methods" / (method + ".yaml");
    if (fs::is_regular_file(p)) return p;
  }
  throw UnknownNameError(fmt::format("unknown method '{}'; valid: {}", method,
                                     join_names(method_names(search_paths))));
}

std::vector<std::string> method_names(const std::vector<fs::path>& search_paths) {
  std::set<std::string> names;
  for (const auto& dir : search_paths) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir / "methods", ec)) {
      if (e.path().extension() == ".yaml" && !e.path().stem().string().starts_with("_")) {
        names.insert(e.path().stem().string());
      }
    }
  }
  return {names.begin(), names.end()};
}

ResolvedConfig resolve_run_config(const RunSpec& spec, const ConfigSchema& schema,
                                  const std::vector<fs::path>& search_paths) {
  ConfigLoadOptions opts;
  opts.search_paths = search_paths;
  opts.overrides = {"run.seed=" + std::to_string(spec.seed)};
  if (spec.robots > 0) opts.overrides.push_back("robots.count=" + std::to_string(spec.robots));
  opts.overrides.insert(opts.overrides.end(), spec.overrides.begin(), spec.overrides.end());
  return load_config(find_method_file(spec.method, search_paths), schema, opts);
}

std::string run_key(const ResolvedConfig& config, const std::string& scene) {
  return fmt::format("{:016x}", fnv1a64(config.to_yaml() + "scene: " + scene + "\n"));
}

}  // namespace omtscan
