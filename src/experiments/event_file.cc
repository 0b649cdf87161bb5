#include "experiments/event_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>

#include "core/error.h"
#include "core/files.h"
#include "experiments/run_dir.h"
#include "experiments/tfrecord.h"
#include "tensorboard.pb.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;
namespace tb = lagea::tensorboard;

constexpr std::string_view kPrefix = "events.out.tfevents.";
constexpr int kDtString = 7;  // TensorFlow's DT_STRING

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0') return "localhost";
  return name;
}

fs::path new_event_path(const fs::path& dir) {
  std::string host = host_name();
  for (auto t = static_cast<int64_t>(std::time(nullptr));; ++t) {
    fs::path p = dir / fmt::format("{}{}.{}", kPrefix, t, host);
    if (!fs::exists(p)) return p;
  }
}

double unix_time() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

tb::Event event_at(int64_t step) {
  tb::Event e;
  e.set_wall_time(unix_time());
  e.set_step(step);
  return e;
}

std::string serialized(const tb::Event& e) {
  std::string bytes;
  LAGEA_CHECK(e.SerializeToString(&bytes));
  return bytes;
}

// `event` without the values `keep` refuses; false if none is left (the file version stays).
bool trim(tb::Event& event, const std::function<bool(std::string_view, int64_t)>& keep) {
  if (!event.has_summary()) return true;
  auto* values = event.mutable_summary()->mutable_value();
  values->erase(
      std::remove_if(values->begin(), values->end(),
                     [&](const tb::Summary::Value& v) { return !keep(v.tag(), event.step()); }),
      values->end());
  return !values->empty();
}

}  // namespace

EventFile::EventFile(const fs::path& dir) : path_(new_event_path(dir)) {
  file_ = std::fopen(path_.c_str(), "wb");
  if (!file_) fail("cannot write '{}': {}", path_.string(), std::strerror(errno));
  tb::Event version = event_at(0);
  version.set_file_version("brain.Event:2");
  append(serialized(version));
}

EventFile::~EventFile() {
  if (file_) std::fclose(file_);
}

void EventFile::scalars(int64_t step, std::span<const std::string> tags,
                        std::span<const double> values) {
  LAGEA_CHECK(tags.size() == values.size());
  tb::Event e = event_at(step);
  for (size_t i = 0; i < tags.size(); ++i) {
    if (tags[i].empty() || std::isnan(values[i])) continue;
    tb::Summary::Value* v = e.mutable_summary()->add_value();
    v->set_tag(tags[i]);
    v->set_simple_value(static_cast<float>(values[i]));
  }
  if (e.has_summary()) append(serialized(e));
}

void EventFile::text(int64_t step, const std::string& tag, const std::string& markdown) {
  tb::Event e = event_at(step);
  tb::Summary::Value* v = e.mutable_summary()->add_value();
  v->set_tag(tag);
  v->mutable_metadata()->mutable_plugin_data()->set_plugin_name("text");
  v->mutable_tensor()->set_dtype(kDtString);
  v->mutable_tensor()->mutable_tensor_shape();  // present and without dims: a scalar
  v->mutable_tensor()->add_string_val(markdown);
  append(serialized(e));
}

// Flushed per record, as the CSV logs are, so a crash loses nothing already logged.
void EventFile::append(const std::string& event_bytes) {
  std::string record = tfrecord(event_bytes);
  if (std::fwrite(record.data(), 1, record.size(), file_) != record.size() ||
      std::fflush(file_) != 0) {
    fail("cannot append to '{}': {}", path_.string(), std::strerror(errno));
  }
}

std::vector<fs::path> event_files(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.starts_with(kPrefix)) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void trim_event_files(const fs::path& dir,
                      const std::function<bool(std::string_view, int64_t)>& keep) {
  for (const fs::path& file : event_files(dir)) {
    std::string kept;
    for (const std::string& record : read_tfrecords(file)) {
      tb::Event event;
      if (!event.ParseFromString(record)) fail("'{}': a record is not an Event", file.string());
      if (trim(event, keep)) kept += tfrecord(serialized(event));
    }
    write_file_atomic(file, kept);
  }
}

}  // namespace lagea::experiments
