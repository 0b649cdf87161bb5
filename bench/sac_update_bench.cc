// SAC update time at batch 256 (256-256 networks, 39-D obs, 4-D actions) on 1 and 2 threads,
// beside the same update in Python/PyTorch (bench/sac_update.py, Debian's python3-torch) timed
// in the same run; and, with --memory, the resident memory of a full 500k replay buffer with
// two 1024-float frame embeddings and a 768-float feedback embedding per row.
//
//   build-*/bench/sac_update_bench [--blocks N]       timing table and ratio
// Each side reports its best block of 20 updates out of N (default 10): on a shared machine the
// minimum is the least disturbed estimate, and both sides are treated alike.
//   build-*/bench/sac_update_bench --memory           buffer memory, computed and measured
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "core/rng.h"
#include "learn/replay_buffer.h"
#include "learn/sac.h"

namespace {

using namespace lagea;

constexpr int kObs = 39, kAction = 4;

constexpr int kBlock = 20;

double libtorch_ms(int threads, int blocks) {
  learn::set_torch_threads(threads);
  learn::SacConfig config;
  learn::ReplayLayout layout{kObs, kAction};
  learn::ReplayBuffer buffer(layout, 10'000);
  Rng rng(0);
  std::vector<float> obs(kObs), next(kObs), action(kAction);
  for (int i = 0; i < 10'000; ++i) {
    for (auto& x : obs) x = float(rng.normal());
    for (auto& x : next) x = float(rng.normal());
    for (auto& x : action) x = float(rng.uniform(-1, 1));
    buffer.add({.obs = obs, .action = action, .reward = -1, .next_obs = next});
  }
  learn::Sac sac(config, kObs, kAction, 0);
  learn::Batch batch(layout, config.batch_size);
  auto run = [&](int n) {
    for (int i = 0; i < n; ++i) {
      buffer.sample(rng, batch);
      sac.update(batch, batch.reward);
    }
  };
  run(kBlock);
  double best = 1e300;
  for (int b = 0; b < blocks; ++b) {
    auto start = std::chrono::steady_clock::now();
    run(kBlock);
    best = std::min(
        best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                      .count() /
                  kBlock);
  }
  return best;
}

double python_ms(int threads, int blocks) {
  std::string cmd =
      fmt::format("/usr/bin/python3 {}/bench/sac_update.py --threads {} --blocks {} --block {}",
                  LAGEA_SOURCE_DIR, threads, blocks, kBlock);
  std::FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  char line[64] = {};
  bool ok = std::fgets(line, sizeof line, pipe) != nullptr;
  ::pclose(pipe);
  return ok ? std::atof(line) : -1;
}

int64_t resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  int64_t value = 0;
  while (status >> key) {
    if (key == "VmRSS:") {
      status >> value;
      return value;
    }
    status.ignore(1 << 20, '\n');
  }
  return -1;
}

void memory() {
  learn::ReplayLayout layout{kObs, kAction, 1024, 768};
  const int64_t capacity = 500'000;
  int64_t before = resident_kib();
  learn::ReplayBuffer buffer(layout, capacity);
  int64_t allocated = resident_kib();
  std::vector<float> obs(kObs, 0.5f), action(kAction, 0.1f), frame(1024, 0.25f);
  for (int64_t i = 0; i < capacity; ++i) {
    buffer.add({.obs = obs,
                .action = action,
                .reward = -1,
                .next_obs = obs,
                .episode = i / 500,
                .step = int(i % 500),
                .frame_before = frame,
                .frame_after = frame});
  }
  int64_t full = resident_kib();
  double computed = double(buffer.row_width()) * 4 * capacity / (1 << 30);
  fmt::print(
      "replay buffer 500k rows x {} floats (obs 39 x2, action 4, 6 scalars, frames 1024 x2, "
      "feedback 768)\n  computed {:.2f} GiB; resident: before {:.2f} GiB, after construction "
      "{:.2f} GiB, full {:.2f} GiB (+{:.2f} GiB)\n",
      buffer.row_width(), computed, before / 1048576.0, allocated / 1048576.0, full / 1048576.0,
      (full - before) / 1048576.0);
}

}  // namespace

int main(int argc, char** argv) {
  int blocks = 10;
  std::vector<int> thread_counts = {1, 2};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--memory")) {
      memory();
      return 0;
    }
    if (!std::strcmp(argv[i], "--blocks") && i + 1 < argc) blocks = std::atoi(argv[++i]);
    // one count per process: libtorch's thread pool is not resized cleanly once it has run
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) thread_counts = {std::atoi(argv[++i])};
  }
  const char* kernels = std::getenv("OPENBLAS_CORETYPE");
  fmt::print(
      "SAC update, batch 256, 256-256 MLPs: best of {} blocks of {} updates, ms/update "
      "(OPENBLAS_CORETYPE={})\n",
      blocks, kBlock, kernels ? kernels : "unset: detected");
  fmt::print("{:>8} {:>14} {:>14} {:>8}\n", "threads", "libtorch ms", "python ms", "ratio");
  for (int threads : thread_counts) {
    double ours = libtorch_ms(threads, blocks);
    double py = python_ms(threads, blocks);
    fmt::print("{:>8} {:>14.3f} {:>14.3f} {:>8.2f}\n", threads, ours, py, py > 0 ? py / ours : 0.0);
    std::fflush(stdout);
  }
  return 0;
}
