#include "experiments/sweep.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include "core/error.hpp"
#include "core/file_text.hpp"
#include "core/param.hpp"
#include "core/yaml_documents.hpp"

namespace omtscan {
namespace fs = std::filesystem;

namespace {

SourceLocation where(const std::string& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.is_null() ? SourceLocation{file} : SourceLocation{file, m.line + 1, m.column + 1};
}

std::string scalar(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) throw ConfigError(where(file, n), key, "expected a single value");
  return n.Scalar();
}

std::vector<std::string> scalars(const YAML::Node& n, const std::string& file,
                                 const std::string& key) {
  std::vector<std::string> out;
  if (n.IsScalar()) {
    out.push_back(n.Scalar());
  } else if (n.IsSequence()) {
    for (const auto& e : n) out.push_back(scalar(e, file, key));
  } else {
    throw ConfigError(where(file, n), key, "expected a list of values");
  }
  if (out.empty()) throw ConfigError(where(file, n), key, "must not be empty");
  return out;
}

template <class T>
T number(const YAML::Node& n, const std::string& file, const std::string& key) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where(file, n), key,
                      "expected a number, got '" + (n.IsScalar() ? n.Scalar() : "?") + "'");
  }
}

bool boolean(const YAML::Node& n, const std::string& file, const std::string& key) {
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where(file, n), key,
                      "expected true or false, got '" + (n.IsScalar() ? n.Scalar() : "?") + "'");
  }
}

template <class F>
void for_each_key(const YAML::Node& map, const std::string& file, const std::string& what, F f) {
  if (!map.IsMap()) throw ConfigError(where(file, map), what, "expected a mapping");
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar())
      throw ConfigError(where(file, it->first), what, "a key must be a name");
    f(it->first.Scalar(), it->first, it->second);
  }
}

[[noreturn]] void unknown_key(const std::string& file, const YAML::Node& key, const std::string& k,
                              const std::vector<std::string>& valid) {
  throw ConfigError(where(file, key), k, "unknown key; valid: " + join_names(valid));
}

std::string read_text(const fs::path& file, const char* what) {
  return read_file_text(file, what);
}

// One document: a second one ('---') would be silently ignored otherwise.
YAML::Node load_yaml(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({name, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
  if (const auto second = second_yaml_document(text)) {
    throw InputError({name, second->line, second->column},
                     "holds more than one YAML document ('---'); a sweep is one document");
  }
  return root;
}

// What the scene specs of one sweep file are resolved against.
struct SceneContext {
  fs::path shared_data;
  std::vector<fs::path> benchmark_dirs;
  fs::path base;  // folder of the sweep file (benchmark:FILE.yaml is relative to it)
};

SceneContext scene_context(const SweepLoadOptions& o, const std::string& file) {
  SceneContext c;
  c.shared_data = o.shared_data.empty() ? default_shared_data() : o.shared_data;
  c.benchmark_dirs = o.benchmark_dirs.empty() ? default_benchmark_dirs(file) : o.benchmark_dirs;
  c.base = fs::path(file).parent_path();
  return c;
}

constexpr std::string_view kBenchmarkPrefix = "benchmark:";

// The scenes of a profile: benchmark:NAME expanded, shared data resolved, duplicates dropped.
std::vector<std::string> expand_scenes(const YAML::Node& v, const std::string& file,
                                       const std::string& key, const SceneContext& ctx) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  auto add = [&](std::string s) {
    if (seen.insert(s).second) out.push_back(std::move(s));
  };
  for (const auto& spec : scalars(v, file, key)) {
    if (!spec.starts_with(kBenchmarkPrefix)) {
      add(resolve_scene_spec(spec, ctx.shared_data));
      continue;
    }
    const std::string name = spec.substr(kBenchmarkPrefix.size());
    fs::path bfile;
    try {
      bfile = find_benchmark(name, ctx.benchmark_dirs, ctx.base);
    } catch (const UnknownNameError& e) {
      throw ConfigError(where(file, v), key, e.what());
    }
    for (auto& s : load_benchmark(bfile, ctx.shared_data).scenes) add(std::move(s));
  }
  return out;
}

SweepProfile parse_profile(const YAML::Node& node, const std::string& file,
                           const std::string& pname, const SceneContext& ctx) {
  SweepProfile p;
  for_each_key(
      node, file, pname, [&](const std::string& k, const YAML::Node& key, const YAML::Node& v) {
        const std::string full = pname + "." + k;
        if (k == "methods")
          p.methods = scalars(v, file, full);
        else if (k == "scenes")
          p.scenes = expand_scenes(v, file, full, ctx);
        else if (k == "robots") {
          for (const auto& s : scalars(v, file, full)) {
            const int r = std::atoi(s.c_str());
            if (r < 1 || std::to_string(r) != s)
              throw ConfigError(where(file, v), full, "robot counts must be integers >= 1");
            p.robots.push_back(r);
          }
        } else if (k == "seeds") {
          for (const auto& s : scalars(v, file, full)) {
            // run.seed is a signed 64-bit integer: [0, 2^63).
            std::int64_t seed = -1;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), seed);
            if (s.empty() || ec != std::errc() || end != s.data() + s.size() || seed < 0) {
              throw ConfigError(where(file, v), full,
                                "seeds must be integers in [0, 2^63 - 1], got '" + s + "'");
            }
            p.seeds.push_back(static_cast<std::uint64_t>(seed));
          }
        } else if (k == "grid") {
          for_each_key(v, file, full,
                       [&](const std::string& gk, const YAML::Node& gkey, const YAML::Node& gv) {
                         if (gk.find('.') == std::string::npos) {
                           throw ConfigError(where(file, gkey), full + "." + gk,
                                             "grid keys read section.key");
                         }
                         p.grid.emplace_back(gk, scalars(gv, file, full + "." + gk));
                       });
        } else if (k == "set") {
          for_each_key(v, file, full,
                       [&](const std::string& sk, const YAML::Node& skey, const YAML::Node& sv) {
                         if (sk.find('.') == std::string::npos) {
                           throw ConfigError(where(file, skey), full + "." + sk,
                                             "keys read section.key");
                         }
                         p.set.push_back(sk + "=" + scalar(sv, file, full + "." + sk));
                       });
        } else if (k == "timeout_s") {
          p.timeout_s = number<double>(v, file, full);
          if (!(p.timeout_s > 0)) throw ConfigError(where(file, v), full, "must be > 0");
        } else {
          unknown_key(file, key, full,
                      {"methods", "scenes", "robots", "seeds", "grid", "set", "timeout_s"});
        }
      });
  for (const auto& [k, v] :
       std::vector<std::pair<const char*, bool>>{{"methods", p.methods.empty()},
                                                 {"scenes", p.scenes.empty()},
                                                 {"robots", p.robots.empty()},
                                                 {"seeds", p.seeds.empty()}}) {
    if (v) throw ConfigError(where(file, node), pname + "." + k, "is required");
  }
  return p;
}

SweepConfig parse(const YAML::Node& root, const std::string& file, const SceneContext& ctx) {
  SweepConfig s;
  if (!root.IsMap()) throw ConfigError(where(file, root), "", "a sweep must be a mapping");
  for_each_key(
      root, file, "", [&](const std::string& k, const YAML::Node& key, const YAML::Node& v) {
        if (k == "name")
          s.name = scalar(v, file, k);
        else if (k == "description")
          s.description = scalar(v, file, k);
        else if (k == "keep_paths")
          s.keep_paths = boolean(v, file, k);
        else if (k == "profiles") {
          for_each_key(v, file, k,
                       [&](const std::string& pk, const YAML::Node&, const YAML::Node& pv) {
                         s.profiles[pk] = parse_profile(pv, file, pk, ctx);
                       });
        } else if (k == "slurm") {
          for_each_key(
              v, file, k, [&](const std::string& sk, const YAML::Node& skey, const YAML::Node& sv) {
                const std::string full = "slurm." + sk;
                if (sk == "partition")
                  s.slurm.partition = scalar(sv, file, full);
                else if (sk == "cpus_per_task")
                  s.slurm.cpus_per_task = number<int>(sv, file, full);
                else if (sk == "mem")
                  s.slurm.mem = scalar(sv, file, full);
                else if (sk == "time")
                  s.slurm.time = scalar(sv, file, full);
                else if (sk == "max_parallel")
                  s.slurm.max_parallel = number<int>(sv, file, full);
                else if (sk == "extra")
                  s.slurm.extra = scalars(sv, file, full);
                else
                  unknown_key(
                      file, skey, full,
                      {"partition", "cpus_per_task", "mem", "time", "max_parallel", "extra"});
              });
        } else {
          unknown_key(file, key, k, {"name", "description", "keep_paths", "profiles", "slurm"});
        }
      });
  if (s.profiles.empty())
    throw ConfigError(where(file, root), "profiles", "a sweep needs at least one profile");
  if (s.name.empty()) s.name = fs::path(file).stem().string();
  return s;
}

}  // namespace

fs::path default_shared_data() {
  if (const char* env = std::getenv("OMTSCAN_SHARED_DATA"); env && *env) return env;
  return OMTSCAN_SHARED_DATA_DEFAULT;
}

std::vector<fs::path> default_benchmark_dirs(const fs::path& sweep_file) {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("OMTSCAN_BENCHMARK_DIR"); env && *env) dirs.emplace_back(env);
  const fs::path base = sweep_file.parent_path();
  dirs.push_back(base.empty() ? fs::path("../benchmarks") : base / ".." / "benchmarks");
  dirs.push_back(base / "benchmarks");
  dirs.emplace_back(OMTSCAN_SOURCE_BENCHMARK_DIR);
  dirs.emplace_back(OMTSCAN_INSTALL_BENCHMARK_DIR);
  return dirs;
}

std::string resolve_scene_spec(const std::string& spec, const fs::path& shared_data) {
  static constexpr std::string_view kShared = "shared:";
  static constexpr std::string_view kVar = "${OMTSCAN_SHARED_DATA}";
  const std::string root = fs::absolute(shared_data).lexically_normal().string();
  std::string s = spec;
  if (s.starts_with(kShared)) {
    std::string rel = s.substr(kShared.size());
    while (rel.starts_with('/')) rel.erase(0, 1);
    return (fs::path(root) / rel).lexically_normal().string();
  }
  if (s.find(kVar) == std::string::npos) return s;
  for (std::size_t at; (at = s.find(kVar)) != std::string::npos;) s.replace(at, kVar.size(), root);
  return fs::path(s).lexically_normal().string();
}

Benchmark load_benchmark(const fs::path& file, const fs::path& shared_data) {
  const std::string name = file.string();
  const YAML::Node root = load_yaml(read_text(file, "benchmark file"), name);
  const fs::path data = shared_data.empty() ? default_shared_data() : shared_data;
  Benchmark b;
  try {
    for_each_key(root, name, "",
                 [&](const std::string& k, const YAML::Node& key, const YAML::Node& v) {
                   if (k == "name")
                     b.name = scalar(v, name, k);
                   else if (k == "description")
                     b.description = scalar(v, name, k);
                   else if (k == "scenes") {
                     for (const auto& spec : scalars(v, name, k)) {
                       if (spec.starts_with(kBenchmarkPrefix)) {
                         throw ConfigError(
                             where(name, v), k,
                             "a benchmark lists scenes, not other benchmarks ('" + spec + "')");
                       }
                       b.scenes.push_back(resolve_scene_spec(spec, data));
                     }
                   } else {
                     unknown_key(name, key, k, {"name", "description", "scenes"});
                   }
                 });
  } catch (const YAML::Exception& e) {
    throw InputError({name, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (b.scenes.empty())
    throw ConfigError(where(name, root), "scenes", "a benchmark needs at least one scene");
  if (b.name.empty()) b.name = file.stem().string();
  return b;
}

fs::path find_benchmark(const std::string& name, const std::vector<fs::path>& dirs,
                        const fs::path& base) {
  if (name.ends_with(".yaml") || name.ends_with(".yml")) {
    const fs::path p = fs::path(name).is_absolute() || base.empty() ? fs::path(name) : base / name;
    if (fs::is_regular_file(p)) return p;
    throw UnknownNameError("benchmark file not found: " + p.string());
  }
  if (!name.empty() && name.find('/') == std::string::npos) {
    for (const auto& dir : dirs) {
      for (const std::string& f : {name + ".yaml", "benchmark-" + name + ".yaml"}) {
        if (fs::is_regular_file(dir / f)) return dir / f;
      }
    }
  }
  throw UnknownNameError(
      fmt::format("unknown benchmark '{}'; valid: {}", name, join_names(benchmark_names(dirs))));
}

std::vector<std::string> benchmark_names(const std::vector<fs::path>& dirs) {
  std::set<std::string> names;
  for (const auto& dir : dirs) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().extension() != ".yaml") continue;
      std::string stem = e.path().stem().string();
      if (stem.starts_with("benchmark-")) stem.erase(0, std::string_view("benchmark-").size());
      names.insert(stem);
    }
  }
  return {names.begin(), names.end()};
}

SweepConfig load_sweep_text(const std::string& text, const std::string& name,
                            const SweepLoadOptions& options) {
  const YAML::Node root = load_yaml(text, name);
  try {
    return parse(root, name, scene_context(options, name));
  } catch (const YAML::Exception& e) {
    throw InputError({name, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
}

SweepConfig load_sweep(const fs::path& file, const SweepLoadOptions& options) {
  return load_sweep_text(read_text(file, "sweep file"), file.string(), options);
}

std::vector<RunSpec> expand_sweep(const SweepConfig& sweep, const std::string& profile) {
  auto it = sweep.profiles.find(profile);
  if (it == sweep.profiles.end()) {
    std::vector<std::string> names;
    for (const auto& [n, p] : sweep.profiles) names.push_back(n);
    throw UnknownNameError(fmt::format("sweep '{}' has no profile '{}'; valid: {}", sweep.name,
                                       profile, join_names(names)));
  }
  const SweepProfile& p = it->second;
  // Cartesian product of the grid, in declaration order.
  std::vector<std::vector<std::pair<std::string, std::string>>> combos{{}};
  for (const auto& [key, values] : p.grid) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& c : combos)
      for (const auto& v : values) {
        auto e = c;
        e.emplace_back(key, v);
        next.push_back(std::move(e));
      }
    combos = std::move(next);
  }
  std::vector<RunSpec> runs;
  for (const auto& m : p.methods)
    for (const auto& sc : p.scenes)
      for (int r : p.robots)
        for (const auto& combo : combos)
          for (auto seed : p.seeds) {
            RunSpec spec;
            spec.method = m;
            spec.scene = sc;
            spec.robots = r;
            spec.seed = seed;
            spec.overrides = p.set;
            for (const auto& [k, v] : combo) {
              spec.overrides.push_back(k + "=" + v);
              spec.labels[k] = v;
            }
            runs.push_back(std::move(spec));
          }
  return runs;
}

}  // namespace omtscan
