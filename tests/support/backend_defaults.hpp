// One source for each default: checks that every parameter a registry declares has the default of
// the corresponding field of the back-end's options struct (built by the caller from `*Options{}`).
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "core/param.hpp"

namespace omtscan::test {

/// Per back-end: parameter name -> the value of its *Options{} field.
using OptionDefaults = std::map<std::string, std::map<std::string, ParamValue>>;

/// Every back-end of `family` must be listed in `options`; each of its declared parameters must be
/// either in its list, with that default, or in `not_options` (parameters that configure no options
/// field, e.g. the fallback switch).
inline void ExpectDefaultsMatchOptions(const FamilyInfo& family, const OptionDefaults& options,
                                       const std::set<std::string>& not_options) {
  for (const BackendInfo& b : family.backends) {
    SCOPED_TRACE(family.family + " '" + b.name + "'");
    const auto it = options.find(b.name);
    ASSERT_NE(it, options.end()) << "no options listed for this back-end";
    for (const ParamSpec& p : b.params) {
      const auto want = it->second.find(p.name);
      if (want == it->second.end()) {
        EXPECT_TRUE(not_options.count(p.name)) << "parameter '" << p.name << "' maps to no field";
        continue;
      }
      EXPECT_EQ(format_value(p.default_value), format_value(want->second))
          << "parameter '" << p.name << "'";
    }
    for (const auto& [name, value] : it->second)
      EXPECT_NE(b.find(name), nullptr) << "'" << name << "' is not declared";
  }
}

}  // namespace omtscan::test
