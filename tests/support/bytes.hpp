// A test string's bytes, as the binary file readers take them.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace omtscan::test {

inline std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

}  // namespace omtscan::test
