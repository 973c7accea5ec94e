// Declared parameters of back-ends and config sections (cf. OMPL declareParam): name, type,
// default, range, description. Values are validated against their specs in one place.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace omtscan {

enum class ParamType { kBool, kInt, kDouble, kString, kStringList, kRealList };
std::string to_string(ParamType t);

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<std::string>,
                                std::vector<double>>;

/// Canonical text of a value (doubles in shortest round-trip form, always with '.', 'e' or 'inf').
std::string format_value(const ParamValue& v);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kDouble;
  ParamValue default_value = 0.0;
  std::optional<double> min;         // inclusive, numeric types only (each element of a list)
  std::optional<double> max;         // inclusive, numeric types only (each element of a list)
  std::vector<std::string> choices;  // for strings and string lists: the allowed words
  std::string description;

  static ParamSpec boolean(std::string name, bool def, std::string description);
  static ParamSpec integer(std::string name, std::int64_t def, std::optional<double> min,
                           std::optional<double> max, std::string description);
  static ParamSpec real(std::string name, double def, std::optional<double> min,
                        std::optional<double> max, std::string description);
  static ParamSpec text(std::string name, std::string def, std::vector<std::string> choices,
                        std::string description);
  static ParamSpec text_list(std::string name, std::vector<std::string> def,
                             std::vector<std::string> choices, std::string description);
  static ParamSpec real_list(std::string name, std::vector<double> def, std::optional<double> min,
                             std::optional<double> max, std::string description);

  /// Empty when v is acceptable for this spec, else why not (e.g. "must be in [0, 10], got 12").
  std::string check(const ParamValue& v) const;
  /// "double in [0, inf), default 1" and the like, for listings and error messages.
  std::string summary() const;
};

/// A set of named values; typed getters throw InvalidArgument for a missing name or wrong type.
class ParamSet {
 public:
  ParamSet() = default;
  ParamSet(std::initializer_list<std::pair<const std::string, ParamValue>> init) : values_(init) {}

  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  const ParamValue& get(const std::string& name) const;

  bool get_bool(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;
  double get_double(const std::string& name) const;  // an int value is accepted
  const std::string& get_string(const std::string& name) const;
  const std::vector<std::string>& get_list(const std::string& name) const;
  const std::vector<double>& get_reals(const std::string& name) const;

  const std::map<std::string, ParamValue>& values() const { return values_; }
  bool operator==(const ParamSet&) const = default;

 private:
  std::map<std::string, ParamValue> values_;
};

/// What a back-end is and which parameters it takes.
struct BackendInfo {
  std::string name;
  std::string description;
  std::vector<ParamSpec> params;
  const ParamSpec* find(const std::string& param) const;
  std::vector<std::string> param_names() const;
};

/// One family of interchangeable back-ends (assigners, sequencers, ...).
struct FamilyInfo {
  std::string family;  // "assigner"
  std::string description;
  std::vector<BackendInfo> backends;
  const BackendInfo* find(const std::string& name) const;
  std::vector<std::string> names() const;
};

/// Fills defaults for missing parameters and validates the given ones. Throws ConfigError (without
/// a file location) naming the parameter for unknown names, wrong types and out-of-range values.
ParamSet resolve_params(const BackendInfo& backend, const ParamSet& given);

/// "a, b, c" for error messages.
std::string join_names(const std::vector<std::string>& names);

}  // namespace omtscan
