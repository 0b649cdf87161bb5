// `torchscript:FILE`: a scripted or traced image tower (LIV, CLIP; see tools/export_image_tower.py)
// fed the preprocessed batch (batch x 3 x size x size). The output dimension is read from one
// forward pass at load time, which also turns a wrong input size into an error right away.
#include <torch/script.h>

#include <filesystem>

#include "core/error.h"
#include "encoders/image_backends.h"

namespace lagea::encoders {
namespace {

// c10 messages carry a C++ backtrace after the first line; the first line is the useful part.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

torch::jit::Module load_module(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    fail(
        "TorchScript image encoder '{}': no such file (export one with "
        "tools/export_image_tower.py)",
        path);
  }
  try {
    auto module = torch::jit::load(path, torch::kCPU);
    module.eval();
    return module;
  } catch (const c10::Error& e) {
    fail("TorchScript image encoder '{}' cannot be loaded: {}", path, first_line(e.what()));
  }
}

class TorchScriptImageEncoder final : public ImageEncoder {
 public:
  TorchScriptImageEncoder(const std::string& path, const TorchScriptImageConfig& config, int batch)
      : ImageEncoder("torchscript:" + path, 0, batch),
        config_(config),
        path_(path),
        module_(load_module(path)) {
    validate(config.preprocess);
    const int64_t s = config.preprocess.size;
    auto probe = run(torch::zeros({1, 3, s, s}));
    set_dim(static_cast<int>(probe.size(1)));
  }

 private:
  void encode_batch(std::span<const render::Image> frames, float* out) override {
    const int64_t n = static_cast<int64_t>(frames.size()), s = config_.preprocess.size;
    auto x = torch::empty({n, 3, s, s});
    preprocess(frames, config_.preprocess, x.data_ptr<float>());
    auto y = run(x);
    if (y.size(1) != dim()) {
      fail("TorchScript image encoder '{}' returned {} values per frame, {} at load time", path_,
           y.size(1), dim());
    }
    std::memcpy(out, y.data_ptr<float>(), sizeof(float) * n * dim());
  }

  // Forward pass -> contiguous float (batch x dim); any module failure becomes a lagea::Error.
  torch::Tensor run(const torch::Tensor& x) {
    c10::InferenceMode guard;
    torch::jit::IValue result;
    try {
      result = module_.forward({x});
    } catch (const std::exception& e) {
      fail(
          "TorchScript image encoder '{}' failed on a ({} x 3 x {} x {}) input: {} (check "
          "torchscript.preprocess.size)",
          path_, x.size(0), x.size(2), x.size(3), first_line(e.what()));
    }
    if (!result.isTensor()) {
      fail("TorchScript image encoder '{}' returned a {}, expected a (batch x dim) tensor", path_,
           result.tagKind());
    }
    auto y = result.toTensor();
    if (y.dim() < 2 || y.size(0) != x.size(0)) {
      fail("TorchScript image encoder '{}' returned shape {}, expected ({} x dim)", path_,
           fmt::format("{}", fmt::join(y.sizes(), "x")), x.size(0));
    }
    return y.flatten(1).to(torch::kFloat).contiguous();
  }

  TorchScriptImageConfig config_;
  std::string path_;
  torch::jit::Module module_;
};

}  // namespace

std::unique_ptr<ImageEncoder> make_torchscript_image_encoder(const std::string& path,
                                                             const TorchScriptImageConfig& config,
                                                             int batch) {
  return std::make_unique<TorchScriptImageEncoder>(path, config, batch);
}

}  // namespace lagea::encoders
