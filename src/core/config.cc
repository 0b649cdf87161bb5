#include "core/config.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <type_traits>

#include "core/error.h"
#include "core/nearest.h"

namespace lagea {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string unquote(std::string_view s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) {
    return std::string(s.substr(1, s.size() - 2));
  }
  return std::string(s);
}

template <typename Int>
Int parse_int(const std::string& key, std::string_view text) {
  Int value{};
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) {
    fail("config key '{}': {} is out of range for an integer of this key", key, text);
  }
  if (ec != std::errc() || ptr != text.data() + text.size()) {
    fail("config key '{}': '{}' is not an integer", key, text);
  }
  return value;
}

double parse_double(const std::string& key, std::string_view text) {
  std::string s(text);
  char* end = nullptr;
  double value = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(value)) {
    fail("config key '{}': '{}' is not a finite number", key, text);
  }
  return value;
}

// A TOML basic string "...", escaped by the TOML library (quotes, backslashes, control
// characters); UTF-8 kept as it is.
std::string toml_string(const std::string& s) {
  std::ostringstream out;
  out << toml::toml_formatter{toml::value<std::string>(s),
                              toml::format_flags::allow_unicode_strings};
  return out.str();
}

std::string format_double(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

void ConfigFieldCollector::operator()(const char* key, bool& field, const char* doc) {
  std::string full = prefix_ + key;
  fields_.push_back({full,
                     "bool",
                     doc,
                     {},
                     {},
                     [&field, full](std::string_view v) {
                       std::string s = unquote(trim(v));
                       if (s == "true" || s == "1")
                         field = true;
                       else if (s == "false" || s == "0")
                         field = false;
                       else
                         fail("config key '{}': '{}' is not a boolean (true|false)", full, s);
                     },
                     [&field] { return std::string(field ? "true" : "false"); }});
}

template <typename Number>
void ConfigFieldCollector::number(const char* key, Number& field, const char* doc, Bounds bounds) {
  std::string full = prefix_ + key;
  constexpr bool integral = std::is_integral_v<Number>;
  fields_.push_back({full,
                     integral ? "int" : "float",
                     doc,
                     bounds,
                     {},
                     [&field, full, bounds](std::string_view v) {
                       // integers stay integers: a double would round those above 2^53
                       Number value{};
                       double checked = 0;
                       if constexpr (integral) {
                         value = parse_int<Number>(full, trim(v));
                         checked = static_cast<double>(value);
                       } else {
                         checked = parse_double(full, trim(v));
                         value = static_cast<Number>(checked);
                       }
                       if (!bounds.contains(checked)) {
                         fail("config key '{}': {} must be {}", full, trim(v), bounds.text());
                       }
                       field = value;
                     },
                     [&field] {
                       if constexpr (integral) {
                         return std::to_string(field);
                       } else {
                         return format_double(field);
                       }
                     }});
}

void ConfigFieldCollector::operator()(const char* key, int& field, const char* doc, Bounds b) {
  number(key, field, doc, b);
}
void ConfigFieldCollector::operator()(const char* key, int64_t& field, const char* doc, Bounds b) {
  number(key, field, doc, b);
}
void ConfigFieldCollector::operator()(const char* key, double& field, const char* doc, Bounds b) {
  number(key, field, doc, b);
}
void ConfigFieldCollector::operator()(const char* key, float& field, const char* doc, Bounds b) {
  number(key, field, doc, b);
}

void ConfigFieldCollector::operator()(const char* key, std::string& field, const char* doc) {
  std::string full = prefix_ + key;
  fields_.push_back({full,
                     "string",
                     doc,
                     {},
                     {},
                     [&field](std::string_view v) { field = unquote(trim(v)); },
                     [&field] { return toml_string(field); }});
}

void ConfigFieldCollector::choice(const char* key, std::string& field,
                                  std::initializer_list<const char*> choices, const char* doc) {
  choice(key, field, std::vector<std::string>(choices.begin(), choices.end()), doc);
}

void ConfigFieldCollector::choice(const char* key, std::string& field,
                                  std::vector<std::string> allowed, const char* doc) {
  std::string full = prefix_ + key;
  fields_.push_back({full,
                     "string",
                     doc,
                     {},
                     allowed,
                     [&field, full, allowed](std::string_view v) {
                       std::string s = unquote(trim(v));
                       for (const auto& a : allowed) {
                         if (a == s) {
                           field = s;
                           return;
                         }
                       }
                       fail("config key '{}': '{}' is not one of {}", full, s,
                            fmt::join(allowed, "|"));
                     },
                     [&field] { return toml_string(field); }});
}

void ConfigFieldCollector::renamed(const char* key, const char* new_key) {
  std::string full = prefix_ + key;
  fields_.push_back({full,
                     "renamed",
                     fmt::format("now {}", new_key),
                     {},
                     {},
                     [full, to = std::string(new_key)](std::string_view) {
                       fail("config key '{}' is now '{}'", full, to);
                     },
                     [] { return std::string(); }});
}

std::string Bounds::text() const {
  bool low = std::isfinite(min), high = std::isfinite(max);
  if (low && high) return fmt::format("in {}{}, {}]", min_open ? "(" : "[", min, max);
  if (low) return fmt::format("{} {}", min_open ? ">" : ">=", min);
  if (high) return fmt::format("<= {}", max);
  return "any";
}

void check_ranges(std::vector<ConfigField>& fields) {
  for (auto& f : fields) {
    if (f.type == "int" || f.type == "float") f.parse(f.format());  // re-setting checks the range
  }
}

void apply_override(std::vector<ConfigField>& fields, std::string_view assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string_view::npos) {
    fail("override '{}' is not of the form key=value", assignment);
  }
  std::string key(trim(assignment.substr(0, eq)));
  for (auto& f : fields) {
    if (f.key == key) {
      f.parse(assignment.substr(eq + 1));
      return;
    }
  }
  std::vector<std::string> keys;
  for (const auto& f : fields) keys.push_back(f.key);
  fail("unknown config key '{}'{} (see `lagea train --help-config` for the list)", key,
       did_you_mean(key, keys));
}

namespace {

void apply_table(std::vector<ConfigField>& fields, const toml::table& table,
                 const std::string& prefix, const std::string& source) {
  for (const auto& [k, node] : table) {
    std::string key = prefix + std::string(k.str());
    if (const auto* sub = node.as_table()) {
      apply_table(fields, *sub, key + ".", source);
      continue;
    }
    std::string value;
    if (auto s = node.value<std::string>(); s && node.is_string()) {
      value = "\"" + *s + "\"";  // quoted, so the override's trim and unquote keep it as it is
    } else if (node.is_boolean()) {
      value = *node.value<bool>() ? "true" : "false";
    } else if (node.is_integer()) {
      value = std::to_string(*node.value<int64_t>());
    } else if (node.is_floating_point()) {
      value = fmt::format("{}", *node.value<double>());
    } else {
      fail("{}: key '{}' has an unsupported value type (expected a scalar)", source, key);
    }
    try {
      apply_override(fields, key + "=" + value);
    } catch (const Error& e) {
      fail("{}: {}", source, e.what());
    }
  }
}

}  // namespace

void apply_toml_text(std::vector<ConfigField>& fields, std::string_view text,
                     const std::string& source_name) {
  toml::table table;
  try {
    table = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    fail("{}: TOML parse error at line {}: {}", source_name, e.source().begin.line,
         e.description());
  }
  apply_table(fields, table, "", source_name);
}

void apply_toml_file(std::vector<ConfigField>& fields, const std::string& path) {
  // an ifstream opens a directory and reads nothing: that would be an empty config, silently
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    fail("config file '{}' is a directory (expected a TOML file, e.g. a run's config.toml)", path);
  }
  std::ifstream in(path);
  if (!in) fail("cannot read config file '{}'", path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  apply_toml_text(fields, buffer.str(), path);
}

std::string to_toml(const std::vector<ConfigField>& fields) {
  // Group by section (everything before the last dot) preserving declaration order.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const ConfigField*>> sections;
  for (const auto& f : fields) {
    if (f.type == "renamed") continue;
    auto dot = f.key.rfind('.');
    std::string section = dot == std::string::npos ? "" : f.key.substr(0, dot);
    if (!sections.count(section)) order.push_back(section);
    sections[section].push_back(&f);
  }
  std::string out;
  for (const auto& section : order) {
    if (!section.empty()) out += fmt::format("\n[{}]\n", section);
    for (const auto* f : sections[section]) {
      auto dot = f->key.rfind('.');
      std::string leaf = dot == std::string::npos ? f->key : f->key.substr(dot + 1);
      out += fmt::format("{} = {}  # {}\n", leaf, f->format(), f->doc);
    }
  }
  return out;
}

std::string describe(const std::vector<ConfigField>& fields) {
  std::string out;
  for (const auto& f : fields) {
    if (f.type == "renamed") continue;
    std::string allowed = f.choices.empty() ? "" : fmt::format(" [{}]", fmt::join(f.choices, "|"));
    if (f.bounds.declared && f.bounds.text() != "any")
      allowed = fmt::format(" ({})", f.bounds.text());
    out += fmt::format("  {} = {}{}  # {}\n", f.key, f.format(), allowed, f.doc);
  }
  return out;
}

}  // namespace lagea
