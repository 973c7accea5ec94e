// String <-> enum translation that rejects unknown names and lists the valid ones.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/param.hpp"

namespace omtscan {

template <class E>
class EnumNames {
 public:
  EnumNames(std::string what, std::vector<std::pair<E, std::string>> table)
      : what_(std::move(what)), table_(std::move(table)) {}

  E parse(std::string_view name) const {
    for (const auto& [e, n] : table_)
      if (n == name) return e;
    throw UnknownNameError("unknown " + what_ + " '" + std::string(name) +
                           "'; valid: " + join_names(names()));
  }
  const std::string& name(E e) const {
    for (const auto& [v, n] : table_)
      if (v == e) return n;
    throw InvalidArgument("unnamed " + what_ + " value");
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : table_) out.push_back(entry.second);
    return out;
  }

 private:
  std::string what_;
  std::vector<std::pair<E, std::string>> table_;
};

}  // namespace omtscan
