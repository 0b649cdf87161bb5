#include "core/config.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"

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

void ConfigFieldCollector::operator()(const char* key, int& field, const char* doc) {
  std::string full = prefix_ + key;
  fields_.push_back({full,
                     "int",
                     doc,
                     {},
                     [&field, full](std::string_view v) { field = parse_int<int>(full, trim(v)); },
                     [&field] { return std::to_string(field); }});
}

void ConfigFieldCollector::operator()(const char* key, int64_t& field, const char* doc) {
  std::string full = prefix_ + key;
  fields_.push_back(
      {full,
       "int",
       doc,
       {},
       [&field, full](std::string_view v) { field = parse_int<int64_t>(full, trim(v)); },
       [&field] { return std::to_string(field); }});
}

void ConfigFieldCollector::operator()(const char* key, double& field, const char* doc) {
  std::string full = prefix_ + key;
  fields_.push_back({full,
                     "float",
                     doc,
                     {},
                     [&field, full](std::string_view v) { field = parse_double(full, trim(v)); },
                     [&field] { return format_double(field); }});
}

void ConfigFieldCollector::operator()(const char* key, float& field, const char* doc) {
  std::string full = prefix_ + key;
  fields_.push_back({full,
                     "float",
                     doc,
                     {},
                     [&field, full](std::string_view v) {
                       field = static_cast<float>(parse_double(full, trim(v)));
                     },
                     [&field] { return format_double(field); }});
}

void ConfigFieldCollector::operator()(const char* key, std::string& field, const char* doc) {
  std::string full = prefix_ + key;
  fields_.push_back({full,
                     "string",
                     doc,
                     {},
                     [&field](std::string_view v) { field = unquote(trim(v)); },
                     [&field] { return fmt::format("\"{}\"", field); }});
}

void ConfigFieldCollector::choice(const char* key, std::string& field,
                                  std::initializer_list<const char*> choices, const char* doc) {
  choice(key, field, std::vector<std::string>(choices.begin(), choices.end()), doc);
}

void ConfigFieldCollector::choice(const char* key, std::string& field,
                                  std::vector<std::string> allowed, const char* doc) {
  std::string full = prefix_ + key;
  fields_.push_back({full, "string", doc, allowed,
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
                     [&field] { return fmt::format("\"{}\"", field); }});
}

void ConfigFieldCollector::renamed(const char* key, const char* new_key) {
  std::string full = prefix_ + key;
  fields_.push_back({full,
                     "renamed",
                     fmt::format("now {}", new_key),
                     {},
                     [full, to = std::string(new_key)](std::string_view) {
                       fail("config key '{}' is now '{}'", full, to);
                     },
                     [] { return std::string(); }});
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
  fail("unknown config key '{}' (see `lagea train --help-config` for the list)", key);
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
      value = *s;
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
    std::string choices = f.choices.empty() ? "" : fmt::format(" [{}]", fmt::join(f.choices, "|"));
    out += fmt::format("  {} = {}{}  # {}\n", f.key, f.format(), choices, f.doc);
  }
  return out;
}

}  // namespace lagea
