// Typed configuration. Each component has one aggregate struct with in-class defaults; the struct
// lists its fields once in a `visit` member, which gives key=value overrides, TOML files, help
// text and the effective config written to a run directory from the same single declaration:
//
//   struct SacConfig {
//     double lr = 1e-4;  // Adam step size (reference code)
//     template <class V> void visit(V& v) { v("lr", lr, "Adam step size (reference code)"); }
//   };
//
// Supported field types: bool, int, int64_t, double, float, std::string. A numeric field names
// the range it accepts, v("lr", lr, "doc", above(0)), checked whenever the key is set (--set or
// TOML), so a bad value is refused at configure time naming the key. A string field may be
// restricted to a set of choices with v.choice(key, field, {"a", "b"}, doc) or a registry's
// names, v.choice(key, field, names(), doc). A nested component
// is v.section("sac", sac) and its keys read "sac.lr".
#pragma once

#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "core/bounds.h"

namespace lagea {

struct ConfigField {
  std::string key;                              // dotted path, e.g. "sac.lr"
  std::string type;                             // "bool", "int", "float", "string"
  std::string doc;                              // one-line reason for the default
  Bounds bounds;                                // numeric fields only
  std::vector<std::string> choices;             // empty: any value of the type
  std::function<void(std::string_view)> parse;  // throws lagea::Error naming key and value
  std::function<std::string()> format;          // current value as TOML literal
};

class ConfigFieldCollector {
 public:
  explicit ConfigFieldCollector(std::string prefix = "") : prefix_(std::move(prefix)) {}

  void operator()(const char* key, bool& field, const char* doc);
  void operator()(const char* key, int& field, const char* doc, Bounds bounds = {});
  void operator()(const char* key, int64_t& field, const char* doc, Bounds bounds = {});
  void operator()(const char* key, double& field, const char* doc, Bounds bounds = {});
  void operator()(const char* key, float& field, const char* doc, Bounds bounds = {});
  void operator()(const char* key, std::string& field, const char* doc);
  void choice(const char* key, std::string& field, std::initializer_list<const char*> choices,
              const char* doc);
  // Choices from a registry (e.g. the method table's names).
  void choice(const char* key, std::string& field, std::vector<std::string> choices,
              const char* doc);
  // A key of an earlier version that is now `new_key` (a full dotted path): setting it, by
  // --set or in a TOML file, fails naming the new key. Not written to TOML or help.
  void renamed(const char* key, const char* new_key);
  template <typename Section>
  void section(const char* key, Section& section) {
    ConfigFieldCollector inner(prefix_ + key + ".");
    section.visit(inner);
    for (auto& f : inner.fields_) fields_.push_back(std::move(f));
  }

  std::vector<ConfigField>& fields() { return fields_; }

 private:
  template <typename Number>
  void number(const char* key, Number& field, const char* doc, Bounds bounds);

  std::string prefix_;
  std::vector<ConfigField> fields_;
};

template <typename Config>
std::vector<ConfigField> config_fields(Config& config) {
  ConfigFieldCollector collector;
  config.visit(collector);
  return std::move(collector.fields());
}

// Applies "key=value"; unknown keys and unparsable values throw lagea::Error.
void apply_override(std::vector<ConfigField>& fields, std::string_view assignment);
// Throws lagea::Error naming the first numeric key whose current value is outside its bounds
// (values set in code skip the check that --set and TOML get).
void check_ranges(std::vector<ConfigField>& fields);
// Applies every value of a TOML file (tables map to dotted sections).
void apply_toml_file(std::vector<ConfigField>& fields, const std::string& path);
void apply_toml_text(std::vector<ConfigField>& fields, std::string_view text,
                     const std::string& source_name);
// The effective configuration as a TOML document (sections as tables), with docs as comments.
std::string to_toml(const std::vector<ConfigField>& fields);
// One line per key: "key = default  # doc", for --help and docs.
std::string describe(const std::vector<ConfigField>& fields);

// Applies every "key=value" or none: on an error `config` is left as it was.
template <typename Config>
void apply_overrides(Config& config, const std::vector<std::string>& assignments) {
  Config changed = config;
  auto fields = config_fields(changed);
  for (const auto& a : assignments) apply_override(fields, a);
  config = std::move(changed);
}

}  // namespace lagea
