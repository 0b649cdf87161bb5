#include "learn/adam_state.h"

#include <string>

#include "core/error.h"

namespace lagea::learn {
namespace {

const std::vector<at::Tensor>& params(const torch::optim::Adam& adam) {
  LAGEA_CHECK(adam.param_groups().size() == 1);  // every optimizer here has one group
  return adam.param_groups()[0].params();
}

}  // namespace

std::string adam_state_key(const at::Tensor& param) {
  return c10::guts::to_string(param.unsafeGetTensorImpl());
}

void save_adam(const torch::optim::Adam& adam, torch::serialize::OutputArchive& out) {
  const auto& ps = params(adam);
  for (size_t i = 0; i < ps.size(); ++i) {
    auto it = adam.state().find(adam_state_key(ps[i]));
    if (it == adam.state().end()) continue;
    const auto& s = static_cast<const torch::optim::AdamParamState&>(*it->second);
    std::string key = std::to_string(i) + ".";
    out.write(key + "step", torch::tensor(s.step(), torch::kLong));
    out.write(key + "exp_avg", s.exp_avg());
    out.write(key + "exp_avg_sq", s.exp_avg_sq());
    if (s.max_exp_avg_sq().defined()) out.write(key + "max_exp_avg_sq", s.max_exp_avg_sq());
  }
}

void load_adam(torch::optim::Adam& adam, torch::serialize::InputArchive& in) {
  const auto& ps = params(adam);
  adam.state().clear();
  for (size_t i = 0; i < ps.size(); ++i) {
    std::string key = std::to_string(i) + ".";
    at::Tensor step, exp_avg, exp_avg_sq, max_exp_avg_sq;
    if (!in.try_read(key + "step", step)) continue;
    in.read(key + "exp_avg", exp_avg);
    in.read(key + "exp_avg_sq", exp_avg_sq);
    auto s = std::make_unique<torch::optim::AdamParamState>();
    s->step(step.item<int64_t>());
    s->exp_avg(exp_avg);
    s->exp_avg_sq(exp_avg_sq);
    if (in.try_read(key + "max_exp_avg_sq", max_exp_avg_sq)) s->max_exp_avg_sq(max_exp_avg_sq);
    adam.state()[adam_state_key(ps[i])] = std::move(s);
  }
}

}  // namespace lagea::learn
