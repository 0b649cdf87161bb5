#include "encoders/text_encoder.h"

#include "core/error.h"

namespace lagea::encoders {

std::unique_ptr<TextEncoder> make_text_encoder(const TextEncoderConfig& config) {
  const std::string& spec = config.spec;
  if (spec == "hash") return make_hash_text_encoder(config.hash);
  const std::string prefix = "openai:";
  if (spec.starts_with(prefix) && spec.size() > prefix.size()) {
    std::string url = spec.substr(prefix.size());
    std::string model;
    if (auto hash = url.find('#'); hash != std::string::npos) {
      model = url.substr(hash + 1);
      url.resize(hash);
    }
    return make_openai_text_encoder(url, model, config.openai);
  }
  fail("text encoder spec '{}' is unknown (expected hash or openai:URL[#model])", spec);
}

}  // namespace lagea::encoders
