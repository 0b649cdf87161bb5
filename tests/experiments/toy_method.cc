// A throwaway method, added the way docs/shaping.md#adding-a-method says: this one file and one
// table line (here a register_method call, as an extension outside the built-in table does).
// Its reward: the task reward plus 0.1 * the mean of the frame embedding after the action.
#include <torch/torch.h>

#include "shaping/method_base.h"

namespace lagea::shaping {
namespace {

class Toy : public MethodBase {
 public:
  explicit Toy(const MethodArgs& args)
      : MethodBase(args, false), brightness_(columns_.add("brightness")) {}
  UpdateResult begin_update(const Batch& batch, int64_t) override {
    check_batch(batch, {.frames = true});
    at::Tensor score = batch.frame_emb_after.mean(1);
    UpdateResult out{(batch.r_task + 0.1 * score).detach(), Stats(columns_), {}};
    out.stats.set(brightness_, score.mean().item<double>());
    return out;
  }

 private:
  Column brightness_;
};

}  // namespace

void register_toy_method() {
  register_method({"toy",
                   "task reward + 0.1 * mean frame embedding (a test)",
                   {.frames = true},
                   [](const MethodArgs& args) { return std::make_unique<Toy>(args); }});
}

}  // namespace lagea::shaping
