// Text encoders: strings -> one float vector per string (count x dim), chosen by a spec string:
//
//   hash                 hashed word and character n-gram features (weightless, 768-D)
//   openai:URL[#model]   an OpenAI-compatible /v1/embeddings endpoint (llama.cpp --embeddings,
//                        vLLM, Ollama, text-embeddings-inference): GPT-2, BGE, MPNet, ...
#pragma once

#include <memory>
#include <span>
#include <string>

#include "core/bounds.h"
#include "encoders/embeddings.h"
#include "net/http_client.h"

namespace lagea::encoders {

struct HashTextConfig {
  int dim = 768;
  int word_ngrams = 2;
  int char_ngram = 3;
  double char_weight = 0.5;

  template <class V>
  void visit(V& v) {
    v("dim", dim, "GPT-2 base's width, so heads are shaped as with the paper's encoder",
      at_least(1));
    v("word_ngrams", word_ngrams, "longest word n-gram: bigrams tell word order apart",
      at_least(1));
    v("char_ngram", char_ngram, "character n-gram length inside words (0: none)", at_least(0));
    v("char_weight", char_weight, "weight of character n-grams relative to words", at_least(0));
  }
};

struct OpenAiEmbeddingsConfig {
  int batch = 32;
  net::HttpConfig http{.read_timeout_s = 30.0};  // an embedding takes milliseconds to seconds

  template <class V>
  void visit(V& v) {
    v("batch", batch, "inputs per request: servers cap batch size", at_least(1));
    v.section("http", http);
  }
};

struct TextEncoderConfig {
  std::string spec = "hash";
  HashTextConfig hash;
  OpenAiEmbeddingsConfig openai;

  template <class V>
  void visit(V& v) {
    v("spec", spec, "hash | openai:URL[#model] (see docs/encoders.md)");
    v.section("hash", hash);
    v.section("openai", openai);
  }
};

class TextEncoder {
 public:
  virtual ~TextEncoder() = default;
  const std::string& spec() const { return spec_; }
  int dim() const { return dim_; }

  // (texts.size() x dim). Throws lagea::Error when a backend fails (server down, bad reply).
  virtual Embeddings embed(std::span<const std::string> texts) = 0;
  Embeddings embed(const std::string& text) { return embed(std::span(&text, 1)); }

 protected:
  TextEncoder(std::string spec, int dim) : spec_(std::move(spec)), dim_(dim) {}
  void set_dim(int dim) { dim_ = dim; }

 private:
  std::string spec_;
  int dim_;
};

// Throws lagea::Error for an unknown spec or bad config. An openai backend sends one request
// here to learn the dimension, so an unreachable server fails at start, not mid-run.
std::unique_ptr<TextEncoder> make_text_encoder(const TextEncoderConfig& config);

std::unique_ptr<TextEncoder> make_hash_text_encoder(const HashTextConfig& config);
// url: server root or an OpenAI-style base ending in /v1; model may be empty (server default).
std::unique_ptr<TextEncoder> make_openai_text_encoder(const std::string& url,
                                                      const std::string& model,
                                                      const OpenAiEmbeddingsConfig& config);

}  // namespace lagea::encoders
