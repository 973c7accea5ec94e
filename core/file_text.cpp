#include "core/file_text.hpp"

#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace omtscan {
namespace fs = std::filesystem;

std::string read_file_text(const fs::path& file, std::string_view what) {
  const std::string name = file.string();
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) throw InputError({name}, std::string(what) + " not found");
  if (fs::is_directory(st)) throw InputError({name}, "is a directory, not a " + std::string(what));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({name}, "cannot open " + std::string(what));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError({name}, "cannot read " + std::string(what));
  return ss.str();
}

}  // namespace omtscan
