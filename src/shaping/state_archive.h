// Method state in torch archives, for checkpoints that resume a run exactly: scalars and text
// (RNG states) stored as tensors beside the heads' own tensors.
#pragma once

#include <torch/torch.h>

#include <string>

namespace lagea::shaping {

inline void write_number(torch::serialize::OutputArchive& out, const std::string& key, double v) {
  out.write(key, torch::tensor({v}, torch::kDouble));
}

inline double read_number(torch::serialize::InputArchive& in, const std::string& key) {
  at::Tensor t;
  in.read(key, t);
  return t.item<double>();
}

inline void write_text(torch::serialize::OutputArchive& out, const std::string& key,
                       const std::string& text) {
  at::Tensor bytes = torch::empty({static_cast<int64_t>(text.size())}, torch::kUInt8);
  std::copy(text.begin(), text.end(), bytes.data_ptr<uint8_t>());
  out.write(key, bytes);
}

inline std::string read_text(torch::serialize::InputArchive& in, const std::string& key) {
  at::Tensor t;
  in.read(key, t);
  t = t.contiguous();
  const auto* p = reinterpret_cast<const char*>(t.data_ptr<uint8_t>());
  return {p, p + t.numel()};
}

// A nested archive under `key`, written by `fill(sub)`.
template <class Fill>
void write_nested(torch::serialize::OutputArchive& out, const std::string& key, Fill&& fill) {
  torch::serialize::OutputArchive sub;
  fill(sub);
  out.write(key, sub);
}

template <class Use>
void read_nested(torch::serialize::InputArchive& in, const std::string& key, Use&& use) {
  torch::serialize::InputArchive sub;
  in.read(key, sub);
  use(sub);
}

}  // namespace lagea::shaping
