#include "experiments/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <numeric>

namespace lagea::experiments {
namespace {

constexpr size_t kRecentEpisodes = 20;

std::string duration(double seconds) {
  auto s = static_cast<int64_t>(std::max(seconds, 0.0));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, s / 60 % 60);
  return fmt::format("{}m{:02}s", s / 60, s % 60);
}

}  // namespace

Progress::Progress(std::FILE* out, int64_t total)
    : out_(out),
      tty_(out && ::isatty(fileno(out))),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

double Progress::steps_per_s() const {
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return first_step_ < 0 || s <= 0 ? 0.0 : (step_ - first_step_) / s;
}

void Progress::update(int64_t step) {
  if (first_step_ < 0) first_step_ = step - 1;
  step_ = step;
  auto now = std::chrono::steady_clock::now();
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
  double sps = steps_per_s();
  double rate = recent_.empty() ? 0.0
                                : std::accumulate(recent_.begin(), recent_.end(), 0.0) /
                                      static_cast<double>(recent_.size());
  std::string eval = last_eval_ < 0 ? "-" : fmt::format("{:.2f}", last_eval_);
  fmt::print(
      out_, "\rstep {}/{} | {:.0f} steps/s | ETA {} | eval success {} | episode success {:.2f}{} ",
      step_, total_, sps, sps > 0 ? duration((total_ - step_) / sps) : "-", eval, rate, feedback_);
  std::fflush(out_);
}

void Progress::eval(int64_t step, const EvalResult& r) {
  last_eval_ = r.success_final;
  if (!out_ || tty_) return;
  double sps = steps_per_s();
  fmt::print(
      out_,
      "step {}/{}  eval success {:.2f} (any step {:.2f}) return {:.1f}  {:.0f} steps/s  ETA {}{}\n",
      step, total_, r.success_final, r.success_any, r.mean_return, sps,
      sps > 0 ? duration((total_ - step) / sps) : "-", feedback_);
  std::fflush(out_);
}

void Progress::finish() {
  if (!tty_) return;
  draw();
  fmt::print(out_, "\n");
}

}  // namespace lagea::experiments
