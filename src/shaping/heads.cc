#include "shaping/heads.h"

#include <torch/torch.h>

#include "core/error.h"
#include "core/rng.h"
#include "learn/adam_state.h"
#include "learn/fused_updates.h"
#include "learn/mlp.h"
#include "shaping/state_archive.h"

namespace lagea::shaping {
namespace {

torch::nn::Sequential make_mlp(int64_t in, const HeadConfig& c, at::Generator& gen) {
  torch::nn::Sequential mlp(torch::nn::Linear(in, c.hidden), torch::nn::ReLU(),
                            torch::nn::Linear(c.hidden, c.out));
  learn::init_uniform(*mlp, gen);
  return mlp;
}

// The Sequential holds the parameters (and names them in checkpoints); learn::mlp computes.
std::vector<at::Tensor> layers(torch::nn::Sequential mlp) {  // a shared handle
  const auto& first = *mlp[0]->as<torch::nn::LinearImpl>();
  const auto& second = *mlp[2]->as<torch::nn::LinearImpl>();
  return {first.weight, first.bias, second.weight, second.bias};
}

at::Tensor unit_rows(const at::Tensor& y) {
  return torch::nn::functional::normalize(
      y, torch::nn::functional::NormalizeFuncOptions().dim(1).eps(1e-8));
}

at::Tensor project(torch::nn::Sequential mlp, const at::Tensor& x, learn::GemmPrecision precision) {
  bool vector = x.dim() == 1;
  at::Tensor rows = vector ? x.unsqueeze(0) : x;
  at::Tensor z = unit_rows(learn::mlp(rows, layers(mlp), precision));
  return vector ? z.squeeze(0) : z;
}

}  // namespace

struct ProjectionHeads::Impl {
  torch::nn::Sequential image, text, feedback;
  std::unique_ptr<torch::optim::Adam> adam;
  learn::GemmPrecision precision = learn::GemmPrecision::fp32;
};

ProjectionHeads::ProjectionHeads(const Dims& dims, const HeadConfig& config, uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(Rng(seed).next_u64());
  impl_->precision = learn::gemm_precision(config.bf16_gemm);
  impl_->image = make_mlp(dims.image, config, gen);
  impl_->text = make_mlp(dims.text, config, gen);
  impl_->feedback = make_mlp(dims.feedback, config, gen);
  std::vector<at::Tensor> params;
  for (auto* m : {&impl_->image, &impl_->text, &impl_->feedback}) {
    for (auto& p : (*m)->parameters()) params.push_back(p);
  }
  impl_->adam = std::make_unique<torch::optim::Adam>(params, torch::optim::AdamOptions(config.lr));
}

ProjectionHeads::~ProjectionHeads() = default;
ProjectionHeads::ProjectionHeads(ProjectionHeads&&) noexcept = default;
ProjectionHeads& ProjectionHeads::operator=(ProjectionHeads&&) noexcept = default;

at::Tensor ProjectionHeads::image(const at::Tensor& x) const {
  return project(impl_->image, x, impl_->precision);
}
at::Tensor ProjectionHeads::text(const at::Tensor& x) const {
  return project(impl_->text, x, impl_->precision);
}
at::Tensor ProjectionHeads::feedback(const at::Tensor& x) const {
  return project(impl_->feedback, x, impl_->precision);
}

ProjectionHeads::ImagePass ProjectionHeads::image_ahead(const at::Tensor& x) const {
  LAGEA_CHECK(x.dim() == 2);
  return {x, learn::mlp_ahead(x, layers(impl_->image), impl_->precision)};
}
at::Tensor ProjectionHeads::image(const ImagePass& pass) const {
  return unit_rows(learn::mlp(pass.mlp, pass.x, layers(impl_->image)));
}

void ProjectionHeads::step(const at::Tensor& loss) {
  impl_->adam->zero_grad();
  loss.backward();
  learn::adam_step(*impl_->adam);
}

void ProjectionHeads::save(torch::serialize::OutputArchive& archive) const {
  for (auto [name, m] : {std::pair{"image", &impl_->image}, std::pair{"text", &impl_->text},
                         std::pair{"feedback", &impl_->feedback}}) {
    write_nested(archive, name, [m](auto& sub) { (*m)->save(sub); });
  }
  write_nested(archive, "adam", [this](auto& sub) { learn::save_adam(*impl_->adam, sub); });
}

void ProjectionHeads::load(torch::serialize::InputArchive& archive) {
  for (auto [name, m] : {std::pair{"image", &impl_->image}, std::pair{"text", &impl_->text},
                         std::pair{"feedback", &impl_->feedback}}) {
    read_nested(archive, name, [m](auto& sub) { (*m)->load(sub); });
  }
  read_nested(archive, "adam", [this](auto& sub) { learn::load_adam(*impl_->adam, sub); });
}

}  // namespace lagea::shaping
