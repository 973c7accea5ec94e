// A downstream project: loads the default run config through the installed library.
#include <cstdio>

#include "core/geometry.hpp"
#include "core/version.hpp"
#include "scanner/loop/run_config.hpp"

int main() {
  const omtscan::ResolvedConfig cfg = omtscan::default_config(omtscan::run_config_schema());
  const double speed = cfg.params("robots").get_double("speed");
  if (speed != 0.3 || omtscan::wrap_angle(3 * omtscan::kPi) <= 0.0) return 1;
  std::printf("consumer ok: omtscan %s, config hash %s\n", omtscan::kVersion, cfg.hash().c_str());
  return 0;
}
