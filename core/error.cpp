#include "core/error.hpp"

namespace omtscan {

std::string SourceLocation::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

InputError::InputError(SourceLocation where, const std::string& what)
    : Error(where.str() + ": " + what), where_(std::move(where)) {}

ConfigError::ConfigError(SourceLocation where, std::string key, const std::string& what)
    : InputError(std::move(where), (key.empty() ? std::string() : "'" + key + "': ") + what),
      key_(std::move(key)) {}

}  // namespace omtscan
