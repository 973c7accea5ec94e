// A child process for one run: own process group (so a kill takes its children too), output to
// files, killed if the parent dies (PR_SET_PDEATHSIG), waited on without blocking.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace omtscan {

struct ExitStatus {
  bool exited = false;  // true: normal exit with `code`; false: killed by `signal`
  int code = 0;
  int signal = 0;
  bool ok() const { return exited && code == 0; }
  std::string describe() const;  // "exit code 3", "killed by signal 9 (Killed)"
};

class Subprocess {
 public:
  /// Starts argv[0] (looked up on PATH when it has no '/') with stdout and stderr sent to files.
  /// Throws Error when the program cannot be started.
  static Subprocess spawn(const std::vector<std::string>& argv,
                          const std::filesystem::path& stdout_file,
                          const std::filesystem::path& stderr_file);
  Subprocess(Subprocess&& o) noexcept : pid_(o.pid_) { o.pid_ = -1; }
  Subprocess& operator=(Subprocess&& o) noexcept;
  ~Subprocess();

  pid_t pid() const { return pid_; }
  /// The exit status once the child has ended; nullopt while it runs.
  std::optional<ExitStatus> poll();
  /// Blocks until the child ends.
  ExitStatus wait();
  /// SIGKILL to the child's whole process group.
  void kill();

 private:
  explicit Subprocess(pid_t pid) : pid_(pid) {}
  pid_t pid_ = -1;
};

/// The absolute path of the running program (for re-invoking `omtscan scan`).
std::filesystem::path self_executable();

}  // namespace omtscan
