#include "experiments/stage_clock.h"

#include <cmath>

namespace lagea::experiments {
namespace {

const std::array<std::string, StageClock::kStages + StageClock::kSideJobs> kNames = {
    "act", "physics",    "render",      "encode", "record",     "store", "sample",   "reward",
    "sac", "wait_heads", "episode_end", "eval",   "checkpoint", "heads", "plain_sac"};

}  // namespace

const std::vector<std::string>& StageClock::columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c;
    for (const std::string& name : kNames) c.push_back("time_" + name + "_ms");
    return c;
  }();
  return columns;
}

StageClock::Clock::time_point StageClock::start() {
  last_ = Clock::now();
  episode_ = session_ = {};
  return last_;
}

StageClock::Clock::time_point StageClock::lap(Stage stage) {
  Clock::time_point now = Clock::now();
  double s = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  auto i = static_cast<size_t>(stage);
  episode_.seconds[i] += s;
  session_.seconds[i] += s;
  if (stage == Stage::kPhysics) ++episode_.steps, ++session_.steps;
  return now;
}

void StageClock::side_total(SideJob job, double seconds) {
  auto j = static_cast<size_t>(job);
  double s = seconds - side_seen_[j];
  side_seen_[j] = seconds;
  episode_.seconds[kStages + j] += s;
  session_.seconds[kStages + j] += s;
}

std::vector<double> StageClock::ms_per_step(const Sums& sums) {
  std::vector<double> ms;
  for (double s : sums.seconds) ms.push_back(sums.steps ? 1000.0 * s / sums.steps : NAN);
  return ms;
}

std::vector<double> StageClock::end_episode() {
  std::vector<double> ms = ms_per_step(episode_);
  episode_ = {};
  return ms;
}

std::vector<std::pair<std::string, double>> StageClock::session() const {
  std::vector<double> ms = ms_per_step(session_);
  std::vector<std::pair<std::string, double>> named;
  for (size_t i = 0; i < ms.size(); ++i) named.emplace_back(kNames[i], ms[i]);
  return named;
}

}  // namespace lagea::experiments
