#include "learn/mlp.h"

#include <ATen/Parallel.h>
#include <oneapi/dnnl/dnnl.h>
#include <torch/torch.h>

#include <atomic>
#include <cmath>
#include <future>
#include <memory>
#include <span>

#include "core/error.h"
#include "learn/bf16_gemm.h"

namespace lagea::learn {
namespace {

std::atomic<int64_t> multiply_adds{0};

// Row-major C = op(A) op(B), C (m x n) float, beta 0 overwrites C and 1 adds to it. A and B are
// both float or both bfloat16 (sums in float either way).
void gemm(char trans_a, char trans_b, int64_t m, int64_t n, int64_t k, const at::Tensor& a,
          const at::Tensor& b, float beta, at::Tensor& c) {
  if (a.scalar_type() == at::kBFloat16) {
    LAGEA_CHECK(b.scalar_type() == at::kBFloat16);
    bf16_gemm(trans_a, trans_b, m, n, k, a.data_ptr<at::BFloat16>(), b.data_ptr<at::BFloat16>(),
              beta, c.data_ptr<float>());
  } else {
    int64_t lda = trans_a == 'N' ? k : m, ldb = trans_b == 'N' ? n : k;
    dnnl_status_t status = dnnl_sgemm(trans_a, trans_b, m, n, k, 1.0f, a.data_ptr<float>(), lda,
                                      b.data_ptr<float>(), ldb, beta, c.data_ptr<float>(), n);
    LAGEA_CHECK(status == dnnl_success);
  }
  multiply_adds.fetch_add(m * n * k, std::memory_order_relaxed);
}

// The GEMM operand of a float tensor: itself, or rounded to bfloat16 (to nearest even).
at::Tensor operand(const at::Tensor& x, GemmPrecision precision) {
  return precision == GemmPrecision::bf16 ? x.to(at::kBFloat16).contiguous() : x.contiguous();
}

// h = max(h, 0) in place, as torch::relu keeps a NaN (and a -0.0).
void relu_in_place(at::Tensor& h) {
  float* p = h.data_ptr<float>();
  for (int64_t i = 0, n = h.numel(); i < n; ++i) p[i] = p[i] < 0 ? 0.0f : p[i];
}

// d = 0 where the ReLU's output h is not positive (torch's threshold_backward at 0), in place.
// Rounding to bfloat16 keeps the sign, and zero stays zero, so h may be either.
template <class T>
void relu_grad_in_place(at::Tensor& d, const at::Tensor& h) {
  float* g = d.data_ptr<float>();
  const T* p = h.data_ptr<T>();
  for (int64_t i = 0, n = d.numel(); i < n; ++i) g[i] = float(p[i]) <= 0 ? 0.0f : g[i];
}

// y = x W^T + b: the bias in every row, then the GEMM adds to it (a fresh tensor: with one row,
// expand() would be the bias itself, and the GEMM would write into it).
at::Tensor affine(const at::Tensor& x, const at::Tensor& weight, const at::Tensor& bias) {
  int64_t rows = x.size(0), in = x.size(1), out = weight.size(0);
  at::Tensor y = at::empty({rows, out}, x.options().dtype(at::kFloat));
  y.copy_(bias.expand({rows, out}));
  gemm('N', 'T', rows, out, in, x, weight, 1.0f, y);
  return y;
}

// One MLP's forward pass. `saved` gets what its backward needs, as the GEMMs' operands (float
// or bfloat16): each layer's input (x, then every hidden activation), then the weights.
at::Tensor forward_layers(const at::Tensor& x_in, at::TensorList layers, GemmPrecision precision,
                          std::vector<at::Tensor>& saved) {
  const size_t depth = layers.size() / 2;
  LAGEA_CHECK(depth >= 1 && layers.size() == 2 * depth);
  LAGEA_CHECK(x_in.dim() == 2 && x_in.scalar_type() == at::kFloat);
  saved = {operand(x_in, precision)};
  std::vector<at::Tensor> weights;
  at::Tensor y;
  for (size_t k = 0; k < depth; ++k) {
    if (k > 0) {
      relu_in_place(y);
      saved.push_back(operand(y, precision));  // the next layer's input
    }
    LAGEA_CHECK(layers[2 * k].dim() == 2 && layers[2 * k].scalar_type() == at::kFloat &&
                saved.back().size(1) == layers[2 * k].size(1));
    at::Tensor weight = operand(layers[2 * k], precision);
    y = affine(saved.back(), weight, layers[2 * k + 1]);
    weights.push_back(weight);
  }
  saved.insert(saved.end(), weights.begin(), weights.end());
  return y;
}

// The backward pass of forward_layers from its `saved` tensors and the output's gradient dy, its
// GEMMs in the precision of `saved` (dy rounded to bfloat16 for them where that is bfloat16).
// Returns the gradients of x, W1, b1, W2, ... where needs[i] asks for one (others undefined).
torch::autograd::variable_list backward_layers(std::span<const at::Tensor> saved,
                                               const std::vector<bool>& needs, at::Tensor dy) {
  const size_t depth = saved.size() / 2;
  torch::autograd::variable_list out(1 + 2 * depth);
  // below[k]: layer k's input needs a gradient (it is x and x needs one, or a layer under k
  // has a weight or bias that needs one)
  std::vector<bool> below(depth + 1, needs[0]);
  for (size_t k = 0; k < depth; ++k) {
    below[k + 1] = below[k] || needs[1 + 2 * k] || needs[2 + 2 * k];
  }
  dy = dy.contiguous();
  for (size_t k = depth; k-- > 0;) {
    const at::Tensor& input = saved[k];
    const at::Tensor& weight = saved[depth + k];
    int64_t rows = input.size(0), in = input.size(1), units = weight.size(0);
    const bool bf16 = input.scalar_type() == at::kBFloat16;
    const at::Tensor dy_operand = bf16 ? dy.to(at::kBFloat16) : dy;
    const auto options = dy.options();  // gradients are float
    if (needs[1 + 2 * k]) {
      out[1 + 2 * k] = at::empty({units, in}, options);  // dL/dW = dy^T input
      gemm('T', 'N', units, in, rows, dy_operand, input, 0.0f, out[1 + 2 * k]);
    }
    if (needs[2 + 2 * k]) out[2 + 2 * k] = dy.sum(0);
    if (!below[k]) break;
    at::Tensor dx = at::empty({rows, in}, options);  // dL/dinput = dy W
    gemm('N', 'N', rows, in, units, dy_operand, weight, 0.0f, dx);
    if (k == 0) {
      out[0] = dx;
      break;
    }
    if (bf16) {
      relu_grad_in_place<at::BFloat16>(dx, input);
    } else {
      relu_grad_in_place<float>(dx, input);
    }
    dy = dx;
  }
  return out;
}

// needs_input_grad of inputs first .. first + count - 1, with x's (input 0) in front.
std::vector<bool> needs_of(torch::autograd::AutogradContext* ctx, size_t first, size_t count) {
  std::vector<bool> needs{ctx->needs_input_grad(0)};
  for (size_t i = first; i < first + count; ++i) needs.push_back(ctx->needs_input_grad(i));
  return needs;
}

struct Mlp : torch::autograd::Function<Mlp> {
  static at::Tensor forward(torch::autograd::AutogradContext* ctx, const at::Tensor& x,
                            at::TensorList layers, GemmPrecision precision) {
    std::vector<at::Tensor> saved;
    at::Tensor y = forward_layers(x, layers, precision, saved);
    ctx->save_for_backward(saved);
    return y;
  }

  // Input i of the node: 0 is x, 1 + 2k is layer k's weight, 2 + 2k its bias.
  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    auto saved = ctx->get_saved_variables();  // depth inputs + depth weights = 2 depth
    auto out = backward_layers(saved, needs_of(ctx, 1, saved.size()), grads[0]);
    out.emplace_back();  // the precision
    return out;
  }
};

// Mlp's node for a forward pass done ahead (mlp_ahead): the same saved tensors and backward.
struct MlpAttached : torch::autograd::Function<MlpAttached> {
  static at::Tensor forward(torch::autograd::AutogradContext* ctx, const at::Tensor& /*x*/,
                            at::TensorList /*layers*/, const MlpPass* pass) {
    ctx->save_for_backward(pass->saved);
    return pass->y;
  }
  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    return Mlp::backward(ctx, std::move(grads));  // its last output stands for `pass`
  }
};

// Runs `here` on the calling thread and `there` on libtorch's inter-op pool at the same time
// (at::launch carries grad mode and the other thread-local state over; the pool's threads take
// the intra-op thread count set_torch_threads set); returns when both are done.
template <class Here, class There>
void run_both(Here&& here, There&& there) {
  auto promise = std::make_shared<std::promise<void>>();
  auto done = promise->get_future();
  at::launch([promise, &there] {
    try {
      there();
      promise->set_value();
    } catch (...) {
      promise->set_exception(std::current_exception());
    }
  });
  try {
    here();
  } catch (...) {
    done.wait();  // `there` refers to the caller's stack
    throw;
  }
  done.get();
}

// Two MLPs of one depth on one input, each on its own thread: layers = the first's, then the
// second's. Saved: the first's forward_layers tensors, then the second's.
struct TwinMlp : torch::autograd::Function<TwinMlp> {
  static at::Tensor forward(torch::autograd::AutogradContext* ctx, const at::Tensor& x,
                            at::TensorList layers, GemmPrecision precision) {
    const size_t half = layers.size() / 2;
    LAGEA_CHECK(layers.size() == 2 * half);
    std::vector<at::Tensor> saved_a, saved_b;
    at::Tensor y_a, y_b;
    run_both([&] { y_a = forward_layers(x, layers.slice(0, half), precision, saved_a); },
             [&] { y_b = forward_layers(x, layers.slice(half), precision, saved_b); });
    saved_a.insert(saved_a.end(), saved_b.begin(), saved_b.end());
    ctx->save_for_backward(saved_a);
    return at::stack({y_a, y_b});
  }

  // Input 0 is x, 1 .. half the first MLP's layers, half + 1 .. 2 half the second's. x's
  // gradient is the sum of both MLPs' (as the engine sums them for two separate nodes).
  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    auto saved = ctx->get_saved_variables();
    const size_t half = saved.size() / 2;
    std::span<const at::Tensor> all(saved);
    // on this thread: needs_input_grad reads the engine's thread-local graph task
    auto needs_a = needs_of(ctx, 1, half), needs_b = needs_of(ctx, 1 + half, half);
    torch::autograd::variable_list a, b;
    run_both([&] { a = backward_layers(all.first(half), needs_a, grads[0][0]); },
             [&] { b = backward_layers(all.last(half), needs_b, grads[0][1]); });
    torch::autograd::variable_list out{a[0].defined() ? a[0] + b[0] : at::Tensor()};
    out.insert(out.end(), a.begin() + 1, a.end());
    out.insert(out.end(), b.begin() + 1, b.end());
    out.emplace_back();  // the precision
    return out;
  }
};

}  // namespace

at::Tensor mlp(const at::Tensor& x, at::TensorList layers, GemmPrecision precision) {
  return Mlp::apply(x, layers, precision);
}

MlpPass mlp_ahead(const at::Tensor& x, at::TensorList layers, GemmPrecision precision) {
  torch::NoGradGuard no_grad;  // as in Mlp::forward
  MlpPass pass;
  pass.y = forward_layers(x, layers, precision, pass.saved);
  return pass;
}

at::Tensor mlp(const MlpPass& pass, const at::Tensor& x, at::TensorList layers) {
  return MlpAttached::apply(x, layers, &pass);
}

at::Tensor twin_mlp(const at::Tensor& x, at::TensorList first, at::TensorList second, bool parallel,
                    GemmPrecision precision) {
  LAGEA_CHECK(first.size() == second.size());
  if (!parallel) return at::stack({mlp(x, first, precision), mlp(x, second, precision)});
  std::vector<at::Tensor> layers(first.begin(), first.end());
  layers.insert(layers.end(), second.begin(), second.end());
  // a vector would not count as inputs
  return TwinMlp::apply(x, at::TensorList(layers), precision);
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
