// Throughput of episode collection with feedback off and on against a VLM server that takes 2 s
// per reflection (issue #6: on >= 95 % of off). Each env step is busy work of a training step's
// cost; each episode end submits its record, with 64 frames to encode as PNG, to the async
// worker, which talks to a loopback server speaking the OpenAI chat format.
// Off and on alternate for `rounds` rounds so that a change in machine load hits both arms.
//   feedback_async_bench [episodes=2] [step_ms=8] [server_delay_s=2] [frame_size=256] [rounds=3]
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdlib>

#include "feedback/async_feedback.h"
#include "net/test_server.h"
#include "render/gl_context.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace lagea;

struct Args {
  int episodes = 2;      // per round and arm
  double step_ms = 8.0;  // a SAC update at batch 256 on this machine (platform.md)
  double server_delay_s = 2.0;
  int frame_size = 256;
  int length = 500;
  int rounds = 3;
};

// Spins for `ms` like a training step would (no sleeping: it holds a core).
double busy(double ms) {
  auto until = Clock::now() + std::chrono::duration<double, std::milli>(ms);
  double x = 0;
  while (Clock::now() < until) {
    for (int i = 0; i < 1000; ++i) x += std::sin(x + i);
  }
  return x;
}

feedback::EpisodeRecord make_record(const Args& a, int episode) {
  feedback::EpisodeRecord r;
  r.task = "bench-v2";
  r.instruction = "Benchmark the feedback path.";
  r.steps.resize(a.length);
  for (int step : feedback::frame_steps(a.length, 64)) {
    render::Image image{a.frame_size, a.frame_size,
                        std::vector<uint8_t>(3 * a.frame_size * a.frame_size)};
    for (size_t i = 0; i < image.rgb.size(); ++i) {
      image.rgb[i] = static_cast<uint8_t>((i * 7 + step * 13 + episode) % 251);
    }
    r.frames.push_back({step, std::move(image)});
  }
  return r;
}

std::string valid_reply() {
  nlohmann::json reply = {
      {"task", "bench-v2"},
      {"outcome", "failure"},
      {"primary_error", {{"code", "drift_from_goal"}, {"explanation", "It drifted."}}},
      {"secondary_factors", nlohmann::json::array()},
      {"key_frame_indices", {10}},
      {"suggested_fix", "Go to the goal."},
      {"confidence", 0.5},
      {"summary", "The robot drifted away from the goal."}};
  return net::chat_reply(reply.dump());
}

// Seconds to collect a.episodes episodes; `feedback` null means feedback off.
double collect(const Args& a, feedback::AsyncFeedback* feedback) {
  auto start = Clock::now();
  double sink = 0;
  for (int e = 0; e < a.episodes; ++e) {
    feedback::EpisodeRecord record = make_record(a, e);  // outside the timed steps in both arms
    for (int t = 0; t < a.length; ++t) sink += busy(a.step_ms);
    if (feedback != nullptr) {
      feedback->submit(static_cast<uint64_t>(e), std::move(record));
      feedback->poll();
    }
  }
  double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (sink == 12345.678) std::puts("");  // keeps the busy work from being optimised away
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  lagea::render::rasterize_on_calling_thread();  // as the lagea CLI renders
  Args a;
  if (argc > 1) a.episodes = std::atoi(argv[1]);
  if (argc > 2) a.step_ms = std::atof(argv[2]);
  if (argc > 3) a.server_delay_s = std::atof(argv[3]);
  if (argc > 4) a.frame_size = std::atoi(argv[4]);

  if (argc > 5) a.rounds = std::atoi(argv[5]);

  auto server = net::TestServer::sequence({{.body = valid_reply(), .delay_s = a.server_delay_s}});
  feedback::FeedbackConfig config;
  config.vlm = "openai:" + server->url() + "/v1";
  config.http.read_timeout_s = a.server_delay_s + 10;
  feedback::FeedbackStats stats;
  double off_s = 0, on_s = 0;
  {
    feedback::AsyncFeedback worker(feedback::make_backend(config, 0), config);
    for (int round = 0; round < a.rounds; ++round) {
      double off = collect(a, nullptr);
      double on = collect(a, &worker);
      fmt::print("round {}: off {:.1f} steps/s, on {:.1f} steps/s\n", round,
                 a.episodes * a.length / off, a.episodes * a.length / on);
      off_s += off;
      on_s += on;
    }
    worker.wait_idle(a.server_delay_s + 30);  // after the timing: the last episode's reflection
    stats = worker.stats();
  }
  double steps = static_cast<double>(a.rounds) * a.episodes * a.length;
  double off = steps / off_s, on = steps / on_s;
  fmt::print(
      "{} rounds x {} episodes x {} steps, {:.1f} ms/step, server delay {:.1f} s, 64 frames "
      "{}x{}\n",
      a.rounds, a.episodes, a.length, a.step_ms, a.server_delay_s, a.frame_size, a.frame_size);
  fmt::print(
      "feedback off: {:.1f} steps/s\nfeedback on:  {:.1f} steps/s ({} delivered, {} failed, "
      "{} dropped)\nratio on/off: {:.3f} (target >= 0.95)\n",
      off, on, stats.delivered, stats.failed, stats.dropped, on / off);
  return 0;
}
