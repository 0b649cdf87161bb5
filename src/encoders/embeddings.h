// A batch of embedding vectors, kept free of libtorch so that any layer can hold one.
#pragma once

#include <span>
#include <vector>

namespace lagea::encoders {

struct Embeddings {
  int rows = 0;
  int dim = 0;
  std::vector<float> values;  // (rows x dim), row-major

  Embeddings() = default;
  Embeddings(int rows, int dim) : rows(rows), dim(dim), values(static_cast<size_t>(rows) * dim) {}

  std::span<const float> row(int i) const {
    return {values.data() + static_cast<size_t>(i) * dim, static_cast<size_t>(dim)};
  }
  std::span<float> row(int i) {
    return {values.data() + static_cast<size_t>(i) * dim, static_cast<size_t>(dim)};
  }
};

// Cosine similarity; 0 when either vector is all zeros (it carries no direction).
double cosine(std::span<const float> a, std::span<const float> b);

}  // namespace lagea::encoders
