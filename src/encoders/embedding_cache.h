// Remembers embeddings so nothing is embedded twice: texts (instructions, repeated reflection
// summaries) keyed by their exact string, goal images keyed by a hash of size and pixels. Misses
// of one call are embedded together in one batch. One cache per encoder pair of a run; training
// frames are not cached (each is new).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "encoders/image_encoder.h"
#include "encoders/text_encoder.h"

namespace lagea::encoders {

class EmbeddingCache {
 public:
  // Either encoder may be null when only the other kind is cached; both must outlive the cache.
  EmbeddingCache(TextEncoder* text, ImageEncoder* image) : text_(text), image_(image) {}

  Embeddings text(std::span<const std::string> texts);
  Embeddings image(std::span<const render::Image> images);

  int64_t hits() const { return hits_; }
  int64_t misses() const { return misses_; }
  size_t size() const { return entries_.size(); }

 private:
  // Looks up every key, embeds the missing items in one call to `embed`, stores them.
  template <typename Item, typename Embed>
  Embeddings lookup(std::span<const Item> items, const std::vector<std::string>& keys, int dim,
                    Embed embed);

  TextEncoder* text_;
  ImageEncoder* image_;
  std::unordered_map<std::string, std::vector<float>> entries_;  // key -> (dim)
  int64_t hits_ = 0;
  int64_t misses_ = 0;
};

// "image:WxH:<64-bit FNV-1a of the pixels, hex>": the cache key of a frame.
std::string image_key(const render::Image& image);

}  // namespace lagea::encoders
