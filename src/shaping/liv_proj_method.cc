// LIV-Proj: LIV through randomly initialised projection heads that are never trained.
#include <torch/torch.h>

#include "shaping/method_base.h"

namespace lagea::shaping {
namespace {

class LivProj : public MethodBase {
 public:
  explicit LivProj(const MethodArgs& args)
      : MethodBase(args, false),
        heads_(dims_, config_.heads, Rng::derive(seed_, kHeadStream).next_u64()) {
    declare_fuzzy_columns();
  }
  UpdateResult begin_update(const Batch& batch, int64_t) override {
    check_batch(batch, {.frames = true});
    torch::NoGradGuard no_grad;
    at::Tensor score = heads_.image(batch.frame_emb_after).matmul(heads_.text(instruction_));
    return fuzzy_reward(batch, score);
  }

 private:
  ProjectionHeads heads_;
};

}  // namespace

std::unique_ptr<Method> make_liv_proj(const MethodArgs& args) {
  return std::make_unique<LivProj>(args);
}

}  // namespace lagea::shaping
