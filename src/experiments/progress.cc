#include "experiments/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <numeric>

#include "core/duration_text.h"

namespace lagea::experiments {
namespace {

constexpr size_t kRecentEpisodes = 20;
constexpr std::chrono::seconds kRateWindow{60}, kSampleEvery{1};

// "- steps/s  ETA -" while there is no rate (the warm-up's last step starts it over): a printed 0
// would read as a stalled run, and so would a slow rate rounded to 0: it keeps decimals ("0.25").
std::string rate_and_eta(double steps_per_s, double eta_s, const char* gap) {
  if (steps_per_s <= 0) return fmt::format("- steps/s{}ETA -", gap);
  int decimals = steps_per_s < 1 ? 2 : steps_per_s < 10 ? 1 : 0;
  return fmt::format("{:.{}f} steps/s{}ETA {}", steps_per_s, decimals, gap, duration_text(eta_s));
}

}  // namespace

Progress::Progress(std::FILE* out, int64_t total, int64_t warmup, Clock clock)
    : out_(out),
      tty_(out && ::isatty(fileno(out))),
      total_(total),
      warmup_(warmup),
      clock_(std::move(clock)),
      last_draw_(clock_()) {}

double Progress::steps_per_s() const {
  if (samples_.empty()) return 0.0;
  const Sample& oldest = samples_.front();
  double s = std::chrono::duration<double>(clock_() - oldest.time).count();
  return s < std::chrono::duration<double>(kSampleEvery).count() ? 0.0 : (step_ - oldest.step) / s;
}

double Progress::eta_s() const {
  double sps = steps_per_s();
  return sps > 0 ? (total_ - step_) / sps : -1.0;
}

void Progress::update(int64_t step) {
  auto now = clock_();
  if (warmup_ > 0 && step == warmup_) samples_.clear();   // its rate says nothing of updates
  if (samples_.empty()) samples_.push_back({now, step});  // the session's (or updates') start
  step_ = step;
  if (now - samples_.back().time >= kSampleEvery) samples_.push_back({now, step});
  while (samples_.size() > 2 && now - samples_[1].time >= kRateWindow) samples_.pop_front();
  // redraw at most 4 times a second
  if (tty_ && now - last_draw_ > std::chrono::milliseconds(250)) {
    last_draw_ = now;
    draw();
  }
}

void Progress::episode(bool success) {
  recent_.push_back(success);
  if (recent_.size() > kRecentEpisodes) recent_.pop_front();
}

void Progress::feedback(int64_t delivered, int64_t repaired, int64_t failed, int64_t late) {
  feedback_ = fmt::format(" | fb {} ok, {} repaired, {} failed, {} late", delivered - failed,
                          repaired, failed, late);
}

void Progress::draw() {
  double rate = recent_.empty() ? 0.0
                                : std::accumulate(recent_.begin(), recent_.end(), 0.0) /
                                      static_cast<double>(recent_.size());
  std::string eval = last_eval_ < 0 ? "-" : fmt::format("{:.2f}", last_eval_);
  fmt::print(out_, "\rstep {}/{} | {} | eval success {} | episode success {:.2f}{} ", step_, total_,
             rate_and_eta(steps_per_s(), eta_s(), " | "), eval, rate, feedback_);
  std::fflush(out_);
}

void Progress::eval(int64_t step, const EvalResult& r) {
  update(step);  // the trainer evaluates before its own update() of this step
  last_eval_ = r.success_final;
  if (!out_ || tty_) return;
  fmt::print(
      out_,
      "step {}/{}  eval success {:.2f} (any step {:.2f}) return {:.1f} progress {:.2f}  {}{}\n",
      step, total_, r.success_final, r.success_any, r.mean_return, r.progress_mean,
      rate_and_eta(steps_per_s(), eta_s(), "  "), feedback_);
  std::fflush(out_);
}

void Progress::finish() {
  if (!tty_) return;
  draw();
  fmt::print(out_, "\n");
}

}  // namespace lagea::experiments
