#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "feedback/backend.h"
#include "feedback/feedback_log.h"
#include "feedback/prompt.h"
#include "net/test_server.h"
#include "synthetic_episode.h"

namespace lagea::feedback {
namespace {

using net::chat_reply;
using net::TestReply;
using net::TestServer;
using nlohmann::json;

EpisodeRecord record_with_frames() {
  EpisodeRecord r = testing::pick_place({.close_gripper = false});
  for (int step : frame_steps(r.length(), 4)) {
    render::Image image{8, 8, std::vector<uint8_t>(8 * 8 * 3, static_cast<uint8_t>(step))};
    r.frames.push_back({step, image});
  }
  return r;
}

// A reply the validator accepts for record_with_frames().
json valid_reply() {
  return json::parse(R"({"task": "pick-place-v2", "outcome": "failure",
    "primary_error": {"code": "failed_grasp", "explanation": "The gripper never closed."},
    "secondary_factors": [], "key_frame_indices": [55],
    "suggested_fix": "Close the gripper on the puck.", "confidence": 0.7,
    "summary": "The robot failed because it never closed the gripper."})");
}

FeedbackConfig fast_config() {
  FeedbackConfig c;
  c.http.connect_timeout_s = 1;
  c.http.read_timeout_s = 1;
  c.http.max_attempts = 3;
  c.http.backoff_initial_s = 0.01;
  c.http.backoff_max_s = 0.02;
  return c;
}

FeedbackResult reflect(TestServer& server, const FeedbackConfig& c = fast_config()) {
  auto backend = make_openai_backend(server.url() + "/v1", c);
  return backend->reflect(record_with_frames(), "none yet.", 0);
}

TEST(OpenAiBackend, ValidReflectionWithFramesAndSchema) {
  auto server = TestServer::sequence({{.body = chat_reply(valid_reply().dump())}});
  FeedbackResult r = reflect(*server);
  ASSERT_TRUE(r.ok()) << r.failure;
  ASSERT_TRUE(r.reflection);
  EXPECT_EQ(r.reflection->primary_error.code, "failed_grasp");
  EXPECT_EQ(r.provenance.source, "openai:" + server->url() + "/v1");
  EXPECT_EQ(r.provenance.model, "Qwen2.5-VL-3B-Instruct");
  EXPECT_EQ(r.provenance.attempts, 1);
  EXPECT_EQ(r.embedding_text("instr"), r.reflection->summary);

  auto requests = server->requests();
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].path, "/v1/chat/completions");
  json body = json::parse(requests[0].body);
  EXPECT_EQ(body["model"], "Qwen2.5-VL-3B-Instruct");
  EXPECT_DOUBLE_EQ(body["temperature"].get<double>(), 0.5);
  EXPECT_EQ(body["response_format"]["type"], "json_schema");
  EXPECT_EQ(body["response_format"]["json_schema"]["schema"]["properties"]["task"]["enum"][0],
            "pick-place-v2");
  EXPECT_EQ(body["messages"][0]["role"], "system");
  int images = 0;
  for (const auto& part : body["messages"][1]["content"]) {
    if (part["type"] != "image_url") continue;
    ++images;
    // base64 of the PNG signature
    EXPECT_TRUE(part["image_url"]["url"].get<std::string>().starts_with(
        "data:image/png;base64,iVBORw0KGgo"));
  }
  EXPECT_EQ(images, 4);
  EXPECT_NE(requests[0].body.find("step 199:"), std::string::npos);
}

TEST(OpenAiBackend, InvalidJsonIsRetriedWithTheErrors) {
  auto server = TestServer::sequence({{.body = chat_reply("Sure! The robot failed.")},
                                      {.body = chat_reply(valid_reply().dump())}});
  FeedbackResult r = reflect(*server);
  ASSERT_TRUE(r.ok()) << r.failure;
  EXPECT_EQ(r.provenance.attempts, 2);
  ASSERT_EQ(r.provenance.validation_errors.size(), 1u);
  EXPECT_NE(r.provenance.validation_errors[0].find("not JSON"), std::string::npos);
  // the retry is the first request plus a note of the violations, not the rejected reply
  json first = json::parse(server->requests()[0].body);
  json second = json::parse(server->requests()[1].body);
  auto& messages = second["messages"];
  ASSERT_EQ(messages.size(), 3u);
  EXPECT_EQ(messages[0], first["messages"][0]);
  EXPECT_EQ(messages[1], first["messages"][1]);
  EXPECT_EQ(messages[2]["role"], "user");
  EXPECT_NE(messages[2]["content"].get<std::string>().find("rejected"), std::string::npos);
  EXPECT_EQ(second.dump().find("Sure! The robot"), std::string::npos);
}

// A 5 MB reply once made every retry resend every earlier reply (0.36 to 45 MB over 10
// attempts); now a reply over max_reply_bytes is a counted violation and retries stay the size
// of the first request plus a note of at most kRetryNoteBytes.
TEST(OpenAiBackend, RetriesDoNotGrowWithHugeReplies) {
  auto server = TestServer::sequence({{.body = chat_reply(std::string(5 << 20, '{'))}});
  FeedbackConfig c = fast_config();
  c.max_attempts = 4;
  FeedbackResult r = reflect(*server, c);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(server->request_count(), 4);
  ASSERT_GE(r.provenance.validation_errors.size(), 4u);
  EXPECT_NE(r.provenance.validation_errors[0].find("exceeds feedback.max_reply_bytes"),
            std::string::npos)
      << r.provenance.validation_errors[0];
  auto requests = server->requests();
  size_t first = requests[0].body.size();
  for (size_t i = 1; i < requests.size(); ++i) {
    EXPECT_EQ(requests[i].body.size(), requests[1].body.size()) << "attempt " << i + 1;
    EXPECT_LE(requests[i].body.size(), first + kRetryNoteBytes + 200) << "attempt " << i + 1;
  }
}

// `lagea reflect` once sat silent for 608 s on a hung server: each call and its outcome is a line.
TEST(OpenAiBackend, EveryAttemptIsLoggedAsItHappens) {
  auto server = TestServer::sequence(
      {{.body = chat_reply("not json")}, {.body = chat_reply(valid_reply().dump())}});
  auto backend = make_openai_backend(server->url() + "/v1", fast_config());
  std::vector<std::string> lines;
  backend->set_attempt_log([&](const std::string& line) { lines.push_back(line); });
  ASSERT_TRUE(backend->reflect(record_with_frames(), "none yet.", 0).ok());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[0].find("attempt 1/10: asking openai:"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("up to 1 s"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("attempt 1: rejected"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("attempt 2/10"), std::string::npos) << lines[2];
}

TEST(Prompt, RetryNoteIsCappedWhateverTheViolationsQuote) {
  std::vector<Violation> many(50, {ViolationKind::unknown_code, "/primary_error/code",
                                   "unknown code '" + std::string(300, 'x') + "'"});
  std::string note = retry_text(many);
  EXPECT_LE(note.size(), kRetryNoteBytes + 200);
  EXPECT_NE(note.find("more)"), std::string::npos);
  EXPECT_NE(note.find("rejected"), std::string::npos);
}

TEST(OpenAiBackend, EachViolationUntilAttemptsRunOutIsNoFeedback) {
  const std::vector<std::pair<const char*, void (*)(json&)>> kinds = {
      {"missing field", [](json& j) { j.erase("confidence"); }},
      {"wrong type", [](json& j) { j["key_frame_indices"] = "55"; }},
      {"unknown code", [](json& j) { j["primary_error"]["code"] = "oops"; }},
      {"confidence out of range", [](json& j) { j["confidence"] = 7; }},
      {"frame outside the episode", [](json& j) { j["key_frame_indices"] = {200}; }},
      {"empty summary", [](json& j) { j["summary"] = ""; }},
      {"outcome contradicted", [](json& j) { j["outcome"] = "success"; }},
      {"extra field", [](json& j) { j["note"] = 1; }},
  };
  FeedbackConfig retry = fast_config();
  retry.on_contradiction = "retry";  // a contradicted outcome is a violation like the others
  for (const auto& [name, mutate] : kinds) {
    json bad = valid_reply();
    mutate(bad);
    auto server = TestServer::sequence({{.body = chat_reply(bad.dump())}});
    FeedbackResult r = reflect(*server, retry);
    EXPECT_FALSE(r.ok()) << name;
    EXPECT_FALSE(r.reflection) << name;  // never a default filled in
    EXPECT_EQ(r.provenance.attempts, 10) << name;
    EXPECT_EQ(server->request_count(), 10) << name;
    EXPECT_GE(r.provenance.validation_errors.size(), 10u) << name;
    EXPECT_NE(r.failure.find("no valid reflection after 10"), std::string::npos) << r.failure;
  }
}

// The default: an answer that only gets the outcome wrong keeps the rest, in one call, and says so.
TEST(OpenAiBackend, ContradictedOutcomeIsRepairedByDefault) {
  json contradicting = valid_reply();
  contradicting["outcome"] = "success";  // the episode failed
  auto server = TestServer::sequence({{.body = chat_reply(contradicting.dump())}});
  FeedbackResult r = reflect(*server);
  ASSERT_TRUE(r.ok()) << r.failure;
  EXPECT_EQ(r.reflection->outcome, "failure");
  EXPECT_EQ(r.reflection->primary_error.code, "failed_grasp");
  EXPECT_TRUE(r.provenance.repaired);
  EXPECT_EQ(r.provenance.attempts, 1);
  EXPECT_EQ(to_json(r.provenance)["repaired"], true);
  // a valid answer is not marked
  auto valid = TestServer::sequence({{.body = chat_reply(valid_reply().dump())}});
  EXPECT_FALSE(reflect(*valid).provenance.repaired);
}

TEST(OpenAiBackend, ServerErrorsAndRateLimitsAreRetriedWithBackoff) {
  auto server = TestServer::sequence({{.status = 500, .body = "overloaded"},
                                      {.status = 429, .body = "slow down"},
                                      {.body = chat_reply(valid_reply().dump())}});
  FeedbackResult r = reflect(*server);
  ASSERT_TRUE(r.ok()) << r.failure;
  EXPECT_EQ(r.provenance.attempts, 1);  // one VLM attempt, three HTTP requests
  EXPECT_EQ(server->request_count(), 3);
  EXPECT_GE(r.provenance.latency_s, 0.01 + 0.02);
}

TEST(OpenAiBackend, PersistentServerErrorIsNoFeedback) {
  auto server = TestServer::sequence({{.status = 503, .body = "down"}});
  FeedbackResult r = reflect(*server);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.failure.find("HTTP 503"), std::string::npos) << r.failure;
  EXPECT_EQ(server->request_count(), 3);  // the HTTP attempts, not 10 x 3
}

TEST(OpenAiBackend, ConnectionRefusedIsNoFeedback) {
  auto backend = make_openai_backend(
      "http://127.0.0.1:" + std::to_string(net::unused_port()) + "/v1", fast_config());
  FeedbackResult r = backend->reflect(record_with_frames(), "", 0);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.failure.find("no response"), std::string::npos) << r.failure;
}

TEST(OpenAiBackend, SlowerThanTimeoutIsNoFeedback) {
  auto server = TestServer::sequence({{.body = chat_reply(valid_reply().dump()), .delay_s = 0.5}});
  FeedbackConfig c = fast_config();
  c.http.read_timeout_s = 0.1;
  c.http.max_attempts = 1;
  FeedbackResult r = reflect(*server, c);
  EXPECT_FALSE(r.ok());
  EXPECT_LT(r.provenance.latency_s, 0.45);
}

TEST(OpenAiBackend, HugeBodyIsNoFeedback) {
  auto server = TestServer::sequence({{.body = chat_reply(std::string(2 << 20, 'a'))}});
  FeedbackConfig c = fast_config();
  c.http.max_response_bytes = 256 << 10;
  FeedbackResult r = reflect(*server, c);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.failure.find("exceeds"), std::string::npos) << r.failure;
  EXPECT_EQ(server->request_count(), 1);
}

TEST(OpenAiBackend, ReplyWithoutContentIsAViolation) {
  auto server = TestServer::sequence(
      {{.body = R"({"choices": []})"}, {.body = chat_reply(valid_reply().dump())}});
  FeedbackResult r = reflect(*server);
  ASSERT_TRUE(r.ok()) << r.failure;
  EXPECT_EQ(r.provenance.attempts, 2);
}

TEST(OpenAiBackend, FreeformSendsNoSchemaAndKeepsTheText) {
  auto server =
      TestServer::sequence({{.body = chat_reply("The gripper stayed open over the puck.")}});
  FeedbackConfig c = fast_config();
  c.mode = "freeform";
  FeedbackResult r = reflect(*server, c);
  ASSERT_TRUE(r.ok()) << r.failure;
  EXPECT_FALSE(r.reflection);
  EXPECT_EQ(r.free_text, "The gripper stayed open over the puck.");
  EXPECT_EQ(r.embedding_text("instr"), r.free_text);
  json body = json::parse(server->requests()[0].body);
  EXPECT_FALSE(body.contains("response_format"));
  EXPECT_EQ(body["messages"][1]["content"][0]["text"].get<std::string>().find("Schema"),
            std::string::npos);
}

TEST(OpenAiBackend, ApiKeyNeverReachesLogsOrFiles) {
  const std::string key = "sk-lagea-test-0d9c1e77";
  ::setenv("LAGEA_TEST_VLM_KEY", key.c_str(), 1);
  auto server = TestServer::sequence({{.status = 500, .body = "Authorization failed?"},
                                      {.body = chat_reply("not json")},
                                      {.status = 401, .body = "bad key"}});
  FeedbackConfig c = fast_config();
  c.http.api_key_env = "LAGEA_TEST_VLM_KEY";
  auto path = std::filesystem::temp_directory_path() / "lagea_feedback_key_test.jsonl";
  std::filesystem::remove(path);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  {
    auto backend = make_openai_backend(server->url() + "/v1", c);
    FeedbackLog log(path.string());
    for (uint64_t e = 0; e < 2; ++e) {
      Delivery d{e, "pick-place-v2", "", backend->reflect(record_with_frames(), "", e)};
      log.write(d);
      EXPECT_EQ(delivery_json(d).dump().find(key), std::string::npos);
    }
  }
  std::string out = ::testing::internal::GetCapturedStdout();
  std::string err = ::testing::internal::GetCapturedStderr();
  ::unsetenv("LAGEA_TEST_VLM_KEY");
  // the key did go on the wire...
  EXPECT_EQ(server->requests()[0].headers["Authorization"], "Bearer " + key);
  // ...and nowhere else
  std::stringstream file;
  file << std::ifstream(path).rdbuf();
  EXPECT_FALSE(file.str().empty());
  EXPECT_EQ(file.str().find(key), std::string::npos);
  EXPECT_EQ(out.find(key), std::string::npos);
  EXPECT_EQ(err.find(key), std::string::npos);
  std::filesystem::remove(path);
}

// A reply that is not UTF-8 used to abort training when feedback.jsonl was written (rc 134); a
// reply's content that echoes the key must not be stored either.
TEST(OpenAiBackend, HostileRepliesAreCountedFailuresAndWrittenSafely) {
  const std::string key = "sk-lagea-echo-51c2";
  ::setenv("LAGEA_TEST_VLM_KEY", key.c_str(), 1);
  auto server =
      TestServer::sequence({{.body = "{\"choices\": [{\"message\": {\"content\": \"\xFF\xFE\"}}]}"},
                            {.status = 400, .body = "\xC3\x28 bad key " + key},
                            {.body = chat_reply("Your key " + key + " is not valid JSON")}});
  FeedbackConfig c = fast_config();
  c.http.api_key_env = "LAGEA_TEST_VLM_KEY";
  c.max_attempts = 2;
  auto path = std::filesystem::temp_directory_path() / "lagea_feedback_hostile_test.jsonl";
  std::filesystem::remove(path);
  {
    auto backend = make_openai_backend(server->url() + "/v1", c);
    FeedbackLog log(path.string());
    for (uint64_t e = 0; e < 3; ++e) {
      Delivery d{e, "pick-place-v2", "", backend->reflect(record_with_frames(), "", e)};
      EXPECT_FALSE(d.result.ok());
      EXPECT_NO_THROW(log.write(d));
    }
  }
  ::unsetenv("LAGEA_TEST_VLM_KEY");
  std::ifstream in(path);
  int lines = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    EXPECT_NO_THROW(json::parse(line)) << line;
    EXPECT_EQ(line.find(key), std::string::npos) << line;
  }
  EXPECT_EQ(lines, 3);
  std::filesystem::remove(path);
}

TEST(Backends, SpecSelectsTheBackend) {
  FeedbackConfig c;
  auto builtin = make_backend(c, 1);
  FeedbackResult r = builtin->reflect(testing::pick_place(), "", 0);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.provenance.source, "builtin critic");
  EXPECT_EQ(r.provenance.attempts, 1);
  c.mode = "freeform";
  FeedbackResult f =
      make_backend(c, 1)->reflect(testing::pick_place({.close_gripper = false}), "", 0);
  EXPECT_NE(f.free_text.find("never closed"), std::string::npos) << f.free_text;
  EXPECT_EQ(f.provenance.source, "builtin critic");
  c.vlm = "gpt:http://x";
  EXPECT_THROW(make_backend(c, 1), Error);
  c.vlm = "openai:not-a-url";
  EXPECT_THROW(make_backend(c, 1), Error);
  c.vlm = "builtin";
  c.critic.noise = 1.5;
  EXPECT_THROW(make_backend(c, 1), Error);
}

TEST(Prompt, FollowsThePapersOrder) {
  EpisodeRecord r = record_with_frames();
  Prompt p = build_prompt(r, "2 of the last 10: ...", false);
  const std::string& t = p.user[0].text;
  std::vector<size_t> at = {t.find("\"door-open-v2\""),
                            t.find("\"button-press-topdown-v2\""),
                            t.find("task: pick-place-v2"),
                            t.find("observed outcome: failure"),
                            t.find("2 of the last 10"),
                            t.find("wrong_object:"),
                            t.find("Cite 1 to 3 key frames"),
                            t.find("JSON Schema"),
                            t.find("one sentence")};
  for (size_t i = 0; i < at.size(); ++i) {
    ASSERT_NE(at[i], std::string::npos) << i;
    if (i > 0) EXPECT_LT(at[i - 1], at[i]) << i;
  }
  EXPECT_NE(p.system.find("only one JSON object"), std::string::npos);
  // frames follow the text, each after its step label
  int images = 0;
  for (size_t i = 1; i < p.user.size(); ++i) {
    if (p.user[i].image == nullptr) continue;
    EXPECT_EQ(p.user[i - 1].text, fmt::format("step {}:", r.frames[images].step));
    ++images;
  }
  EXPECT_EQ(images, 4);
}

}  // namespace
}  // namespace lagea::feedback

namespace lagea::feedback {
namespace {

// budget_s bounds a reflection's time over all its attempts: past it, no feedback.
TEST(OpenAiBackend, TimeBudgetStopsFurtherAttempts) {
  auto server = TestServer::sequence({{.body = chat_reply("not json"), .delay_s = 0.1}});
  FeedbackConfig c = fast_config();
  c.budget_s = 0.3;
  FeedbackResult r = reflect(*server, c);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.failure.find("budget_s"), std::string::npos) << r.failure;
  EXPECT_LT(r.provenance.latency_s, 0.3 + 0.1 + 0.5);  // the budget plus one reply, and slack
  EXPECT_GE(r.provenance.attempts, 2);
  EXPECT_LE(r.provenance.attempts, 4);
}

}  // namespace
}  // namespace lagea::feedback
