#include "shaping/relay.h"

#include <charconv>
#include <sstream>
#include <string>
#include <string_view>

#include "core/error.h"
#include "shaping/state_archive.h"

namespace lagea::shaping {
namespace {

std::vector<int> parse_freqs(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t first = item.find_first_not_of(' '), last = item.find_last_not_of(' ');
    std::string_view digits =
        first == std::string::npos ? "" : std::string_view(item).substr(first, last - first + 1);
    int f = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), f);
    if (ec != std::errc() || end != digits.data() + digits.size() || f <= 0) {
      fail("relay.freqs '{}': '{}' is not a positive integer", text, item);
    }
    out.push_back(f);
  }
  if (out.empty()) fail("relay.freqs '{}': expected comma-separated positive integers", text);
  return out;
}

}  // namespace

RelaySchedule::RelaySchedule(const RelayConfig& config, uint64_t seed)
    : config_(config), freqs_(parse_freqs(config.freqs)), rng_(seed) {}

void RelaySchedule::begin_episode() {
  freq_ = freqs_[rng_.integer(0, static_cast<int64_t>(freqs_.size()) - 1)];
  main_first_ = episodes_ % 2 == 0;
  ++episodes_;
}

Agent RelaySchedule::agent_at(int step) const {
  if (!active() || freq_ == 0) return Agent::kMain;
  bool first_agent = (step / freq_) % 2 == 0;
  return first_agent == main_first_ ? Agent::kMain : Agent::kPlain;
}

void RelaySchedule::end_episode(int positive_frames) { positives_ += positive_frames; }

void RelaySchedule::save(torch::serialize::OutputArchive& archive) const {
  write_text(archive, "rng", rng_.save());
  write_number(archive, "freq", freq_);
  write_number(archive, "episodes", episodes_);
  write_number(archive, "main_first", main_first_);
  write_number(archive, "positives", positives_);
}

void RelaySchedule::load(torch::serialize::InputArchive& archive) {
  rng_.restore(read_text(archive, "rng"));
  freq_ = static_cast<int>(read_number(archive, "freq"));
  episodes_ = static_cast<int>(read_number(archive, "episodes"));
  main_first_ = read_number(archive, "main_first") != 0;
  positives_ = static_cast<int>(read_number(archive, "positives"));
}

}  // namespace lagea::shaping
