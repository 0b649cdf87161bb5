// Row-major C = op(A) op(B) (+ C) with bfloat16 A and B and float32 C, sums in float32: oneDNN's
// matmul primitive (its BLAS-like C API has no bfloat16 GEMM). On this AVX-512 BF16 CPU it is
// ~1.7x sgemm's rate at 256 x 256 x 256 on one thread, conversions included (bench/gemm_bench:
// 94 against 161 GMAC/s).
#pragma once

#include <c10/util/BFloat16.h>

#include <cstdint>

namespace lagea::learn {

// C (m x n) = op(A) (m x k) op(B) (k x n), op = transpose where trans is 'T'; beta 0 overwrites
// C, 1 adds to it. A, B and C are dense row-major as stored (lda, ldb implied by the shapes).
void bf16_gemm(char trans_a, char trans_b, int64_t m, int64_t n, int64_t k, const c10::BFloat16* a,
               const c10::BFloat16* b, float beta, float* c);

}  // namespace lagea::learn
