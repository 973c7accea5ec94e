#include "core/text.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

namespace omtscan {

std::string to_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

namespace {

bool blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

}  // namespace

std::vector<std::string_view> split_blanks(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    const std::size_t j = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (i > j) out.push_back(line.substr(j, i - j));
  }
  return out;
}

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return blank(c) || c == '\n'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

bool starts_with_ci(std::string_view s, std::string_view prefix_lower) {
  return s.size() >= prefix_lower.size() &&
         to_lower(s.substr(0, prefix_lower.size())) == prefix_lower;
}

std::vector<std::string> split_names(std::string_view s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',' || c == ' ') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::string fixed(double v, int decimals) {
  if (std::isfinite(v) && std::abs(v) < 1e9) return fmt::format("{:.{}f}", v, decimals);
  return fmt::format("{:g}", v);
}

}  // namespace omtscan
