#include "core/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace omtscan {

void init_logging(Verbosity v) {
  spdlog::drop("omtscan");  // init_logging may be called again (tests, repeated CLI runs)
  auto logger = spdlog::stderr_color_mt("omtscan");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%^%l%$] %v");
  switch (v) {
    case Verbosity::kQuiet:
      spdlog::set_level(spdlog::level::err);
      break;
    case Verbosity::kNormal:
      spdlog::set_level(spdlog::level::info);
      break;
    case Verbosity::kVerbose:
      spdlog::set_level(spdlog::level::debug);
      break;
    case Verbosity::kDebug:
      spdlog::set_level(spdlog::level::trace);
      break;
  }
}

}  // namespace omtscan
