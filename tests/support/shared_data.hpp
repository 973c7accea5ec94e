// Where the third-party test data lives (../shared/data by default, $OMTSCAN_SHARED_DATA wins).
// Tests that need it call OMTSCAN_REQUIRE_SHARED_DATA() and are reported as skipped without it.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace omtscan::test {

inline std::filesystem::path shared_data_dir() {
  if (const char* env = std::getenv("OMTSCAN_SHARED_DATA"); env && *env) return env;
  return OMTSCAN_SHARED_DATA_DEFAULT;  // the CMake cache entry OMTSCAN_SHARED_DATA
}

inline std::filesystem::path test_data_dir() {
  return OMTSCAN_TEST_DATA_DIR;
}

}  // namespace omtscan::test

#define OMTSCAN_REQUIRE_SHARED_DATA(sub)                                                        \
  do {                                                                                          \
    if (!std::filesystem::exists(::omtscan::test::shared_data_dir() / (sub))) {                 \
      GTEST_SKIP() << "shared data not found: " << (::omtscan::test::shared_data_dir() / (sub)) \
                   << " (set OMTSCAN_SHARED_DATA)";                                             \
    }                                                                                           \
  } while (0)
