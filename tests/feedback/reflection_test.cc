#include "feedback/reflection.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "feedback/prompt_text.h"
#include "feedback/taxonomy.h"

namespace lagea::feedback {
namespace {

using nlohmann::json;

SchemaLimits limits() {
  SchemaLimits l;
  l.task = "door-open-v2";
  l.observed_outcome = "failure";
  l.episode_length = 500;
  return l;
}

// The paper's door-open failure example.
json valid_failure() {
  return json::parse(R"({
    "task": "door-open-v2", "outcome": "failure",
    "primary_error": {"code": "failed_grasp",
                      "explanation": "The gripper did not close properly around the handle."},
    "secondary_factors": ["insufficient_force"], "key_frame_indices": [16, 24],
    "suggested_fix": "Close the gripper tightly around the handle.", "confidence": 0.9,
    "summary": "The agent failed to open the door because the grasp failed."})");
}

bool has_kind(const std::vector<Violation>& v, ViolationKind kind, const std::string& path) {
  return std::any_of(v.begin(), v.end(),
                     [&](const Violation& x) { return x.kind == kind && x.path == path; });
}

std::string dump(const std::vector<Violation>& v) {
  std::string s;
  for (const auto& x : v) s += std::string(to_string(x.kind)) + " " + x.to_string() + "\n";
  return s;
}

TEST(Reflection, PaperExampleIsValidAndRoundTrips) {
  auto result = parse_reflection(valid_failure().dump(), limits());
  ASSERT_TRUE(result.reflection) << dump(result.violations);
  const Reflection& r = *result.reflection;
  EXPECT_EQ(r.primary_error.code, "failed_grasp");
  EXPECT_EQ(r.key_frame_indices, (std::vector<int>{16, 24}));
  EXPECT_DOUBLE_EQ(r.confidence, 0.9);
  EXPECT_EQ(json(to_json(r)), valid_failure());
}

TEST(Reflection, AcceptsACodeFence) {
  std::string fenced = "```json\n" + valid_failure().dump(2) + "\n```\n";
  EXPECT_TRUE(parse_reflection(fenced, limits()).reflection);
}

// Servers that do not enforce the schema wrap the object in prose: the block is taken, and the
// reply counts as repaired.
TEST(Reflection, FencedBlockInsideProseIsExtractedAndCountsAsRepaired) {
  std::string prose = "Sure! Here is my reflection:\n```json\n" + valid_failure().dump(2) +
                      "\n```\nLet me know if you need more.";
  auto result = parse_reflection(prose, limits());
  ASSERT_TRUE(result.reflection) << dump(result.violations);
  EXPECT_TRUE(result.repaired);
  EXPECT_EQ(result.reflection->primary_error.code, "failed_grasp");
  EXPECT_FALSE(parse_reflection("```json\n" + valid_failure().dump() + "\n```", limits()).repaired);
  auto broken = parse_reflection("Here: ```json {\"task\": ``` done", limits());
  ASSERT_EQ(broken.violations.size(), 1u);
  EXPECT_EQ(broken.violations[0].kind, ViolationKind::not_json);
}

TEST(Reflection, NotJsonAndNotObject) {
  auto a = parse_reflection("The robot failed.", limits());
  EXPECT_FALSE(a.reflection);
  ASSERT_EQ(a.violations.size(), 1u);
  EXPECT_EQ(a.violations[0].kind, ViolationKind::not_json);
  auto b = parse_reflection("[1, 2]", limits());
  ASSERT_EQ(b.violations.size(), 1u);
  EXPECT_EQ(b.violations[0].kind, ViolationKind::not_object);
}

struct Mutation {
  const char* name;
  void (*apply)(json&);
  ViolationKind kind;
  const char* path;
};

const Mutation kMutations[] = {
    {"missing summary", [](json& j) { j.erase("summary"); }, ViolationKind::missing_field,
     "/summary"},
    {"missing code", [](json& j) { j["primary_error"].erase("code"); },
     ViolationKind::missing_field, "/primary_error/code"},
    {"extra field", [](json& j) { j["mood"] = "sad"; }, ViolationKind::unexpected_field, "/mood"},
    {"confidence as string", [](json& j) { j["confidence"] = "high"; }, ViolationKind::wrong_type,
     "/confidence"},
    {"frames as string", [](json& j) { j["key_frame_indices"] = "16"; }, ViolationKind::wrong_type,
     "/key_frame_indices"},
    {"fractional frame", [](json& j) { j["key_frame_indices"][0] = 16.5; },
     ViolationKind::wrong_type, "/key_frame_indices/0"},
    {"primary_error as string", [](json& j) { j["primary_error"] = "failed_grasp"; },
     ViolationKind::wrong_type, "/primary_error"},
    {"empty summary", [](json& j) { j["summary"] = "  "; }, ViolationKind::empty_text, "/summary"},
    {"long fix", [](json& j) { j["suggested_fix"] = std::string(1001, 'a'); },
     ViolationKind::too_long, "/suggested_fix"},
    {"unknown code", [](json& j) { j["primary_error"]["code"] = "grasp_fail"; },
     ViolationKind::unknown_code, "/primary_error/code"},
    {"unknown secondary", [](json& j) { j["secondary_factors"] = {"bad_luck"}; },
     ViolationKind::unknown_code, "/secondary_factors/0"},
    {"success code on failure", [](json& j) { j["primary_error"]["code"] = "good_grasp"; },
     ViolationKind::code_outcome_mismatch, "/primary_error/code"},
    {"duplicate factor",
     [](json& j) {
       j["secondary_factors"] = {"drift_from_goal", "drift_from_goal"};
     },
     ViolationKind::duplicate, "/secondary_factors/1"},
    {"no key frames", [](json& j) { j["key_frame_indices"] = json::array(); }, ViolationKind::count,
     "/key_frame_indices"},
    {"four key frames",
     [](json& j) {
       j["key_frame_indices"] = {1, 2, 3, 4};
     },
     ViolationKind::count, "/key_frame_indices"},
    {"frame past the end", [](json& j) { j["key_frame_indices"][1] = 500; },
     ViolationKind::out_of_range, "/key_frame_indices/1"},
    {"negative frame", [](json& j) { j["key_frame_indices"][0] = -1; }, ViolationKind::out_of_range,
     "/key_frame_indices/0"},
    {"confidence above 1", [](json& j) { j["confidence"] = 1.5; }, ViolationKind::out_of_range,
     "/confidence"},
    {"other task", [](json& j) { j["task"] = "reach-v2"; }, ViolationKind::task_mismatch, "/task"},
    {"contradicted outcome", [](json& j) { j["outcome"] = "success"; },
     ViolationKind::outcome_mismatch, "/outcome"},
    {"bad outcome word", [](json& j) { j["outcome"] = "partial"; }, ViolationKind::unknown_code,
     "/outcome"},
};

TEST(Reflection, ReportsEachViolationKindAtItsPath) {
  for (const auto& m : kMutations) {
    json j = valid_failure();
    m.apply(j);
    auto v = validate(j, limits());
    EXPECT_TRUE(has_kind(v, m.kind, m.path)) << m.name << ":\n" << dump(v);
    EXPECT_FALSE(parse_reflection(j.dump(), limits()).reflection) << m.name;
  }
}

TEST(Reflection, ReportsEveryViolationAtOnce) {
  json j = valid_failure();
  j.erase("summary");
  j["confidence"] = -0.1;
  j["primary_error"]["code"] = "nope";
  auto v = validate(j, limits());
  EXPECT_EQ(v.size(), 3u) << dump(v);
  EXPECT_TRUE(has_kind(v, ViolationKind::missing_field, "/summary"));
  EXPECT_TRUE(has_kind(v, ViolationKind::out_of_range, "/confidence"));
  EXPECT_TRUE(has_kind(v, ViolationKind::unknown_code, "/primary_error/code"));
}

TEST(Reflection, MessagesNameTheBadValue) {
  json j = valid_failure();
  j["key_frame_indices"] = {3, 777};
  auto v = validate(j, limits());
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].message.find("777"), std::string::npos) << v[0].message;
  EXPECT_NE(v[0].message.find("0..499"), std::string::npos) << v[0].message;
}

TEST(Reflection, EmptyLimitsAcceptAnyTaskAndOutcome) {
  json j = valid_failure();
  j["task"] = "anything";
  j["outcome"] = "success";
  j["primary_error"]["code"] = "good_grasp";
  j["secondary_factors"] = json::array();
  EXPECT_TRUE(validate(j, SchemaLimits{}).empty());
}

TEST(ReflectionSchema, PinsTaskOutcomeAndFrameRange) {
  json s = reflection_schema(limits());
  EXPECT_EQ(s["additionalProperties"], false);
  EXPECT_EQ(s["required"].size(), 8u);
  EXPECT_EQ(s["properties"]["task"]["enum"], json({"door-open-v2"}));
  EXPECT_EQ(s["properties"]["outcome"]["enum"], json({"failure"}));
  EXPECT_EQ(s["properties"]["key_frame_indices"]["items"]["maximum"], 499);
  EXPECT_EQ(s["properties"]["key_frame_indices"]["maxItems"], 3);
  // failure outcome: only error codes may be chosen
  auto codes = s["properties"]["primary_error"]["properties"]["code"]["enum"];
  EXPECT_EQ(std::count(codes.begin(), codes.end(), "good_grasp"), 0);
  EXPECT_EQ(std::count(codes.begin(), codes.end(), "failed_grasp"), 1);
  // every schema property is checked by the validator: removing one is a violation
  for (const auto& [name, _] : s["properties"].items()) {
    json j = valid_failure();
    j.erase(name);
    EXPECT_TRUE(has_kind(validate(j, limits()), ViolationKind::missing_field, "/" + name)) << name;
  }
}

TEST(Taxonomy, HasThePaperCodes) {
  for (const char* c : {"wrong_object", "bad_approach_direction", "failed_grasp",
                        "insufficient_force", "drift_from_goal"}) {
    ASSERT_NE(find_code(c), nullptr) << c;
    EXPECT_FALSE(find_code(c)->success);
  }
  EXPECT_TRUE(find_code("good_grasp")->success);
  EXPECT_EQ(find_code("bogus"), nullptr);
}

}  // namespace
}  // namespace lagea::feedback

namespace lagea::feedback {
namespace {

// The prompt's few-shot examples are replies the validator accepts for their own episodes.
TEST(Reflection, FewShotExamplesAreValidReplies) {
  const struct {
    const char* text;
    const char* task;
    const char* outcome;
    int length;
  } examples[] = {{prompt_text::kFewShotFailure, "door-open-v2", "failure", 500},
                  {prompt_text::kFewShotSuccess, "button-press-topdown-v2", "success", 500},
                  {prompt_text::kFewShotFailureFetch, "FetchSlide-v4", "failure", 50},
                  {prompt_text::kFewShotSuccessFetch, "FetchPickAndPlace-v4", "success", 50}};
  for (const auto& e : examples) {
    SchemaLimits l;
    l.task = e.task;
    l.observed_outcome = e.outcome;
    l.episode_length = e.length;
    const auto parsed = parse_reflection(e.text, l);
    EXPECT_TRUE(parsed.reflection.has_value()) << e.task << ": " << parsed.violations.size();
  }
}

}  // namespace
}  // namespace lagea::feedback
