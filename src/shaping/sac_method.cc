// Plain SAC: the task reward only, no frames, no feedback.
#include "shaping/method_base.h"

namespace lagea::shaping {
namespace {

class Sac : public MethodBase {
 public:
  explicit Sac(const MethodArgs& args) : MethodBase(args, false) {}
  UpdateResult begin_update(const Batch& batch, int64_t) override {
    check_batch(batch, {});
    return {batch.r_task.detach().clone(), Stats(columns_), {}};
  }
};

}  // namespace

std::unique_ptr<Method> make_sac(const MethodArgs& args) { return std::make_unique<Sac>(args); }

}  // namespace lagea::shaping
