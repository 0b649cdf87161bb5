#include "experiments/stop_signals.h"

#include <time.h>
#include <unistd.h>

namespace lagea::experiments {
namespace {

volatile std::sig_atomic_t g_stop = 0;
timespec g_first = {};  // when the first stop signal came (written by the handler only)
// A SIGINT/SIGTERM this long after the first one exits at once. Shorter gaps are one request: a
// terminal's ^C reaches a sweep's children and the sweep forwards it to them too.
constexpr double kSecondSignalGap_s = 1.0;

void request_stop(int signal) {
  timespec now = {};
  ::clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
  if (g_stop == 0) {
    g_first = now;
    g_stop = 1;
    return;
  }
  const double since =
      double(now.tv_sec - g_first.tv_sec) + 1e-9 * double(now.tv_nsec - g_first.tv_nsec);
  if (signal != SIGUSR1 && since >= kSecondSignalGap_s) ::_exit(128 + signal);
}

}  // namespace

StopSignals::StopSignals() : alt_stack_(kAltStackBytes) {
  g_stop = 0;
  stack_t ours = {};
  ours.ss_sp = alt_stack_.data();
  ours.ss_size = alt_stack_.size();
  ::sigaltstack(&ours, &old_stack_);
  struct sigaction stop = {};
  stop.sa_handler = request_stop;
  stop.sa_flags = SA_ONSTACK;
  ::sigemptyset(&stop.sa_mask);
  ::sigaction(SIGINT, &stop, &old_int_);
  ::sigaction(SIGTERM, &stop, &old_term_);
  // Slurm's warning before a time limit (sbatch --signal=B:USR1@<s>, passed on by the batch shell)
  ::sigaction(SIGUSR1, &stop, &old_usr1_);
}

StopSignals::~StopSignals() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
  ::sigaction(SIGUSR1, &old_usr1_, nullptr);
  ::sigaltstack(&old_stack_, nullptr);
}

bool StopSignals::requested() { return g_stop != 0; }

}  // namespace lagea::experiments
