#include "learn/linear.h"

#include <oneapi/dnnl/dnnl.h>
#include <torch/torch.h>

#include <atomic>
#include <cmath>

#include "core/error.h"

namespace lagea::learn {
namespace {

std::atomic<int64_t> multiply_adds{0};

// Row-major C = A op(B)-style product, C (m x n), beta 0 overwrites C and 1 adds to it.
void gemm(char trans_a, char trans_b, int64_t m, int64_t n, int64_t k, const at::Tensor& a,
          const at::Tensor& b, float beta, at::Tensor& c) {
  int64_t lda = trans_a == 'N' ? k : m, ldb = trans_b == 'N' ? n : k;
  dnnl_status_t status = dnnl_sgemm(trans_a, trans_b, m, n, k, 1.0f, a.data_ptr<float>(), lda,
                                    b.data_ptr<float>(), ldb, beta, c.data_ptr<float>(), n);
  LAGEA_CHECK(status == dnnl_success);
  multiply_adds.fetch_add(m * n * k, std::memory_order_relaxed);
}

struct Linear : torch::autograd::Function<Linear> {
  static at::Tensor forward(torch::autograd::AutogradContext* ctx, const at::Tensor& x_in,
                            const at::Tensor& weight_in, const at::Tensor& bias) {
    LAGEA_CHECK(x_in.dim() == 2 && weight_in.dim() == 2 && x_in.size(1) == weight_in.size(1));
    LAGEA_CHECK(x_in.scalar_type() == at::kFloat && weight_in.scalar_type() == at::kFloat);
    auto x = x_in.contiguous(), weight = weight_in.contiguous();
    ctx->save_for_backward({x, weight});
    int64_t rows = x.size(0), in = x.size(1), out = weight.size(0);
    // y = the bias in every row, then y += x W^T (a fresh tensor: with one row, expand() would
    // be the bias itself, and the GEMM would write into it)
    at::Tensor y = at::empty({rows, out}, x.options());
    y.copy_(bias.expand({rows, out}));
    gemm('N', 'T', rows, out, in, x, weight, 1.0f, y);
    return y;
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    auto saved = ctx->get_saved_variables();
    const at::Tensor& x = saved[0];
    const at::Tensor& weight = saved[1];
    at::Tensor dy = grads[0].contiguous();
    int64_t rows = x.size(0), in = x.size(1), out = weight.size(0);
    at::Tensor dx, dweight, dbias;
    if (ctx->needs_input_grad(0)) {
      dx = at::empty({rows, in}, x.options());  // dL/dx = dy W
      gemm('N', 'N', rows, in, out, dy, weight, 0.0f, dx);
    }
    if (ctx->needs_input_grad(1)) {
      dweight = at::empty({out, in}, weight.options());  // dL/dW = dy^T x
      gemm('T', 'N', out, in, rows, dy, x, 0.0f, dweight);
    }
    if (ctx->needs_input_grad(2)) dbias = dy.sum(0);
    return {dx, dweight, dbias};
  }
};

}  // namespace

at::Tensor linear(const at::Tensor& x, const at::Tensor& weight, const at::Tensor& bias) {
  return Linear::apply(x, weight, bias);
}

int64_t gemm_multiply_adds() { return multiply_adds.load(std::memory_order_relaxed); }

void init_uniform(torch::nn::Module& module, at::Generator& gen) {
  torch::NoGradGuard no_grad;
  for (const auto& child : module.modules(/*include_self=*/false)) {
    if (auto* layer = child->as<torch::nn::LinearImpl>()) {
      double bound = 1.0 / std::sqrt(static_cast<double>(layer->weight.size(1)));
      layer->weight.uniform_(-bound, bound, gen);
      layer->bias.uniform_(-bound, bound, gen);
    }
  }
}

}  // namespace lagea::learn
