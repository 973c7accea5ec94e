// A stand-in for `omtscan scan` that honours its command-line contract and its output rule
// (run.json written atomically, last), so that the runner's bookkeeping can be tested quickly and
// with failures on demand: seed % 10 == 7 aborts, seed % 10 == 8 hangs, others succeed. Energy:
// 10 m per robot (half for the method `oracle`) plus the seed in metres.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

int main(int argc, char** argv) {
  std::string out, scene, method;
  long seed = 0, robots = 0;
  double sleep_s = 0.2;
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out")
      out = argv[++i];
    else if (a == "--seed")
      seed = std::atol(argv[++i]);
    else if (a == "--robots")
      robots = std::atol(argv[++i]);
    else if (a == "--scene")
      scene = argv[++i];
    else if (a == "--method")
      method = argv[++i];
    else if (a == "--set" && std::string(argv[i + 1]).rfind("fake.sleep=", 0) == 0)
      sleep_s = std::atof(argv[++i] + 11);
  }
  if (out.empty()) return 2;
  if (seed % 10 == 7) {
    std::fprintf(stderr, "fake scan: simulated crash\n");
    std::abort();
  }
  if (seed % 10 == 8) std::this_thread::sleep_for(std::chrono::hours(1));
  std::this_thread::sleep_for(std::chrono::duration<double>(sleep_s));
  // the files a real scan writes before run.json (the runner may drop them: keep_paths)
  for (const char* f : {"paths.csv", "paths.png", "map.bt", "reconstruction.ply"}) {
    std::ofstream(std::filesystem::path(out) / f) << "fake\n";
  }
  const std::filesystem::path tmp = std::filesystem::path(out) / ".run.json.tmp";
  {
    std::ofstream f(tmp);
    f << "{\"metrics\": {\"completeness_pct\": " << 50.0 + seed
      << ", \"energy_m\": " << 10.0 * robots * (method == "oracle" ? 0.5 : 1.0) + seed
      << ", \"termination_reason\": \"fake\"}, \"scene\": {\"area_m2\": 42.5}, \"method\": \""
      << method << "\"}\n";
  }
  std::filesystem::rename(tmp, std::filesystem::path(out) / "run.json");
  return 0;
}
