// LIV, and Relay = LIV + relay RL: the reward is r_task + vlm_scale * cos of the raw encoder
// embeddings of the frame after the action and of the instruction.
#include <torch/torch.h>

#include "core/error.h"
#include "shaping/method_base.h"

namespace lagea::shaping {
namespace {

class Liv : public MethodBase {
 public:
  Liv(const MethodArgs& args, bool relay) : MethodBase(args, relay) {
    if (dims_.image != dims_.text) {
      fail("method '{}' needs image and text embeddings of one width, got {} and {}", name_,
           dims_.image, dims_.text);
    }
    declare_fuzzy_columns();
  }
  UpdateResult begin_update(const Batch& batch, int64_t) override {
    check_batch(batch, {.frames = true});
    torch::NoGradGuard no_grad;
    at::Tensor score =
        torch::cosine_similarity(batch.frame_emb_after, instruction_.unsqueeze(0), 1);
    return fuzzy_reward(batch, score);
  }
};

}  // namespace

std::unique_ptr<Method> make_liv(const MethodArgs& args) {
  return std::make_unique<Liv>(args, false);
}

std::unique_ptr<Method> make_relay(const MethodArgs& args) {
  return std::make_unique<Liv>(args, true);
}

}  // namespace lagea::shaping
