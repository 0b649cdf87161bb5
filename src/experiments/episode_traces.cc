#include "experiments/episode_traces.h"

#include <fmt/format.h>

#include <cstring>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "experiments/run_dir.h"
#include "net/base64.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

template <class T>
std::string encode(const std::vector<T>& v) {
  auto bytes = std::as_bytes(std::span(v));
  return net::base64_encode({reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()});
}

template <class T>
std::vector<T> decode(const std::string& text) {
  std::vector<uint8_t> bytes = net::base64_decode(text);
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

json to_json(const EpisodeTrace& t) {
  return {{"episode", t.episode},
          {"step", t.step},
          {"seed", t.seed},
          {"action_dim", t.action_dim},
          {"actions_f32", encode(t.actions)},
          {"key_frames", t.key_frames.indices},
          {"similarity_f32", encode(t.key_frames.similarity)},
          {"weights_f32", encode(t.key_frames.weights)}};
}

EpisodeTrace from_json(const json& j) {
  EpisodeTrace t{j.at("episode").get<int64_t>(), j.at("step").get<int64_t>(),
                 j.at("seed").get<uint64_t>(), j.at("action_dim").get<int>(),
                 decode<float>(j.at("actions_f32").get<std::string>())};
  t.key_frames.indices = j.at("key_frames").get<std::vector<int>>();
  t.key_frames.similarity = decode<float>(j.at("similarity_f32").get<std::string>());
  t.key_frames.weights = decode<float>(j.at("weights_f32").get<std::string>());
  return t;
}

// The lines of `path` for episodes before `episode`.
std::string lines_before(const fs::path& path, int64_t episode) {
  if (!fs::exists(path)) return "";
  std::istringstream in(read_file(path));
  std::string kept;
  for (std::string line; std::getline(in, line);) {
    json j = json::parse(line, nullptr, false);
    if (j.is_object() && j.value("episode", episode) < episode) kept += line + "\n";
  }
  return kept;
}

// Each line of the traces file at `path` parsed; a torn last line of a killed run is skipped.
void for_each_line(const fs::path& path, const std::function<void(json&)>& f) {
  if (!fs::exists(path)) {
    fail("'{}' does not exist (runs of this version log every episode there)", path.string());
  }
  std::istringstream in(read_file(path));
  for (std::string line; std::getline(in, line);) {
    json j = json::parse(line, nullptr, false);
    if (!j.is_discarded()) f(j);
  }
}

}  // namespace

EpisodeTraces::EpisodeTraces(fs::path path, int64_t resume_episode) : path_(std::move(path)) {
  write_file_atomic(path_, resume_episode >= 0 ? lines_before(path_, resume_episode) : "");
  out_.open(path_, std::ios::app);
  if (!out_) fail("cannot open '{}' for appending", path_.string());
}

void EpisodeTraces::write(const EpisodeTrace& trace) {
  out_ << to_json(trace).dump() << '\n';
  out_.flush();
  if (!out_) fail("cannot write '{}'", path_.string());
}

EpisodeTrace read_episode_trace(const fs::path& path, int64_t episode) {
  std::optional<json> found;
  int64_t first = -1, last = -1;
  for_each_line(path, [&](json& j) {
    last = j.at("episode").get<int64_t>();
    if (first < 0) first = last;
    if (last == episode || episode < 0) found = std::move(j);
  });
  if (!found) {
    fail("'{}' has no episode {} (it holds episodes {} to {})", path.string(), episode, first,
         last);
  }
  return from_json(*found);
}

std::vector<EpisodeTrace> read_episode_traces(const fs::path& path) {
  std::vector<EpisodeTrace> out;
  for_each_line(path, [&](json& j) { out.push_back(from_json(j)); });
  return out;
}

}  // namespace lagea::experiments
