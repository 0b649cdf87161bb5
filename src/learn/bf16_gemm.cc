#include "learn/bf16_gemm.h"

#include <map>
#include <oneapi/dnnl/dnnl.hpp>
#include <tuple>

#include "core/error.h"

namespace lagea::learn {
namespace {

using Shape = std::tuple<char, char, int64_t, int64_t, int64_t, bool>;  // trans a, b, m, n, k, add

// Strides of op(X) (rows x cols) for X stored row-major as given ('T': stored cols x rows).
dnnl::memory::dims strides(char trans, int64_t rows, int64_t cols) {
  return trans == 'N' ? dnnl::memory::dims{cols, 1} : dnnl::memory::dims{1, rows};
}

struct Primitives {
  dnnl::engine engine{dnnl::engine::kind::cpu, 0};
  dnnl::stream stream{engine};
  // a primitive per shape: creating one costs far more than running it at these sizes
  std::map<Shape, std::pair<dnnl::matmul::primitive_desc, dnnl::matmul>> matmuls;

  std::pair<dnnl::matmul::primitive_desc, dnnl::matmul>& matmul(const Shape& shape) {
    auto it = matmuls.find(shape);
    if (it != matmuls.end()) return it->second;
    auto [ta, tb, m, n, k, add] = shape;
    using dt = dnnl::memory::data_type;
    dnnl::memory::desc a({m, k}, dt::bf16, strides(ta, m, k));
    dnnl::memory::desc b({k, n}, dt::bf16, strides(tb, k, n));
    dnnl::memory::desc c({m, n}, dt::f32, dnnl::memory::dims{n, 1});
    dnnl::primitive_attr attr;
    if (add) {
      dnnl::post_ops sum;
      sum.append_sum(1.0f);
      attr.set_post_ops(sum);
    }
    dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(a, b, c), attr, engine);
    return matmuls.emplace(shape, std::pair{pd, dnnl::matmul(pd)}).first->second;
  }
};

}  // namespace

void bf16_gemm(char trans_a, char trans_b, int64_t m, int64_t n, int64_t k, const c10::BFloat16* a,
               const c10::BFloat16* b, float beta, float* c) {
  LAGEA_CHECK((trans_a == 'N' || trans_a == 'T') && (trans_b == 'N' || trans_b == 'T'));
  LAGEA_CHECK(beta == 0.0f || beta == 1.0f);
  thread_local Primitives primitives;  // oneDNN streams are not shared between threads
  auto& [pd, matmul] = primitives.matmul({trans_a, trans_b, m, n, k, beta == 1.0f});
  auto* a_data = const_cast<c10::BFloat16*>(a);  // oneDNN's memory takes a non-const handle
  auto* b_data = const_cast<c10::BFloat16*>(b);
  dnnl::memory a_mem(pd.src_desc(), primitives.engine, a_data);
  dnnl::memory b_mem(pd.weights_desc(), primitives.engine, b_data);
  dnnl::memory c_mem(pd.dst_desc(), primitives.engine, c);
  matmul.execute(primitives.stream,
                 {{DNNL_ARG_SRC, a_mem}, {DNNL_ARG_WEIGHTS, b_mem}, {DNNL_ARG_DST, c_mem}});
}

}  // namespace lagea::learn
