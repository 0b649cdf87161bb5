#include "experiments/episode_card.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "experiments/episode_traces.h"
#include "experiments/gnuplot.h"
#include "experiments/run_config.h"
#include "experiments/run_dir.h"
#include "feedback/episode_record.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kGap = 4;             // white pixels between the strip's frames
constexpr size_t kLineChars = 150;  // text lines wrap here at the card's font size

// The feedback.jsonl line of `episode`, if one was logged.
std::optional<json> reflection_line(const RunDir& run, int64_t episode) {
  if (!fs::exists(run.feedback())) return std::nullopt;
  std::istringstream in(read_file(run.feedback()));
  for (std::string line; std::getline(in, line);) {
    json j = json::parse(line, nullptr, false);
    if (j.is_object() && j.value("episode", int64_t{-1}) == episode) return j;
  }
  return std::nullopt;
}

std::vector<int> cited_frames(const std::optional<json>& line) {
  if (!line || !line->contains("reflection")) return {};
  return line->at("reflection").value("key_frame_indices", std::vector<int>{});
}

struct Replay {
  std::vector<int> shown;          // strip steps, ascending
  std::vector<uint8_t> strip_rgb;  // the strip's pixels, rows top-down
  int width = 0, height = 0;
  std::vector<uint8_t> success;  // (T) the success test after each action
};

// Replays the trace (the environment contract makes it bit-identical to training) and renders
// the frames after the actions of the `shown` steps, side by side.
Replay replay(TrainEnv& env, const EpisodeTrace& t, std::vector<int> shown,
              const std::string& camera, int size) {
  Replay r{std::move(shown), {}, 0, size, {}};
  r.width = static_cast<int>(r.shown.size()) * (size + kGap) - kGap;
  r.strip_rgb.assign(static_cast<size_t>(r.width) * size * 3, 255);
  env.reset(t.seed);
  for (int step = 0, k = 0; step < t.length(); ++step) {
    r.success.push_back(env.step(t.action(step)).success);
    if (k == static_cast<int>(r.shown.size()) || r.shown[k] != step) continue;
    render::Image frame = env.render(camera, size, size);
    for (int y = 0; y < size; ++y) {
      std::copy_n(frame.pixel(0, y), 3 * size,
                  r.strip_rgb.begin() + 3 * (static_cast<size_t>(y) * r.width + k * (size + kGap)));
    }
    ++k;
  }
  return r;
}

std::vector<std::string> wrapped(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string line;
  for (std::string w; words >> w;) {
    if (!line.empty() && line.size() + 1 + w.size() > kLineChars) lines.push_back(line), line = "";
    line += (line.empty() ? "" : " ") + w;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string provenance_text(const json& p) {
  std::string who = p.value("source", "?");
  std::string model = p.value("model", "");
  return fmt::format("{}{}, {} mode, {} attempt(s), {:.2f} s{}", who,
                     model.empty() ? "" : " (" + model + ")", p.value("mode", "?"),
                     p.value("attempts", 0), p.value("latency_s", 0.0),
                     p.value("repaired", false) ? ", outcome repaired" : "");
}

// The card's text: the reflection and its provenance, or why there is none.
std::vector<std::string> reflection_text(const std::optional<json>& line, int64_t episode,
                                         const std::string& method) {
  if (!line) {
    return {
        fmt::format("No reflection logged for episode {} (method {}: feedback methods log "
                    "one per episode to feedback.jsonl)",
                    episode, method)};
  }
  std::vector<std::string> out = {"Reflection from " +
                                  provenance_text(line->value("provenance", json::object()))};
  auto add = [&out](const std::string& label, const std::string& text) {
    for (const auto& l : wrapped(label + ": " + text)) out.push_back(l);
  };
  if (!line->contains("reflection")) {
    add("No usable reflection", line->value("failure", line->value("free_text", "")));
    return out;
  }
  const json& r = line->at("reflection");
  const json& error = r.at("primary_error");
  add("Outcome",
      fmt::format("{} (confidence {})", r.value("outcome", "?"), r.value("confidence", 0.0)));
  add("Primary error",
      fmt::format("{}: {}", error.value("code", "?"), error.value("explanation", "")));
  auto factors = r.value("secondary_factors", std::vector<std::string>{});
  add("Secondary factors", factors.empty() ? "none" : fmt::format("{}", fmt::join(factors, ", ")));
  add("Suggested fix", r.value("suggested_fix", ""));
  add("Summary", r.value("summary", ""));
  add("Cited key frames", fmt::format("{}", fmt::join(cited_frames(line), ", ")));
  return out;
}

std::string datablock(const std::string& name, const std::vector<float>& values) {
  std::string out = fmt::format("${} << EOD\n", name);
  for (size_t t = 0; t < values.size(); ++t) out += fmt::format("{} {}\n", t, values[t]);
  return out + "EOD\n";
}

// Marks the strip frame of each step in `steps` with a coloured box and a tic label.
std::string strip_marks(const Replay& r, const std::vector<int>& keys,
                        const std::vector<int>& cited) {
  std::string out;
  std::vector<std::string> tics;
  for (size_t k = 0; k < r.shown.size(); ++k) {
    int step = r.shown[k], x0 = static_cast<int>(k) * (r.height + kGap);
    bool key = std::count(keys.begin(), keys.end(), step) > 0;
    bool cite = std::count(cited.begin(), cited.end(), step) > 0;
    tics.push_back(fmt::format("'{}' {}", step, x0 + r.height / 2));
    if (!key && !cite) continue;
    out +=
        fmt::format("set object rect from {},0 to {},{} front fs empty border lc rgb '{}' lw 5\n",
                    x0, x0 + r.height, r.height, key ? "#d62728" : "#ff7f0e");
  }
  return out + fmt::format("set xtics ({}) scale 0 rotate by 45 right\n", fmt::join(tics, ", "));
}

std::string strip_panel(const Replay& r, const fs::path& pixels, const std::vector<int>& keys,
                        const std::vector<int>& cited) {
  return fmt::format(
             "set origin 0,0.64\nset size 1,0.32\nset title 'Frames after the action at step "
             "t, labelled t (red: key frames that set the weights; orange: cited by the "
             "reflection only)'\n"
             "set xrange [0:{}]\nset yrange [0:{}]\nset size ratio -1\nunset ytics\nunset "
             "border\n",
             r.width, r.height) +
         strip_marks(r, keys, cited) +
         fmt::format(
             "plot {} binary array=({},{}) flipy format='%uchar' with rgbimage "
             "notitle\nunset object\nset size noratio\nset border\nset xtics auto norotate scale "
             "1\n",
             gnuplot_quote(pixels.string()), r.width, r.height);
}

// Success intervals shaded, key frames as red lines, s_t on the left axis, w_t on the right.
std::string curve_panel(const EpisodeTrace& t, const Replay& r) {
  std::string out =
      "set origin 0,0.30\nset size 1,0.32\nset title 'Goal similarity s_t and per-step weights "
      "w_t (green: the success test held)'\nset xlabel 'episode step t'\nset ylabel 'goal "
      "similarity s_t'\nset y2label 'weight w_t'\nset ytics nomirror\nset y2tics\nset grid\n";
  out += fmt::format("set xrange [0:{}]\nset yrange [*:*]\nset key top left opaque box\n",
                     std::max(1, t.length() - 1));
  for (size_t s = 0; s < r.success.size(); ++s) {
    if (r.success[s]) {
      out += fmt::format(
          "set object rect from {},graph 0 to {},graph 1 back fc rgb '#c7e9c0' fs solid "
          "noborder\n",
          s, s + 1);
    }
  }
  for (int k : t.key_frames.indices) {
    out +=
        fmt::format("set arrow from {},graph 0 to {},graph 1 nohead lc rgb '#d62728' dt 2\n", k, k);
  }
  const auto& kf = t.key_frames;
  std::vector<std::string> items;
  if (!kf.similarity.empty()) {
    items.push_back(
        "$similarity using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'goal "
        "similarity s_t'");
  }
  if (!kf.weights.empty()) {
    items.push_back(
        "$weights using 1:2 axes x1y2 with lines lw 2 lc rgb '#ff7f0e' title "
        "'weight w_t (right axis)'");
  }
  if (items.empty()) {
    out +=
        "set label 'this method has no goal-similarity curve or key frames' at graph 0.5,"
        "graph 0.5 center\n";
    items.push_back("1/0 notitle");
  }
  return out +
         fmt::format("plot {}\nunset object\nunset arrow\nunset label\n", fmt::join(items, ", "));
}

std::string text_panel(const std::vector<std::string>& lines) {
  std::string out =
      "set origin 0,0\nset size 1,0.28\nunset title\nunset xlabel\nunset ylabel\nunset "
      "y2label\nunset tics\nunset border\nunset grid\nunset key\nset xrange [0:1]\nset yrange "
      "[0:1]\n";
  for (size_t i = 0; i < lines.size(); ++i) {
    out +=
        fmt::format("set label {} at graph 0.0,graph {} left font ',{}'\n", gnuplot_quote(lines[i]),
                    0.95 - 0.085 * static_cast<double>(i), i == 0 ? 13 : 12);
  }
  return out + "plot 1/0 notitle\n";
}

}  // namespace

fs::path write_episode_card(const fs::path& run_dir, int64_t episode, fs::path png,
                            const EnvFactory& make_env) {
  RunDir run{run_dir};
  RunConfig config;
  configure(config, run.config().string(), {});
  EpisodeTrace trace = read_episode_trace(run.episodes(), episode);
  std::optional<json> line = reflection_line(run, trace.episode);
  std::vector<int> cited = cited_frames(line);
  std::set<int> shown;
  for (int s : feedback::frame_steps(trace.length(), config.cards.frames)) shown.insert(s);
  for (int s : trace.key_frames.indices) shown.insert(s);
  for (int s : cited) {
    if (s >= 0 && s < trace.length()) shown.insert(s);
  }
  auto env = make_env(config.env);
  std::string camera = config.frames.camera.empty() ? env->default_camera() : config.frames.camera;
  Replay r = replay(*env, trace, {shown.begin(), shown.end()}, camera, config.cards.size);
  TempFile pixels(".rgb", std::string(r.strip_rgb.begin(), r.strip_rgb.end()));
  bool success = std::count(r.success.begin(), r.success.end(), 1) > 0;
  std::string title = fmt::format(
      "Episode {} of {} · {} · seed {}: {} (success at {} of {} steps), ended at env step {}",
      trace.episode, config.env.task, config.train.method, config.env.seed,
      success ? "success" : "failure", std::count(r.success.begin(), r.success.end(), 1),
      trace.length(), trace.step);
  if (png.empty()) png = run.cards() / fmt::format("episode_{}.png", trace.episode);
  fs::create_directories(fs::absolute(png).parent_path());
  std::string script = fmt::format(
      "set encoding utf8\nset terminal pngcairo size 1600,1150 font 'sans,11' noenhanced\nset "
      "output {}\n{}{}set multiplot title {} font ',14'\n",
      gnuplot_quote(png.string()), datablock("similarity", trace.key_frames.similarity),
      datablock("weights", trace.key_frames.weights), gnuplot_quote(title));
  script += strip_panel(r, pixels.path(), trace.key_frames.indices, cited) + curve_panel(trace, r) +
            text_panel(reflection_text(line, trace.episode, config.train.method)) +
            "unset multiplot\nunset output\n";
  run_gnuplot(script);
  return png;
}

}  // namespace lagea::experiments
