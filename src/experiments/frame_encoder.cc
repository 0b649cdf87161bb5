#include "experiments/frame_encoder.h"

#include <torch/torch.h>

namespace lagea::experiments {

FrameEncoder::FrameEncoder(const FrameConfig& config, const encoders::ImageEncoderConfig& encoder,
                           const TrainEnv& env)
    : camera_(config.camera.empty() ? env.default_camera() : config.camera),
      size_(config.size),
      encoder_(encoders::make_image_encoder(encoder)) {}

std::vector<float> FrameEncoder::goal(const TrainEnv& env) const {
  return encoder_->encode(env.goal_image(camera_, size_, size_)).values;
}

std::vector<float> FrameEncoder::embed(TrainEnv& env) const {
  return encoder_->encode(env.render(camera_, size_, size_)).values;
}

void FrameEncoder::reset(TrainEnv& env) {
  after_ = embed(env);
  episode_frames_.clear();
  episode_success_.clear();
}

void FrameEncoder::step(TrainEnv& env, bool success, StageClock* clock) {
  // the frame before this action is the one after the previous action (or the reset frame)
  before_.swap(after_);
  render::Image frame = env.render(camera_, size_, size_);
  if (clock) clock->lap(Stage::kRender);
  after_ = encoder_->encode(frame).values;
  if (clock) clock->lap(Stage::kEncode);
  episode_frames_.insert(episode_frames_.end(), after_.begin(), after_.end());
  episode_success_.push_back(success ? 1 : 0);
}

shaping::Episode FrameEncoder::episode() const {
  auto steps = static_cast<int64_t>(episode_success_.size());
  at::Tensor frames =
      torch::from_blob(const_cast<float*>(episode_frames_.data()), {steps, dim()}, torch::kFloat);
  return {frames.clone(), episode_success_, {}};
}

void FrameEncoder::save(learn::ArchiveWriter& out) const {
  out.put_vector("frames.last", after_);
  out.put_vector("frames.episode", episode_frames_);
  out.put_vector("frames.episode_success", episode_success_);
}

void FrameEncoder::restore(const learn::ArchiveReader& in) {
  after_ = in.get_vector<float>("frames.last");
  episode_frames_ = in.get_vector<float>("frames.episode");
  episode_success_ = in.get_vector<uint8_t>("frames.episode_success");
}

}  // namespace lagea::experiments
