#include "net/http_client.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "core/error.h"
#include "net/test_server.h"

namespace lagea::net {
namespace {

// Tiny waits so retry tests take milliseconds.
HttpConfig fast_config() {
  HttpConfig c;
  c.connect_timeout_s = 1.0;
  c.read_timeout_s = 1.0;
  c.max_attempts = 3;
  c.backoff_initial_s = 0.01;
  c.backoff_max_s = 0.05;
  return c;
}

TEST(HttpJsonClient, PostsJsonAndParsesReply) {
  auto server = TestServer::sequence({{.body = R"({"answer": 42})"}});
  HttpJsonClient client(server->url() + "/v1/", fast_config());
  HttpResponse r = client.post_json("/chat", {{"q", "life"}});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.body["answer"], 42);
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.attempts, 1);
  auto seen = server->requests();
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].path, "/v1/chat");
  EXPECT_EQ(nlohmann::json::parse(seen[0].body)["q"], "life");
  EXPECT_EQ(seen[0].headers.count("Authorization"), 0u);
}

TEST(HttpJsonClient, RetriesServerErrorsThenSucceeds) {
  auto server = TestServer::sequence({{.status = 500, .body = "boom"},
                                      {.status = 503, .body = "busy"},
                                      {.body = R"({"ok": true})"}});
  HttpResponse r = HttpJsonClient(server->url(), fast_config()).post_json("/x", {});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.attempts, 3);
  EXPECT_EQ(server->request_count(), 3);
}

TEST(HttpJsonClient, RateLimitBacksOffAndHonoursRetryAfter) {
  auto server = TestServer::sequence(
      {{.status = 429, .headers = {{"Retry-After", "0"}}}, {.status = 429}, {.body = "[1]"}});
  HttpConfig c = fast_config();
  c.backoff_initial_s = 0.5;
  c.backoff_max_s = 0.5;
  HttpResponse r = HttpJsonClient(server->url(), c).post_json("/x", {});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.attempts, 3);
  // one wait honours Retry-After: 0, the other is the 0.5 s backoff (ignoring it would be 1 s)
  EXPECT_GE(r.latency_s, 0.49);
  EXPECT_LT(r.latency_s, 0.95);
}

TEST(HttpJsonClient, BackoffGrowsExponentially) {
  auto server = TestServer::sequence({{.status = 502}});
  HttpConfig c = fast_config();
  c.max_attempts = 4;
  c.backoff_initial_s = 0.05;
  c.backoff_max_s = 1.0;
  HttpResponse r = HttpJsonClient(server->url(), c).post_json("/x", {});
  EXPECT_EQ(r.failure, HttpFailure::status);
  EXPECT_EQ(r.status, 502);
  EXPECT_EQ(r.attempts, 4);
  EXPECT_GE(r.latency_s, 0.05 + 0.1 + 0.2);
}

TEST(HttpJsonClient, ClientErrorIsNotRetried) {
  auto server = TestServer::sequence({{.status = 400, .body = R"({"error": "bad schema"})"}});
  HttpResponse r = HttpJsonClient(server->url(), fast_config()).post_json("/x", {});
  EXPECT_EQ(r.failure, HttpFailure::status);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_NE(r.error.find("HTTP 400"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("bad schema"), std::string::npos) << r.error;
}

TEST(HttpJsonClient, ConnectionRefusedIsReportedAfterRetries) {
  HttpJsonClient client("http://127.0.0.1:" + std::to_string(unused_port()), fast_config());
  HttpResponse r = client.post_json("/x", {});
  EXPECT_EQ(r.failure, HttpFailure::connection) << r.error;
  EXPECT_EQ(r.attempts, 3);
  EXPECT_EQ(r.status, 0);
  EXPECT_THROW(client.post_json_or_fail("/x", {}), Error);
}

TEST(HttpJsonClient, SlowServerTimesOut) {
  auto server = TestServer::sequence({{.body = "{}", .delay_s = 0.6}});
  HttpConfig c = fast_config();
  c.read_timeout_s = 0.15;
  c.max_attempts = 2;
  HttpResponse r = HttpJsonClient(server->url(), c).post_json("/x", {});
  EXPECT_EQ(r.failure, HttpFailure::timeout) << r.error;
  EXPECT_EQ(r.attempts, 2);
  EXPECT_LT(r.latency_s, 0.6);
}

TEST(HttpJsonClient, HugeBodyIsCutOffAndNotRetried) {
  auto server = TestServer::sequence({{.body = std::string(4 << 20, 'x')}});
  HttpConfig c = fast_config();
  c.max_response_bytes = 64 << 10;
  HttpResponse r = HttpJsonClient(server->url(), c).post_json("/x", {});
  EXPECT_EQ(r.failure, HttpFailure::too_large) << r.error;
  EXPECT_EQ(r.attempts, 1);
}

TEST(HttpJsonClient, NonJsonBodyIsBadJson) {
  auto server = TestServer::sequence({{.body = "<html>oops</html>", .content_type = "text/html"}});
  HttpResponse r = HttpJsonClient(server->url(), fast_config()).post_json("/x", {});
  EXPECT_EQ(r.failure, HttpFailure::bad_json);
  EXPECT_EQ(r.status, 200);
}

TEST(HttpJsonClient, ApiKeyIsSentButNeverInErrors) {
  const std::string key = "sk-test-secret-7f3a9c";
  ::setenv("LAGEA_NET_TEST_KEY", key.c_str(), 1);
  auto server = TestServer::sequence({{.status = 500, .body = "fail"}});
  HttpConfig c = fast_config();
  c.api_key_env = "LAGEA_NET_TEST_KEY";
  HttpJsonClient client(server->url(), c);
  HttpResponse r = client.post_json("/x", {{"msg", "hi"}});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error.find(key), std::string::npos);
  EXPECT_EQ(server->requests()[0].headers["Authorization"], "Bearer " + key);
  try {
    client.post_json_or_fail("/x", {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find(key), std::string::npos);
  }
  ::unsetenv("LAGEA_NET_TEST_KEY");
}

// Gateways echo the key in their errors, and bodies need not be UTF-8: the error line is safe to
// print and to store in JSON either way.
TEST(HttpJsonClient, ErrorBodiesAreRedactedAndMadeValidUtf8) {
  const std::string key = "sk-echoed-4b1d";
  ::setenv("LAGEA_NET_TEST_KEY", key.c_str(), 1);
  HttpConfig c = fast_config();
  c.api_key_env = "LAGEA_NET_TEST_KEY";
  for (TestReply reply :
       {TestReply{.status = 401, .body = "Incorrect API key provided: " + key + " \xFF\xFE\n"},
        TestReply{.status = 200, .body = "\xC3(not json) " + key, .content_type = "text/plain"}}) {
    auto server = TestServer::sequence({reply});
    HttpResponse r = HttpJsonClient(server->url(), c).post_json("/x", {});
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.error.find(key), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("[redacted]"), std::string::npos) << r.error;
    EXPECT_NO_THROW(nlohmann::json(r.error).dump());  // valid UTF-8
    EXPECT_EQ(r.error.find('\n'), std::string::npos);
  }
  ::unsetenv("LAGEA_NET_TEST_KEY");
}

TEST(HttpJsonClient, MissingKeyVariableNamesItWithoutValue) {
  ::unsetenv("LAGEA_NET_NO_SUCH_KEY");
  HttpConfig c = fast_config();
  c.api_key_env = "LAGEA_NET_NO_SUCH_KEY";
  try {
    HttpJsonClient client("http://127.0.0.1:1", c);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("LAGEA_NET_NO_SUCH_KEY"), std::string::npos);
  }
}

TEST(HttpJsonClient, RejectsMalformedUrlsAndConfig) {
  EXPECT_THROW(HttpJsonClient("localhost:8080", fast_config()), Error);
  EXPECT_THROW(HttpJsonClient("http://", fast_config()), Error);
  HttpConfig c = fast_config();
  c.max_attempts = 0;
  EXPECT_THROW(HttpJsonClient("http://127.0.0.1:1", c), Error);
}

}  // namespace
}  // namespace lagea::net

namespace lagea::net {
namespace {

// cancel() abandons a request a hung server holds (the reply would come in 3 s, the read timeout
// is 30 s), fails later requests without sending them, and is shared by the client's copies.
TEST(HttpJsonClient, CancelAbandonsARequestInFlightAndLaterOnes) {
  auto server = TestServer::sequence({{.delay_s = 3}});
  HttpConfig c = fast_config();
  c.read_timeout_s = 30;
  const HttpJsonClient client(server->url(), c);
  HttpResponse r;
  std::thread call([&] { r = client.post_json("/slow", {}); });
  while (server->request_count() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const HttpJsonClient copy = client;
  copy.cancel();
  call.join();
  EXPECT_EQ(r.failure, HttpFailure::cancelled) << r.error;  // not the 3 s reply
  EXPECT_LT(r.latency_s, 3.0);
  HttpResponse later = client.post_json("/slow", {});
  EXPECT_EQ(later.failure, HttpFailure::cancelled);
  EXPECT_EQ(server->request_count(), 1);
}

// A backoff wait (20 s after a 500) ends at cancel() too.
TEST(HttpJsonClient, CancelEndsABackoffWait) {
  auto server = TestServer::sequence({{.status = 500, .body = "boom"}});
  HttpConfig c = fast_config();
  c.backoff_initial_s = 20;
  c.backoff_max_s = 20;
  const HttpJsonClient client(server->url(), c);
  HttpResponse r;
  std::thread call([&] { r = client.post_json("/busy", {}); });
  while (server->request_count() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  client.cancel();
  call.join();
  EXPECT_EQ(r.failure, HttpFailure::cancelled) << r.error;
  EXPECT_EQ(r.attempts, 1);
  EXPECT_LT(r.latency_s, 20.0);
}

}  // namespace
}  // namespace lagea::net
