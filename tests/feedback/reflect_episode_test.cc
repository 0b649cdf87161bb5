#include "feedback/reflect_episode.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "net/test_server.h"

namespace lagea::feedback {
namespace {

using nlohmann::json;

TEST(ReflectEpisode, BuiltinCriticOnTheExpert) {
  ReflectOptions o;
  o.env.task = "reach-v2";
  o.env.seed = 3;
  Delivery d = reflect_episode(o);
  ASSERT_TRUE(d.result.ok()) << d.result.failure;
  EXPECT_EQ(d.task, "reach-v2");
  EXPECT_EQ(d.result.reflection->outcome, "success");
  EXPECT_EQ(d.result.provenance.source, "builtin critic");
}

TEST(ReflectEpisode, RandomPolicyFailsAndIsDeterministic) {
  ReflectOptions o;
  o.env.task = "pick-place-v2";
  o.policy = "random";
  Delivery a = reflect_episode(o);
  Delivery b = reflect_episode(o);
  ASSERT_TRUE(a.result.ok());
  EXPECT_EQ(a.result.reflection->outcome, "failure");
  EXPECT_EQ(json(to_json(*a.result.reflection)), json(to_json(*b.result.reflection)));
}

TEST(ReflectEpisode, SendsRenderedFramesToAVlmServer) {
  json reply = {{"task", "reach-v2"},
                {"outcome", "success"},
                {"primary_error", {{"code", "good_grasp"}, {"explanation", "It reached."}}},
                {"secondary_factors", json::array()},
                {"key_frame_indices", {100}},
                {"suggested_fix", "(n/a)"},
                {"confidence", 0.8},
                {"summary", "The hand reached the goal."}};
  auto server = net::TestServer::sequence({{.body = net::chat_reply(reply.dump())}});
  ReflectOptions o;
  o.env.task = "reach-v2";
  o.frame_size = 32;
  o.feedback.vlm = "openai:" + server->url() + "/v1";
  o.feedback.num_frames = 3;
  Delivery d = reflect_episode(o);
  ASSERT_TRUE(d.result.ok()) << d.result.failure;
  EXPECT_EQ(d.result.reflection->summary, "The hand reached the goal.");
  json sent = json::parse(server->requests().at(0).body);
  int images = 0;
  for (const auto& part : sent["messages"][1]["content"]) images += part["type"] == "image_url";
  EXPECT_EQ(images, 3);
  EXPECT_NE(server->requests()[0].body.find("step 499:"), std::string::npos);
}

TEST(ReflectEpisode, BadSpecFailsBeforeTheEpisode) {
  ReflectOptions o;
  o.env.task = "reach-v2";
  o.feedback.vlm = "llava";
  EXPECT_THROW(reflect_episode(o), Error);
  o.feedback.vlm = "builtin";
  o.policy = "scripted";
  EXPECT_THROW(reflect_episode(o), Error);
}

// The built-in critic renders no frame, so a mistyped camera would go unnoticed: refused.
TEST(ReflectEpisode, UnknownCameraIsRefusedEvenWithoutFrames) {
  ReflectOptions o;
  o.env.task = "reach-v2";
  o.camera = "topview9";
  try {
    reflect_episode(o);
    FAIL() << "camera 'topview9' was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'topview'"), std::string::npos) << e.what();
  }
  o.camera = "topview";
  EXPECT_TRUE(reflect_episode(o).result.ok());
}

}  // namespace
}  // namespace lagea::feedback
