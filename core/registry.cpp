#include "core/registry.hpp"

#include <fmt/format.h>

namespace omtscan::detail {

void check_backend_declaration(const FamilyInfo& family, const BackendInfo& info,
                               const FallbackChain& fallbacks) {
  if (info.name.empty()) throw InvalidArgument(family.family + " registry: empty back-end name");
  if (family.find(info.name)) {
    throw InvalidArgument(
        fmt::format("{} registry: back-end '{}' registered twice", family.family, info.name));
  }
  for (std::size_t i = 0; i < info.params.size(); ++i) {
    const ParamSpec& p = info.params[i];
    for (std::size_t j = 0; j < i; ++j) {
      if (info.params[j].name == p.name) {
        throw InvalidArgument(fmt::format("{} '{}': parameter '{}' declared twice", family.family,
                                          info.name, p.name));
      }
    }
    if (p.name == "backend") {
      throw InvalidArgument(
          fmt::format("{} '{}': 'backend' is a reserved key", family.family, info.name));
    }
    if (auto e = p.check(p.default_value); !e.empty()) {
      throw InvalidArgument(
          fmt::format("{} '{}': default of '{}' {}", family.family, info.name, p.name, e));
    }
  }
  for (const std::string& f : fallbacks.backends) {
    if (f == info.name) {
      throw InvalidArgument(
          fmt::format("{} '{}': a back-end cannot fall back to itself", family.family, info.name));
    }
  }
  if (!fallbacks.switch_param.empty()) {
    const ParamSpec* s = info.find(fallbacks.switch_param);
    if (s == nullptr || s->type != ParamType::kBool) {
      throw InvalidArgument(fmt::format("{} '{}': fallback switch '{}' is not a bool parameter",
                                        family.family, info.name, fallbacks.switch_param));
    }
  }
}

void throw_unknown_backend(const FamilyInfo& family, std::string_view name) {
  throw UnknownNameError(
      fmt::format("unknown {} '{}'; valid: {}", family.family, name, join_names(family.names())));
}

}  // namespace omtscan::detail
