// Projection heads E_i (image), E_t (instruction), E_f (feedback): Linear(in, hidden) -> ReLU ->
// Linear(hidden, out), outputs L2-normalised, trained by one Adam.
#pragma once

#include <ATen/core/Tensor.h>

#include <cstdint>
#include <memory>

#include "learn/mlp.h"
#include "shaping/config.h"

namespace torch::serialize {
class OutputArchive;
class InputArchive;
}  // namespace torch::serialize

namespace lagea::shaping {

// Input widths of the frozen encoders.
struct Dims {
  int64_t image = 1024;    // LIV image embedding
  int64_t text = 1024;     // LIV text embedding of the instruction
  int64_t feedback = 768;  // GPT-2 embedding of the reflection
};

class ProjectionHeads {
 public:
  // Weights drawn from `seed` (torch's default Linear bounds, +-1/sqrt(fan_in)).
  ProjectionHeads(const Dims& dims, const HeadConfig& config, uint64_t seed);
  ~ProjectionHeads();
  ProjectionHeads(ProjectionHeads&&) noexcept;
  ProjectionHeads& operator=(ProjectionHeads&&) noexcept;

  // (B x in) -> (B x out) unit rows; a 1-D input is treated as one row and returns (out).
  at::Tensor image(const at::Tensor& x) const;
  at::Tensor text(const at::Tensor& x) const;
  at::Tensor feedback(const at::Tensor& x) const;

  // E_i's forward pass over x (B x in) done now, outside autograd, for image(pass) later.
  struct ImagePass {
    at::Tensor x;
    learn::MlpPass mlp;
  };
  ImagePass image_ahead(const at::Tensor& x) const;
  // image(x) from its pass done ahead, the heads not stepped since: the same values and
  // gradients, its graph built now, as image(x) here would build it.
  at::Tensor image(const ImagePass& pass) const;

  // One Adam step on `loss` (zeroes gradients first).
  void step(const at::Tensor& loss);

  // Parameters and optimiser state, for checkpoints. load throws c10::Error on a mismatch.
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lagea::shaping
