// The reward probe (`lagea probe-reward`): does a method's shaping signal carry information about
// progress, before any policy is trained on it? Episodes of graded quality (the scripted expert,
// each action replaced by a uniform random one with probability epsilon) are recorded once per
// task. Each probed variant then takes them through the training loop's own stages: the frame
// embeddings into replay rows, the reflections and key-frame weights through the feedback
// channel, head updates on batches sampled from the training episodes' rows; and its per-step
// reward terms are scored on the held-out episodes (experiments/probe_scores.h).
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "env/environment.h"
#include "experiments/frame_encoder.h"
#include "experiments/probe_scores.h"
#include "experiments/run_config.h"
#include "experiments/train_env.h"

namespace lagea::experiments {

struct RewardProbeConfig {
  // the quality levels: the chance that a step's action is uniform random instead of the expert's
  std::vector<double> epsilons = {0, 0.25, 0.5, 0.75, 1};
  int train_episodes = 4;    // per level: the heads train on these (20 episodes, 10k rows)
  int heldout_episodes = 5;  // per level: scored only (25 episodes: chance Spearman +-0.2)
  int updates = 1000;        // head updates of sac.batch_size rows: ~25 passes over the rows
};

// A probed configuration: a method of the table, with config overrides for an ablation.
struct ProbeVariant {
  std::string name;               // e.g. "lagea/no-key-frames"
  std::string method;             // the method table's name
  std::vector<std::string> sets;  // key=value on top of the run's config
  std::string what;               // one line, for --help and the report
};

// Every method with a learned reward, then LaGEA's ablation switches (docs/shaping.md).
const std::vector<ProbeVariant>& probe_variants();
// Throws lagea::Error naming the choices for an unknown name.
const ProbeVariant& find_probe_variant(const std::string& name);

// One recorded episode, T steps.
struct ProbeEpisode {
  uint64_t seed = 0;
  double quality = 0;  // graded episodes: 1 - epsilon; a run's: its place in training, 0..1
  bool heldout = false;
  std::vector<float> obs;            // ((T + 1) x obs_dim), the reset observation first
  std::vector<float> actions;        // (T x action_dim)
  std::vector<float> frames;         // ((T + 1) x frame_dim), the reset frame first
  std::vector<uint8_t> success;      // (T) after each action
  std::vector<uint8_t> terminated;   // (T)
  std::vector<double> progress;      // (T) the dense oracle reward after each action (Meta-World:
                                     // 10 x the task's progress in [0, 1])
  std::vector<env::StepInfo> infos;  // (T) privileged state, for the reflections
  int steps() const { return static_cast<int>(success.size()); }
  // The frame after step t's action, `dim` wide.
  std::span<const float> frame_after(int t, size_t dim) const {
    return std::span(frames).subspan((t + 1) * dim, dim);
  }
};

struct ProbeData {
  std::vector<ProbeEpisode> episodes;  // training episodes, then held-out ones
  int obs_dim = 0, action_dim = 0, frame_dim = 0;
  double record_s = 0;
};

// Records the episodes on `env` (which pays the dense reward: it is the probe's task progress),
// embedding frames with `frames`. Seeds come from the run seed's probe stream.
ProbeData record_probe_episodes(TrainEnv& env, FrameEncoder& frames,
                                const RewardProbeConfig& config, int64_t seed,
                                std::FILE* log = nullptr);

struct VariantScores {
  std::string variant, what;
  std::vector<SignalScore> signals;  // "shaping" first, then the method's terms
  // the method's statistics (metrics.csv columns: signal statistics, rho, ...) on one batch of
  // every held-out row
  std::vector<std::pair<std::string, double>> stats;
  double train_s = 0;  // head updates' wall time
};

struct RewardProbeResult {
  std::string task, env_variant;
  std::string recorded;  // one sentence: what the episodes are, how the heads were trained
  std::vector<uint64_t> train_seeds, heldout_seeds;
  int heldout_successes = 0;        // held-out episodes with a success step
  std::vector<VariantScores> rows;  // "reference" (task progress, random noise) first
  double record_s = 0;
};

// Probes `variants` on the task of `config.env` (config: the run's, before the variant's
// method and overrides). Reflections are logged to `feedback_dir`/<variant>.jsonl. Throws
// lagea::Error for an unknown variant, bad overrides, or held-out episodes of one outcome only
// when nothing can be scored.
RewardProbeResult probe_rewards(const RunConfig& config, const RewardProbeConfig& probe,
                                const std::vector<std::string>& variants,
                                const std::filesystem::path& feedback_dir,
                                std::FILE* log = nullptr);

// The probe on a run's own episodes (`lagea probe-run`): `count` of the training episodes in
// RUN_DIR/episodes.jsonl, evenly spaced over them, replayed from their seeds and actions and
// scored, all held out, by the run's method with its heads as its last checkpoint holds them (no
// head update). An episode's quality is its place in the run's training (0 first, 1 last).
// Reflections go to `feedback_log` (its directory made once the run has been checked). Throws
// lagea::Error, writing nothing, for a run without a checkpoint or episodes.jsonl, a method
// without a learned reward, or a replay that does not end as the run logged.
RewardProbeResult probe_run(const std::filesystem::path& run_dir, int count,
                            const std::filesystem::path& feedback_log, std::FILE* log = nullptr);

}  // namespace lagea::experiments
