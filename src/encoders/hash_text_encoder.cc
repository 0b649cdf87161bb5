// `hash`: feature hashing of word n-grams and in-word character n-grams, each n-gram adding a
// signed count to one of `dim` slots (the sign halves collision bias), then L2 normalisation.
// Instructions and reflections that share words and word stems get a high cosine; no weights.
#include <cctype>
#include <cmath>

#include "core/error.h"
#include "encoders/hashing.h"
#include "encoders/text_encoder.h"

namespace lagea::encoders {
namespace {

// Lower-cased runs of letters and digits; bytes >= 0x80 count as letters so UTF-8 words survive.
std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::string current;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c >= 0x80) {
      current += static_cast<char>(std::tolower(c));
    } else if (!current.empty()) {
      out.push_back(std::move(current));
      current.clear();
    }
  }
  if (!current.empty()) out.push_back(std::move(current));
  return out;
}

class HashTextEncoder final : public TextEncoder {
 public:
  explicit HashTextEncoder(const HashTextConfig& config)
      : TextEncoder("hash", config.dim), config_(config) {
    if (config.dim < 1 || config.word_ngrams < 1 || config.char_ngram < 0 ||
        !(config.char_weight >= 0)) {
      fail(
          "hash text encoder: dim {} / word_ngrams {} / char_ngram {} / char_weight {} out of "
          "range (expected >= 1, >= 1, >= 0, >= 0)",
          config.dim, config.word_ngrams, config.char_ngram, config.char_weight);
    }
  }

  Embeddings embed(std::span<const std::string> texts) override {
    Embeddings out(static_cast<int>(texts.size()), dim());
    for (size_t i = 0; i < texts.size(); ++i) embed_one(texts[i], out.row(static_cast<int>(i)));
    return out;
  }

 private:
  void embed_one(const std::string& text, std::span<float> row) const {
    const auto w = words(text);
    // word n-grams, tagged with n so that "a b" (bigram) and a unigram never share a key
    for (int n = 1; n <= config_.word_ngrams; ++n) {
      for (size_t i = 0; i + n <= w.size(); ++i) {
        uint64_t h = fnv1a(&n, sizeof n);
        for (int k = 0; k < n; ++k) h = fnv1a(w[i + k] + ' ', h);
        add(h, 1.0, row);
      }
    }
    // character n-grams of "<word>", so prefixes and suffixes are marked
    const int c = config_.char_ngram;
    for (const auto& word : w) {
      const std::string padded = "<" + word + ">";
      for (size_t i = 0; c > 0 && i + c <= padded.size(); ++i) {
        add(fnv1a(std::string_view(padded).substr(i, c), fnv1a("char")), config_.char_weight, row);
      }
    }
    double norm = 0;
    for (float v : row) norm += static_cast<double>(v) * v;
    if (norm == 0) return;  // no words: the zero vector, cosine 0 with everything
    for (float& v : row) v = static_cast<float>(v / std::sqrt(norm));
  }

  void add(uint64_t hash, double weight, std::span<float> row) const {
    const float sign = (hash >> 63) ? -1.0f : 1.0f;
    row[hash % static_cast<uint64_t>(dim())] += sign * static_cast<float>(weight);
  }

  HashTextConfig config_;
};

}  // namespace

std::unique_ptr<TextEncoder> make_hash_text_encoder(const HashTextConfig& config) {
  return std::make_unique<HashTextEncoder>(config);
}

}  // namespace lagea::encoders
