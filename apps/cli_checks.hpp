// Checks shared by the subcommands' options, so that every command refuses the same numbers alike.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace omtscan::app {

/// A number option must be finite: CLI11 reads "nan" and "inf" as doubles.
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(s, v)) return "expected a number, got '" + s + "'";
        if (!std::isfinite(v)) return "must be a finite number, got '" + s + "'";
        return {};
      },
      "FINITE");
}

/// Seeds are recorded as signed 64-bit integers (run.json, run.seed): [0, 2^63). Checked on the
/// text, since CLI11 saturates a number too large for the type instead of refusing it.
inline CLI::Option* add_seed_option(CLI::App* cmd, std::int64_t& seed, const std::string& help) {
  return cmd->add_option("--seed", seed, help)
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            std::int64_t v = 0;
            const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (ec != std::errc() || p != s.data() + s.size() || v < 0)
              return "must be an integer in [0, 2^63 - 1 = 9223372036854775807], got '" + s + "'";
            return {};
          },
          "SEED"))
      ->capture_default_str();
}

}  // namespace omtscan::app
