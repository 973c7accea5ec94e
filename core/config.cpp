#include "core/config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/file_text.hpp"
#include "core/rng.hpp"
#include "core/yaml_documents.hpp"

namespace omtscan {
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Schema

ConfigSchema& ConfigSchema::add_section(std::string name, std::string description,
                                        std::vector<ParamSpec> params) {
  if (find(name)) throw InvalidArgument("config schema: section '" + name + "' declared twice");
  SectionSchema s;
  s.name = std::move(name);
  s.description = std::move(description);
  s.params = std::move(params);
  sections_.push_back(std::move(s));
  return *this;
}

ConfigSchema& ConfigSchema::add_family(std::string name, std::string description, FamilyInfo family,
                                       std::string default_backend) {
  if (find(name)) throw InvalidArgument("config schema: section '" + name + "' declared twice");
  if (!default_backend.empty() && !family.find(default_backend)) {
    throw InvalidArgument("config schema: default back-end '" + default_backend + "' of '" + name +
                          "' is not registered");
  }
  SectionSchema s;
  s.name = std::move(name);
  s.description = std::move(description);
  s.is_family = true;
  s.family = std::move(family);
  s.default_backend = std::move(default_backend);
  sections_.push_back(std::move(s));
  return *this;
}

ConfigSchema& ConfigSchema::add_constraint(std::vector<std::string> keys,
                                           std::function<std::string(const ResolvedConfig&)> check,
                                           bool runnable_only) {
  constraints_.push_back({std::move(keys), std::move(check), runnable_only});
  return *this;
}

const SectionSchema* ConfigSchema::find(const std::string& name) const {
  for (const auto& s : sections_)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> ConfigSchema::section_names() const {
  std::vector<std::string> n;
  for (const auto& s : sections_) n.push_back(s.name);
  return n;
}

// ---------------------------------------------------------------------------------------------
// Resolved config

const ResolvedSection& ResolvedConfig::section(const std::string& name) const {
  auto it = sections_.find(name);
  if (it == sections_.end()) throw InvalidArgument("config has no section '" + name + "'");
  return it->second;
}

namespace {

void emit_value(YAML::Emitter& out, const ParamValue& v) {
  if (const auto* b = std::get_if<bool>(&v)) {
    out << *b;
  } else if (const auto* i = std::get_if<std::int64_t>(&v)) {
    out << *i;
  } else if (const auto* l = std::get_if<std::vector<std::string>>(&v)) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& s : *l) out << s;
    out << YAML::EndSeq;
  } else if (const auto* d = std::get_if<std::vector<double>>(&v)) {
    out << YAML::Flow << YAML::BeginSeq;
    for (double x : *d) out << format_value(x);
    out << YAML::EndSeq;
  } else if (std::holds_alternative<double>(v)) {
    out << format_value(v);
  } else {
    // Quote strings so that "true" or "1" stays a string when read back.
    out << YAML::DoubleQuoted << std::get<std::string>(v);
  }
}

}  // namespace

std::string ResolvedConfig::to_yaml() const {
  YAML::Emitter out;
  out << YAML::BeginMap;
  std::map<std::string, const ResolvedSection*> all;  // sorted; null: a family switched off
  for (const auto& [name, sec] : sections_) all[name] = &sec;
  for (const auto& name : off_) all.emplace(name, nullptr);
  for (const auto& [name, ptr] : all) {
    out << YAML::Key << name << YAML::Value << YAML::BeginMap;
    if (!ptr) {
      out << YAML::Key << "backend" << YAML::Value << YAML::Null << YAML::EndMap;
      continue;
    }
    const ResolvedSection& sec = *ptr;
    if (!sec.backend.empty()) out << YAML::Key << "backend" << YAML::Value << sec.backend;
    for (const auto& [key, value] : sec.params.values()) {
      out << YAML::Key << key << YAML::Value;
      emit_value(out, value);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string ResolvedConfig::hash() const {
  return fmt::format("{:016x}", fnv1a64(to_yaml()));
}

// ---------------------------------------------------------------------------------------------
// Loading: files become raw layers (nodes with locations), layers merge, the result is checked.

namespace {

struct RawValue {
  YAML::Node node;
  SourceLocation key_loc;
  SourceLocation value_loc;
};

struct RawSection {
  std::optional<RawValue> backend;
  std::map<std::string, RawValue> keys;
  SourceLocation loc;
};

using RawConfig = std::map<std::string, RawSection>;

SourceLocation loc_of(const std::string& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

std::string describe(const YAML::Node& n);

// Keys must be plain names; YAML allows complex keys ("? [a, b]"), configs do not.
std::string key_name(const YAML::Node& key, const std::string& file) {
  if (!key.IsScalar())
    throw ConfigError(loc_of(file, key), "", "a key must be a name, got " + describe(key));
  return key.Scalar();
}

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

// Deeper than any config needs; a deeper document is a mistake or an attack on the parser.
constexpr int kMaxDepth = 32;

int depth_of(const YAML::Node& n, int limit) {
  if (limit <= 0 || !(n.IsMap() || n.IsSequence())) return 0;
  int deepest = 0;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const YAML::Node child = n.IsMap() ? it->second : *it;
    deepest = std::max(deepest, depth_of(child, limit - 1));
    if (n.IsMap()) deepest = std::max(deepest, depth_of(it->first, limit - 1));
  }
  return deepest + 1;
}

// One document, not too deep: a second document would be silently ignored otherwise.
YAML::Node load_document(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({name, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
  if (const auto second = second_yaml_document(text)) {
    throw InputError({name, second->line, second->column},
                     "holds more than one YAML document ('---'); a config is one document");
  }
  if (depth_of(root, kMaxDepth + 1) > kMaxDepth)
    throw InputError({name}, fmt::format("YAML nested deeper than {} levels", kMaxDepth));
  return root;
}

void merge_into(RawConfig& base, RawConfig overlay) {
  for (auto& [name, sec] : overlay) {
    auto it = base.find(name);
    if (it == base.end()) {
      base.emplace(name, std::move(sec));
      continue;
    }
    RawSection& b = it->second;
    auto name_of = [](const RawValue& v) {
      return v.node.IsScalar() ? v.node.Scalar() : std::string("~");
    };
    const bool backend_changes =
        sec.backend && b.backend && name_of(*sec.backend) != name_of(*b.backend);
    if (backend_changes) {
      b = std::move(sec);  // another back-end: the base's parameters no longer apply
      continue;
    }
    if (sec.backend) b.backend = std::move(sec.backend);
    for (auto& [k, v] : sec.keys) b.keys[k] = std::move(v);
  }
}

RawConfig parse_layer(const YAML::Node& root, const std::string& name, const fs::path& dir,
                      const ConfigLoadOptions& options, std::vector<fs::path>& stack,
                      std::vector<std::string>& sources);

RawConfig load_file_layer(const fs::path& file, const ConfigLoadOptions& options,
                          std::vector<fs::path>& stack, std::vector<std::string>& sources,
                          const SourceLocation& included_from) {
  std::error_code ec;
  fs::path canon = fs::weakly_canonical(file, ec);
  if (ec) canon = file;
  for (const auto& s : stack) {
    if (s == canon) throw ConfigError(included_from, "base", "circular base: " + file.string());
  }
  std::string text;
  try {
    text = read_file_text(file, "config file");
  } catch (const InputError& e) {
    if (included_from.file.empty()) throw;
    throw ConfigError(included_from, "base", e.what());
  }
  const YAML::Node root = load_document(text, file.string());
  stack.push_back(canon);
  RawConfig raw = parse_layer(root, file.string(), file.parent_path(), options, stack, sources);
  stack.pop_back();
  return raw;
}

fs::path find_base(const std::string& base, const fs::path& dir, const ConfigLoadOptions& options,
                   const SourceLocation& where) {
  std::vector<fs::path> tried;
  fs::path p(base);
  if (p.is_absolute()) {
    tried.push_back(p);
  } else {
    tried.push_back(dir / p);
    for (const auto& s : options.search_paths) tried.push_back(s / p);
  }
  for (const auto& t : tried) {
    std::error_code ec;  // a name the OS refuses (too long, say) is simply not found
    if (fs::is_regular_file(t, ec)) return t;
  }
  std::string list;
  for (const auto& t : tried) list += (list.empty() ? "" : ", ") + t.string();
  throw ConfigError(where, "base",
                    "base config '" + base + "' not found (looked for " + list + ")");
}

RawConfig parse_layer(const YAML::Node& root, const std::string& name, const fs::path& dir,
                      const ConfigLoadOptions& options, std::vector<fs::path>& stack,
                      std::vector<std::string>& sources) {
  RawConfig raw;
  if (!root.IsDefined() || root.IsNull()) {
    sources.push_back(name);
    return raw;
  }
  if (!root.IsMap()) {
    throw ConfigError(loc_of(name, root), "",
                      "a config must be a mapping of sections, got " + describe(root));
  }
  // The base comes first so that this file's keys override it.
  if (const YAML::Node base = root["base"]; base) {
    if (!base.IsScalar())
      throw ConfigError(loc_of(name, base), "base", "expected a file name, got " + describe(base));
    const SourceLocation where = loc_of(name, base);
    const fs::path file = find_base(base.Scalar(), dir, options, where);
    raw = load_file_layer(file, options, stack, sources, where);
  }
  sources.push_back(name);
  RawConfig mine;
  std::set<std::string> seen_sections;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = key_name(it->first, name);
    const SourceLocation key_loc = loc_of(name, it->first);
    // YAML leaves duplicate keys to the reader; which one wins would be an accident here.
    if (!seen_sections.insert(key).second)
      throw ConfigError(key_loc, key, "appears twice in this file");
    if (key == "base") continue;
    if (key == "description") {
      if (!it->second.IsScalar()) throw ConfigError(loc_of(name, it->second), key, "expected text");
      continue;
    }
    if (!it->second.IsMap()) {
      throw ConfigError(loc_of(name, it->second), key,
                        "a section must be a mapping of keys, got " + describe(it->second));
    }
    RawSection sec;
    sec.loc = key_loc;
    for (auto kv = it->second.begin(); kv != it->second.end(); ++kv) {
      const std::string k = key_name(kv->first, name);
      if (k == "backend" ? sec.backend.has_value() : sec.keys.count(k) != 0) {
        throw ConfigError(loc_of(name, kv->first), key + "." + k, "appears twice in this section");
      }
      RawValue v{kv->second, loc_of(name, kv->first), loc_of(name, kv->second)};
      if (v.value_loc.line == 0) v.value_loc = v.key_loc;
      if (k == "backend")
        sec.backend = std::move(v);
      else
        sec.keys[k] = std::move(v);
    }
    mine[key] = std::move(sec);
  }
  merge_into(raw, std::move(mine));
  return raw;
}

RawConfig parse_overrides(const std::vector<std::string>& overrides) {
  RawConfig raw;
  for (const auto& o : overrides) {
    const SourceLocation where{"<command line: " + o + ">"};
    const auto eq = o.find('=');
    const auto dot = o.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 ||
        dot + 1 == eq) {
      throw ConfigError(where, o, "an override must read section.key=value");
    }
    const std::string section = o.substr(0, dot);
    const std::string key = o.substr(dot + 1, eq - dot - 1);
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ConfigError(where, section + "." + key, "bad value: " + e.msg);
    }
    RawSection& sec = raw[section];
    sec.loc = where;
    RawValue v{value, where, where};
    if (key == "backend") {
      // An override of the back-end replaces the whole section, like a file would.
      if (sec.backend && (!value.IsScalar() || !sec.backend->node.IsScalar() ||
                          sec.backend->node.Scalar() != value.Scalar())) {
        sec.keys.clear();
      }
      sec.backend = v;
    } else {
      sec.keys[key] = v;
    }
  }
  return raw;
}

bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t extra = 0;
    if (c < 0x80)
      extra = 0;
    else if (c >= 0xC2 && c <= 0xDF)
      extra = 1;
    else if (c >= 0xE0 && c <= 0xEF)
      extra = 2;
    else if (c >= 0xF0 && c <= 0xF4)
      extra = 3;
    else
      return false;
    if (i + extra >= s.size() && extra > 0) return false;
    for (std::size_t k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    }
    i += extra + 1;
  }
  return true;
}

// Text values must be UTF-8 so that the canonical YAML (and its hash) reads back identically.
const std::string& checked_text(const YAML::Node& n, const RawValue& raw, const std::string& key) {
  if (!valid_utf8(n.Scalar())) throw ConfigError(raw.value_loc, key, "text is not valid UTF-8");
  return n.Scalar();
}

template <class T>
std::optional<T> parse_number(const std::string& s) {
  T v{};
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e) return std::nullopt;
  return v;
}

ParamValue convert(const RawValue& raw, const ParamSpec& spec, const std::string& key) {
  const YAML::Node& n = raw.node;
  auto bad = [&](const std::string& what) {
    return ConfigError(raw.value_loc, key, what + ", got " + describe(n));
  };
  switch (spec.type) {
    case ParamType::kBool: {
      if (!n.IsScalar()) throw bad("expected a bool (true or false)");
      const std::string& s = n.Scalar();
      if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
      if (s == "false" || s == "False" || s == "no" || s == "off") return false;
      throw bad("expected a bool (true or false)");
    }
    case ParamType::kInt: {
      if (!n.IsScalar()) throw bad("expected an integer");
      if (auto v = parse_number<std::int64_t>(n.Scalar())) return *v;
      throw bad("expected an integer");
    }
    case ParamType::kDouble: {
      if (!n.IsScalar()) throw bad("expected a number");
      const std::string& s = n.Scalar();
      if (s == ".inf" || s == "inf") return std::numeric_limits<double>::infinity();
      if (auto v = parse_number<double>(s)) return *v;
      throw bad("expected a number");
    }
    case ParamType::kString: {
      if (!n.IsScalar()) throw bad("expected a string");
      return checked_text(n, raw, key);
    }
    case ParamType::kStringList: {
      std::vector<std::string> out;
      if (n.IsScalar()) {
        out.push_back(checked_text(n, raw, key));
      } else if (n.IsSequence()) {
        for (const auto& e : n) {
          if (!e.IsScalar())
            throw ConfigError(loc_of(raw.value_loc.file, e), key, "expected a list of names");
          out.push_back(checked_text(e, raw, key));
        }
      } else if (!n.IsNull()) {
        throw bad("expected a list of names");
      }
      return out;
    }
    case ParamType::kRealList: {
      std::vector<double> out;
      const auto number = [&](const YAML::Node& e) {
        if (e.IsScalar()) {
          if (auto v = parse_number<double>(e.Scalar())) return *v;
        }
        throw ConfigError(loc_of(raw.value_loc.file, e), key,
                          "expected a list of numbers, got " + describe(e));
      };
      if (n.IsScalar()) {
        out.push_back(number(n));
      } else if (n.IsSequence()) {
        for (const auto& e : n) out.push_back(number(e));
      } else if (!n.IsNull()) {
        throw bad("expected a list of numbers");
      }
      return out;
    }
  }
  throw bad("unsupported parameter type");
}

ParamSet convert_section(const RawSection& raw, const std::vector<ParamSpec>& specs,
                         const std::string& section, const std::string& owner) {
  ParamSet out;
  for (const auto& [k, v] : raw.keys) {
    const ParamSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == k) spec = &s;
    const std::string full = section + "." + k;
    if (!spec) {
      std::vector<std::string> names;
      for (const auto& s : specs) names.push_back(s.name);
      throw ConfigError(v.key_loc, full,
                        fmt::format("unknown key for {}; valid keys: {}", owner,
                                    names.empty() ? std::string("(none)") : join_names(names)));
    }
    ParamValue value = convert(v, *spec, full);
    if (spec->type == ParamType::kDouble && std::holds_alternative<std::int64_t>(value)) {
      value = static_cast<double>(std::get<std::int64_t>(value));
    }
    if (auto e = spec->check(value); !e.empty()) throw ConfigError(v.value_loc, full, e);
    out.set(k, std::move(value));
  }
  for (const auto& s : specs)
    if (!out.has(s.name)) out.set(s.name, s.default_value);
  return out;
}

// Where a broken rule is reported: the value given last among those it reads (a `--set` wins over
// the files), else the config file itself.
const RawValue* given(const RawConfig& raw, const std::string& full_key) {
  const auto dot = full_key.find('.');
  auto sec = raw.find(full_key.substr(0, dot));
  if (sec == raw.end() || dot == std::string::npos) return nullptr;
  const std::string key = full_key.substr(dot + 1);
  if (key == "backend") return sec->second.backend ? &*sec->second.backend : nullptr;
  auto it = sec->second.keys.find(key);
  return it == sec->second.keys.end() ? nullptr : &it->second;
}

void check_constraints(const RawConfig& raw, const ConfigSchema& schema, const ResolvedConfig& cfg,
                       bool defaults) {
  for (const auto& c : schema.constraints()) {
    if (defaults && c.runnable_only) continue;
    const std::string why = c.check(cfg);
    if (why.empty()) continue;
    const RawValue* at = nullptr;
    std::string key = c.keys.empty() ? std::string() : c.keys.front();
    for (const auto& k : c.keys) {
      const RawValue* v = given(raw, k);
      if (!v) continue;
      const bool command_line = v->value_loc.file.starts_with("<command line");
      if (!at || command_line || !at->value_loc.file.starts_with("<command line")) {
        at = v;
        key = k;
      }
    }
    SourceLocation where =
        at ? at->value_loc : SourceLocation{cfg.sources.empty() ? "" : cfg.sources.back()};
    throw ConfigError(where, key, why);
  }
}

ResolvedConfig resolve(const RawConfig& raw, const ConfigSchema& schema,
                       std::vector<std::string> sources, bool defaults = false) {
  ResolvedConfig cfg;
  cfg.sources = std::move(sources);
  for (const auto& [name, sec] : raw) {
    if (!schema.find(name)) {
      throw ConfigError(sec.loc, name,
                        "unknown section; valid: " + join_names(schema.section_names()));
    }
  }
  for (const auto& s : schema.sections()) {
    auto it = raw.find(s.name);
    const RawSection empty;
    const RawSection& sec = it == raw.end() ? empty : it->second;
    ResolvedSection out;
    if (s.is_family) {
      std::string backend = s.default_backend;
      if (sec.backend) {
        if (sec.backend->node.IsNull()) {
          backend.clear();  // `backend: null` switches an optional family off
        } else if (!sec.backend->node.IsScalar()) {
          throw ConfigError(sec.backend->value_loc, s.name + ".backend",
                            "expected a back-end name");
        } else {
          backend = sec.backend->node.Scalar();
        }
      }
      if (backend.empty()) {
        if (!sec.keys.empty()) {
          throw ConfigError(
              sec.keys.begin()->second.key_loc, s.name,
              "keys given but no back-end chosen; valid: " + join_names(s.family.names()));
        }
        if (!s.default_backend.empty()) cfg.switch_off(s.name);
        continue;  // optional family not used by this config
      }
      const BackendInfo* info = s.family.find(backend);
      if (!info) {
        const SourceLocation where = sec.backend ? sec.backend->value_loc : sec.loc;
        throw ConfigError(where, s.name + ".backend",
                          fmt::format("unknown {} '{}'; valid: {}", s.family.family, backend,
                                      join_names(s.family.names())));
      }
      out.backend = backend;
      out.params =
          convert_section(sec, info->params, s.name, s.family.family + " '" + backend + "'");
    } else {
      if (sec.backend)
        throw ConfigError(sec.backend->key_loc, s.name + ".backend",
                          "this section has no back-ends");
      out.params = convert_section(sec, s.params, s.name, "section '" + s.name + "'");
    }
    cfg.mutable_sections()[s.name] = std::move(out);
  }
  check_constraints(raw, schema, cfg, defaults);
  return cfg;
}

}  // namespace

ResolvedConfig load_config_text(const std::string& text, const std::string& name,
                                const ConfigSchema& schema, const ConfigLoadOptions& options,
                                const fs::path& dir) {
  const YAML::Node root = load_document(text, name);
  std::vector<fs::path> stack;
  std::vector<std::string> sources;
  RawConfig raw = parse_layer(root, name, dir, options, stack, sources);
  merge_into(raw, parse_overrides(options.overrides));
  return resolve(raw, schema, std::move(sources));
}

ResolvedConfig load_config(const fs::path& file, const ConfigSchema& schema,
                           const ConfigLoadOptions& options) {
  std::vector<fs::path> stack;
  std::vector<std::string> sources;
  RawConfig raw = load_file_layer(file, options, stack, sources, {});
  merge_into(raw, parse_overrides(options.overrides));
  return resolve(raw, schema, std::move(sources));
}

ResolvedConfig default_config(const ConfigSchema& schema, const ConfigLoadOptions& options) {
  RawConfig raw = parse_overrides(options.overrides);
  return resolve(raw, schema, {}, true);
}

}  // namespace omtscan
