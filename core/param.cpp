#include "core/param.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace omtscan {

std::string to_string(ParamType t) {
  switch (t) {
    case ParamType::kBool:
      return "bool";
    case ParamType::kInt:
      return "int";
    case ParamType::kDouble:
      return "double";
    case ParamType::kString:
      return "string";
    case ParamType::kStringList:
      return "string list";
    case ParamType::kRealList:
      return "list of numbers";
  }
  return "?";
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) {
    if (!s.empty()) s += ", ";
    s += n;
  }
  return s;
}

namespace {

std::string format_double(double d) {
  if (std::isnan(d)) return ".nan";
  if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
  std::string s = fmt::format("{}", d);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string format_bound(const std::optional<double>& b, bool lower) {
  if (!b) return lower ? "-inf" : "inf";
  return fmt::format("{}", *b);
}

}  // namespace

std::string format_value(const ParamValue& v) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_double(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<std::string>& l) const {
      return "[" + join_names(l) + "]";
    }
    std::string operator()(const std::vector<double>& l) const {
      std::vector<std::string> parts;
      for (double d : l) parts.push_back(format_double(d));
      return "[" + join_names(parts) + "]";
    }
  };
  return std::visit(Visitor{}, v);
}

ParamSpec ParamSpec::boolean(std::string name, bool def, std::string description) {
  return {std::move(name),       ParamType::kBool, def, std::nullopt, std::nullopt, {},
          std::move(description)};
}
ParamSpec ParamSpec::integer(std::string name, std::int64_t def, std::optional<double> min,
                             std::optional<double> max, std::string description) {
  return {std::move(name), ParamType::kInt, def, min, max, {}, std::move(description)};
}
ParamSpec ParamSpec::real(std::string name, double def, std::optional<double> min,
                          std::optional<double> max, std::string description) {
  return {std::move(name), ParamType::kDouble, def, min, max, {}, std::move(description)};
}
ParamSpec ParamSpec::text(std::string name, std::string def, std::vector<std::string> choices,
                          std::string description) {
  return {std::move(name), ParamType::kString, std::move(def),        std::nullopt,
          std::nullopt,    std::move(choices), std::move(description)};
}
ParamSpec ParamSpec::real_list(std::string name, std::vector<double> def, std::optional<double> min,
                               std::optional<double> max, std::string description) {
  return {std::move(name),       ParamType::kRealList, std::move(def), min, max, {},
          std::move(description)};
}
ParamSpec ParamSpec::text_list(std::string name, std::vector<std::string> def,
                               std::vector<std::string> choices, std::string description) {
  return {std::move(name), ParamType::kStringList, std::move(def),        std::nullopt,
          std::nullopt,    std::move(choices),     std::move(description)};
}

std::string ParamSpec::check(const ParamValue& v) const {
  // A list names the element at fault, a number itself.
  auto range_error = [&](double x, bool element = false) -> std::string {
    if ((min && x < *min) || (max && x > *max) || std::isnan(x)) {
      return fmt::format("{} in [{}, {}], got {}", element ? "each must be" : "must be",
                         format_bound(min, true), format_bound(max, false),
                         element ? format_double(x) : format_value(v));
    }
    return {};
  };
  auto choice_error = [&](const std::string& s) -> std::string {
    if (choices.empty() || std::find(choices.begin(), choices.end(), s) != choices.end()) return {};
    return fmt::format("unknown value '{}'; valid: {}", s, join_names(choices));
  };
  switch (type) {
    case ParamType::kBool:
      return std::holds_alternative<bool>(v) ? std::string() : "expected a bool (true or false)";
    case ParamType::kInt:
      if (!std::holds_alternative<std::int64_t>(v)) return "expected an integer";
      return range_error(static_cast<double>(std::get<std::int64_t>(v)));
    case ParamType::kDouble:
      if (std::holds_alternative<std::int64_t>(v))
        return range_error(static_cast<double>(std::get<std::int64_t>(v)));
      if (!std::holds_alternative<double>(v)) return "expected a number";
      return range_error(std::get<double>(v));
    case ParamType::kString:
      if (!std::holds_alternative<std::string>(v)) return "expected a string";
      return choice_error(std::get<std::string>(v));
    case ParamType::kStringList:
      if (!std::holds_alternative<std::vector<std::string>>(v)) return "expected a list of strings";
      for (const auto& s : std::get<std::vector<std::string>>(v)) {
        if (auto e = choice_error(s); !e.empty()) return e;
      }
      return {};
    case ParamType::kRealList:
      if (!std::holds_alternative<std::vector<double>>(v)) return "expected a list of numbers";
      for (double x : std::get<std::vector<double>>(v)) {
        if (auto e = range_error(x, true); !e.empty()) return e;
      }
      return {};
  }
  return "unknown parameter type";
}

std::string ParamSpec::summary() const {
  std::string s = to_string(type);
  if (type == ParamType::kInt || type == ParamType::kDouble || type == ParamType::kRealList) {
    if (min || max)
      s += fmt::format(" in [{}, {}]", format_bound(min, true), format_bound(max, false));
  }
  if (!choices.empty()) s += " of {" + join_names(choices) + "}";
  s += ", default " + format_value(default_value);
  return s;
}

const ParamValue& ParamSet::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw InvalidArgument("parameter '" + name + "' is not set");
  return it->second;
}

template <class T>
static const T& typed(const ParamSet& p, const std::string& name, const char* type) {
  const ParamValue& v = p.get(name);
  if (const T* t = std::get_if<T>(&v)) return *t;
  throw InvalidArgument("parameter '" + name + "' is not a " + type);
}

bool ParamSet::get_bool(const std::string& name) const {
  return typed<bool>(*this, name, "bool");
}
std::int64_t ParamSet::get_int(const std::string& name) const {
  return typed<std::int64_t>(*this, name, "int");
}
double ParamSet::get_double(const std::string& name) const {
  const ParamValue& v = get(name);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return typed<double>(*this, name, "double");
}
const std::string& ParamSet::get_string(const std::string& name) const {
  return typed<std::string>(*this, name, "string");
}
const std::vector<std::string>& ParamSet::get_list(const std::string& name) const {
  return typed<std::vector<std::string>>(*this, name, "string list");
}
const std::vector<double>& ParamSet::get_reals(const std::string& name) const {
  return typed<std::vector<double>>(*this, name, "list of numbers");
}

const ParamSpec* BackendInfo::find(const std::string& param) const {
  for (const auto& p : params)
    if (p.name == param) return &p;
  return nullptr;
}

std::vector<std::string> BackendInfo::param_names() const {
  std::vector<std::string> n;
  for (const auto& p : params) n.push_back(p.name);
  return n;
}

const BackendInfo* FamilyInfo::find(const std::string& name) const {
  for (const auto& b : backends)
    if (b.name == name) return &b;
  return nullptr;
}

std::vector<std::string> FamilyInfo::names() const {
  std::vector<std::string> n;
  for (const auto& b : backends) n.push_back(b.name);
  return n;
}

ParamSet resolve_params(const BackendInfo& backend, const ParamSet& given) {
  ParamSet out;
  for (const auto& [name, value] : given.values()) {
    const ParamSpec* spec = backend.find(name);
    if (!spec) {
      throw ConfigError({}, name,
                        fmt::format("unknown parameter of '{}'; valid: {}", backend.name,
                                    backend.params.empty() ? std::string("(none)")
                                                           : join_names(backend.param_names())));
    }
    if (auto e = spec->check(value); !e.empty()) throw ConfigError({}, name, e);
    // Store doubles as doubles even when written as integers, so hashes do not depend on "1" vs
    // "1.0".
    if (spec->type == ParamType::kDouble && std::holds_alternative<std::int64_t>(value)) {
      out.set(name, static_cast<double>(std::get<std::int64_t>(value)));
    } else {
      out.set(name, value);
    }
  }
  for (const auto& spec : backend.params) {
    if (!out.has(spec.name)) out.set(spec.name, spec.default_value);
  }
  return out;
}

}  // namespace omtscan
