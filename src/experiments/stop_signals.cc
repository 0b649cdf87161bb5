#include "experiments/stop_signals.h"

namespace lagea::experiments {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void request_stop(int) { g_stop = 1; }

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
