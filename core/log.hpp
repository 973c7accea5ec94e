// Logging through spdlog. One process-wide verbosity, set by the CLI's --verbose / --quiet.
#pragma once

#include <spdlog/spdlog.h>

namespace omtscan {

enum class Verbosity { kQuiet, kNormal, kVerbose, kDebug };

/// Sets up the default spdlog logger (stderr, "[level] message") at the given verbosity.
void init_logging(Verbosity v);

namespace log = ::spdlog;  // omtscan::log::info(...), warn(...), debug(...)

}  // namespace omtscan
