// A registry of interchangeable back-ends for one solver family. Filled explicitly, in one
// register_*.cpp per family; there is no static self-registration.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/param.hpp"

namespace omtscan {

namespace detail {
/// Checks a back-end declaration (non-empty unique name, defaults within their own ranges).
void check_backend_declaration(const FamilyInfo& family, const BackendInfo& info);
[[noreturn]] void throw_unknown_backend(const FamilyInfo& family, std::string_view name);
}  // namespace detail

template <class Interface>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Interface>(const ParamSet&)>;

  explicit Registry(std::string family, std::string description = {}) {
    info_.family = std::move(family);
    info_.description = std::move(description);
  }

  /// Adds a back-end. Throws InvalidArgument for a duplicate name or an inconsistent declaration.
  Registry& add(BackendInfo info, Factory factory) {
    detail::check_backend_declaration(info_, info);
    info_.backends.push_back(std::move(info));
    factories_.push_back(std::move(factory));
    return *this;
  }

  /// Creates a back-end by name with its parameters (missing ones take their defaults). Throws
  /// UnknownNameError listing the valid names, or ConfigError for a bad parameter.
  std::unique_ptr<Interface> create(std::string_view name, const ParamSet& params = {}) const {
    for (std::size_t i = 0; i < info_.backends.size(); ++i) {
      if (info_.backends[i].name == name)
        return factories_[i](resolve_params(info_.backends[i], params));
    }
    detail::throw_unknown_backend(info_, name);
  }

  bool contains(std::string_view name) const { return info_.find(std::string(name)) != nullptr; }
  std::vector<std::string> names() const { return info_.names(); }
  const FamilyInfo& info() const { return info_; }

 private:
  FamilyInfo info_;
  std::vector<Factory> factories_;
};

}  // namespace omtscan
