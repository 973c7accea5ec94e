#include "experiments/runner.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "core/log.hpp"
#include "experiments/subprocess.hpp"
#include "io/atomic_file.hpp"

namespace omtscan {
namespace fs = std::filesystem;
using json = nlohmann::json;

std::string to_string(RunState s) {
  switch (s) {
    case RunState::kPending:
      return "pending";
    case RunState::kOk:
      return "ok";
    case RunState::kFailed:
      return "failed";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const int t = static_cast<int>(std::lround(s));
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t / 60) % 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

json spec_json(const RunSpec& s) {
  return {{"method", s.method}, {"scene", s.scene},         {"robots", s.robots},
          {"seed", s.seed},     {"overrides", s.overrides}, {"labels", s.labels}};
}

// A value of the manifest of the expected type, or InputError naming the file, the key and what
// was expected (never a raw json.exception).
template <class T>
T field(const json& j, const std::string& parent, const std::string& key, const char* expected,
        const std::string& file) {
  const std::string path = parent.empty() ? key : parent + "." + key;
  if (!j.is_object())
    throw InputError({file},
                     fmt::format("not a sweep manifest: {} must be an object, got {}",
                                 parent.empty() ? "the file" : "'" + parent + "'", j.type_name()));
  const auto it = j.find(key);
  if (it == j.end())
    throw InputError({file},
                     fmt::format("not a sweep manifest: key '{}' is missing ({})", path, expected));
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw InputError({file}, fmt::format("not a sweep manifest: key '{}' must be {}, got {}", path,
                                         expected, it->type_name()));
  }
}

RunSpec spec_from_json(const json& j, const std::string& at, const std::string& file) {
  RunSpec s;
  s.method = field<std::string>(j, at, "method", "a string", file);
  s.scene = field<std::string>(j, at, "scene", "a string", file);
  s.robots = field<int>(j, at, "robots", "an integer", file);
  s.seed = field<std::uint64_t>(j, at, "seed", "a non-negative integer", file);
  s.overrides = field<std::vector<std::string>>(j, at, "overrides", "a list of strings", file);
  s.labels =
      field<std::map<std::string, std::string>>(j, at, "labels", "an object of strings", file);
  return s;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw InputError({p.string()}, "cannot open");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError({p.string()}, std::string("not valid JSON: ") + e.what());
  }
}

std::string tail_of(const fs::path& p, std::size_t max_chars) {
  std::ifstream in(p);
  std::stringstream buf;
  buf << in.rdbuf();
  std::string s = buf.str();
  if (s.size() > max_chars) s = s.substr(s.size() - max_chars);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  const auto nl = s.rfind('\n');
  return nl == std::string::npos ? s : s.substr(nl + 1);  // the last line says most
}

}  // namespace

std::string SweepSummary::brief() const {
  return fmt::format("{} runs: {} ok ({} skipped), {} failed, {}", total, ok, skipped, failed,
                     format_duration(wall_s));
}

fs::path run_dir(const fs::path& out_dir, const std::string& key) {
  return out_dir / "runs" / key;
}

SweepManifest plan_sweep(const SweepConfig& sweep, const std::string& profile,
                         const ConfigSchema& schema, const std::vector<fs::path>& search_paths) {
  SweepManifest m;
  m.sweep = sweep.name;
  m.profile = profile;
  std::vector<RunSpec> specs = expand_sweep(sweep, profile);  // names the profiles if unknown
  m.timeout_s = sweep.profiles.at(profile).timeout_s;
  m.keep_paths = sweep.keep_paths;
  std::set<std::string> seen;
  for (RunSpec& spec : specs) {
    const ResolvedConfig cfg =
        resolve_run_config(spec, schema, search_paths);  // errors surface before any run
    RunRecord r;
    r.key = run_key(cfg, spec.scene);
    r.spec = std::move(spec);
    if (!seen.insert(r.key).second) continue;  // two grid points that resolve alike run once
    m.runs.push_back(std::move(r));
  }
  return m;
}

std::string manifest_difference(const SweepManifest& before, const SweepManifest& now) {
  std::vector<std::string> d;
  if (before.sweep != now.sweep)
    d.push_back(fmt::format("sweep '{}' there, '{}' now", before.sweep, now.sweep));
  if (before.profile != now.profile)
    d.push_back(fmt::format("profile '{}' there, '{}' now", before.profile, now.profile));
  std::set<std::string> a, b;
  for (const auto& r : before.runs) a.insert(r.key);
  for (const auto& r : now.runs) b.insert(r.key);
  int only_before = 0, only_now = 0;
  for (const auto& k : a) only_before += b.count(k) ? 0 : 1;
  for (const auto& k : b) only_now += a.count(k) ? 0 : 1;
  if (only_before || only_now)
    d.push_back(
        fmt::format("{} of its {} runs are not in this sweep, {} of this sweep's {} are new",
                    only_before, a.size(), only_now, b.size()));
  if (before.timeout_s != now.timeout_s)
    d.push_back(fmt::format("timeout_s {} there, {} now", before.timeout_s, now.timeout_s));
  if (before.keep_paths != now.keep_paths)
    d.push_back(fmt::format("keep_paths {} there, {} now", before.keep_paths, now.keep_paths));
  std::string out;
  for (const auto& s : d) out += (out.empty() ? "" : "; ") + s;
  return out;
}

void write_manifest(const SweepManifest& m, const fs::path& out_dir) {
  json j{{"sweep", m.sweep},
         {"profile", m.profile},
         {"timeout_s", m.timeout_s},
         {"keep_paths", m.keep_paths},
         {"runs", json::array()}};
  for (const auto& r : m.runs) j["runs"].push_back({{"key", r.key}, {"spec", spec_json(r.spec)}});
  write_file_atomic(out_dir / "sweep.json", j.dump(2) + "\n");
}

SweepManifest prepare_sweep(const SweepConfig& sweep, const std::string& profile,
                            const fs::path& out_dir, const ConfigSchema& schema,
                            const std::vector<fs::path>& search_paths) {
  SweepManifest m = plan_sweep(sweep, profile, schema, search_paths);
  if (fs::exists(out_dir / "sweep.json")) {
    // Resuming: the folder's runs must be this sweep's, or results of two sweeps would mix.
    const std::string diff = manifest_difference(read_manifest(out_dir), m);
    if (!diff.empty())
      throw InputError({(out_dir / "sweep.json").string()},
                       "made by a different sweep (" + diff +
                           "); resume it with the sweep and profile that made it, or choose "
                           "another --out");
  }
  write_manifest(m, out_dir);
  return m;
}

SweepManifest read_manifest(const fs::path& out_dir) {
  const fs::path p = out_dir / "sweep.json";
  const json j = read_json(p);
  SweepManifest m;
  const std::string f = p.string();
  m.sweep = field<std::string>(j, "", "sweep", "a string", f);
  m.profile = field<std::string>(j, "", "profile", "a string", f);
  m.timeout_s = field<double>(j, "", "timeout_s", "a number", f);
  m.keep_paths =
      j.contains("keep_paths") ? field<bool>(j, "", "keep_paths", "true or false", f) : true;
  const json runs = field<json>(j, "", "runs", "a list of runs", f);
  if (!runs.is_array())
    throw InputError({f}, fmt::format("not a sweep manifest: key 'runs' must be a list of runs, "
                                      "got {}",
                                      runs.type_name()));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string at = fmt::format("runs[{}]", i);
    RunRecord rec;
    rec.key = field<std::string>(runs[i], at, "key", "a string", f);
    rec.spec = spec_from_json(field<json>(runs[i], at, "spec", "an object", f), at + ".spec", f);
    m.runs.push_back(std::move(rec));
  }
  return m;
}

namespace {

std::string run_result_problem(const fs::path& file) {
  if (!fs::is_regular_file(file)) return "missing";
  try {
    const json j = read_json(file);
    if (!j.is_object()) return "not a run result: expected a JSON object";
    if (!j.contains("metrics") || !j["metrics"].is_object())
      return "not a run result: expected key 'metrics' holding an object";
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

}  // namespace

RunState read_run_state(const fs::path& out_dir, const std::string& key, std::string* reason) {
  const fs::path dir = run_dir(out_dir, key);
  // A run.json that does not read as a result (truncated, another shape) is a run to redo,
  // whatever status.json says.
  const std::string problem = run_result_problem(dir / "run.json");
  const bool has_result = problem.empty();
  if (!has_result && problem != "missing") {
    if (reason) *reason = (dir / "run.json").string() + ": " + problem;
    return RunState::kPending;
  }
  if (fs::is_regular_file(dir / "status.json")) {
    try {
      const json s = read_json(dir / "status.json");
      const std::string state = s.value("status", "");
      if (reason) *reason = s.value("reason", "");
      if (state == "ok" && has_result) return RunState::kOk;
      if (state == "failed") return RunState::kFailed;
    } catch (const Error&) {
    }
  }
  // run.json is written atomically and last by a completed scan: a runner killed between the scan's
  // end and its own status write still counts the run as done.
  return has_result ? RunState::kOk : RunState::kPending;
}

RunRecord execute_run(const RunRecord& run, const fs::path& out_dir, const SweepManifest& manifest,
                      const RunnerOptions& options) {
  const double timeout_s = manifest.timeout_s;
  RunRecord r = run;
  const fs::path dir = run_dir(out_dir, run.key);
  std::error_code ec;
  fs::remove_all(dir, ec);  // a previous attempt's partial output must not be mistaken for this one
  fs::create_directories(dir);
  std::vector<std::string> argv{options.scan_program.empty() ? self_executable().string()
                                                             : options.scan_program.string()};
  argv.insert(argv.end(), options.scan_subcommand.begin(), options.scan_subcommand.end());
  const auto args = run.spec.scan_args(dir);
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back("--quiet");
  const auto t0 = Clock::now();
  bool timed_out = false;
  ExitStatus status;
  try {
    Subprocess child = Subprocess::spawn(argv, dir / "stdout.log", dir / "stderr.log");
    while (true) {
      if (auto s = child.poll()) {
        status = *s;
        break;
      }
      if (seconds_since(t0) > timeout_s) {
        timed_out = true;
        child.kill();
        status = child.wait();
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } catch (const Error& e) {
    status = ExitStatus{true, 127, 0};
    r.reason = e.what();
  }
  r.wall_s = seconds_since(t0);
  if (timed_out) {
    r.state = RunState::kFailed;
    r.reason = fmt::format("timed out after {}", format_duration(timeout_s));
  } else if (!status.ok()) {
    r.state = RunState::kFailed;
    const std::string last = tail_of(dir / "stderr.log", 2000);
    if (r.reason.empty()) r.reason = status.describe() + (last.empty() ? "" : ": " + last);
  } else if (const std::string bad = run_result_problem(dir / "run.json"); !bad.empty()) {
    r.state = RunState::kFailed;
    r.reason = bad == "missing" ? "exited 0 but wrote no run.json" : "run.json: " + bad;
  } else {
    r.state = RunState::kOk;
    if (!manifest.keep_paths) {
      for (const char* f : {"paths.csv", "paths.png", "reconstruction.ply", "map.bt"})
        fs::remove(dir / f, ec);
    }
  }
  const json s{{"key", r.key},
               {"status", to_string(r.state)},
               {"reason", r.reason},
               {"wall_time_s", r.wall_s},
               {"spec", spec_json(r.spec)}};
  write_file_atomic(dir / "status.json", s.dump(2) + "\n");
  return r;
}

SweepSummary run_local(SweepManifest& manifest, const fs::path& out_dir,
                       const RunnerOptions& options) {
  SweepSummary sum;
  sum.total = static_cast<int>(manifest.runs.size());
  const auto t0 = Clock::now();
  std::deque<std::size_t> pending;
  for (std::size_t i = 0; i < manifest.runs.size(); ++i) {
    RunRecord& r = manifest.runs[i];
    if (options.resume && read_run_state(out_dir, r.key) == RunState::kOk) {
      r.state = RunState::kOk;
      ++sum.ok;
      ++sum.skipped;
    } else {
      pending.push_back(i);
    }
  }
  const int jobs = std::max(1, options.jobs);
  const bool tty = ::isatty(STDERR_FILENO);
  int finished_here = 0;
  auto report = [&](const RunRecord* just) {
    if (!options.progress) return;
    const int done = sum.ok + sum.failed;
    const double elapsed = seconds_since(t0);
    const int todo = sum.total - done;
    const double eta = finished_here > 0 ? elapsed / finished_here * todo : NAN;
    const int width = 30;
    const int fill = sum.total ? done * width / sum.total : width;
    const std::string bar = std::string(fill, '#') + std::string(width - fill, '.');
    const std::string line = fmt::format("[{}] {}/{} done, {} failed, ETA {}", bar, done, sum.total,
                                         sum.failed, todo == 0 ? "0s" : format_duration(eta));
    if (tty) {
      std::fprintf(stderr, "\r%s", line.c_str());
      if (todo == 0) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "%s%s\n", line.c_str(),
                   just ? fmt::format("  ({} {} {}: {})", just->spec.method, just->spec.scene,
                                      just->key, just->state == RunState::kOk ? "ok" : just->reason)
                              .c_str()
                        : "");
    }
    std::fflush(stderr);
  };
  report(nullptr);
  // Each worker is a thread that waits on one child process; the children do the work.
  std::vector<std::thread> workers;
  std::mutex mutex;
  for (int w = 0; w < jobs; ++w) {
    workers.emplace_back([&] {
      while (true) {
        std::size_t i;
        {
          std::lock_guard lock(mutex);
          if (pending.empty()) return;
          i = pending.front();
          pending.pop_front();
        }
        RunRecord r = execute_run(manifest.runs[i], out_dir, manifest, options);
        std::lock_guard lock(mutex);
        manifest.runs[i] = r;
        (r.state == RunState::kOk ? sum.ok : sum.failed)++;
        ++finished_here;
        report(&manifest.runs[i]);
      }
    });
  }
  for (auto& t : workers) t.join();
  sum.wall_s = seconds_since(t0);
  return sum;
}

namespace {

void flatten(const json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string k = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      flatten(*it, k, out);
    } else if (it->is_string()) {
      out[k] = it->get<std::string>();
    } else if (it->is_number_float()) {
      out[k] = fmt::format("{}", it->get<double>());
    } else if (!it->is_array()) {
      out[k] = it->dump();
    }
  }
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

fs::path collect_results(const fs::path& out_dir) {
  const SweepManifest m = read_manifest(out_dir);
  std::set<std::string> label_keys, metric_keys;
  std::vector<std::map<std::string, std::string>> metrics(m.runs.size());
  std::vector<RunState> states(m.runs.size());
  std::vector<std::string> reasons(m.runs.size());
  for (std::size_t i = 0; i < m.runs.size(); ++i) {
    const RunRecord& r = m.runs[i];
    for (const auto& [k, v] : r.spec.labels) label_keys.insert(k);
    states[i] = read_run_state(out_dir, r.key, &reasons[i]);
    if (states[i] != RunState::kOk && !reasons[i].empty()) log::warn("{}: {}", r.key, reasons[i]);
    if (states[i] == RunState::kOk) {
      const json run = read_json(run_dir(out_dir, r.key) / "run.json");
      if (run.contains("metrics")) flatten(run["metrics"], "", metrics[i]);
      if (run.contains("scene") && run["scene"].is_object())
        flatten(run["scene"], "scene", metrics[i]);
      for (const auto& [k, v] : metrics[i]) metric_keys.insert(k);
    }
  }
  // energy_vs_oracle (issue 19): a run's energy over that of the `oracle` run of the same sweep
  // with the same scene, robots, seed and grid labels, where there is one.
  {
    const auto group = [&](const RunRecord& r) {
      std::string g = fmt::format("{}|{}|{}", r.spec.scene, r.spec.robots, r.spec.seed);
      for (const auto& [k, v] : r.spec.labels) g += "|" + k + "=" + v;
      return g;
    };
    std::map<std::string, double> oracle_energy;
    for (std::size_t i = 0; i < m.runs.size(); ++i) {
      const auto it = metrics[i].find("energy_m");
      if (m.runs[i].spec.method != "oracle" || it == metrics[i].end()) continue;
      const double e = std::strtod(it->second.c_str(), nullptr);
      if (e > 0.0) oracle_energy[group(m.runs[i])] = e;
    }
    for (std::size_t i = 0; i < m.runs.size(); ++i) {
      const auto o = oracle_energy.find(group(m.runs[i]));
      const auto it = metrics[i].find("energy_m");
      if (o == oracle_energy.end() || it == metrics[i].end()) continue;
      metrics[i]["energy_vs_oracle"] =
          fmt::format("{}", std::strtod(it->second.c_str(), nullptr) / o->second);
      metric_keys.insert("energy_vs_oracle");
    }
  }
  std::string csv = "key,method,scene,robots,seed";
  for (const auto& k : label_keys) csv += "," + csv_field(k);
  csv += ",status,reason";
  for (const auto& k : metric_keys) csv += "," + csv_field(k);
  csv += "\n";
  for (std::size_t i = 0; i < m.runs.size(); ++i) {
    const RunRecord& r = m.runs[i];
    csv += fmt::format("{},{},{},{},{}", r.key, csv_field(r.spec.method), csv_field(r.spec.scene),
                       r.spec.robots, r.spec.seed);
    for (const auto& k : label_keys) {
      auto it = r.spec.labels.find(k);
      csv += "," + csv_field(it == r.spec.labels.end() ? "" : it->second);
    }
    csv += "," + to_string(states[i]) + "," +
           csv_field(states[i] == RunState::kFailed ? reasons[i] : "");
    for (const auto& k : metric_keys) {
      auto it = metrics[i].find(k);
      csv += "," + csv_field(it == metrics[i].end() ? "" : it->second);
    }
    csv += "\n";
  }
  const fs::path out = out_dir / "summary.csv";
  write_file_atomic(out, csv);
  return out;
}

}  // namespace omtscan
