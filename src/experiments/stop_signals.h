// A stop request from SIGINT/SIGTERM, for the long loops (training, the sweep): the loop polls
// it, checkpoints and returns instead of dying mid-write.
#pragma once

#include <csignal>

namespace lagea::experiments {

// While one exists, SIGINT and SIGTERM only set the flag; the old handlers come back after.
// Installed without SA_RESTART, so a blocking waitpid() returns EINTR and its caller can act.
class StopSignals {
 public:
  StopSignals();  // clears the flag
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  static bool requested();

 private:
  struct sigaction old_int_ = {}, old_term_ = {};
};

}  // namespace lagea::experiments
