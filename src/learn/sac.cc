// SAC, top to bottom: networks, acting, the update (critics, actor, temperature, targets),
// checkpointing. Shapes are written (batch x width); B = batch, A = action dim.
#include "learn/sac.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.h"

namespace lagea::learn {
namespace {

// ---------------------------------------------------------------------------------- networks

// Linear-ReLU-Linear-ReLU-Linear. (Measured here: batched-matmul "ensemble" critics are ~2x
// slower than plain addmm layers on this CPU build, so each critic is its own MLP.)
struct MlpImpl : torch::nn::Module {
  MlpImpl(int in, int hidden, int out)
      : l1(register_module("l1", torch::nn::Linear(in, hidden))),
        l2(register_module("l2", torch::nn::Linear(hidden, hidden))),
        l3(register_module("l3", torch::nn::Linear(hidden, out))) {}
  torch::Tensor forward(const torch::Tensor& x) { return l3(torch::relu(l2(torch::relu(l1(x))))); }
  torch::nn::Linear l1, l2, l3;
};
TORCH_MODULE(Mlp);

// obs (B x obs_dim) -> per-dimension mean and pre-softplus std of the Gaussian, each (B x A).
struct ActorImpl : torch::nn::Module {
  ActorImpl(int obs_dim, int action_dim, int hidden)
      : net(register_module("net", Mlp(obs_dim, hidden, 2 * action_dim))) {}
  std::vector<torch::Tensor> forward(const torch::Tensor& obs) {
    return net(obs).chunk(2, /*dim=*/1);
  }
  Mlp net;
};
TORCH_MODULE(Actor);

// (obs, action) -> Q of both critics, (2 x B x 1).
struct TwinCriticImpl : torch::nn::Module {
  TwinCriticImpl(int obs_dim, int action_dim, int hidden)
      : q1(register_module("q1", Mlp(obs_dim + action_dim, hidden, 1))),
        q2(register_module("q2", Mlp(obs_dim + action_dim, hidden, 1))) {}
  torch::Tensor forward(const torch::Tensor& obs, const torch::Tensor& action) {
    auto x = torch::cat({obs, action}, 1);
    return torch::stack({q1(x), q2(x)});
  }
  Mlp q1, q2;
};
TORCH_MODULE(TwinCritic);

// PyTorch's nn.Linear default, U(-1/sqrt(fan_in), 1/sqrt(fan_in)), drawn from our generator.
void init_uniform(torch::nn::Module& module, at::Generator& gen) {
  torch::NoGradGuard no_grad;
  for (auto& child : module.modules(/*include_self=*/false)) {
    if (auto* layer = child->as<torch::nn::LinearImpl>()) {
      double bound = 1.0 / std::sqrt(static_cast<double>(layer->weight.size(1)));
      layer->weight.uniform_(-bound, bound, gen);
      layer->bias.uniform_(-bound, bound, gen);
    }
  }
}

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
        actor(obs_dim, action_dim, c.hidden),
        critic(obs_dim, action_dim, c.hidden),
        target_critic(obs_dim, action_dim, c.hidden),
        log_alpha(torch::full({1}, c.init_log_alpha, torch::requires_grad())),
        actor_opt(actor->parameters(), torch::optim::AdamOptions(c.actor_lr)),
        critic_opt(critic->parameters(), torch::optim::AdamOptions(c.critic_lr)),
        alpha_opt(std::vector<torch::Tensor>{log_alpha}, torch::optim::AdamOptions(c.alpha_lr)) {
    if (c.hidden < 1 || c.batch_size < 1 || !(c.gamma >= 0 && c.gamma <= 1) ||
        !(c.tau > 0 && c.tau <= 1) || !(c.min_std > 0)) {
      fail(
          "sac config invalid: hidden {} and batch_size {} must be >= 1, gamma {} in [0, 1], "
          "tau {} in (0, 1], min_std {} > 0",
          c.hidden, c.batch_size, c.gamma, c.tau, c.min_std);
    }
    init_uniform(*actor, gen);
    init_uniform(*critic, gen);
    torch::NoGradGuard no_grad;
    auto online = critic->parameters(), target = target_critic->parameters();
    for (size_t i = 0; i < online.size(); ++i) target[i].requires_grad_(false).copy_(online[i]);
  }

  // target <- (1 - tau) target + tau online
  void update_target() {
    torch::NoGradGuard no_grad;
    auto online = critic->parameters(), target = target_critic->parameters();
    for (size_t i = 0; i < online.size(); ++i) target[i].lerp_(online[i], config.tau);
  }

  // Every tensor a checkpoint restores, with its shape, to refuse one of another configuration.
  std::vector<std::vector<int64_t>> shapes() const {
    std::vector<std::vector<int64_t>> out;
    for (auto* m : std::initializer_list<const torch::nn::Module*>{actor.get(), critic.get(),
                                                                   target_critic.get()}) {
      for (const auto& p : m->parameters()) out.push_back(p.sizes().vec());
    }
    return out;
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

  SacStats update(const Batch& b, std::span<const float> reward_in) {
    LAGEA_CHECK(static_cast<int>(reward_in.size()) == b.size);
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
    critic_opt.zero_grad();
    critic_loss.backward();
    critic_opt.step();

    // actor: minimise alpha log pi(a|s) - min_j Q_j(s, a), a ~ pi fresh; gradients only into
    // the actor (autograd::grad skips the critics' weight gradients entirely)
    auto [new_action, logp] = sample(obs);
    auto q_pi = std::get<0>(critic(obs, new_action).min(0));
    auto actor_loss = (alpha * logp - q_pi).mean();
    auto actor_params = actor->parameters();
    auto grads = torch::autograd::grad({actor_loss}, actor_params);
    for (size_t i = 0; i < actor_params.size(); ++i) actor_params[i].mutable_grad() = grads[i];
    actor_opt.step();

    // temperature: move entropy -log pi towards the target entropy
    auto entropy = -logp.detach();
    auto alpha_loss = (log_alpha.exp() * (entropy - target_entropy)).mean();
    alpha_opt.zero_grad();
    alpha_loss.backward();
    alpha_opt.step();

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
  torch::Tensor log_alpha;  // (1)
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

SacStats Sac::update(const Batch& batch, std::span<const float> reward) {
  return impl_->update(batch, reward);
}

void Sac::save(ArchiveWriter& out, const std::string& prefix) const {
  auto& m = *impl_;
  torch::serialize::OutputArchive archive;
  auto nested = [&archive](const char* key, auto&& save_into) {
    torch::serialize::OutputArchive sub;
    save_into(sub);
    archive.write(key, sub);
  };
  nested("actor", [&](auto& a) { m.actor->save(a); });
  nested("critic", [&](auto& a) { m.critic->save(a); });
  nested("target_critic", [&](auto& a) { m.target_critic->save(a); });
  nested("actor_opt", [&](auto& a) { m.actor_opt.save(a); });
  nested("critic_opt", [&](auto& a) { m.critic_opt.save(a); });
  nested("alpha_opt", [&](auto& a) { m.alpha_opt.save(a); });
  archive.write("log_alpha", m.log_alpha.detach());
  archive.write("generator", m.gen.get_state());
  std::ostringstream bytes;
  archive.save_to(bytes);
  out.put(prefix + "sac", bytes.str());
}

void Sac::restore(const ArchiveReader& in, const std::string& prefix) {
  auto& m = *impl_;
  auto expected = m.shapes();
  std::istringstream bytes(in.get(prefix + "sac"));
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(bytes);
    auto nested = [&archive](const char* key, auto&& load_from) {
      torch::serialize::InputArchive sub;
      archive.read(key, sub);
      load_from(sub);
    };
    nested("actor", [&](auto& a) { m.actor->load(a); });
    nested("critic", [&](auto& a) { m.critic->load(a); });
    nested("target_critic", [&](auto& a) { m.target_critic->load(a); });
    nested("actor_opt", [&](auto& a) { m.actor_opt.load(a); });
    nested("critic_opt", [&](auto& a) { m.critic_opt.load(a); });
    nested("alpha_opt", [&](auto& a) { m.alpha_opt.load(a); });
    torch::Tensor log_alpha, state;
    archive.read("log_alpha", log_alpha);
    archive.read("generator", state);
    torch::NoGradGuard no_grad;
    m.log_alpha.copy_(log_alpha);
    m.gen.set_state(state);
  } catch (const c10::Error& e) {
    fail("checkpoint SAC state '{}sac' is unreadable: {}", prefix, e.what_without_backtrace());
  }
  if (m.shapes() != expected) {
    fail(
        "checkpoint SAC state '{}sac' has other network sizes than this configuration "
        "(sac.hidden = {}, obs/action dims)",
        prefix, m.config.hidden);
  }
}

std::vector<float> Sac::parameters() const {
  std::vector<torch::Tensor> parts;
  for (auto* module : std::initializer_list<torch::nn::Module*>{
           impl_->actor.get(), impl_->critic.get(), impl_->target_critic.get()}) {
    for (const auto& p : module->parameters()) parts.push_back(p.detach().flatten());
  }
  parts.push_back(impl_->log_alpha.detach());
  auto flat = torch::cat(parts).contiguous();
  return {flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel()};
}

}  // namespace lagea::learn
