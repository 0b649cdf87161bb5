// `torchscript:FILE`: a scripted or traced image tower (LIV, CLIP; see tools/export_image_tower.py)
// fed the preprocessed batch (batch x 3 x size x size). The output dimension is read from one
// forward pass at load time, which also turns a wrong input size into an error right away.
// `fitted:FILE`: the same for a module `lagea fit-encoder` wrote, whose preprocessing and
// provenance come from the metadata inside it.
#include <fmt/format.h>
#include <torch/script.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "encoders/fit_encoder.h"
#include "encoders/image_backends.h"

namespace lagea::encoders {
namespace {

// c10 messages carry a C++ backtrace after the first line; the first line is the useful part.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

torch::jit::Module load_module(const std::string& path,
                               torch::jit::ExtraFilesMap* extra = nullptr) {
  if (!std::filesystem::is_regular_file(path)) {
    fail(
        "TorchScript image encoder '{}': no such file (export one with "
        "tools/export_image_tower.py, or fit one with lagea fit-encoder)",
        path);
  }
  try {
    torch::jit::ExtraFilesMap none;
    auto module = torch::jit::load(path, torch::kCPU, extra ? *extra : none);
    module.eval();
    return module;
  } catch (const c10::Error& e) {
    fail("TorchScript image encoder '{}' cannot be loaded: {}", path, first_line(e.what()));
  }
}

class TorchScriptImageEncoder final : public ImageEncoder {
 public:
  TorchScriptImageEncoder(const std::string& spec, const std::string& path,
                          const TorchScriptImageConfig& config, int batch,
                          torch::jit::Module module)
      : ImageEncoder(spec, 0, batch), config_(config), path_(path), module_(std::move(module)) {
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

struct FittedInfo {
  PreprocessConfig preprocess;
  std::string summary;  // what it is, what it was fitted on, how it probed
};

std::string probe_summary(const nlohmann::json& meta) {
  const auto& probe = meta.at("probe");
  if (probe.empty()) return "not probed";
  const ProbeMeans m = mean_probe(probe);
  return fmt::format("held-out seeds {}..{}: spearman {:.3f}, auc {:.3f}",
                     meta.at("probe_seeds").at(0).get<int64_t>(),
                     meta.at("probe_seeds").at(1).get<int64_t>(), m.fitted_spearman, m.fitted_auc);
}

// The fitted module's metadata; throws lagea::Error when the file is no fitted encoder.
FittedInfo read_fitted(const std::string& path, const torch::jit::ExtraFilesMap& extra) {
  const std::string& text = extra.at(kFittedMetadataName);
  if (text.empty()) {
    fail(
        "image encoder fitted:{}: the module carries no fit-encoder metadata (for other "
        "TorchScript modules use torchscript:FILE)",
        path);
  }
  try {
    const auto meta = nlohmann::json::parse(text);
    const auto& pre = meta.at("preprocess");
    FittedInfo info;
    info.preprocess = {.crop = pre.at("crop").get<std::string>(),
                       .size = pre.at("size").get<int>(),
                       .normalise = pre.at("normalise").get<std::string>()};
    info.summary =
        fmt::format("{}; {} on {} scenes ({} camera); {}", meta.at("what").get<std::string>(),
                    fmt::join(meta.at("tasks").get<std::vector<std::string>>(), ","),
                    meta.at("scenes").get<std::string>(), meta.at("camera").get<std::string>(),
                    probe_summary(meta));
    return info;
  } catch (const nlohmann::json::exception& e) {
    fail("image encoder fitted:{}: its metadata is malformed ({})", path, e.what());
  }
}

}  // namespace

std::unique_ptr<ImageEncoder> make_torchscript_image_encoder(const std::string& path,
                                                             const TorchScriptImageConfig& config,
                                                             int batch) {
  return std::make_unique<TorchScriptImageEncoder>("torchscript:" + path, path, config, batch,
                                                   load_module(path));
}

std::unique_ptr<ImageEncoder> make_fitted_image_encoder(const std::string& path, int batch) {
  torch::jit::ExtraFilesMap extra{{kFittedMetadataName, ""}};
  auto module = load_module(path, &extra);
  const FittedInfo info = read_fitted(path, extra);
  // said once at load, so that no number made with it passes for a pretrained model's
  fmt::print(stderr, "lagea: image encoder fitted:{}: {}\n", path, info.summary);
  const TorchScriptImageConfig config{.preprocess = info.preprocess};
  return std::make_unique<TorchScriptImageEncoder>("fitted:" + path, path, config, batch,
                                                   std::move(module));
}

}  // namespace lagea::encoders
