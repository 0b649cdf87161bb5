// The pipeline's perception stage: the training camera's frame after every env step, rendered
// and embedded. Each replay row gets the frames before and after its action; at an episode's end
// the method gets the episode's frames (for key frames and its stores).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "encoders/embeddings.h"
#include "encoders/image_encoder.h"
#include "experiments/stage_clock.h"
#include "experiments/train_env.h"
#include "learn/archive.h"
#include "shaping/method.h"

namespace lagea::experiments {

struct FrameConfig {
  std::string camera = "";
  int size = 64;

  template <class V>
  void visit(V& v) {
    v("camera", camera,
      "training camera of frames and goal image; empty = the task family's default (Meta-World: "
      "corner2, the reference's)");
    v("size", size, "rendered frame side in px; 64 is cheap and >= the default encoder's input",
      within(8, 2048));
  }
};

class FrameEncoder {
 public:
  // Throws lagea::Error for a bad encoder configuration.
  FrameEncoder(const FrameConfig& config, const encoders::ImageEncoderConfig& encoder,
               const TrainEnv& env);

  int dim() const { return encoder_->dim(); }
  const std::string& camera() const { return camera_; }
  // The task's goal image, rendered and embedded exactly as training frames are: (dim).
  std::vector<float> goal(const TrainEnv& env) const;

  // An episode starts: its reset frame is the first step's before-frame.
  void reset(TrainEnv& env);
  // After an env step: renders and embeds the frame after the action (each a lap of `clock`).
  void step(TrainEnv& env, bool success, StageClock* clock = nullptr);
  std::span<const float> before() const { return before_; }  // (dim) of the last step
  std::span<const float> after() const { return after_; }    // (dim)
  // The episode so far: (T x dim) frames after each action and the T success flags.
  shaping::Episode episode() const;

  // The episode in progress (a resumed run does not render it again).
  void save(learn::ArchiveWriter& out) const;
  void restore(const learn::ArchiveReader& in);

 private:
  std::vector<float> embed(TrainEnv& env) const;

  std::string camera_;
  int size_;
  std::unique_ptr<encoders::ImageEncoder> encoder_;
  std::vector<float> before_, after_;     // (dim) the last step's frames
  std::vector<float> episode_frames_;     // (T x dim) frames after each action of the episode
  std::vector<uint8_t> episode_success_;  // (T)
};

}  // namespace lagea::experiments
