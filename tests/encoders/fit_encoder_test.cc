// lagea fit-encoder: the fitted module is the network that was trained (TorchScript round trip),
// fitting is deterministic for a seed, and a short fit on reach at 48 px beats the untrained
// network on held-out seeds.
#include "encoders/fit_encoder.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "encoders/fitted_network.h"
#include "encoders/image_encoder.h"
#include "encoders/threads.h"
#include "test_images.h"

namespace lagea::encoders {
namespace {

namespace fs = std::filesystem;

fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() / ("fit_encoder_test_" + name);
}

// A small fit on reach: 48-px frames, a few episodes; one libtorch thread for determinism.
FitConfig tiny_fit(int steps, int episodes = 4) {
  FitConfig c;
  c.data.env.task = "reach";
  c.data.size = 48;
  c.data.episodes = episodes;
  c.probe_episodes = 2;
  c.steps = steps;
  c.batch = 16;
  return c;
}

std::vector<render::Image> frames() {
  return {testing::scene(48, 4, 6, 10), testing::scene(48, 30, 20, 10),
          testing::scene(64, 10, 40, 12)};
}

TEST(FittedNetwork, TheSavedModuleGivesTheTrainedNetworksEmbeddings) {
  auto network = make_fitted_network(FittedNetworkConfig{}, 48, 7);
  set_mean_frame(network, torch::linspace(-1, 1, 3 * 48 * 48).reshape({3, 48, 48}));
  const fs::path path = temp_path("roundtrip.pt");
  network.save(path.string());
  ImageEncoderConfig config{.spec = "torchscript:" + path.string()};
  config.torchscript.preprocess = {.crop = "none", .size = 48, .normalise = "clip"};
  auto encoder = make_image_encoder(config);
  ASSERT_EQ(encoder->dim(), FittedNetworkConfig{}.dim);
  const auto f = frames();
  const auto loaded = encoder->encode(f);
  auto x = torch::empty({3, 3, 48, 48});
  preprocess(f, config.torchscript.preprocess, x.data_ptr<float>());
  c10::InferenceMode guard;
  const auto direct = run_network(network, x).contiguous();
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < encoder->dim(); ++k) {
      ASSERT_EQ(loaded.row(i)[k], direct[i][k].item<float>()) << "frame " << i << " value " << k;
    }
  }
  fs::remove(path);
}

TEST(FittedNetwork, RefusesFramesTooSmallForItsConvolutions) {
  EXPECT_THROW(make_fitted_network(FittedNetworkConfig{}, 35, 1), Error);
  EXPECT_EQ(fitted_feature_side(84), 7);
  EXPECT_EQ(fitted_feature_side(36), 1);
  EXPECT_EQ(fitted_feature_side(35), 0);
}

TEST(FitEncoder, IsDeterministicForASeedAndWritesItsMetadata) {
  set_torch_threads(1);
  const fs::path a = temp_path("a.pt"), b = temp_path("b.pt"), c = temp_path("c.pt");
  FitConfig config = tiny_fit(6);
  std::FILE* log = std::tmpfile();
  const auto ra = fit_encoder(config, {"reach"}, a, log);
  const auto rb = fit_encoder(config, {"reach"}, b, log);
  config.decay = false;  // a constant step size: the same first update, different later ones
  const auto rd = fit_encoder(config, {"reach"}, c, log);
  EXPECT_EQ(ra.losses.front().total, rd.losses.front().total);
  EXPECT_NE(ra.losses.back().total, rd.losses.back().total);
  config.decay = true;
  config.subtract_mean_frame = false;  // the input as it is: another first update
  const auto rm = fit_encoder(config, {"reach"}, c, log);
  EXPECT_NE(ra.losses.front().total, rm.losses.front().total);
  config.subtract_mean_frame = true;
  config.seed = 2;
  const auto rc = fit_encoder(config, {"reach"}, c, log);
  std::fclose(log);
  ASSERT_EQ(ra.losses.size(), 6u);  // a point per tenth of the updates, at least one update each
  for (size_t i = 0; i < ra.losses.size(); ++i) {
    EXPECT_EQ(ra.losses[i].total, rb.losses[i].total) << "point " << i;
  }
  EXPECT_NE(ra.losses.back().total, rc.losses.back().total);
  auto ea = make_image_encoder({.spec = "fitted:" + a.string()})->encode(frames());
  auto eb = make_image_encoder({.spec = "fitted:" + b.string()})->encode(frames());
  EXPECT_EQ(ea.values, eb.values);

  // the metadata beside the module: provenance, seeds, losses, held-out probe scores
  std::ifstream in(a.string() + ".json");
  const auto meta = nlohmann::json::parse(in);
  EXPECT_NE(meta["what"].get<std::string>().find("not a pretrained LIV"), std::string::npos);
  EXPECT_EQ(meta["tasks"], nlohmann::json::array({"reach-v2"}));
  EXPECT_EQ(meta["train_seeds"], nlohmann::json::array({1000, 1003}));
  EXPECT_EQ(meta["probe_seeds"], nlohmann::json::array({0, 1}));
  EXPECT_EQ(meta["preprocess"]["size"], 48);
  EXPECT_EQ(meta["losses"].size(), 6u);
  ASSERT_EQ(meta["probe"].size(), 1u);
  EXPECT_EQ(meta["probe"][0]["fitted"]["spearman"].get<double>(), ra.probe[0].fitted.spearman);
  for (const auto& p : {a, b, c}) {
    fs::remove(p);
    fs::remove(p.string() + ".json");
  }
}

// reach's expert succeeds after ~25-30 steps: a time scale above that changes nothing, one
// below it draws other transitions.
TEST(FitEncoder, ScalesTheTimeOnlyOfExpertsSlowerThanTheTimeScale) {
  set_torch_threads(1);
  const fs::path path = temp_path("scaled.pt");
  FitConfig config = tiny_fit(6);
  std::FILE* log = std::tmpfile();
  config.time_scale = 0;
  const auto unscaled = fit_encoder(config, {"reach"}, path, log);
  config.time_scale = 1000;
  const auto above = fit_encoder(config, {"reach"}, path, log);
  config.time_scale = 8;
  const auto below = fit_encoder(config, {"reach"}, path, log);
  std::fclose(log);
  for (size_t i = 0; i < unscaled.losses.size(); ++i) {
    EXPECT_EQ(unscaled.losses[i].total, above.losses[i].total) << "point " << i;
  }
  EXPECT_NE(unscaled.losses.front().total, below.losses.front().total);
  fs::remove(path);
  fs::remove(path.string() + ".json");
}

TEST(FitEncoder, AShortFitTracksProgressBetterThanTheUntrainedNetwork) {
  set_torch_threads(1);
  const fs::path untrained = temp_path("untrained.pt"), fitted = temp_path("fitted.pt");
  std::FILE* log = std::tmpfile();
  const auto before = fit_encoder(tiny_fit(1, 8), {"reach"}, untrained, log);
  const auto after = fit_encoder(tiny_fit(1000, 8), {"reach"}, fitted, log);
  std::fclose(log);
  // same held-out frames (seeds 0, 1), so the scores compare directly
  EXPECT_GT(after.probe[0].fitted.spearman, before.probe[0].fitted.spearman + 0.1)
      << "untrained " << before.probe[0].fitted.spearman << ", fitted "
      << after.probe[0].fitted.spearman;
  EXPECT_LT(after.losses.back().image, after.losses.front().image);
  for (const auto& p : {untrained, fitted}) {
    fs::remove(p);
    fs::remove(p.string() + ".json");
  }
}

TEST(FitEncoder, RefusesTrainingSeedsThatOverlapTheProbesSeeds) {
  FitConfig config = tiny_fit(1);
  config.data.env.seed = 1;  // seeds 1..4 against held-out 0..1
  try {
    fit_encoder(config, {"reach"}, temp_path("never.pt"), stdout);
    FAIL() << "expected lagea::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("overlap the held-out probe seeds"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(temp_path("never.pt")));
}

TEST(FittedImageEncoder, RefusesAModuleWithoutFitMetadata) {
  const std::string fixture = std::string(LAGEA_ENCODER_TEST_DATA) + "/tiny_linear.pt";
  try {
    make_image_encoder({.spec = "fitted:" + fixture});
    FAIL() << "expected lagea::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no fit-encoder metadata"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_image_encoder({.spec = "fitted:/nonexistent/x.pt"}), Error);
}

}  // namespace
}  // namespace lagea::encoders
