// Fuzzes the YAML config loader: any input must load or throw omtscan::Error, never crash or leak.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/config.hpp"
#include "core/error.hpp"

namespace {

const omtscan::ConfigSchema& schema() {
  static const omtscan::ConfigSchema s = [] {
    using omtscan::ParamSpec;
    omtscan::FamilyInfo fam;
    fam.family = "assigner";
    fam.backends.push_back(
        {"lloyd",
         "",
         {ParamSpec::real("delta", 1.0, 0.0, 10.0, ""), ParamSpec::boolean("refine", true, ""),
          ParamSpec::text_list("polish", {}, {"two_opt", "or_opt"}, "")}});
    fam.backends.push_back({"greedy", "", {ParamSpec::integer("targets", 1, 1, 5, "")}});
    omtscan::ConfigSchema c;
    c.add_section(
        "robots", "",
        {ParamSpec::integer("count", 3, 1, 100, ""), ParamSpec::real("speed", 0.3, 0.01, 5, ""),
         ParamSpec::text("name", "a", {}, "")});
    c.add_family("assignment", "", fam, "lloyd");
    return c;
  }();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const omtscan::ResolvedConfig c = omtscan::load_config_text(text, "fuzz.yaml", schema());
    // A loaded config must survive its own canonical round trip.
    const omtscan::ResolvedConfig again =
        omtscan::load_config_text(c.to_yaml(), "round.yaml", schema());
    if (!(again == c)) __builtin_trap();
  } catch (const omtscan::Error&) {
  }
  return 0;
}
