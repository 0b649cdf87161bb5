// SAC, top to bottom: networks, acting, the update (critics, actor, temperature, targets),
// checkpointing. Shapes are written (batch x width); B = batch, A = action dim.
#include "learn/sac.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.h"
#include "learn/adam_state.h"
#include "learn/fused_updates.h"
#include "learn/mlp.h"

namespace lagea::learn {
namespace {

// ---------------------------------------------------------------------------------- networks

// Linear-ReLU-Linear-ReLU-Linear; the modules hold the parameters, learn::mlp does the math.
// (Measured here: batched-matmul "ensemble" critics are ~2x slower than plain GEMM layers on
// this CPU build, so each critic is its own MLP.)
struct MlpImpl : torch::nn::Module {
  MlpImpl(int in, int hidden, int out, GemmPrecision precision)
      : l1(register_module("l1", torch::nn::Linear(in, hidden))),
        l2(register_module("l2", torch::nn::Linear(hidden, hidden))),
        l3(register_module("l3", torch::nn::Linear(hidden, out))),
        precision(precision) {}
  std::vector<torch::Tensor> layers() const {
    return {l1->weight, l1->bias, l2->weight, l2->bias, l3->weight, l3->bias};
  }
  torch::Tensor forward(const torch::Tensor& x) { return mlp(x, layers(), precision); }
  torch::nn::Linear l1, l2, l3;
  GemmPrecision precision;
};
TORCH_MODULE(Mlp);

// obs (B x obs_dim) -> per-dimension mean and pre-softplus std of the Gaussian, each (B x A).
struct ActorImpl : torch::nn::Module {
  ActorImpl(int obs_dim, int action_dim, int hidden, GemmPrecision precision)
      : net(register_module("net", Mlp(obs_dim, hidden, 2 * action_dim, precision))) {}
  std::vector<torch::Tensor> forward(const torch::Tensor& obs) {
    return net(obs).chunk(2, /*dim=*/1);
  }
  Mlp net;
};
TORCH_MODULE(Actor);

// (obs, action) -> Q of both critics, (2 x B x 1); with `parallel` each on its own thread.
struct TwinCriticImpl : torch::nn::Module {
  TwinCriticImpl(int obs_dim, int action_dim, int hidden, GemmPrecision precision)
      : q1(register_module("q1", Mlp(obs_dim + action_dim, hidden, 1, precision))),
        q2(register_module("q2", Mlp(obs_dim + action_dim, hidden, 1, precision))) {}
  torch::Tensor forward(const torch::Tensor& obs, const torch::Tensor& action) {
    return twin_mlp(torch::cat({obs, action}, 1), q1->layers(), q2->layers(), parallel,
                    q1->precision);
  }
  Mlp q1, q2;
  bool parallel = false;
};
TORCH_MODULE(TwinCritic);

// A module's parameters moved into one contiguous tensor (values) with one contiguous gradient
// (grads); each parameter becomes a view of both. Adam, zeroing and the Polyak update then run
// as a handful of whole-network ops instead of a dozen per network: measured here, that is most
// of libtorch's fixed per-update overhead (bench/sac_update_bench).
struct FlatParams {
  explicit FlatParams(torch::nn::Module& module) {
    torch::NoGradGuard no_grad;
    auto params = module.parameters();
    std::vector<torch::Tensor> flat;
    for (const auto& p : params) flat.push_back(p.detach().flatten());
    values = torch::cat(flat).requires_grad_(true);
    values.mutable_grad() = torch::zeros_like(values);
    int64_t offset = 0;
    for (auto& p : params) {
      auto n = p.numel();
      auto shape = p.sizes().vec();
      p.set_(values.detach().narrow(0, offset, n).view(shape));
      p.mutable_grad() = values.grad().narrow(0, offset, n).view(shape);
      offset += n;
    }
  }
  // Backward passes accumulate into the parameters' gradient views, so zero them once here.
  void zero_grad() { values.mutable_grad().zero_(); }
  torch::Tensor values;  // (number of parameters), the optimiser's one parameter
};

// Checkpoint record names of Impl::networks(), in its order.
constexpr const char* kNetworks[] = {"actor", "critic", "target_critic"};

torch::Tensor view(const std::vector<float>& v, int64_t rows) {
  return torch::from_blob(const_cast<float*>(v.data()),
                          {rows, static_cast<int64_t>(v.size()) / rows});
}

}  // namespace

void set_torch_threads(int threads) {
  if (threads < 1) fail("--threads {} must be at least 1", threads);
  at::set_num_threads(threads);
}

struct Sac::Impl {
  Impl(const SacConfig& c, int obs_dim, int action_dim, uint64_t seed)
      : config(c),
        action_dim(action_dim),
        target_entropy(-c.target_entropy_scale * action_dim),
        gen(at::make_generator<at::CPUGeneratorImpl>(seed)),
        actor(obs_dim, action_dim, c.hidden, gemm_precision(c.bf16_gemm)),
        critic(obs_dim, action_dim, c.hidden, gemm_precision(c.bf16_gemm)),
        target_critic(obs_dim, action_dim, c.hidden, gemm_precision(c.bf16_gemm)),
        actor_params((init_uniform(*actor, gen), *actor)),
        critic_params((init_uniform(*critic, gen), *critic)),
        target_params(*target_critic),
        log_alpha(torch::full({1}, c.init_log_alpha, torch::requires_grad())),
        actor_opt({actor_params.values}, torch::optim::AdamOptions(c.actor_lr)),
        critic_opt({critic_params.values}, torch::optim::AdamOptions(c.critic_lr)),
        alpha_opt({log_alpha}, torch::optim::AdamOptions(c.alpha_lr)) {
    if (c.hidden < 1 || c.batch_size < 1 || !(c.gamma >= 0 && c.gamma <= 1) ||
        !(c.tau > 0 && c.tau <= 1) || !(c.min_std > 0)) {
      fail(
          "sac config invalid: hidden {} and batch_size {} must be >= 1, gamma {} in [0, 1], "
          "tau {} in (0, 1], min_std {} > 0",
          c.hidden, c.batch_size, c.gamma, c.tau, c.min_std);
    }
    torch::NoGradGuard no_grad;
    target_params.values.requires_grad_(false).copy_(critic_params.values);
  }

  // target <- (1 - tau) target + tau online
  void update_target() {
    torch::NoGradGuard no_grad;
    lerp_in_place(target_params.values, critic_params.values, config.tau);
  }

  // The networks' storage in a fixed order: what a checkpoint holds and parameters() returns.
  std::vector<torch::Tensor> networks() const {
    return {actor_params.values, critic_params.values, target_params.values};
  }

  // Reparameterised tanh-Gaussian sample and its log-probability (B x 1), in one place:
  // log pi(a) = log N(u; mean, std) - sum log(1 - tanh(u)^2), the latter written stably as
  // 2 (log 2 - u - softplus(-2u)).
  std::pair<torch::Tensor, torch::Tensor> sample(const torch::Tensor& obs) {
    auto out = actor(obs);
    auto mean = out[0];
    auto std = torch::softplus(out[1]) + config.min_std;
    auto eps = torch::empty_like(mean).normal_(0.0, 1.0, gen);
    auto u = mean + std * eps;
    auto gauss = -0.5 * eps.square() - std.log() - 0.5 * std::log(2 * std::numbers::pi);
    auto squash = 2.0 * (std::log(2.0) - u - torch::softplus(-2.0 * u));
    return {torch::tanh(u), (gauss - squash).sum(1, /*keepdim=*/true)};
  }

  SacStats update(const Batch& b, std::span<const float> reward_in, bool second_core_free) {
    LAGEA_CHECK(static_cast<int>(reward_in.size()) == b.size);
    critic->parallel = target_critic->parallel = config.parallel_critics && second_core_free;
    const int64_t n = b.size;
    auto obs = view(b.obs, n), action = view(b.action, n), next_obs = view(b.next_obs, n);
    auto reward = torch::from_blob(const_cast<float*>(reward_in.data()), {n, 1});
    auto not_done = 1.0 - view(b.terminated, n);
    auto alpha = log_alpha.detach().exp();

    // critic target y = r + gamma (1 - terminated) (min_j Q'_j(s', a') - alpha log pi(a'|s'))
    torch::Tensor y;
    {
      torch::NoGradGuard no_grad;
      auto [next_action, next_logp] = sample(next_obs);
      auto next_q = std::get<0>(target_critic(next_obs, next_action).min(0));
      y = reward + config.gamma * not_done * (next_q - alpha * next_logp);
    }

    // critics: sum over both of the mean squared TD error
    auto q = critic(obs, action);
    auto critic_loss = (q - y.unsqueeze(0)).square().mean({1, 2}).sum();
    critic_params.zero_grad();
    critic_loss.backward();
    adam_step(critic_opt);

    // actor: minimise alpha log pi(a|s) - min_j Q_j(s, a), a ~ pi fresh; gradients only into
    // the actor (backward with `inputs` skips the critics' weight gradients entirely)
    auto [new_action, logp] = sample(obs);
    auto q_pi = std::get<0>(critic(obs, new_action).min(0));
    auto actor_loss = (alpha * logp - q_pi).mean();
    actor_params.zero_grad();
    torch::autograd::backward({actor_loss}, {}, c10::nullopt, false, actor->parameters());
    adam_step(actor_opt);

    // temperature: move entropy -log pi towards the target entropy
    auto entropy = -logp.detach();
    auto alpha_loss = (log_alpha.exp() * (entropy - target_entropy)).mean();
    alpha_opt.zero_grad();
    alpha_loss.backward();
    adam_step(alpha_opt);

    update_target();
    return {critic_loss.item<double>(),       actor_loss.item<double>(),
            alpha_loss.item<double>(),        alpha.item<double>(),
            q.detach().mean().item<double>(), entropy.mean().item<double>()};
  }

  SacConfig config;
  int action_dim;
  double target_entropy;
  at::Generator gen;
  Actor actor;
  TwinCritic critic, target_critic;
  FlatParams actor_params, critic_params, target_params;  // the networks' storage
  torch::Tensor log_alpha;                                // (1)
  torch::optim::Adam actor_opt, critic_opt, alpha_opt;
};

Sac::Sac(const SacConfig& config, int obs_dim, int action_dim, uint64_t seed)
    : impl_(std::make_unique<Impl>(config, obs_dim, action_dim, seed)) {}
Sac::~Sac() = default;
Sac::Sac(Sac&&) noexcept = default;
Sac& Sac::operator=(Sac&&) noexcept = default;

const SacConfig& Sac::config() const { return impl_->config; }

void Sac::act(std::span<const float> obs, bool deterministic, std::span<float> action) {
  LAGEA_CHECK(static_cast<int>(action.size()) == impl_->action_dim);
  torch::NoGradGuard no_grad;
  auto o = torch::from_blob(const_cast<float*>(obs.data()), {1, static_cast<int64_t>(obs.size())});
  auto a = deterministic ? torch::tanh(impl_->actor(o)[0]) : impl_->sample(o).first;
  a = a.contiguous();
  std::copy_n(a.data_ptr<float>(), action.size(), action.data());
}

SacStats Sac::update(const Batch& batch, std::span<const float> reward, bool second_core_free) {
  return impl_->update(batch, reward, second_core_free);
}

void Sac::save(ArchiveWriter& out, const std::string& prefix) const {
  auto& m = *impl_;
  torch::serialize::OutputArchive archive;
  auto nested = [&archive](const char* key, auto&& save_into) {
    torch::serialize::OutputArchive sub;
    save_into(sub);
    archive.write(key, sub);
  };
  auto networks = m.networks();
  for (size_t i = 0; i < networks.size(); ++i) archive.write(kNetworks[i], networks[i].detach());
  nested("actor_opt", [&](auto& a) { save_adam(m.actor_opt, a); });
  nested("critic_opt", [&](auto& a) { save_adam(m.critic_opt, a); });
  nested("alpha_opt", [&](auto& a) { save_adam(m.alpha_opt, a); });
  archive.write("log_alpha", m.log_alpha.detach());
  archive.write("generator", m.gen.get_state());
  std::ostringstream bytes;
  archive.save_to(bytes);
  out.put(prefix + "sac", bytes.str());
}

void Sac::restore(const ArchiveReader& in, const std::string& prefix) {
  auto& m = *impl_;
  std::istringstream bytes(in.get(prefix + "sac"));
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(bytes);
    auto nested = [&archive](const char* key, auto&& load_from) {
      torch::serialize::InputArchive sub;
      archive.read(key, sub);
      load_from(sub);
    };
    auto networks = m.networks();
    for (size_t i = 0; i < networks.size(); ++i) {
      torch::Tensor saved;
      archive.read(kNetworks[i], saved);
      if (!saved.sizes().equals(networks[i].sizes())) {
        fail(
            "checkpoint SAC state '{}sac' has other network sizes than this configuration "
            "(sac.hidden = {}, obs/action dims)",
            prefix, m.config.hidden);
      }
      torch::NoGradGuard no_grad;
      networks[i].copy_(saved);
    }
    nested("actor_opt", [&](auto& a) { load_adam(m.actor_opt, a); });
    nested("critic_opt", [&](auto& a) { load_adam(m.critic_opt, a); });
    nested("alpha_opt", [&](auto& a) { load_adam(m.alpha_opt, a); });
    torch::Tensor log_alpha, state;
    archive.read("log_alpha", log_alpha);
    archive.read("generator", state);
    torch::NoGradGuard no_grad;
    m.log_alpha.copy_(log_alpha);
    m.gen.set_state(state);
  } catch (const c10::Error& e) {
    fail("checkpoint SAC state '{}sac' is unreadable: {}", prefix, e.what_without_backtrace());
  }
}

std::vector<float> Sac::parameters() const {
  auto parts = impl_->networks();
  parts.push_back(impl_->log_alpha);
  auto flat = torch::cat(parts).detach().contiguous();
  return {flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel()};
}

}  // namespace lagea::learn
