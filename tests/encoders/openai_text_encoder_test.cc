// The openai backend against a loopback server speaking the OpenAI embeddings format.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "encoders/text_encoder.h"
#include "net/test_server.h"

namespace lagea::encoders {
namespace {

using net::TestReply;
using net::TestRequest;
using net::TestServer;

// The server's embedding of a text: (length, first byte, 1), so tests can check the mapping.
nlohmann::json vector_of(const std::string& text) {
  return {static_cast<double>(text.size()), text.empty() ? 0.0 : text[0], 1.0};
}

// Answers with the embedding of each input; `reverse` lists entries in reverse order.
TestReply embeddings_reply(const TestRequest& request, bool reverse) {
  auto body = nlohmann::json::parse(request.body);
  nlohmann::json data = nlohmann::json::array();
  const auto& input = body["input"];
  for (size_t i = 0; i < input.size(); ++i) {
    const size_t k = reverse ? input.size() - 1 - i : i;
    data.push_back({{"object", "embedding"},
                    {"index", k},
                    {"embedding", vector_of(input[k].get<std::string>())}});
  }
  return {.body = nlohmann::json{{"object", "list"}, {"data", data}}.dump()};
}

OpenAiEmbeddingsConfig quick_config(int batch = 2) {
  OpenAiEmbeddingsConfig config{.batch = batch};
  config.http.max_attempts = 1;
  config.http.read_timeout_s = 2.0;
  return config;
}

TEST(OpenAiTextEncoder, BatchesRequestsAndKeepsInputOrder) {
  TestServer server([](const TestRequest& r, int) { return embeddings_reply(r, true); });
  auto encoder = make_openai_text_encoder(server.url(), "gpt2", quick_config(2));
  EXPECT_EQ(encoder->dim(), 3);
  EXPECT_EQ(encoder->spec(), "openai:" + server.url() + "#gpt2");
  std::vector<std::string> texts = {"a", "bb", "ccc", "dddd", "eeeee"};
  auto e = encoder->embed(texts);
  ASSERT_EQ(e.rows, 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_FLOAT_EQ(e.row(i)[0], static_cast<float>(texts[i].size()));
    EXPECT_FLOAT_EQ(e.row(i)[1], static_cast<float>(texts[i][0]));
  }
  // one dimension probe, then ceil(5 / 2) requests of at most 2 inputs
  auto requests = server.requests();
  ASSERT_EQ(requests.size(), 4u);
  for (size_t r = 1; r < requests.size(); ++r) {
    auto body = nlohmann::json::parse(requests[r].body);
    EXPECT_EQ(requests[r].path, "/v1/embeddings");
    EXPECT_EQ(body["model"], "gpt2");
    EXPECT_EQ(body["input"].size(), r < 3 ? 2u : 1u);
  }
}

TEST(OpenAiTextEncoder, SpecStringSelectsUrlAndModel) {
  TestServer server([](const TestRequest& r, int) { return embeddings_reply(r, false); });
  TextEncoderConfig config{.spec = "openai:" + server.url() + "/v1"};
  config.openai = quick_config();
  auto encoder = make_text_encoder(config);
  encoder->embed(std::string("reach"));
  auto requests = server.requests();
  ASSERT_FALSE(requests.empty());
  EXPECT_EQ(requests.back().path, "/v1/embeddings");
  EXPECT_FALSE(nlohmann::json::parse(requests.back().body).contains("model"));
}

TEST(OpenAiTextEncoder, HttpErrorIsALageaError) {
  auto server = TestServer::sequence({{.status = 500, .body = R"({"error":"boom"})"}});
  try {
    make_openai_text_encoder(server->url(), "", quick_config());
    FAIL() << "HTTP 500 must fail";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("HTTP 500"), std::string::npos) << e.what();
  }
}

TEST(OpenAiTextEncoder, SlowServerTimesOut) {
  auto server = TestServer::sequence({{.body = "{}", .delay_s = 1.5}});
  auto config = quick_config();
  config.http.read_timeout_s = 0.2;
  EXPECT_THROW(make_openai_text_encoder(server->url(), "", config), Error);
}

TEST(OpenAiTextEncoder, ServerDownIsAnError) {
  const std::string url = "http://127.0.0.1:" + std::to_string(net::unused_port());
  EXPECT_THROW(make_openai_text_encoder(url, "", quick_config()), Error);
}

TEST(OpenAiTextEncoder, MalformedRepliesAreErrors) {
  const std::vector<std::string> bodies = {
      R"({"object":"list"})",                            // no data
      R"({"data":[{"index":0}]})",                       // no embedding
      R"({"data":[{"index":3,"embedding":[1,2]}]})",     // index out of range
      R"({"data":[{"index":0,"embedding":["x"]}]})",     // not a number
      R"({"data":[{"index":0,"embedding":[]}]})",        // empty vector
      R"({"data":[{"index":"zero","embedding":[1]}]})",  // index of the wrong type
  };
  for (const auto& body : bodies) {
    auto server = TestServer::sequence({{.body = body}});
    EXPECT_THROW(make_openai_text_encoder(server->url(), "", quick_config()), Error) << body;
  }
}

TEST(OpenAiTextEncoder, ChangingDimensionMidRunIsAnError) {
  TestServer server([](const TestRequest& r, int index) {
    if (index == 0) return embeddings_reply(r, false);
    return TestReply{.body = R"({"data":[{"index":0,"embedding":[1,2]}]})"};
  });
  auto encoder = make_openai_text_encoder(server.url(), "", quick_config());
  EXPECT_THROW(encoder->embed(std::string("two values now")), Error);
}

}  // namespace
}  // namespace lagea::encoders
