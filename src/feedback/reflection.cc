#include "feedback/reflection.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "core/error.h"
#include "feedback/taxonomy.h"

namespace lagea::feedback {
namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

// The single field table: schema, validator and conversion all walk it.
enum class Type { task, outcome, primary_error, code_list, frame_list, text, probability };
struct Field {
  const char* name;
  Type type;
  const char* description;
};
constexpr Field kFields[] = {
    {"task", Type::task, "the task id, as given"},
    {"outcome", Type::outcome, "success or failure, as observed in the environment"},
    {"primary_error", Type::primary_error, "one taxonomy code and a one-sentence explanation"},
    {"secondary_factors", Type::code_list, "other error codes that contributed (may be empty)"},
    {"key_frame_indices", Type::frame_list, "1-3 episode steps where the decisive change happened"},
    {"suggested_fix", Type::text, "what the robot should do differently, or (n/a) on success"},
    {"confidence", Type::probability, "confidence in this diagnosis, in [0, 1]"},
    {"summary", Type::text, "one sentence summarising the episode"},
};
constexpr const char* kCode = "code";
constexpr const char* kExplanation = "explanation";

ojson text_schema(const SchemaLimits& limits) {
  return {{"type", "string"}, {"minLength", 1}, {"maxLength", limits.max_text_chars}};
}

ojson code_enum(const SchemaLimits& limits) {
  if (limits.observed_outcome.empty()) {
    std::vector<std::string> all;
    for (const auto& c : error_codes()) all.emplace_back(c.code);
    return all;
  }
  return code_names(limits.observed_outcome == "success");
}

ojson field_schema(const Field& f, const SchemaLimits& limits) {
  switch (f.type) {
    case Type::task:
      if (limits.task.empty()) return text_schema(limits);
      return {{"type", "string"}, {"enum", {limits.task}}};
    case Type::outcome:
      if (!limits.observed_outcome.empty()) {
        return {{"type", "string"}, {"enum", {limits.observed_outcome}}};
      }
      return {{"type", "string"}, {"enum", {"success", "failure"}}};
    case Type::primary_error:
      return {{"type", "object"},
              {"additionalProperties", false},
              {"required", {kCode, kExplanation}},
              {"properties",
               {{kCode, {{"type", "string"}, {"enum", code_enum(limits)}}},
                {kExplanation, text_schema(limits)}}}};
    case Type::code_list:
      return {{"type", "array"},
              {"uniqueItems", true},
              {"items", {{"type", "string"}, {"enum", code_names(false)}}}};
    case Type::frame_list:
      return {
          {"type", "array"},
          {"minItems", limits.min_key_frames},
          {"maxItems", limits.max_key_frames},
          {"items", {{"type", "integer"}, {"minimum", 0}, {"maximum", limits.episode_length - 1}}}};
    case Type::text:
      return text_schema(limits);
    case Type::probability:
      return {{"type", "number"}, {"minimum", 0}, {"maximum", 1}};
  }
  return {};
}

// Collects violations for one reflection object.
class Checker {
 public:
  explicit Checker(const SchemaLimits& limits) : limits_(limits) {}

  void object(const json& j) {
    for (const auto& item : j.items()) {
      const std::string& key = item.key();
      bool known = std::any_of(std::begin(kFields), std::end(kFields),
                               [&](const Field& f) { return key == f.name; });
      if (!known) add(ViolationKind::unexpected_field, "/" + key, "is not a schema field");
    }
    for (const auto& f : kFields) {
      std::string path = std::string("/") + f.name;
      if (!j.contains(f.name)) {
        add(ViolationKind::missing_field, path, fmt::format("is missing ({})", f.description));
        continue;
      }
      field(f.type, j.at(f.name), path);
    }
    cross_check(j);
  }

  std::vector<Violation> take() { return std::move(violations_); }

 private:
  void add(ViolationKind kind, std::string path, std::string message) {
    violations_.push_back({kind, std::move(path), std::move(message)});
  }

  bool text(const json& v, const std::string& path) {
    if (!v.is_string()) {
      add(ViolationKind::wrong_type, path, fmt::format("is {} (expected a string)", v.type_name()));
      return false;
    }
    const auto& s = v.get_ref<const std::string&>();
    if (s.find_first_not_of(" \t\r\n") == std::string::npos) {
      add(ViolationKind::empty_text, path, "is empty (expected text)");
      return false;
    }
    if (static_cast<int>(s.size()) > limits_.max_text_chars) {
      add(ViolationKind::too_long, path,
          fmt::format("has {} characters (expected at most {})", s.size(), limits_.max_text_chars));
      return false;
    }
    return true;
  }

  void code(const json& v, const std::string& path) {
    if (!text(v, path)) return;
    const auto& s = v.get_ref<const std::string&>();
    if (find_code(s) == nullptr) {
      std::vector<std::string> all;
      for (const auto& c : error_codes()) all.emplace_back(c.code);
      add(ViolationKind::unknown_code, path,
          fmt::format("'{}' is not a taxonomy code (expected one of {})", s, fmt::join(all, "|")));
    }
  }

  void code_list(const json& v, const std::string& path) {
    if (!v.is_array()) {
      add(ViolationKind::wrong_type, path, fmt::format("is {} (expected an array)", v.type_name()));
      return;
    }
    std::set<std::string> seen;
    for (size_t i = 0; i < v.size(); ++i) {
      std::string item = fmt::format("{}/{}", path, i);
      code(v[i], item);
      if (!v[i].is_string()) continue;
      const auto& s = v[i].get_ref<const std::string&>();
      const ErrorCode* c = find_code(s);
      if (c != nullptr && c->success) {
        add(ViolationKind::code_outcome_mismatch, item,
            fmt::format("'{}' is a success code (secondary factors are error codes)", s));
      }
      if (!seen.insert(s).second) {
        add(ViolationKind::duplicate, item, fmt::format("'{}' is listed twice", s));
      }
    }
  }

  void frame_list(const json& v, const std::string& path) {
    if (!v.is_array()) {
      add(ViolationKind::wrong_type, path, fmt::format("is {} (expected an array)", v.type_name()));
      return;
    }
    int n = static_cast<int>(v.size());
    if (n < limits_.min_key_frames || n > limits_.max_key_frames) {
      add(ViolationKind::count, path,
          fmt::format("has {} entries (expected {}-{})", n, limits_.min_key_frames,
                      limits_.max_key_frames));
    }
    std::set<int64_t> seen;
    for (size_t i = 0; i < v.size(); ++i) {
      std::string item = fmt::format("{}/{}", path, i);
      if (!v[i].is_number_integer()) {
        add(ViolationKind::wrong_type, item,
            fmt::format("is {} {} (expected an integer step)", v[i].type_name(), v[i].dump()));
        continue;
      }
      // unsigned values above INT64_MAX read as negative here and are rejected the same way
      int64_t k =
          v[i].is_number_unsigned() && v[i].get<uint64_t>() > INT64_MAX ? -1 : v[i].get<int64_t>();
      if (k < 0 || k >= limits_.episode_length) {
        add(ViolationKind::out_of_range, item,
            fmt::format("step {} is outside the episode (expected 0..{})", v[i].dump(),
                        limits_.episode_length - 1));
      } else if (!seen.insert(k).second) {
        add(ViolationKind::duplicate, item, fmt::format("step {} is listed twice", k));
      }
    }
  }

  void probability(const json& v, const std::string& path) {
    if (!v.is_number()) {
      add(ViolationKind::wrong_type, path, fmt::format("is {} (expected a number)", v.type_name()));
      return;
    }
    double p = v.get<double>();
    if (!(p >= 0 && p <= 1)) {
      add(ViolationKind::out_of_range, path, fmt::format("{} is outside [0, 1]", v.dump()));
    }
  }

  void primary_error(const json& v, const std::string& path) {
    if (!v.is_object()) {
      add(ViolationKind::wrong_type, path,
          fmt::format("is {} (expected an object)", v.type_name()));
      return;
    }
    for (const auto& item : v.items()) {
      if (item.key() != kCode && item.key() != kExplanation) {
        add(ViolationKind::unexpected_field, path + "/" + item.key(),
            "is not a primary_error field");
      }
    }
    for (const char* sub : {kCode, kExplanation}) {
      std::string p = path + "/" + sub;
      if (!v.contains(sub)) {
        add(ViolationKind::missing_field, p, "is missing");
      } else if (std::string_view(sub) == kCode) {
        code(v.at(sub), p);
      } else {
        text(v.at(sub), p);
      }
    }
  }

  void field(Type type, const json& v, const std::string& path) {
    switch (type) {
      case Type::task:
        if (text(v, path) && !limits_.task.empty() && v.get<std::string>() != limits_.task) {
          add(ViolationKind::task_mismatch, path,
              fmt::format("'{}' is not the episode's task '{}'", v.get<std::string>(),
                          limits_.task));
        }
        return;
      case Type::outcome:
        outcome(v, path);
        return;
      case Type::primary_error:
        primary_error(v, path);
        return;
      case Type::code_list:
        code_list(v, path);
        return;
      case Type::frame_list:
        frame_list(v, path);
        return;
      case Type::text:
        text(v, path);
        return;
      case Type::probability:
        probability(v, path);
        return;
    }
  }

  void outcome(const json& v, const std::string& path) {
    if (!text(v, path)) return;
    const auto& s = v.get_ref<const std::string&>();
    if (s != "success" && s != "failure") {
      add(ViolationKind::unknown_code, path, fmt::format("'{}' is not success|failure", s));
    } else if (!limits_.observed_outcome.empty() && s != limits_.observed_outcome) {
      add(ViolationKind::outcome_mismatch, path,
          fmt::format("'{}' contradicts the observed outcome '{}'", s, limits_.observed_outcome));
    }
  }

  // The primary code must agree with the outcome: success codes only for successes.
  void cross_check(const json& j) {
    if (!j.contains("outcome") || !j.contains("primary_error")) return;
    const json& out = j["outcome"];
    const json& pe = j["primary_error"];
    if (!out.is_string() || !pe.is_object() || !pe.contains(kCode) || !pe[kCode].is_string()) {
      return;
    }
    const ErrorCode* c = find_code(pe[kCode].get<std::string>());
    std::string o = out.get<std::string>();
    if (c == nullptr || (o != "success" && o != "failure")) return;
    if (c->success != (o == "success")) {
      add(ViolationKind::code_outcome_mismatch, "/primary_error/code",
          fmt::format("'{}' is {} code but the outcome is '{}'", c->code,
                      c->success ? "a success" : "an error", o));
    }
  }

  const SchemaLimits& limits_;
  std::vector<Violation> violations_;
};

// Strips surrounding whitespace and one optional ``` or ```json fence.
std::string_view unfence(std::string_view s) {
  auto trim = [](std::string_view t) {
    size_t a = t.find_first_not_of(" \t\r\n");
    if (a == std::string_view::npos) return std::string_view();
    size_t b = t.find_last_not_of(" \t\r\n");
    return t.substr(a, b - a + 1);
  };
  s = trim(s);
  if (s.size() >= 6 && s.starts_with("```") && s.ends_with("```")) {
    s = s.substr(3, s.size() - 6);
    if (s.starts_with("json")) s.remove_prefix(4);
    s = trim(s);
  }
  return s;
}

// The parsed text, or a discarded value with `error` set.
nlohmann::json parse_json(std::string_view text, std::string& error) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    error = e.what();
    return nlohmann::json(nlohmann::json::value_t::discarded);
  }
}

// The inside of the first ``` fenced block of a reply with prose around it (servers that do not
// enforce the schema answer "Here is the reflection: ```json {...} ``` Hope this helps").
std::optional<std::string_view> fenced_block(std::string_view s) {
  size_t open = s.find("```");
  if (open == std::string_view::npos) return std::nullopt;
  size_t close = s.find("```", open + 3);
  if (close == std::string_view::npos) return std::nullopt;
  return unfence(s.substr(open, close + 3 - open));
}

}  // namespace

const char* to_string(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::not_json:
      return "not_json";
    case ViolationKind::not_object:
      return "not_object";
    case ViolationKind::missing_field:
      return "missing_field";
    case ViolationKind::unexpected_field:
      return "unexpected_field";
    case ViolationKind::wrong_type:
      return "wrong_type";
    case ViolationKind::empty_text:
      return "empty_text";
    case ViolationKind::too_long:
      return "too_long";
    case ViolationKind::unknown_code:
      return "unknown_code";
    case ViolationKind::code_outcome_mismatch:
      return "code_outcome_mismatch";
    case ViolationKind::duplicate:
      return "duplicate";
    case ViolationKind::count:
      return "count";
    case ViolationKind::out_of_range:
      return "out_of_range";
    case ViolationKind::task_mismatch:
      return "task_mismatch";
    case ViolationKind::outcome_mismatch:
      return "outcome_mismatch";
  }
  return "?";
}

std::string Violation::to_string() const {
  return fmt::format("{}: {}", path.empty() ? "/" : path, message);
}

std::vector<Violation> validate(const nlohmann::json& json, const SchemaLimits& limits) {
  if (!json.is_object()) {
    return {{ViolationKind::not_object, "",
             fmt::format("reply is {} (expected a JSON object)", json.type_name())}};
  }
  Checker checker(limits);
  checker.object(json);
  return checker.take();
}

ParseResult parse_reflection(std::string_view text, const SchemaLimits& limits,
                             bool repair_outcome) {
  ParseResult result;
  std::string error;
  nlohmann::json j = parse_json(unfence(text), error);
  if (j.is_discarded()) {
    auto block = fenced_block(text);
    if (block) j = parse_json(*block, error);
    if (j.is_discarded()) {
      result.violations.push_back(
          {ViolationKind::not_json, "", fmt::format("reply is not JSON ({})", error)});
      return result;
    }
    result.repaired = true;  // the prose around the block was dropped
  }
  if (repair_outcome && !limits.observed_outcome.empty() && j.is_object() &&
      j.contains("outcome") && j["outcome"].is_string()) {
    const std::string said = j["outcome"].get<std::string>();
    if ((said == "success" || said == "failure") && said != limits.observed_outcome) {
      j["outcome"] = limits.observed_outcome;
      result.repaired = true;
    }
  }
  result.violations = validate(j, limits);
  if (result.violations.empty()) result.reflection = reflection_from_json(j);
  return result;
}

nlohmann::ordered_json reflection_schema(const SchemaLimits& limits) {
  ojson properties = ojson::object();
  ojson required = ojson::array();
  for (const auto& f : kFields) {
    ojson s = field_schema(f, limits);
    s["description"] = f.description;
    properties[f.name] = std::move(s);
    required.push_back(f.name);
  }
  return {{"type", "object"},
          {"additionalProperties", false},
          {"required", std::move(required)},
          {"properties", std::move(properties)}};
}

nlohmann::ordered_json to_json(const Reflection& r) {
  return {{"task", r.task},
          {"outcome", r.outcome},
          {"primary_error",
           {{kCode, r.primary_error.code}, {kExplanation, r.primary_error.explanation}}},
          {"secondary_factors", r.secondary_factors},
          {"key_frame_indices", r.key_frame_indices},
          {"suggested_fix", r.suggested_fix},
          {"confidence", r.confidence},
          {"summary", r.summary}};
}

nlohmann::ordered_json to_json(const Provenance& p) {
  return {{"source", p.source},       {"model", p.model},
          {"mode", p.mode},           {"attempts", p.attempts},
          {"latency_s", p.latency_s}, {"validation_errors", p.validation_errors},
          {"repaired", p.repaired}};
}

Reflection reflection_from_json(const nlohmann::json& j) {
  LAGEA_CHECK(j.is_object() && j.contains("primary_error"));
  Reflection r;
  r.task = j.at("task").get<std::string>();
  r.outcome = j.at("outcome").get<std::string>();
  r.primary_error.code = j.at("primary_error").at(kCode).get<std::string>();
  r.primary_error.explanation = j.at("primary_error").at(kExplanation).get<std::string>();
  r.secondary_factors = j.at("secondary_factors").get<std::vector<std::string>>();
  r.key_frame_indices = j.at("key_frame_indices").get<std::vector<int>>();
  r.suggested_fix = j.at("suggested_fix").get<std::string>();
  r.confidence = j.at("confidence").get<double>();
  r.summary = j.at("summary").get<std::string>();
  return r;
}

}  // namespace lagea::feedback
