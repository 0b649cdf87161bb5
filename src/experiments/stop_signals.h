// A stop request from SIGINT/SIGTERM/SIGUSR1 (Slurm's warning before a time limit), for the long
// loops (training, the sweep): the loop polls it, checkpoints and returns instead of dying
// mid-write.
#pragma once

#include <csignal>
#include <cstddef>
#include <vector>

namespace lagea::experiments {

// While one exists, SIGINT, SIGTERM and SIGUSR1 only set the flag; the old handlers come back
// after. A second SIGINT or SIGTERM a second or more after the first exits at once with status
// 128 + signal (130 for Ctrl-C), without the checkpoint the first one was writing (the previous
// one stays intact). Installed without SA_RESTART, so a blocking waitpid() returns EINTR and its
// caller can act. The handler runs on an alternate stack of the constructing thread (the one
// kill(pid) reaches first): library kernels on that thread may keep data below the stack pointer,
// beyond the ABI's red zone, and a signal frame pushed there corrupted the heap in about 1 of 5
// Ctrl-Cs during a SAC update (seen: glibc "corrupted size vs. prev_size" in 5 of 24 tries; 0 of 24
// with the alternate stack).
class StopSignals {
 public:
  StopSignals();  // clears the flag
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  static bool requested();

 private:
  static constexpr size_t kAltStackBytes = 64 << 10;
  std::vector<char> alt_stack_;
  stack_t old_stack_ = {};
  struct sigaction old_int_ = {}, old_term_ = {}, old_usr1_ = {};
};

}  // namespace lagea::experiments
