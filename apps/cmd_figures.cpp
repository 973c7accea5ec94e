// `omtscan figures DIR`: regenerates the paper's figures and tables from a results folder by
// running paper_figures/make_all.py with the system Python (Debian's matplotlib, numpy, pandas).
// The scripts read result files only; this command just finds them and the interpreter.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "core/error.hpp"
#include "core/param.hpp"
#include "io/output_path.hpp"

extern char** environ;

namespace omtscan::app {

namespace fs = std::filesystem;

namespace {

struct FiguresArgs {
  std::string results;
  std::string out;
  std::string only;
  std::string python;
  std::string scripts;
};

// $OMTSCAN_PAPER_FIGURES_DIR, the source tree's paper_figures/, the installed
// share/omtscan/paper_figures.
fs::path find_scripts(const std::string& given) {
  std::vector<std::string> tried;
  std::vector<std::string> dirs;
  if (!given.empty()) dirs.push_back(given);
  if (const char* env = std::getenv("OMTSCAN_PAPER_FIGURES_DIR"); env && *env)
    dirs.emplace_back(env);
  dirs.emplace_back(OMTSCAN_SOURCE_FIGURES_DIR);
  dirs.emplace_back(OMTSCAN_INSTALL_FIGURES_DIR);
  for (const auto& d : dirs) {
    if (fs::is_regular_file(fs::path(d) / "make_all.py")) return fs::path(d) / "make_all.py";
    tried.push_back(d);
    if (!given.empty()) break;  // an explicit --scripts folder must be the one
  }
  throw Error("paper_figures/make_all.py not found in " + join_names(tried) +
              " (set OMTSCAN_PAPER_FIGURES_DIR)");
}

int run_and_wait(const std::vector<std::string>& argv) {
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  pid_t pid = -1;
  if (const int rc = posix_spawn(&pid, cargv[0], nullptr, nullptr, cargv.data(), environ);
      rc != 0) {
    throw Error("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error(std::string("waitpid: ") + std::strerror(errno));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

void add_figures_command(CLI::App& app) {
  auto a = std::make_shared<FiguresArgs>();
  auto* cmd = app.add_subcommand("figures",
                                 "regenerate the paper's figures and tables from a results folder "
                                 "(paper_figures/make_all.py)");
  cmd->add_option("dir", a->results,
                  "results folder: one sub-folder per sweep (scripts/run-quick-sweeps)")
      ->required()
      ->check(CLI::ExistingDirectory);
  auto* out_opt = cmd->add_option("--out", a->out, "output folder (default DIR/figures)");
  cmd->add_option("--only", a->only, "comma-separated outputs or prefixes (fig11,table1,...)");
  cmd->add_option(
      "--python", a->python,
      "interpreter with matplotlib, numpy, pandas (default $OMTSCAN_PYTHON or /usr/bin/python3)");
  cmd->add_option("--scripts", a->scripts, "folder holding make_all.py (default: found)");
  cmd->callback([a, out_opt] {
    prepare_output_dir(out_opt->count() ? fs::path(a->out) : fs::path(a->results) / "figures",
                       "--out");
    std::string python = a->python;
    if (python.empty()) {
      const char* env = std::getenv("OMTSCAN_PYTHON");
      python = env && *env ? env : "/usr/bin/python3";
    }
    if (::access(python.c_str(), X_OK) != 0) {
      throw Error("no Python interpreter at " + python +
                  " (install python3-matplotlib python3-numpy python3-pandas, or pass --python)");
    }
    std::vector<std::string> argv{python, find_scripts(a->scripts).string(), a->results};
    if (!a->out.empty()) argv.insert(argv.end(), {"--out", a->out});
    if (!a->only.empty()) argv.insert(argv.end(), {"--only", a->only});
    const int rc = run_and_wait(argv);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace omtscan::app
