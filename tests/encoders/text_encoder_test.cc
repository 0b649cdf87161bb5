#include "encoders/text_encoder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace lagea::encoders {
namespace {

double norm(std::span<const float> v) {
  double s = 0;
  for (float x : v) s += static_cast<double>(x) * x;
  return std::sqrt(s);
}

TEST(HashTextEncoder, UnitVectorsOfTheConfiguredDim) {
  auto encoder = make_text_encoder({});
  EXPECT_EQ(encoder->spec(), "hash");
  EXPECT_EQ(encoder->dim(), 768);
  std::vector<std::string> texts = {"Open a drawer.", "Press a button from the top."};
  auto e = encoder->embed(texts);
  ASSERT_EQ(e.rows, 2);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(norm(e.row(i)), 1.0, 1e-5);
}

TEST(HashTextEncoder, DeterministicAcrossInstances) {
  std::vector<std::string> texts = {"Insert the peg into the side hole.", "failed_grasp"};
  EXPECT_EQ(make_text_encoder({})->embed(texts).values, make_text_encoder({})->embed(texts).values);
}

TEST(HashTextEncoder, SharedWordsAndStemsAreCloser) {
  auto encoder = make_text_encoder({});
  auto e = encoder->embed(std::vector<std::string>{
      "Open a drawer.", "The gripper opened the drawer", "Press a button from the top."});
  EXPECT_GT(cosine(e.row(0), e.row(1)), cosine(e.row(0), e.row(2)) + 0.1);
}

TEST(HashTextEncoder, CaseAndPunctuationDoNotMatterButWordOrderDoes) {
  auto encoder = make_text_encoder({});
  auto e =
      encoder->embed(std::vector<std::string>{"Push the puck.", "push THE puck", "the puck push"});
  EXPECT_NEAR(cosine(e.row(0), e.row(1)), 1.0, 1e-6);
  EXPECT_LT(cosine(e.row(0), e.row(2)), 0.99);  // same words, different bigrams
  EXPECT_GT(cosine(e.row(0), e.row(2)), 0.5);
}

TEST(HashTextEncoder, TextWithoutWordsIsTheZeroVector) {
  auto e = make_text_encoder({})->embed(std::string("  ?! "));
  EXPECT_EQ(norm(e.row(0)), 0.0);
}

TEST(HashTextEncoder, DimIsConfigurable) {
  TextEncoderConfig config;
  config.hash.dim = 64;
  EXPECT_EQ(make_text_encoder(config)->embed(std::string("reach")).dim, 64);
  config.hash.dim = 0;
  EXPECT_THROW(make_text_encoder(config), Error);
}

TEST(TextEncoder, UnknownSpecIsAnError) {
  EXPECT_THROW(make_text_encoder({.spec = "gpt2"}), Error);
  EXPECT_THROW(make_text_encoder({.spec = "openai:"}), Error);
}

}  // namespace
}  // namespace lagea::encoders
