#include "encoders/embedding_cache.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "encoders/hashing.h"

namespace lagea::encoders {

std::string image_key(const render::Image& image) {
  return fmt::format("image:{}x{}:{:016x}", image.width, image.height,
                     fnv1a(image.rgb.data(), image.rgb.size()));
}

template <typename Item, typename Embed>
Embeddings EmbeddingCache::lookup(std::span<const Item> items, const std::vector<std::string>& keys,
                                  int dim, Embed embed) {
  // the first occurrence of each unknown key is embedded; repeats within the call are hits
  std::vector<Item> missing;
  std::vector<std::string> missing_keys;
  for (size_t i = 0; i < items.size(); ++i) {
    const bool known =
        entries_.count(keys[i]) ||
        std::find(missing_keys.begin(), missing_keys.end(), keys[i]) != missing_keys.end();
    if (known) continue;
    missing.push_back(items[i]);
    missing_keys.push_back(keys[i]);
  }
  if (!missing.empty()) {
    Embeddings fresh = embed(std::span<const Item>(missing));
    for (size_t m = 0; m < missing.size(); ++m) {
      auto row = fresh.row(static_cast<int>(m));
      entries_[missing_keys[m]].assign(row.begin(), row.end());
    }
  }
  misses_ += static_cast<int64_t>(missing.size());
  hits_ += static_cast<int64_t>(items.size() - missing.size());
  Embeddings out(static_cast<int>(items.size()), dim);
  for (size_t i = 0; i < items.size(); ++i) {
    const auto& v = entries_.at(keys[i]);
    std::copy(v.begin(), v.end(), out.row(static_cast<int>(i)).begin());
  }
  return out;
}

Embeddings EmbeddingCache::text(std::span<const std::string> texts) {
  LAGEA_CHECK(text_ != nullptr);
  std::vector<std::string> keys;
  for (const auto& t : texts) keys.push_back("text:" + t);
  return lookup(texts, keys, text_->dim(),
                [this](std::span<const std::string> m) { return text_->embed(m); });
}

Embeddings EmbeddingCache::image(std::span<const render::Image> images) {
  LAGEA_CHECK(image_ != nullptr);
  std::vector<std::string> keys;
  for (const auto& im : images) keys.push_back(image_key(im));
  return lookup(images, keys, image_->dim(),
                [this](std::span<const render::Image> m) { return image_->encode(m); });
}

}  // namespace lagea::encoders
