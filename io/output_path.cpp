#include "io/output_path.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>

#include "core/error.hpp"

namespace omtscan {
namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

}  // namespace

void prepare_output_dir(const fs::path& dir, const std::string& option) {
  if (dir.empty()) throw InputError({option}, "an empty path; name a folder for the results");
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError({dir.string()}, option + " names a file, not a folder");
  // The nearest part of the path that exists must be a folder: nothing can be created under a file.
  for (fs::path p = dir.parent_path(); !p.empty(); p = p.parent_path()) {
    const fs::file_status ps = fs::status(p, ec);
    if (!fs::exists(ps)) {
      if (p == p.parent_path()) break;
      continue;
    }
    if (!fs::is_directory(ps))
      throw InputError({dir.string()}, option + " lies under " + p.string() + ", a regular file");
    break;
  }
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError({dir.string()}, "cannot create the " + option + " folder: " + ec.message());
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError({dir.string()}, "the " + option + " folder is not writable");
}

void check_output_file(const fs::path& file, const std::string& option,
                       const std::vector<std::string>& extensions,
                       const std::vector<fs::path>& inputs) {
  if (file.empty()) throw InputError({option}, "an empty path; name the file to write");
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw InputError({file.string()}, option + " is a directory; name a file");
  for (const auto& in : inputs) {
    if (!in.empty() && same_file(file, in))
      throw InputError({file.string()}, option +
                                            " is also an input of this command; it would be "
                                            "overwritten");
  }
  const std::string ext = lower(file.extension().string());
  if (!extensions.empty() && fs::exists(file, ec) &&
      std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
    std::string valid;
    for (const auto& e : extensions) valid += (valid.empty() ? "" : ", ") + e;
    throw InputError({file.string()}, "exists and is not a " + valid +
                                          " file; refusing to write over it (" + option + ")");
  }
  const fs::path parent = file.parent_path();
  if (parent.empty()) return;
  if (fs::exists(parent, ec) && !fs::is_directory(parent, ec))
    throw InputError({file.string()},
                     option + " lies under " + parent.string() + ", a regular file");
  prepare_output_dir(parent, option + " folder");
}

}  // namespace omtscan
