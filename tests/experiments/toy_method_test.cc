// A method added through the table alone trains through the whole loop, its column in the log.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "experiments/trainer.h"
#include "shaping/methods.h"

namespace lagea::shaping {
void register_toy_method();  // toy_method.cc
}

namespace lagea::experiments {
namespace {

TEST(MethodTable, AMethodAddedThroughTheTableTrains) {
  shaping::register_toy_method();
  EXPECT_THROW(shaping::register_toy_method(), Error);  // one name, one method
  shaping::MethodSpec blind{
      "blind", "feedback without frames", {.feedback = true}, [](const shaping::MethodArgs&) {
        return nullptr;
      }};
  EXPECT_THROW(shaping::register_method(blind), Error);
  TrainOptions o;
  configure(o.config, "",
            {"train.method=toy", "env.task=reach", "env.variant=fixed", "frames.size=16",
             "image_encoder.pixels.preprocess.size=8", "sac.hidden=32", "sac.batch_size=32",
             "replay.capacity=2000", "train.warmup=300", "train.steps=700", "eval.every=100000"});
  o.run_dir = std::filesystem::temp_directory_path() / "lagea_toy_method";
  std::filesystem::remove_all(o.run_dir);
  o.out = nullptr;
  RunDir dir{o.run_dir};
  TrainResult r = train(std::move(o));
  EXPECT_EQ(r.steps, 700);
  CsvTable metrics = read_csv(dir.metrics());
  ASSERT_EQ(metrics.rows.size(), 1u);
  EXPECT_TRUE(std::isfinite(metrics.rows[0][metrics.column("brightness")]));
  EXPECT_TRUE(std::isfinite(metrics.rows[0][metrics.column("critic_loss")]));
  std::filesystem::remove_all(dir.root);
}

}  // namespace
}  // namespace lagea::experiments
