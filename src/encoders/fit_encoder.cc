#include "encoders/fit_encoder.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "core/build_info.h"
#include "core/config.h"
#include "core/duration_text.h"
#include "core/error.h"
#include "core/files.h"
#include "core/rng.h"
#include "encoders/fitted_network.h"
#include "encoders/text_encoder.h"
#include "tasks/registry.h"

namespace lagea::encoders {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr uint64_t kBatchStream = 1;  // Rng::derive stream of the batch draws (weights: the seed)

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

PreprocessConfig fitted_preprocess(int size) {
  return {.crop = "none", .size = size, .normalise = "clip"};
}

struct TaskEpisodes {
  std::string task;
  ProbeData data;
  std::vector<std::vector<const render::Image*>> success_frames;  // per expert episode
};

// Frames that count as one step of the value on a seed whose expert first succeeds at step T:
// T > `time_scale` scales the episode's time to `time_scale` steps (0: no scaling).
double frames_per_step(int64_t first_success, double time_scale) {
  return time_scale > 0 ? std::max(1.0, first_success / time_scale) : 1.0;
}

// A transition from frame t toward frame `last`: k ~ U{1..max_gap} steps of f frames each, cut at
// `last`; returns its frame offset and its length in steps (k when f is 1, as in VIP).
std::pair<int64_t, float> draw_ahead(int64_t t, int64_t last, int max_gap, double f, Rng& rng) {
  const int64_t room = std::max<int64_t>(1, static_cast<int64_t>((last - t) / f));
  const int64_t k = rng.integer(1, std::min<int64_t>(max_gap, room));
  const int64_t offset = std::clamp<int64_t>(std::llround(k * f), 1, last - t);
  return {offset, static_cast<float>(offset / f)};
}

// The expert's frames where the task holds, from its first success on.
std::vector<std::vector<const render::Image*>> success_frames(const ProbeData& data) {
  std::vector<std::vector<const render::Image*>> out;
  for (size_t e = 0; e < data.expert.size(); ++e) {
    const ProbeEpisode& ep = data.expert[e];
    out.emplace_back();
    for (size_t t = data.goal_steps[e]; t < ep.frames.size(); ++t) {
      if (ep.success[t]) out.back().push_back(&ep.frames[t]);
    }
  }
  return out;
}

// The frames of one update. Rows: expert starts, expert frames, their successors (batch each),
// random frames, their successors (batch each), then each distinct goal frame once.
struct UpdateBatch {
  std::vector<const render::Image*> frames;
  std::vector<int64_t> goal;       // per transition, expert then random: its row among the goals
  std::vector<int64_t> task;       // per transition: its task's index (language goal)
  std::vector<float> gap;          // per transition: steps from its frame to its successor
  std::vector<int64_t> goal_task;  // per goal row: its task's index
};

// A goal is a success frame of the episode: its first, or a later one where the task still holds
// (so every success frame plays the goal, as the goal images of other seeds and runs will). VIP's
// own goals, a random sub-trajectory's last frame, tracked button-press-topdown worse (Spearman
// 0.48 against 0.73).
UpdateBatch draw_batch(const std::vector<TaskEpisodes>& tasks, const FitConfig& config, Rng& rng) {
  const int batch = config.batch, max_gap = config.max_gap;
  UpdateBatch b;
  std::vector<const render::Image*> starts, current, next, goals;
  std::map<const render::Image*, int64_t> goal_rows;
  auto add = [&](int k, int e, float ahead) {
    const auto& success = tasks[k].success_frames[e];
    const auto* goal = success[rng.integer(0, static_cast<int64_t>(success.size()) - 1)];
    auto [it, added] = goal_rows.try_emplace(goal, static_cast<int64_t>(goals.size()));
    if (added) {
      goals.push_back(goal);
      b.goal_task.push_back(k);
    }
    b.goal.push_back(it->second);
    b.task.push_back(k);
    b.gap.push_back(ahead);
  };
  auto pick = [&](int& k, int& e) {
    k = static_cast<int>(rng.integer(0, static_cast<int64_t>(tasks.size()) - 1));
    e = static_cast<int>(rng.integer(0, static_cast<int64_t>(tasks[k].data.goals.size()) - 1));
  };
  for (int i = 0; i < batch; ++i) {  // VIP's (o_s, o_t, o_t+k, g) from one expert video
    int k, e;
    pick(k, e);
    const ProbeEpisode& ep = tasks[k].data.expert[e];
    const int64_t last = tasks[k].data.goal_steps[e];
    const int64_t s = rng.integer(0, last - 1), t = rng.integer(s, last - 1);
    const double f = frames_per_step(last, config.time_scale);
    const auto [offset, ahead] = draw_ahead(t, last, max_gap, f, rng);
    starts.push_back(&ep.frames[s]);
    current.push_back(&ep.frames[t]);
    next.push_back(&ep.frames[t + offset]);
    add(k, e, ahead);
  }
  std::vector<const render::Image*> random_current, random_next;
  for (int i = 0; i < batch; ++i) {  // a random transition on the same seed: data off the path
    int k, e;
    pick(k, e);
    const ProbeEpisode& ep = tasks[k].data.random[e];
    const int64_t length = static_cast<int64_t>(ep.frames.size());
    const int64_t t = rng.integer(0, length - 2);
    const double f = frames_per_step(tasks[k].data.goal_steps[e], config.time_scale);
    const auto [offset, ahead] = draw_ahead(t, length - 1, max_gap, f, rng);
    random_current.push_back(&ep.frames[t]);
    random_next.push_back(&ep.frames[t + offset]);
    add(k, e, ahead);
  }
  for (auto* part : {&starts, &current, &next, &random_current, &random_next, &goals}) {
    b.frames.insert(b.frames.end(), part->begin(), part->end());
  }
  return b;
}

torch::Tensor preprocessed(const std::vector<const render::Image*>& frames, int size) {
  const auto config = fitted_preprocess(size);
  auto x = torch::empty({static_cast<int64_t>(frames.size()), 3, size, size});
  const int64_t stride = 3 * size * size;
  for (size_t i = 0; i < frames.size(); ++i) {
    preprocess(std::span(frames[i], 1), config, x.data_ptr<float>() + i * stride);
  }
  return x;
}

// The mean preprocessed frame of every training episode, expert and random, of every task.
torch::Tensor mean_frame(const std::vector<TaskEpisodes>& tasks, int size) {
  const auto config = fitted_preprocess(size);
  std::vector<double> sum(3 * size * size, 0.0);
  std::vector<float> x(sum.size());
  int64_t n = 0;
  for (const auto& t : tasks) {
    for (const auto* episodes : {&t.data.expert, &t.data.random}) {
      for (const auto& ep : *episodes) {
        for (const auto& frame : ep.frames) {
          preprocess(std::span(&frame, 1), config, x.data());
          for (size_t i = 0; i < sum.size(); ++i) sum[i] += x[i];
          ++n;
        }
      }
    }
  }
  auto mean = torch::empty({3, size, size});
  float* m = mean.data_ptr<float>();
  for (size_t i = 0; i < sum.size(); ++i) m[i] = static_cast<float>(sum[i] / n);
  return mean;
}

torch::Tensor long_tensor(const std::vector<int64_t>& values) {
  return torch::tensor(values, torch::kLong);
}

// VIP's objective for values V(o; g) = scale cos(z_o, z_g) and reward -1 per step, over k-step
// transitions (o_t, o_t+k) (k = 1 is VIP's own):
// (1 - gamma) E[-V(o_s; g)] + log E[exp(V(o_t; g) + sum_{j<k} gamma^j - gamma^k V(o_t+k; g))].
torch::Tensor vip_loss(const torch::Tensor& start, const torch::Tensor& current,
                       const torch::Tensor& next, const torch::Tensor& goal_of_start,
                       const torch::Tensor& goal, const torch::Tensor& steps, double gamma,
                       double scale) {
  namespace F = torch::nn::functional;
  const auto cos = [scale](const torch::Tensor& a, const torch::Tensor& b) {
    return scale * F::cosine_similarity(a, b, F::CosineSimilarityFuncOptions().dim(1));
  };
  const auto v0 = cos(start, goal_of_start);
  const auto discount = torch::pow(gamma, steps);
  const auto gap =
      cos(current, goal) + (1.0 - discount) / (1.0 - gamma) - discount * cos(next, goal);
  return (1.0 - gamma) * (-v0).mean() + torch::logsumexp(gap, 0) - std::log(gap.size(0));
}

struct Losses {
  torch::Tensor total, image, language, alignment;
};

class Fitter {
 public:
  Fitter(const FitConfig& config, std::vector<TaskEpisodes>& tasks)
      : config_(config),
        tasks_(tasks),
        network_(make_fitted_network(config.network, config.data.size,
                                     static_cast<uint64_t>(config.seed))),
        rng_(Rng::derive(static_cast<uint64_t>(config.seed), kBatchStream)) {
    if (config.subtract_mean_frame) set_mean_frame(network_, mean_frame(tasks, config.data.size));
    auto text = make_text_encoder(TextEncoderConfig{});
    std::vector<std::string> instructions;
    for (const auto& t : tasks) instructions.push_back(t.data.instruction);
    const Embeddings e = text->embed(instructions);
    instructions_ = torch::from_blob(const_cast<float*>(e.values.data()), {e.rows, e.dim}).clone();
    // the instruction's projection into the image space is trained with the network, not saved
    Rng projection_rng(static_cast<uint64_t>(config.seed) + 1);
    text_projection_ = torch::empty({e.dim, config.network.dim});
    float* p = text_projection_.data_ptr<float>();
    for (int64_t i = 0; i < text_projection_.numel(); ++i) {
      p[i] = static_cast<float>(projection_rng.normal(0, 1.0 / std::sqrt(e.dim)));
    }
    text_projection_.set_requires_grad(true);
    auto params = network_parameters(network_);
    params.push_back(text_projection_);
    optimizer_ = std::make_unique<torch::optim::Adam>(
        params, torch::optim::AdamOptions(config.learning_rate));
  }

  Losses update(int step) {
    if (config_.decay) {
      const double fraction = 1.0 - static_cast<double>(step - 1) / config_.steps;
      for (auto& group : optimizer_->param_groups()) {
        static_cast<torch::optim::AdamOptions&>(group.options())
            .lr(config_.learning_rate * fraction);
      }
    }
    const UpdateBatch b = draw_batch(tasks_, config_, rng_);
    const Losses l = losses(b);
    optimizer_->zero_grad();
    l.total.backward();
    optimizer_->step();
    return l;
  }

  torch::jit::Module& network() { return network_; }

 private:
  Losses losses(const UpdateBatch& b) {
    const int64_t n = config_.batch;
    const auto z = run_network(network_, preprocessed(b.frames, config_.data.size));
    const auto starts = z.narrow(0, 0, n);
    const auto current = torch::cat({z.narrow(0, n, n), z.narrow(0, 3 * n, n)});
    const auto next = torch::cat({z.narrow(0, 2 * n, n), z.narrow(0, 4 * n, n)});
    const auto goals = z.narrow(0, 5 * n, z.size(0) - 5 * n);
    const auto goal = goals.index_select(0, long_tensor(b.goal));
    const auto words = instructions_.mm(text_projection_);  // (tasks x dim)
    const auto word_goal = words.index_select(0, long_tensor(b.task));
    const auto steps = torch::tensor(b.gap);
    Losses l;
    l.image = vip_loss(starts, current, next, goal.narrow(0, 0, n), goal, steps, config_.gamma,
                       config_.value_scale);
    l.language = vip_loss(starts, current, next, word_goal.narrow(0, 0, n), word_goal, steps,
                          config_.gamma, config_.value_scale);
    l.alignment = torch::zeros({});
    if (tasks_.size() > 1) {  // which instruction is this goal frame's, among the fit's tasks
      namespace F = torch::nn::functional;
      const auto unit = [](const torch::Tensor& x) {
        return F::normalize(x, F::NormalizeFuncOptions().dim(1));
      };
      const auto logits = unit(goals).mm(unit(words).t()) / config_.temperature;
      l.alignment = F::cross_entropy(logits, long_tensor(b.goal_task));
    }
    l.total = l.image + config_.language_weight * (l.language + l.alignment);
    return l;
  }

  const FitConfig& config_;
  std::vector<TaskEpisodes>& tasks_;
  torch::jit::Module network_;
  Rng rng_;
  torch::Tensor instructions_, text_projection_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
};

void check_seeds(const FitConfig& c) {
  const int64_t a0 = c.data.env.seed, a1 = a0 + c.data.episodes;
  const int64_t b0 = c.probe_seed, b1 = b0 + c.probe_episodes;
  if (a0 < b1 && b0 < a1) {
    fail(
        "fit-encoder: training seeds {}..{} overlap the held-out probe seeds {}..{} (move "
        "data.env.seed or probe_seed)",
        a0, a1 - 1, b0, b1 - 1);
  }
  if (fitted_feature_side(c.data.size) < 1) {
    fail("fit-encoder: frames of {} px are too small (expected >= 36 px)", c.data.size);
  }
}

std::vector<TaskEpisodes> record_tasks(const ProbeConfig& base, int64_t seed, int episodes,
                                       const std::vector<std::string>& tasks, int workers) {
  std::vector<TaskEpisodes> out;
  for (const auto& task : tasks) {
    ProbeConfig c = base;
    c.env.task = task;
    c.env.seed = seed;
    c.episodes = episodes;
    out.push_back({task, record_probe(c, workers), {}});
    out.back().success_frames = success_frames(out.back().data);
  }
  return out;
}

std::vector<FitLossPoint> train(Fitter& fitter, const FitConfig& c, std::FILE* log) {
  std::vector<FitLossPoint> curve;
  FitLossPoint sum;
  int since = 0;
  const int every = std::max(1, c.steps / 10);
  const auto start = Clock::now();
  for (int step = 1; step <= c.steps; ++step) {
    const Losses l = fitter.update(step);
    sum.total += l.total.item<double>();
    sum.image += l.image.item<double>();
    sum.language += l.language.item<double>();
    sum.alignment += l.alignment.item<double>();
    if (++since < every && step < c.steps) continue;
    curve.push_back(
        {step, sum.total / since, sum.image / since, sum.language / since, sum.alignment / since});
    const double elapsed = seconds_since(start);
    fmt::print(log,
               "fit-encoder: update {}/{}  loss {:.4f} (image {:.4f}, language {:.4f}, alignment "
               "{:.4f})  {} elapsed, ~{} left\n",
               step, c.steps, curve.back().total, curve.back().image, curve.back().language,
               curve.back().alignment, duration_text(elapsed),
               duration_text(elapsed / step * (c.steps - step)));
    std::fflush(log);
    sum = {};
    since = 0;
  }
  return curve;
}

nlohmann::json score_json(const ProbeScore& s) {
  return {{"spearman", s.spearman},
          {"spearman_min", s.spearman_min},
          {"auc", s.auc},
          {"ms_per_frame", s.ms_per_frame}};
}

nlohmann::json metadata(const FitConfig& c, const std::vector<std::string>& tasks,
                        const FitReport& r) {
  FitConfig copy = c;
  auto fields = config_fields(copy);
  nlohmann::json losses = nlohmann::json::array();
  for (const auto& p : r.losses) {
    losses.push_back({{"update", p.step},
                      {"total", p.total},
                      {"image", p.image},
                      {"language", p.language},
                      {"alignment", p.alignment}});
  }
  nlohmann::json probe = nlohmann::json::array();
  for (const auto& s : r.probe) {
    probe.push_back(
        {{"task", s.task}, {"fitted", score_json(s.fitted)}, {"pixels", score_json(s.pixels)}});
  }
  const auto& pre = fitted_preprocess(c.data.size);
  return {{"format", 1},
          {"what",
           "in-domain image encoder fitted on scripted-expert videos with the LIV objective "
           "(not a pretrained LIV)"},
          {"tasks", tasks},
          {"variant", c.data.env.variant},
          {"scenes", c.data.env.assets.empty() ? "lagea" : c.data.env.assets},
          {"camera", c.data.camera.empty() ? "default" : c.data.camera},
          {"preprocess", {{"crop", pre.crop}, {"size", pre.size}, {"normalise", pre.normalise}}},
          {"dim", c.network.dim},
          {"train_seeds", {c.data.env.seed, c.data.env.seed + c.data.episodes - 1}},
          {"probe_seeds", {c.probe_seed, c.probe_seed + c.probe_episodes - 1}},
          {"config", to_toml(fields)},
          {"losses", losses},
          {"probe", probe},
          {"seconds", {{"render", r.render_s}, {"fit", r.fit_s}, {"probe", r.probe_s}}},
          {"torch_threads", at::get_num_threads()},
          {"commit", build_commit()}};
}

// The module with its metadata inside, and the metadata beside it (`out`.json), each written to a
// temporary name first so that an interrupted fit never leaves a half-written file.
void save(torch::jit::Module& network, const nlohmann::json& meta, const fs::path& out) {
  const std::string text = meta.dump(2) + "\n";
  const fs::path tmp = out.string() + ".partial";
  try {
    network.save(tmp.string(), {{kFittedMetadataName, text}});
  } catch (const c10::Error& e) {
    fail("fit-encoder: cannot write '{}': {}", out.string(),
         std::string(e.what()).substr(0, std::string(e.what()).find('\n')));
  }
  fs::rename(tmp, out);
  write_file_atomic(out.string() + ".json", text);
}

std::vector<FitTaskScore> probe_fitted(const FitConfig& c, const std::vector<std::string>& tasks,
                                       const fs::path& module_path, std::FILE* log, int workers) {
  ImageEncoderConfig fitted{.spec = "fitted:" + module_path.string()};
  auto encoder = make_image_encoder(fitted);
  auto pixels = make_image_encoder(ImageEncoderConfig{});
  std::vector<FitTaskScore> out;
  for (auto& t : record_tasks(c.data, c.probe_seed, c.probe_episodes, tasks, workers)) {
    FitTaskScore s{t.task, score_encoder(*encoder, t.data), score_encoder(*pixels, t.data)};
    fmt::print(log,
               "fit-encoder: {} on held-out seeds {}..{}: fitted spearman {:.3f} auc {:.3f}, "
               "pixels spearman {:.3f} auc {:.3f}\n",
               t.task, c.probe_seed, c.probe_seed + c.probe_episodes - 1, s.fitted.spearman,
               s.fitted.auc, s.pixels.spearman, s.pixels.auc);
    out.push_back(s);
  }
  return out;
}

}  // namespace

FitReport fit_encoder(const FitConfig& config, const std::vector<std::string>& names,
                      const fs::path& out, std::FILE* log, int render_workers) {
  if (names.empty()) fail("fit-encoder: no tasks");
  check_seeds(config);
  std::vector<std::string> tasks;  // canonical names, as the metadata records them
  for (const auto& name : names) tasks.push_back(tasks::resolve_task_name(name).task);
  FitReport report;
  auto start = Clock::now();
  auto episodes =
      record_tasks(config.data, config.data.env.seed, config.data.episodes, tasks, render_workers);
  report.render_s = seconds_since(start);
  for (const auto& t : episodes) {
    fmt::print(log, "fit-encoder: {}: {} expert episodes with a goal frame ({} skipped)\n", t.task,
               t.data.goals.size(), t.data.skipped);
  }
  start = Clock::now();
  Fitter fitter(config, episodes);
  report.losses = train(fitter, config, log);
  report.fit_s = seconds_since(start);
  episodes.clear();  // the training frames are not needed any more
  report.metadata = metadata(config, tasks, report);
  save(fitter.network(), report.metadata, out);
  start = Clock::now();
  report.probe = probe_fitted(config, tasks, out, log, render_workers);
  report.probe_s = seconds_since(start);
  report.metadata = metadata(config, tasks, report);
  save(fitter.network(), report.metadata, out);
  return report;
}

ProbeMeans mean_probe(const nlohmann::json& probe) {
  ProbeMeans m;
  const double n = static_cast<double>(probe.size());
  for (const auto& t : probe) {
    m.fitted_spearman += t.at("fitted").at("spearman").get<double>() / n;
    m.fitted_auc += t.at("fitted").at("auc").get<double>() / n;
    m.pixels_spearman += t.at("pixels").at("spearman").get<double>() / n;
    m.pixels_auc += t.at("pixels").at("auc").get<double>() / n;
  }
  return m;
}

}  // namespace lagea::encoders
