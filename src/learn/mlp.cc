#include "learn/mlp.h"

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

// h = max(h, 0) in place, as torch::relu keeps a NaN (and a -0.0).
void relu_in_place(at::Tensor& h) {
  float* p = h.data_ptr<float>();
  for (int64_t i = 0, n = h.numel(); i < n; ++i) p[i] = p[i] < 0 ? 0.0f : p[i];
}

// d = 0 where the ReLU's output h is not positive (torch's threshold_backward at 0), in place.
void relu_grad_in_place(at::Tensor& d, const at::Tensor& h) {
  float* g = d.data_ptr<float>();
  const float* p = h.data_ptr<float>();
  for (int64_t i = 0, n = d.numel(); i < n; ++i) g[i] = p[i] <= 0 ? 0.0f : g[i];
}

// y = x W^T + b: the bias in every row, then the GEMM adds to it (a fresh tensor: with one row,
// expand() would be the bias itself, and the GEMM would write into it).
at::Tensor affine(const at::Tensor& x, const at::Tensor& weight, const at::Tensor& bias) {
  int64_t rows = x.size(0), in = x.size(1), out = weight.size(0);
  at::Tensor y = at::empty({rows, out}, x.options());
  y.copy_(bias.expand({rows, out}));
  gemm('N', 'T', rows, out, in, x, weight, 1.0f, y);
  return y;
}

// Saved for backward: each layer's input (x, then every hidden activation), then the weights.
struct Mlp : torch::autograd::Function<Mlp> {
  static at::Tensor forward(torch::autograd::AutogradContext* ctx, const at::Tensor& x_in,
                            at::TensorList layers) {
    const size_t depth = layers.size() / 2;
    LAGEA_CHECK(depth >= 1 && layers.size() == 2 * depth);
    LAGEA_CHECK(x_in.dim() == 2 && x_in.scalar_type() == at::kFloat);
    std::vector<at::Tensor> saved{x_in.contiguous()}, weights;
    at::Tensor y;
    for (size_t k = 0; k < depth; ++k) {
      if (k > 0) {
        relu_in_place(y);
        saved.push_back(y);  // the next layer's input
      }
      at::Tensor weight = layers[2 * k].contiguous();
      LAGEA_CHECK(weight.dim() == 2 && weight.scalar_type() == at::kFloat &&
                  saved.back().size(1) == weight.size(1));
      y = affine(saved.back(), weight, layers[2 * k + 1]);
      weights.push_back(weight);
    }
    saved.insert(saved.end(), weights.begin(), weights.end());
    ctx->save_for_backward(saved);
    return y;
  }

  // Input i of the node: 0 is x, 1 + 2k is layer k's weight, 2 + 2k its bias.
  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    auto saved = ctx->get_saved_variables();
    const size_t depth = saved.size() / 2;
    torch::autograd::variable_list out(1 + 2 * depth);
    // below[k]: layer k's input needs a gradient (it is x and x needs one, or a layer under k
    // has a weight or bias that needs one)
    std::vector<bool> below(depth + 1, ctx->needs_input_grad(0));
    for (size_t k = 0; k < depth; ++k) {
      below[k + 1] =
          below[k] || ctx->needs_input_grad(1 + 2 * k) || ctx->needs_input_grad(2 + 2 * k);
    }
    at::Tensor dy = grads[0].contiguous();
    for (size_t k = depth; k-- > 0;) {
      const at::Tensor& input = saved[k];
      const at::Tensor& weight = saved[depth + k];
      int64_t rows = input.size(0), in = input.size(1), units = weight.size(0);
      if (ctx->needs_input_grad(1 + 2 * k)) {
        out[1 + 2 * k] = at::empty({units, in}, weight.options());  // dL/dW = dy^T input
        gemm('T', 'N', units, in, rows, dy, input, 0.0f, out[1 + 2 * k]);
      }
      if (ctx->needs_input_grad(2 + 2 * k)) out[2 + 2 * k] = dy.sum(0);
      if (!below[k]) break;
      at::Tensor dx = at::empty({rows, in}, input.options());  // dL/dinput = dy W
      gemm('N', 'N', rows, in, units, dy, weight, 0.0f, dx);
      if (k == 0) {
        out[0] = dx;
        break;
      }
      relu_grad_in_place(dx, input);
      dy = dx;
    }
    return out;
  }
};

}  // namespace

at::Tensor mlp(const at::Tensor& x, at::TensorList layers) { return Mlp::apply(x, layers); }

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
