// TensorBoard event files in a run directory (events.out.tfevents.<time>.<host>): TFRecord files
// of Event protos (tensorboard.proto), the first saying the file version, then one Event per
// logged row with the row's scalars, and text summaries (the run's config). Each training
// session writes a file of its own; a resumed run first cuts the earlier files back to what its
// checkpoint knows, so no step is in two files.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lagea::experiments {

class EventFile {
 public:
  // A new file in `dir`; the time in its name is now, or the next second not taken yet in
  // `dir`, so names sort in session order. Throws lagea::Error if it cannot be written.
  explicit EventFile(const std::filesystem::path& dir);
  ~EventFile();
  EventFile(const EventFile&) = delete;
  EventFile& operator=(const EventFile&) = delete;

  // One Event at `step` with values[i] under tags[i]; empty tags and NaN values are skipped.
  void scalars(int64_t step, std::span<const std::string> tags, std::span<const double> values);
  // Markdown for TensorBoard's text dashboard.
  void text(int64_t step, const std::string& tag, const std::string& markdown);
  const std::filesystem::path& path() const { return path_; }

 private:
  void append(const std::string& event_bytes);

  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

// The event files of `dir`, in name order (session order).
std::vector<std::filesystem::path> event_files(const std::filesystem::path& dir);

// Rewrites each event file of `dir` (atomically) without the values `keep(tag, step)` refuses;
// an Event left without values goes too. A torn last record is dropped.
void trim_event_files(const std::filesystem::path& dir,
                      const std::function<bool(std::string_view tag, int64_t step)>& keep);

}  // namespace lagea::experiments
