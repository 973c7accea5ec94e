// Issue 20's table: bad inputs to every command of the built `omtscan`, each with the exit code and
// a pattern of the one message it must give (file, key and what was expected), before any work.
// A case may prepare its folder with commands and files first ({dir}: this run's scratch folder,
// {run:NAME}: the one run folder under {dir}/NAME/runs/). Every case runs in well under a second
// or two: tiny scenes, failures before the simulation, `/bin/true` as the sweeps' scan program.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace omtscan {
namespace {

namespace fs = std::filesystem;

// --- the fixture files every case may name ------------------------------------------------------

struct Fixture {
  const char* name;
  std::string text;
};

std::string nested(int depth) {
  return "robots: " + std::string(static_cast<std::size_t>(depth), '[') +
         std::string(static_cast<std::size_t>(depth), ']') + "\n";
}

std::string small_grid_problem() {
  std::string s = "grid:\n  origin: [0.0, 0.0]\n  resolution: 0.1\n  rows:\n";
  for (int r = 0; r < 10; ++r)
    s += std::string("    - \"") + (r == 0 || r == 9 ? "##########" : "#........#") + "\"\n";
  s += "robots:\n  - {pose: [0.5, 0.5, 0], speed: 0.3}\n";
  s += "tasks:\n  - {view: [0.05, 0.5, 0], importance: 2}\n"
       "  - {view: [0.5, 0.3, 0], importance: 2}\n  - {view: [0.6, 0.7, 0], importance: 2}\n";
  return s;
}

const std::string kSweep =
    "name: t\nprofiles:\n  quick:\n    methods: [full]\n    scenes: [builtin:empty_square]\n"
    "    robots: [1]\n    seeds: [1]\n    timeout_s: 30\n";

// A random EUC_2D instance of n nodes (class 9: refused at once when too large).
std::string big_instance(int n) {
  std::string s = "NAME: big\nTYPE: TSP\nDIMENSION: " + std::to_string(n) +
                  "\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n";
  std::uint64_t x = 88172645463325252ull;
  for (int i = 1; i <= n; ++i) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    s += std::to_string(i) + " " + std::to_string(x % 100000) + " " +
         std::to_string((x >> 20) % 100000) + "\n";
  }
  return s + "EOF\n";
}

std::vector<Fixture> fixtures() {
  const std::string full = "base: methods/full.yaml\n";
  return {
      {"afile", "a regular file, not a folder\n"},
      {"band.yaml", full + "maps:\n  band_min: 1.6\n  band_max: 0.2\n"},
      {"range.yaml", full + "sensor:\n  min_range: 4\n"},
      {"dinf.yaml", full + "maps:\n  d_max: 7\n"},
      {"dmin.yaml", full + "maps:\n  d_min: 4\n"},
      {"zband.yaml", full + "tasks:\n  z_min: 1.4\n  z_max: 0.2\n"},
      {"tsdf.yaml", full + "maps:\n  tsdf_truncation: 0.02\n"},
      {"both.yaml", full + "dispatch:\n  backend: amtsp\n"},
      {"none.yaml", "tasks:\n  backend: views\n"},
      {"nosmooth.yaml", full + "smoothing:\n  backend: null\n"},
      {"multi.yaml", "run:\n  seed: 1\n---\nrun:\n  seed: 2\n"},
      {"deep.yaml", nested(200)},
      {"typo.yaml", "maps:\n  band_mn: 1\n"},
      {"badtype.yaml", "robots:\n  count: many\n"},
      {"badyaml.yaml", "robots: [1,\n"},
      {"initial.yaml", full + "loop:\n  initial_scan: false\n"},
      {"speeds.yaml", full + "robots:\n  count: 2\n  speeds: [0.3, 20]\n"},
      {"speeds_count.yaml", full + "robots:\n  count: 2\n  speeds: [0.3]\n"},
      {"speeds_text.yaml", full + "robots:\n  speeds: [fast]\n"},
      {"dt.yaml", full + "loop:\n  dt: 1.0\n  horizon_s: 0.5\n"},
      {"nobase.yaml", "base: nowhere.yaml\n"},
      {"empty.world", ""},
      {"truncated.world", "<?xml version='1.0'?>\n<sdf version='1.8'><world name='w'><model"},
      {"text.world", "this is not XML at all\n"},
      {"robot.world", "<?xml version='1.0'?>\n<robot name='r'><link name='l'/></robot>\n"},
      {"shape.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"tiny.tsp",
       "NAME: tiny\nTYPE: TSP\nDIMENSION: 5\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n"
       "2 10 0\n3 10 10\n4 0 10\n5 5 5\nEOF\n"},
      {"empty.tsp", ""},
      {"zero_optima.txt", "tiny 0\n"},
      {"off_free.yaml", small_grid_problem()},
      {"problem.txt", "not a problem\n"},
      {"sweep.yaml", kSweep},
      {"sweep_other.yaml", "name: u\n" + kSweep.substr(kSweep.find('\n') + 1)},
      {"sweep_multi.yaml", kSweep + "---\nname: again\n"},
      {"sweep_bad_method.yaml",
       "name: t\nprofiles:\n  quick:\n    methods: [nope]\n    scenes: [builtin:empty_square]\n"
       "    robots: [1]\n    seeds: [1]\n"},
      {"sweep_big_seed.yaml",
       kSweep.substr(0, kSweep.find("seeds: [1]")) + "seeds: [99999999999999999999]\n"},
      {"sweep_neg_seed.yaml", kSweep.substr(0, kSweep.find("seeds: [1]")) + "seeds: [-1]\n"},
      {"manifest_array/sweep.json", "[1, 2, 3]\n"},
      {"manifest_shape/sweep.json", "{\"sweep\": 1, \"profile\": \"q\", \"runs\": 3}\n"},
      {"manifest_runs/sweep.json",
       "{\"sweep\": \"t\", \"profile\": \"quick\", \"timeout_s\": 30, \"runs\": [{\"key\": \"k\", "
       "\"spec\": {\"method\": \"full\"}}]}\n"},
  };
}

// --- the table ----------------------------------------------------------------------------------

using Files = std::vector<std::pair<std::string, std::string>>;

struct Case {
  Case(const char* n, std::vector<std::string> a, int code, const char* p,
       std::vector<std::vector<std::string>> before = {}, Files write = {})
      : name(n),
        args(std::move(a)),
        exit_code(code),
        pattern(p),
        prep(std::move(before)),
        files(std::move(write)) {}
  const char* name;
  std::vector<std::string> args;
  int exit_code;
  const char* pattern;                         // ECMAScript regex searched in stdout + stderr
  std::vector<std::vector<std::string>> prep;  // commands run first (their exit codes ignored)
  Files files;                                 // then written: path, content
};

// A scan that would run (tiny) if the bad argument were not refused first.
std::vector<std::string> scan(std::vector<std::string> extra) {
  std::vector<std::string> a{"scan", "--scene", "builtin:empty_square"};
  // Defaults unless the case gives its own (CLI11 refuses an option given twice).
  for (const auto& [option, value] :
       {std::pair<std::string, std::string>{"--robots", "1"}, {"--out", "{dir}/scan_out"}}) {
    if (std::find(extra.begin(), extra.end(), option) == extra.end())
      a.insert(a.end(), {option, value});
  }
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
std::vector<std::string> check(const std::string& file, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"config", "check", file};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
std::vector<std::string> plan(std::vector<std::string> extra) {
  std::vector<std::string> a{"plan-once", "--scene", "builtin:empty_square", "--out",
                             "{dir}/plan_out"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
// A sweep folder whose one run "failed" quickly (the scan program is /bin/true).
std::vector<std::string> sweep_into(const std::string& out, const std::string& sweep = "sweep") {
  return {"experiment",     "run",      "{dir}/" + sweep + ".yaml", "--out", "{dir}/" + out,
          "--scan-program", "/bin/true"};
}

constexpr int kCli = 105;  // CLI11's exit code for an option that fails its check

const std::vector<Case>& cases() {
  static const std::vector<Case> table = {
      // Class 2: config check refuses what scan would refuse, at the value's file:line:column.
      {"ConfigBandInverted", check("{dir}/band.yaml"), 1,
       R"(band\.yaml:4:\d+: 'maps\.band_max': maps\.band_min \(1\.6\) must be < maps\.band_max)"},
      {"ConfigSensorRange", check("{dir}/range.yaml"), 1,
       R"(range\.yaml:3:\d+: 'sensor\.min_range': sensor\.min_range \(4\.0\) must be < sensor\.max_range \(3\.0\))"},
      {"ConfigDInf", check("{dir}/dinf.yaml"), 1,
       R"(dinf\.yaml:3:\d+: 'maps\.d_max': maps\.d_max \(7\.0\) must be < maps\.d_inf \(6\.0\))"},
      {"ConfigDMin", check("{dir}/dmin.yaml"), 1,
       R"(dmin\.yaml:3:\d+: 'maps\.d_min': maps\.d_min \(4\.0\) must be <= maps\.d_max)"},
      {"ConfigDMinZero",
       check("{dir}/band.yaml",
             {"--set", "maps.band_min=0.1", "--set", "maps.band_max=1.5", "--set", "maps.d_min=0"}),
       1, R"(<command line: maps\.d_min=0>: 'maps\.d_min': maps\.d_min must be > 0)"},
      {"ConfigHeightBandInverted", check("{dir}/zband.yaml"), 1,
       R"(zband\.yaml:4:\d+: 'tasks\.z_max': tasks\.z_min \(1\.4\) must be < tasks\.z_max \(0\.2\))"},
      {"ConfigTsdfTruncation", check("{dir}/tsdf.yaml"), 1,
       R"(tsdf\.yaml:3:\d+: 'maps\.tsdf_truncation': maps\.tsdf_voxel \(0\.05\) must be <= maps\.tsdf_truncation)"},
      {"ConfigDispatcherWithAssigner", check("{dir}/both.yaml"), 1,
       R"(both\.yaml:3:\d+: 'dispatch\.backend': dispatch 'amtsp' assigns and routes jointly)"},
      {"ConfigNoBackends", check("{dir}/none.yaml"), 1,
       R"(none\.yaml: 'assignment\.backend': no planner back-ends: choose assignment and routing)"},
      {"ConfigNoSmoother", check("{dir}/nosmooth.yaml"), 1,
       R"(nosmooth\.yaml:3:\d+: 'smoothing\.backend': no smoother chosen)"},
      {"ConfigInitialScanOff", check("{dir}/initial.yaml"), 1,
       R"(initial\.yaml:3:\d+: 'loop\.initial_scan': false is not supported)"},
      {"ConfigDtAboveHorizon", check("{dir}/dt.yaml"), 1,
       R"(dt\.yaml:4:\d+: 'loop\.horizon_s': loop\.dt \(1\.0\) must be <= loop\.horizon_s \(0\.5\))"},
      {"ConfigSetOverridesFileInError", check("{dir}/zband.yaml", {"--set", "tasks.z_min=1.45"}), 1,
       R"(<command line: tasks\.z_min=1\.45>: 'tasks\.z_min': tasks\.z_min \(1\.45\) must be <)"},
      {"ConfigSpeedOutOfRange", check("{dir}/speeds.yaml"), 1,
       R"(speeds\.yaml:4:\d+: 'robots\.speeds': each must be in \[0\.001, 10\], got 20\.0)"},
      {"ConfigSpeedCount", check("{dir}/speeds_count.yaml"), 1,
       R"(speeds_count\.yaml:4:\d+: 'robots\.speeds': 1 speeds given for 2 robots)"},
      {"ConfigSpeedNotANumber", check("{dir}/speeds_text.yaml"), 1,
       R"(speeds_text\.yaml:3:\d+: 'robots\.speeds': expected a list of numbers, got 'fast')"},
      // Class 8: what the YAML reader says.
      {"ConfigMultiDocument", check("{dir}/multi.yaml"), 1,
       R"(multi\.yaml:4:1: holds more than one YAML document)"},
      {"ConfigNestedTooDeep", check("{dir}/deep.yaml"), 1, R"(deep\.yaml: YAML nested deeper)"},
      {"ConfigIsADirectory", check("{dir}"), 1, R"(: is a directory, not a config file)"},
      {"ConfigMissing", check("{dir}/absent.yaml"), 1, R"(absent\.yaml: config file not found)"},
      {"ConfigUnknownKey", check("{dir}/typo.yaml"), 1,
       R"(typo\.yaml:2:3: 'maps\.band_mn': unknown key)"},
      {"ConfigWrongType", check("{dir}/badtype.yaml"), 1,
       R"(badtype\.yaml:2:\d+: 'robots\.count': expected an integer, got 'many')"},
      {"ConfigSyntax", check("{dir}/badyaml.yaml"), 1, R"(badyaml\.yaml:\d+:\d+: YAML syntax)"},
      {"ConfigBaseMissing", check("{dir}/nobase.yaml"), 1,
       R"(nobase\.yaml:1:7: 'base': base config 'nowhere\.yaml' not found)"},
      {"ConfigBadOverride", check("{dir}/typo.yaml", {"--set", "nonsense"}), 1,
       R"('nonsense': an override must read section\.key=value)"},

      // Class 2 through scan: the same rules, the same messages, before any work.
      {"ScanConfigBandInverted",
       {"scan", "--config", "{dir}/band.yaml", "--out", "{dir}/s_band"},
       1,
       R"(band\.yaml:4:\d+: 'maps\.band_max': maps\.band_min \(1\.6\) must be <)"},
      {"ScanHeightBandInverted", scan({"--set", "tasks.z_min=1.6"}), 1,
       R"(<command line: tasks\.z_min=1\.6>: 'tasks\.z_min': tasks\.z_min \(1\.6\) must be < tasks\.z_max)"},
      {"ScanSensorRange", scan({"--set", "sensor.min_range=5"}), 1,
       R"('sensor\.min_range': sensor\.min_range \(5\.0\) must be < sensor\.max_range)"},
      // A range the simulator's options refuse is the schema's range (was refused mid-run).
      {"ScanTriggerDistanceZero", scan({"--set", "loop.trigger_distance=0"}), 1,
       R"('loop\.trigger_distance': must be in \[0\.001, 100\], got 0\.0)"},
      {"ScanTriggerAngleZero", scan({"--set", "loop.trigger_angle_deg=0"}), 1,
       R"('loop\.trigger_angle_deg': must be in \[0\.01, 360\])"},
      {"ScanStartSpreadZero", scan({"--set", "robots.start_spread=0"}), 1,
       R"('robots\.start_spread': must be in \[0\.001, 100\])"},
      {"ScanInitialScanOff", scan({"--set", "loop.initial_scan=false"}), 1,
       R"('loop\.initial_scan': false is not supported)"},
      {"ScanUnknownMethod", scan({"--method", "nope"}), 1, R"(unknown method 'nope'; valid: )"},
      {"ScanUnknownScene",
       {"scan", "--scene", "builtin:nope", "--out", "{dir}/s_scene"},
       1,
       R"(builtin scene 'nope'|unknown .*'nope')"},
      {"ScanBadApartment",
       {"scan", "--scene", "apartment:x:50", "--out", "{dir}/s_apt"},
       1,
       R"(seed 'x' is not a non-negative integer)"},
      {"ScanSceneIsADirectory",
       {"scan", "--scene", "{dir}", "--out", "{dir}/s_dir"},
       1,
       R"(: is a directory, not a scene file)"},
      {"ScanEmptyWorld",
       {"scan", "--scene", "{dir}/empty.world", "--out", "{dir}/s_world"},
       1,
       R"(empty\.world: cannot read SDF: empty)"},
      // Class 3: outputs checked before work.
      {"ScanOutEmpty", scan({"--out", ""}), 1, R"(--out: an empty path)"},
      {"ScanOutUnderAFile", scan({"--out", "{dir}/afile/sub"}), 1,
       R"(--out lies under .*afile, a regular file)"},
      {"ScanOutIsAFile", scan({"--out", "{dir}/afile"}), 1, R"(afile: --out names a file)"},
      {"ScanOutUnwritable", scan({"--out", "/proc/omtscan_issue20/x"}), 1,
       R"(cannot create the --out folder)"},
      {"ScanConfigIsAResultName",
       {"scan", "--config", "{dir}/in/run.json", "--scene", "builtin:empty_square", "--out",
        "{dir}/in"},
       1,
       R"(in/run\.json: is an input of this run and a result file name in --out)",
       {},
       {{"{dir}/in/run.json", "base: methods/full.yaml\n"}}},
      // Class 5 and 7: numbers from the command line.
      {"ScanSeedNegative", scan({"--seed", "-1"}), kCli,
       R"(--seed: must be an integer in \[0, 2\^63 - 1 = 9223372036854775807\], got '-1')"},
      {"ScanSeedTooLarge", scan({"--seed", "9223372036854775808"}), kCli,
       R"(--seed: must be an integer .*got '9223372036854775808')"},
      {"ScanSeedText", scan({"--seed", "abc"}), kCli, R"(--seed)"},
      {"ScanRobotsZero", scan({"--robots", "0"}), kCli, R"(--robots)"},
      {"ScanSpeedsNan", scan({"--speeds", "nan"}), kCli, R"(--speeds: must be a finite number)"},
      {"ScanSpeedsInf", scan({"--speeds", "0.3,inf"}), kCli,
       R"(--speeds: must be a finite number)"},
      {"ScanSpeedsRange", scan({"--speeds", "20"}), 1,
       R"('robots\.speeds': each must be in \[0\.001, 10\], got 20\.0)"},
      {"ScanSpeedsCount", scan({"--speeds", "0.3,0.4"}), 1,
       R"('robots\.speeds': 2 speeds given for 1 robots)"},
      {"ScanSpeedsHuge", scan({"--speeds", "1e300"}), 1, R"(got 1e\+300)"},
      {"ScanStaleAfterNan", scan({"--stale-robot", "0", "--stale-after", "nan"}), kCli,
       R"(must be a finite number, got 'nan')"},
      {"ScanStaleRobotOutOfTeam", scan({"--stale-robot", "3"}), 1,
       R"('faults\.stale_robot': faults\.stale_robot \(3\) must be < robots\.count \(1\))"},
      {"ScanStaleRobotNegative", scan({"--stale-robot", "-2"}), kCli,
       R"(Value -2 not in range 0 to 999)"},
      // Class 6: a scan that fused no frame is not a success (its only robot is stale at once).
      {"ScanFusesNoFrame",
       scan({"--stale-robot", "0", "--stale-after", "0", "--out", "{dir}/s_stale"}), 1,
       R"(the scan fused no depth frame \(no active robot\): nothing was scanned)"},
      {"ScanBadOverride", scan({"--set", "robots.count"}), 1,
       R"(an override must read section\.key=value)"},
      {"ScanUnknownSection", scan({"--set", "robot.count=2"}), 1, R"('robot': unknown section)"},
      {"ScanConfigMissing", {"scan", "--config", "{dir}/absent.yaml"}, kCli, R"(--config)"},

      // plan-once (class 3, 7).
      {"PlanPoseOutside", plan({"--poses", "100,100,0"}), 1,
       R"(--poses: pose 1 at \(100, 100\) is outside the plan)"},
      {"PlanPoseInWall", plan({"--poses", "0,0,0;6.05,0,0"}), 1,
       R"(pose 2 at \(6\.05, 0\) is inside an obstacle)"},
      {"PlanPoseHuge", plan({"--poses", "1e300,0,0"}), 1, R"(at \(1e\+300, 0\))"},
      {"PlanPoseMalformed", plan({"--poses", "1,2"}), 1,
       R"(pose 1 must be 'x,y,yaw' with three numbers)"},
      {"PlanThresholdNan", plan({"--poses", "0,0,0", "--threshold", "nan"}), kCli,
       R"(--threshold: must be a finite number)"},
      {"PlanThresholdNegative", plan({"--poses", "0,0,0", "--threshold", "-1"}), kCli,
       R"(--threshold)"},
      {"PlanSliceYawInf", plan({"--poses", "0,0,0", "--slice-yaw", "inf"}), kCli,
       R"(--slice-yaw: must be a finite number)"},
      {"PlanSeedNegative", plan({"--poses", "0,0,0", "--seed", "-5"}), kCli, R"(--seed)"},
      {"PlanUnknownTasks", plan({"--poses", "0,0,0", "--tasks", "nope"}), 1, R"('nope')"},
      {"PlanKnownScene", plan({"--poses", "0,0,0", "--tasks", "known_scene"}), 1,
       R"(known_scene needs a ground-truth reference map)"},
      {"PlanPosesFileIsADirectory", plan({"--poses-file", "{dir}"}), 1,
       R"(: is a directory, not a poses file)"},
      {"PlanPosesFileMissing", plan({"--poses-file", "{dir}/absent.txt"}), 1,
       R"(absent\.txt: poses file not found)"},
      {"PlanBothPoses", plan({"--poses", "0,0,0", "--poses-file", "{dir}/afile"}), 1,
       R"(give exactly one of --poses and --poses-file)"},
      {"PlanOutUnderAFile",
       {"plan-once", "--scene", "builtin:empty_square", "--poses", "0,0,0", "--out",
        "{dir}/afile/x"},
       1,
       R"(--out lies under .*afile, a regular file)"},

      // assign (class 3, 8, 11).
      {"AssignOffFreeSpaceWarns",
       {"assign", "{dir}/off_free.yaml", "--backend", "greedy"},
       0,
       R"(task 0 at \(0\.05, 0\.5\) is inside an obstacle)"},
      {"AssignProblemIsADirectory",
       {"assign", "{dir}/sub.yaml"},
       1,
       R"(sub\.yaml: is a directory, not a assignment problem)",
       {},
       {{"{dir}/sub.yaml/keep", ""}}},
      {"AssignProblemMissing",
       {"assign", "{dir}/absent.yaml"},
       1,
       R"(absent\.yaml: assignment problem not found)"},
      {"AssignWrongExtension",
       {"assign", "{dir}/problem.txt"},
       1,
       R"(expected a \.yaml, \.yml or \.json file)"},
      {"AssignPngIsTheInput",
       {"assign", "{dir}/off_free.yaml", "--png", "{dir}/off_free.yaml"},
       1,
       R"(--png is also an input of this command)"},
      {"AssignPngOverAnotherKind",
       {"assign", "{dir}/off_free.yaml", "--png", "{dir}/shape.obj"},
       1,
       R"(shape\.obj: exists and is not a \.png file)"},
      {"AssignUnknownBackend",
       {"assign", "{dir}/off_free.yaml", "--backend", "nope"},
       1,
       R"('nope')"},

      // tsp (class 3, 8, 11).
      {"TspZeroOptimum",
       {"tsp", "{dir}/tiny.tsp", "--optima", "{dir}/zero_optima.txt"},
       1,
       R"(zero_optima\.txt:1: optimum '0' of tiny is not a positive number)"},
      {"TspEmptyFile", {"tsp", "{dir}/empty.tsp"}, 1, R"(empty\.tsp)"},
      {"TspFileIsADirectory", {"tsp", "{dir}"}, kCli, R"(directory)"},
      {"TspTourOverInput",
       {"tsp", "{dir}/tiny.tsp", "--tour-out", "{dir}/tiny.tsp"},
       1,
       R"(--tour-out is also an input of this command)"},
      {"TspPngOverAnotherKind",
       {"tsp", "{dir}/tiny.tsp", "--png", "{dir}/shape.obj"},
       1,
       R"(shape\.obj: exists and is not a \.png file)"},
      {"TspTourUnderAFile",
       {"tsp", "{dir}/tiny.tsp", "--tour-out", "{dir}/afile/t.tour"},
       1,
       R"(lies under .*afile, a regular file)"},
      {"TspTooLargeRefusedAtOnce",
       {"tsp", "{dir}/big.tsp", "--solver", "christofides"},
       1,
       R"(big\.tsp: 20000 nodes need a dense 20000 x 20000 distance matrix: about 11\.2 GB for christofides \(above --max-memory-gb 2\); up to about \d+ nodes fit)",
       {},
       {{"{dir}/big.tsp", big_instance(20000)}}},
      {"TspMemoryLimitOption",
       {"tsp", "{dir}/tiny.tsp", "--max-memory-gb", "0"},
       kCli,
       R"(--max-memory-gb)"},
      {"TspUnknownSolver", {"tsp", "{dir}/tiny.tsp", "--solver", "nope"}, 1, R"('nope')"},

      // scene (class 3, 7, 8).
      {"ScenePngOverObj",
       {"scene", "png", "builtin:empty_square", "{dir}/shape.obj"},
       1,
       R"(shape\.obj: exists and is not a \.png file)"},
      {"SceneExportOverInput",
       {"scene", "export", "{dir}/shape.obj", "{dir}/shape.obj"},
       1,
       R"(output is also an input of this command)"},
      {"SceneExportWrongKind",
       {"scene", "export", "builtin:empty_square", "{dir}/x.txt"},
       1,
       R"(output must end in \.ply or \.obj)"},
      {"SceneEmptyWorld",
       {"scene", "info", "{dir}/empty.world"},
       1,
       R"(empty\.world: cannot read SDF: empty)"},
      {"SceneTruncatedWorld",
       {"scene", "info", "{dir}/truncated.world"},
       1,
       R"(truncated\.world: cannot read SDF: truncated or not well-formed XML)"},
      {"SceneNonXmlWorld",
       {"scene", "info", "{dir}/text.world"},
       1,
       R"(text\.world: cannot read SDF: not XML)"},
      {"SceneNonSdfRoot",
       {"scene", "info", "{dir}/robot.world"},
       1,
       R"(robot\.world: cannot read SDF: not an SDF document: the root element is <robot>)"},
      {"SceneWorldIsADirectory",
       {"scene", "info", "{dir}/d.world"},
       1,
       R"(d\.world: is a directory, not a scene file)",
       {},
       {{"{dir}/d.world/keep", ""}}},
      {"SceneFloorZNan",
       {"scene", "info", "builtin:empty_square", "--floor-z", "nan"},
       kCli,
       R"(--floor-z: must be a finite number)"},
      {"SceneScaleIgnoredWarns",
       {"scene", "info", "builtin:empty_square", "--scale", "2"},
       0,
       R"(--scale applies to mesh files only; builtin:empty_square ignores it)"},
      {"SceneModelPathIgnoredWarns",
       {"scene", "info", "builtin:empty_square", "--model-path", "{dir}"},
       0,
       R"(--model-path applies to world files only)"},
      {"SceneFloorZIgnoredWarns",
       {"scene", "info", "builtin:empty_square", "--floor-z", "1"},
       0,
       R"(--floor-z applies to mesh and world files only)"},
      {"SceneFloorZHugePrintedShort",
       {"scene", "info", "{dir}/shape.obj", "--floor-z", "1e300"},
       0,
       R"(floor      z = 1e\+300; )"},
      {"SceneScaleHugePrintedShort",
       {"scene", "info", "{dir}/shape.obj", "--scale", "1e300"},
       1,
       R"(.)"},
      {"SceneUnknownBuiltin", {"scene", "info", "builtin:nope"}, 1, R"('nope')"},
      {"SmoothDemoPngUnderAFile",
       {"smooth-demo", "{dir}/afile/x.png"},
       1,
       R"(lies under .*afile, a regular file)"},
      {"FiguresOutUnderAFile",
       {"figures", "{dir}", "--out", "{dir}/afile/figs"},
       1,
       R"(--out lies under .*afile, a regular file)"},

      // experiment (class 1, 3, 4, 8).
      {"SweepUnknownProfile",
       {"experiment", "run", "{dir}/sweep.yaml", "--profile", "nope", "--out", "{dir}/e_prof"},
       1,
       R"(sweep 't' has no profile 'nope'; valid: quick)"},
      {"SweepOutEmpty",
       {"experiment", "run", "{dir}/sweep.yaml", "--out", ""},
       1,
       R"(--out: an empty path)"},
      {"SweepOutUnderAFile",
       {"experiment", "run", "{dir}/sweep.yaml", "--out", "{dir}/afile/e"},
       1,
       R"(--out lies under .*afile, a regular file)"},
      {"SweepMultiDocument",
       {"experiment", "run", "{dir}/sweep_multi.yaml", "--out", "{dir}/e_m"},
       1,
       R"(sweep_multi\.yaml:\d+:\d+: holds more than one YAML document)"},
      {"SweepUnknownMethod",
       {"experiment", "run", "{dir}/sweep_bad_method.yaml", "--out", "{dir}/e_meth"},
       1,
       R"(unknown method 'nope')"},
      {"SweepSeedTooLarge",
       {"experiment", "run", "{dir}/sweep_big_seed.yaml", "--out", "{dir}/e_seed"},
       1,
       R"(sweep_big_seed\.yaml:7:\d+: 'quick\.seeds': seeds must be integers in \[0, 2\^63 - 1\], got '99999999999999999999')"},
      {"SweepSeedNegative",
       {"experiment", "run", "{dir}/sweep_neg_seed.yaml", "--out", "{dir}/e_nseed"},
       1,
       R"('quick\.seeds': seeds must be integers in \[0, 2\^63 - 1\], got '-1')"},
      {"SweepExistingWithoutResume",
       sweep_into("e_again"),
       1,
       R"(already holds a sweep; pass --resume)",
       {sweep_into("e_again")}},
      {"SweepResumeOfAnotherSweep",
       {"experiment", "run", "{dir}/sweep_other.yaml", "--out", "{dir}/e_other", "--resume",
        "--scan-program", "/bin/true"},
       1,
       R"(sweep\.json: made by a different sweep \(sweep 't' there, 'u' now)",
       {sweep_into("e_other")}},
      {"SweepResumeRedoesTruncatedRunJson",
       {"experiment", "run", "{dir}/sweep.yaml", "--out", "{dir}/e_trunc", "--resume",
        "--scan-program", "/bin/true"},
       3,
       R"(failed: .*exited 0 but wrote no run\.json)",
       {sweep_into("e_trunc")},
       {{"{run:e_trunc}/run.json", "{\"metrics\": {\"completeness_pct\": 5"},
        {"{run:e_trunc}/status.json", "{\"status\": \"ok\"}"}}},
      {"SweepResumeRedoesWrongShapeRunJson",
       {"experiment", "run", "{dir}/sweep.yaml", "--out", "{dir}/e_shape", "--resume",
        "--scan-program", "/bin/true"},
       3,
       R"(failed: .*exited 0 but wrote no run\.json)",
       {sweep_into("e_shape")},
       {{"{run:e_shape}/run.json", "[1, 2]"},
        {"{run:e_shape}/status.json", "{\"status\": \"ok\"}"}}},
      {"CollectWrongShapeRunJson",
       {"experiment", "collect", "{dir}/e_coll"},
       0,
       R"(run\.json: not a run result: expected a JSON object)",
       {sweep_into("e_coll")},
       {{"{run:e_coll}/run.json", "[1, 2]"}, {"{run:e_coll}/status.json", "{\"status\": \"ok\"}"}}},
      {"CollectMetricsNotAnObject",
       {"experiment", "collect", "{dir}/e_met"},
       0,
       R"(not a run result: expected key 'metrics' holding an object)",
       {sweep_into("e_met")},
       {{"{run:e_met}/run.json", "{\"metrics\": [1]}"},
        {"{run:e_met}/status.json", "{\"status\": \"ok\"}"}}},
      {"CollectManifestArray",
       {"experiment", "collect", "{dir}/manifest_array"},
       1,
       R"(manifest_array/sweep\.json: not a sweep manifest: the file must be an object, got array)"},
      {"CollectManifestShape",
       {"experiment", "collect", "{dir}/manifest_shape"},
       1,
       R"(manifest_shape/sweep\.json: not a sweep manifest: key 'sweep' must be a string, got number)"},
      {"CollectManifestRunShape",
       {"experiment", "collect", "{dir}/manifest_runs"},
       1,
       R"(sweep\.json: not a sweep manifest: key 'runs\[0\]\.spec\.scene' is missing \(a string\))"},
      {"SweepResumeIntoBrokenManifest",
       {"experiment", "run", "{dir}/sweep.yaml", "--out", "{dir}/manifest_shape", "--resume"},
       1,
       R"(manifest_shape/sweep\.json: not a sweep manifest: key 'sweep' must be a string)"},
      {"RunOneNoManifest",
       {"experiment", "run-one", "{dir}/e_absent", "--index", "0"},
       1,
       R"(e_absent/sweep\.json: cannot open)"},
      {"RunOneIndexWithoutSlurmList",
       {"experiment", "run-one", "{dir}/e_one", "--index", "99"},
       1,
       R"(e_one/slurm/pending\.txt: cannot open)",
       {sweep_into("e_one")}},
      {"CollectNoManifest",
       {"experiment", "collect", "{dir}/e_none"},
       1,
       R"(e_none/sweep\.json: sweep manifest not found|e_none/sweep\.json: cannot open)",
       {},
       {{"{dir}/e_none/keep", ""}}},
  };
  return table;
}

// --- running the program ------------------------------------------------------------------------

struct Output {
  int exit_code = -1;
  std::string text;
};

pid_t spawn_omtscan(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv{OMTSCAN_PROGRAM};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, cargv[0], &fa, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

Output wait_for(pid_t pid, const fs::path& log) {
  Output out;
  if (pid < 0) return out;
  int status = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(60)) {
      ::kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  out.text = ss.str();
  return out;
}

Output run_omtscan(const std::vector<std::string>& args, const fs::path& log) {
  return wait_for(spawn_omtscan(args, log), log);
}

class BadInputs : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("omtscan_bad_inputs_" + std::to_string(::getpid()) + "_" + GetParam().name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const Fixture& f : fixtures()) write(dir_ / f.name, f.text);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
  std::string expand(std::string s) const {
    if (s.starts_with("{run:")) {
      const auto close = s.find('}');
      const fs::path runs = dir_ / s.substr(5, close - 5) / "runs";
      fs::path first;
      for (const auto& e : fs::directory_iterator(runs)) first = e.path();
      s = first.string() + s.substr(close + 1);
    }
    for (std::size_t at; (at = s.find("{dir}")) != std::string::npos;)
      s.replace(at, 5, dir_.string());
    return s;
  }
  std::vector<std::string> expand(const std::vector<std::string>& args) const {
    std::vector<std::string> out;
    for (const auto& a : args) out.push_back(expand(a));
    return out;
  }
  fs::path dir_;
};

TEST_P(BadInputs, OneClearMessageAndTheExpectedExitCode) {
  const Case& c = GetParam();
  for (const auto& prep : c.prep) (void)run_omtscan(expand(prep), dir_ / "prep.log");
  for (const auto& [path, text] : c.files) write(expand(path), text);
  const Output out = run_omtscan(expand(c.args), dir_ / "out.log");
  EXPECT_EQ(out.exit_code, c.exit_code) << c.name << ": " << out.text;
  EXPECT_TRUE(std::regex_search(out.text, std::regex(c.pattern)))
      << "pattern: " << c.pattern << "\noutput:\n"
      << out.text;
  // Every failure is one of ours, never a raw exception from a library.
  for (const char* raw : {"internal error", "terminate called", "json.exception", "what():"})
    EXPECT_EQ(out.text.find(raw), std::string::npos) << out.text;
  EXPECT_LT(out.text.size(), 4000u) << "no page of digits or dumps: " << out.text;
  // One line says what is wrong.
  if (c.exit_code == 1) {
    int lines = 0;
    for (std::size_t at = 0; (at = out.text.find("omtscan: error: ", at)) != std::string::npos;
         ++at)
      ++lines;
    EXPECT_EQ(lines, 1) << out.text;
  }
  // A refused scan or plan did no work: no results where it was told to write them.
  if (c.exit_code != 0) {
    EXPECT_FALSE(fs::exists(dir_ / "scan_out" / "run.json")) << c.name;
    EXPECT_FALSE(fs::exists(dir_ / "plan_out" / "tasks.csv")) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputs, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

TEST(BadInputsTable, CoversEveryCommandWithAtLeastSixtyCases) {
  std::set<std::string> commands;
  for (const Case& c : cases()) commands.insert(c.args.front());
  EXPECT_GE(cases().size(), 60u);
  for (const char* cmd : {"scan", "plan-once", "assign", "tsp", "config", "scene", "experiment",
                          "smooth-demo", "figures"})
    EXPECT_TRUE(commands.count(cmd)) << cmd;
}

// Classes 4 and 10: a scan into a folder holding an older run's results clears them first, so an
// interrupted new run never sits beside an older run.json; SIGTERM exits 143, SIGINT 130, and the
// last message names the file actually written.
TEST(ScanInterrupted, ExitsWithTheSignalAndNoOlderResultStays) {
  for (const auto& [sig, code] : {std::pair{SIGTERM, 143}, std::pair{SIGINT, 130}}) {
    const fs::path dir =
        fs::temp_directory_path() /
        ("omtscan_interrupt_" + std::to_string(::getpid()) + "_" + std::to_string(sig));
    fs::remove_all(dir);
    fs::create_directories(dir / "intervals" / "000");
    std::ofstream(dir / "run.json") << "{\"status\": \"complete\", \"metrics\": {}}\n";
    std::ofstream(dir / "paths.csv") << "t,robot,x,y,yaw\n";
    std::ofstream(dir / "intervals" / "000" / "tasks.csv") << "old\n";
    const fs::path log = dir.string() + ".log";
    const pid_t pid = spawn_omtscan({"scan", "--scene", "builtin:suncg1_like", "--robots", "2",
                                     "--out", dir.string(), "--set", "sensor.downsample=16"},
                                    log);
    ASSERT_GT(pid, 0);
    // Signal once the scan is under way: the older results are gone by then.
    const auto t0 = std::chrono::steady_clock::now();
    while (fs::exists(dir / "run.json") &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30))
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ::kill(pid, sig);
    const Output out = wait_for(pid, log);
    EXPECT_EQ(out.exit_code, code) << out.text;
    EXPECT_NE(out.text.find("run.interrupted.json"), std::string::npos) << out.text;
    EXPECT_EQ(out.text.find("(run.json,"), std::string::npos) << out.text;
    EXPECT_TRUE(fs::exists(dir / "run.interrupted.json"));
    EXPECT_FALSE(fs::exists(dir / "run.json"));
    EXPECT_FALSE(fs::exists(dir / "intervals"));
    fs::remove_all(dir);
    fs::remove(log);
  }
}

// Class 5: per-robot speeds are part of the resolved config, so of run.json and the config hash.
TEST(ScanSpeeds, AreInTheResolvedConfigAndItsHash) {
  const fs::path dir = fs::temp_directory_path() / ("omtscan_speeds_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::vector<std::string> hashes;
  for (const char* speeds : {"", "0.25"}) {
    std::vector<std::string> args{"scan",
                                  "--scene",
                                  "builtin:empty_square",
                                  "--robots",
                                  "1",
                                  "--out",
                                  (dir / (*speeds ? "with" : "without")).string(),
                                  "--set",
                                  "loop.max_intervals=1",
                                  "--set",
                                  "sensor.downsample=16"};
    if (*speeds) args.insert(args.end(), {"--speeds", speeds});
    const Output out = run_omtscan(args, dir.string() + ".log");
    ASSERT_EQ(out.exit_code, 0) << out.text;
    std::ifstream in(dir / (*speeds ? "with" : "without") / "run.json");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string run = ss.str();
    EXPECT_NE(run.find(*speeds ? "speeds: [0.25]" : "speeds: []"), std::string::npos) << run;
    const auto at = run.find("\"config_hash\": \"");
    ASSERT_NE(at, std::string::npos);
    hashes.push_back(run.substr(at + 15, 16));
  }
  EXPECT_NE(hashes[0], hashes[1]);
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log");
}

}  // namespace
}  // namespace omtscan
