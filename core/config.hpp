// Run configuration: YAML files (with `base:` inheritance and command-line overrides) checked
// against a schema of sections. A section is either fixed (declared parameters) or a family
// section whose `backend:` picks a registered back-end and whose other keys are that back-end's
// declared parameters. Every error names the file, line, column and key.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/param.hpp"

namespace omtscan {

struct SectionSchema {
  std::string name;
  std::string description;
  bool is_family = false;
  FamilyInfo family;            // for family sections: the back-ends and their parameters
  std::string default_backend;  // family section absent -> this back-end; empty -> section optional
  std::vector<ParamSpec> params;  // for fixed sections
};

class ResolvedConfig;

/// A rule between parameters that their ranges cannot say (min < max, one back-end or another),
/// checked once every value is resolved, so that every program refuses the same configs at load
/// time. `keys` ("section.key") are the values it reads; an error points at the one given last (a
/// `--set` before a file), or at the config file when none was given.
struct ConfigConstraint {
  std::vector<std::string> keys;
  std::function<std::string(const ResolvedConfig&)> check;  // "" = holds, else what is wrong
  // A rule of a runnable config (back-ends chosen) that default_config(), the schema's defaults
  // and not a run, need not meet.
  bool runnable_only = false;
};

class ConfigSchema {
 public:
  ConfigSchema& add_section(std::string name, std::string description,
                            std::vector<ParamSpec> params);
  ConfigSchema& add_family(std::string name, std::string description, FamilyInfo family,
                           std::string default_backend);
  ConfigSchema& add_constraint(std::vector<std::string> keys,
                               std::function<std::string(const ResolvedConfig&)> check,
                               bool runnable_only = false);
  const SectionSchema* find(const std::string& name) const;
  std::vector<std::string> section_names() const;
  const std::vector<SectionSchema>& sections() const { return sections_; }
  const std::vector<ConfigConstraint>& constraints() const { return constraints_; }

 private:
  std::vector<SectionSchema> sections_;
  std::vector<ConfigConstraint> constraints_;
};

struct ResolvedSection {
  std::string backend;  // empty for fixed sections
  ParamSet params;      // every declared parameter, defaults filled in
  bool operator==(const ResolvedSection&) const = default;
};

/// A fully resolved configuration: every section of the schema that applies, every parameter.
class ResolvedConfig {
 public:
  bool has(const std::string& section) const { return sections_.count(section) != 0; }
  /// Throws InvalidArgument for a missing section.
  const ResolvedSection& section(const std::string& name) const;
  const ParamSet& params(const std::string& section) const { return this->section(section).params; }
  const std::map<std::string, ResolvedSection>& sections() const { return sections_; }
  std::map<std::string, ResolvedSection>& mutable_sections() { return sections_; }
  /// Families with a default back-end that this config switched off (`backend: null`); written
  /// back as `backend: null` so that the canonical YAML loads to the same config.
  const std::set<std::string>& switched_off() const { return off_; }
  void switch_off(const std::string& family) { off_.insert(family); }

  /// Canonical YAML: sections and keys sorted, doubles in shortest round-trip form.
  std::string to_yaml() const;
  /// 16 hex digits of FNV-1a over to_yaml(): independent of key order in the source files.
  std::string hash() const;

  /// Files that contributed, base first.
  std::vector<std::string> sources;
  bool operator==(const ResolvedConfig& o) const {
    return sections_ == o.sections_ && off_ == o.off_;
  }

 private:
  std::map<std::string, ResolvedSection> sections_;
  std::set<std::string> off_;
};

struct ConfigLoadOptions {
  /// Folders searched for a `base:` that is not found next to the including file.
  std::vector<std::filesystem::path> search_paths;
  /// "section.key=value" overrides applied after all files (value parsed as YAML).
  std::vector<std::string> overrides;
};

/// Loads and validates a config file. Throws ConfigError / InputError with file:line:column.
ResolvedConfig load_config(const std::filesystem::path& file, const ConfigSchema& schema,
                           const ConfigLoadOptions& options = {});
/// Same from text; `name` stands for the file in messages, `dir` resolves relative `base:`.
ResolvedConfig load_config_text(const std::string& text, const std::string& name,
                                const ConfigSchema& schema, const ConfigLoadOptions& options = {},
                                const std::filesystem::path& dir = {});
/// Only defaults (and overrides); the constraints marked runnable_only are not checked.
ResolvedConfig default_config(const ConfigSchema& schema, const ConfigLoadOptions& options = {});

}  // namespace omtscan
