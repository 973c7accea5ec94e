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

/// The fallbacks declared with a back-end: other back-ends of the same registry, tried in this
/// order, each created with its default parameters, when the back-end's result is not usable (what
/// "usable" means, and how the fallback is recorded, is the family's business: see its entry
/// point). With a switch parameter, the chain applies only while that bool parameter is true.
struct FallbackChain {
  std::vector<std::string> backends;
  std::string switch_param;  // empty: the chain always applies when attached
};

namespace detail {
/// Checks a back-end declaration (non-empty unique name, defaults within their own ranges, a
/// fallback switch that is one of its bool parameters, no fallback to itself).
void check_backend_declaration(const FamilyInfo& family, const BackendInfo& info,
                               const FallbackChain& fallbacks = {});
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

  /// Adds a back-end and its declared fallback chain. Throws InvalidArgument for a duplicate name
  /// or an inconsistent declaration (fallback names are checked when the chain is created).
  Registry& add(BackendInfo info, Factory factory, FallbackChain chain = {}) {
    detail::check_backend_declaration(info_, info, chain);
    if constexpr (!kTakesFallbacks) {
      if (!chain.backends.empty()) {
        throw InvalidArgument(info_.family + " '" + info.name +
                              "': this family has no fallback chains");
      }
    }
    info_.backends.push_back(std::move(info));
    factories_.push_back(std::move(factory));
    fallbacks_.push_back(std::move(chain));
    return *this;
  }

  /// Creates a back-end by name with its parameters (missing ones take their defaults). Throws
  /// UnknownNameError listing the valid names, or ConfigError for a bad parameter. The declared
  /// fallback chain is attached only when it has a switch parameter and that is true (smoothers'
  /// `fallback`); otherwise the back-end comes alone (see create_with_fallbacks).
  std::unique_ptr<Interface> create(std::string_view name, const ParamSet& params = {}) const {
    return make(index_of(name), params, false);
  }

  /// Like create, with the declared fallback chain attached (unless its switch parameter is
  /// false): the back-end's entry point then tries the fallbacks, each created with its default
  /// parameters, when its own result is not usable, and records that in its SolveSummary.
  std::unique_ptr<Interface> create_with_fallbacks(std::string_view name,
                                                   const ParamSet& params = {}) const {
    return make(index_of(name), params, true);
  }

  /// The fallback chain declared with back-end `name`.
  const FallbackChain& fallbacks(std::string_view name) const { return fallbacks_[index_of(name)]; }

  bool contains(std::string_view name) const { return info_.find(std::string(name)) != nullptr; }
  std::vector<std::string> names() const { return info_.names(); }
  const FamilyInfo& info() const { return info_; }

 private:
  static constexpr bool kTakesFallbacks =
      requires(Interface & i, std::vector<std::unique_ptr<Interface>> v) {
    i.set_fallbacks(std::move(v));
  };

  std::size_t index_of(std::string_view name) const {
    for (std::size_t i = 0; i < info_.backends.size(); ++i) {
      if (info_.backends[i].name == name) return i;
    }
    detail::throw_unknown_backend(info_, name);
  }

  std::unique_ptr<Interface> make(std::size_t i, const ParamSet& params, bool on_request) const {
    const ParamSet resolved = resolve_params(info_.backends[i], params);
    std::unique_ptr<Interface> made = factories_[i](resolved);
    if constexpr (kTakesFallbacks) {
      const FallbackChain& chain = fallbacks_[i];
      const bool on =
          chain.switch_param.empty() ? on_request : resolved.get_bool(chain.switch_param);
      if (on && !chain.backends.empty()) {
        std::vector<std::unique_ptr<Interface>> taken_over_by;
        for (const std::string& name : chain.backends) {
          const std::size_t j = index_of(name);
          taken_over_by.push_back(factories_[j](resolve_params(info_.backends[j], {})));
        }
        made->set_fallbacks(std::move(taken_over_by));
      }
    }
    return made;
  }

  FamilyInfo info_;
  std::vector<Factory> factories_;
  std::vector<FallbackChain> fallbacks_;
};

}  // namespace omtscan
