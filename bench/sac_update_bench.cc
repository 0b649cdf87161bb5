// SAC update time at batch 256 (256-256 networks, 39-D obs, 4-D actions) on 1 and 2 cores,
// beside the same update in Python/PyTorch (bench/sac_update.py, Debian's python3-torch) timed
// in the same run. Our rows: 1 thread with both critics on it; 1 thread plus the second critic
// on its own thread (sac.parallel_critics: what training does when nothing else of the run needs
// the second core); 2 intra-op threads; and the first two again with sac.bf16_gemm (bfloat16
// GEMM operands; Python stays float32, so that ratio is the opt-in's against the float
// reference). Each is compared with Python at as many cores; and, with --memory, the resident
// memory of a full 500k replay buffer with two 1024-float frame embeddings and a 768-float feedback
// embedding per row.
//
//   build-*/bench/sac_update_bench [--blocks N] [--threads T]   timing table and ratio
// The two sides take turns, one block of 20 updates each, N times (default 30), so that drift
// of a shared machine hits both alike. Each side reports its median and best block; the ratio
// is Python's median over ours (and the best-block ratio beside it).
//   build-*/bench/sac_update_bench --memory                     buffer memory, computed and
//   measured
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/allocator.h"
#include "core/host.h"
#include "core/rng.h"
#include "learn/replay_buffer.h"
#include "learn/sac.h"

namespace {

using namespace lagea;

constexpr int kObs = 39, kAction = 4;

constexpr int kBlock = 20;

// Our update on synthetic replay rows; block(n) runs n updates and returns ms per update.
class LibtorchSide {
 public:
  explicit LibtorchSide(const learn::SacConfig& config)
      : config_(config),
        buffer_(layout_, 10'000),
        sac_(config_, kObs, kAction, 0),
        batch_(layout_, config_.batch_size) {
    std::vector<float> obs(kObs), next(kObs), action(kAction);
    for (int i = 0; i < 10'000; ++i) {
      for (auto& x : obs) x = float(rng_.normal());
      for (auto& x : next) x = float(rng_.normal());
      for (auto& x : action) x = float(rng_.uniform(-1, 1));
      buffer_.add({.obs = obs, .action = action, .reward = -1, .next_obs = next});
    }
    block(kBlock);  // warm-up
  }
  double block(int n) {
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      buffer_.sample(rng_, batch_);
      sac_.update(batch_, batch_.reward);
    }
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
               .count() /
           n;
  }

 private:
  learn::SacConfig config_;
  learn::ReplayLayout layout_{kObs, kAction};
  learn::ReplayBuffer buffer_;
  Rng rng_{0};
  learn::Sac sac_;
  learn::Batch batch_;
};

// bench/sac_update.py as a child process that runs a block whenever asked (it warms up first).
class PythonSide {
 public:
  explicit PythonSide(int threads) {
    // the malloc settings keep_freed_heap_memory() gives our side, so the ratio compares the
    // updates and not the allocators (a GLIBC_TUNABLES of the caller's own wins)
    ::setenv("GLIBC_TUNABLES",
             "glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=1073741824", 0);
    int to_child[2], from_child[2];
    if (::pipe(to_child) != 0 || ::pipe(from_child) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, to_child[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, from_child[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, to_child[1]);
    posix_spawn_file_actions_addclose(&actions, from_child[0]);
    std::string script = std::string(LAGEA_SOURCE_DIR) + "/bench/sac_update.py";
    std::string thread_arg = std::to_string(threads);
    const char* argv[] = {"/usr/bin/python3", script.c_str(), "--threads", thread_arg.c_str(),
                          nullptr};
    int err = posix_spawn(&pid_, argv[0], &actions, nullptr, const_cast<char**>(argv), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(to_child[0]);
    ::close(from_child[1]);
    if (err != 0) throw std::runtime_error("cannot start /usr/bin/python3");
    in_ = ::fdopen(to_child[1], "w");
    out_ = ::fdopen(from_child[0], "r");
  }
  ~PythonSide() {
    std::fclose(in_);  // end of input: the script exits
    std::fclose(out_);
    ::waitpid(pid_, nullptr, 0);
  }
  double block(int n) {
    std::fprintf(in_, "%d\n", n);
    std::fflush(in_);
    char line[64] = {};
    if (!std::fgets(line, sizeof line, out_)) {
      throw std::runtime_error("bench/sac_update.py stopped (is python3-torch installed?)");
    }
    return std::atof(line);
  }

 private:
  pid_t pid_ = -1;
  std::FILE* in_ = nullptr;
  std::FILE* out_ = nullptr;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t mid = v.size() / 2;
  return v.size() % 2 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
}

// One row: ours with `threads` intra-op threads (and with the second critic on its own thread
// if `parallel_critics`, bfloat16 GEMM operands if `bf16`) against Python with as many threads
// as ours uses cores.
void compare(int threads, bool parallel_critics, bool bf16, int blocks) {
  learn::set_torch_threads(threads);
  learn::SacConfig config;
  config.parallel_critics = parallel_critics;
  config.bf16_gemm = bf16;
  LibtorchSide ours(config);
  const int cores = threads + (parallel_critics ? 1 : 0);
  PythonSide python(cores);
  std::vector<double> ours_ms, python_ms;
  for (int b = 0; b < blocks; ++b) {
    ours_ms.push_back(ours.block(kBlock));
    python_ms.push_back(python.block(kBlock));
  }
  double ours_median = median(ours_ms), python_median = median(python_ms);
  double ours_best = *std::min_element(ours_ms.begin(), ours_ms.end());
  double python_best = *std::min_element(python_ms.begin(), python_ms.end());
  auto ours_label =
      fmt::format("{}{}{}", threads, parallel_critics ? " + critic" : "", bf16 ? " bf16" : "");
  fmt::print("{:>15} {:>9.3f} {:>9.3f} {:>7} {:>9.3f} {:>9.3f} {:>8.2f} {:>8.2f}\n", ours_label,
             ours_median, ours_best, cores, python_median, python_best, python_median / ours_median,
             python_best / ours_best);
  std::fflush(stdout);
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
  keep_freed_heap_memory();  // as the lagea binary does; the Python child gets the same below
  int blocks = 30;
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
      "SAC update, batch 256, 256-256 MLPs: {} alternating blocks of {} updates per side, "
      "ms/update (OPENBLAS_CORETYPE={})\non {}\n",
      blocks, kBlock, kernels ? kernels : "unset: detected", lagea::cpu_description());
  fmt::print("{:>35} {:>27} {:>17}\n", "libtorch (ours)", "python3-torch", "ratio");
  fmt::print("{:>15} {:>9} {:>9} {:>7} {:>9} {:>9} {:>8} {:>8}\n", "threads", "median", "best",
             "threads", "median", "best", "median", "best");
  for (int threads : thread_counts) {
    compare(threads, /*parallel_critics=*/false, /*bf16=*/false, blocks);
    if (threads == 1) {
      compare(threads, /*parallel_critics=*/true, /*bf16=*/false, blocks);
      compare(threads, /*parallel_critics=*/false, /*bf16=*/true, blocks);
      compare(threads, /*parallel_critics=*/true, /*bf16=*/true, blocks);
    }
  }
  return 0;
}
