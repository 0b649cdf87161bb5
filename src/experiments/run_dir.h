// A run directory and the append-only CSV logs in it:
//   config.toml   the effective configuration      metrics.csv  one row per training episode
//   eval.csv      one row per evaluation           summary.json the run's outcome
//   curves.png/.svg learning curves (plot.h)       checkpoints/latest.ckpt (+ latest.wall_s)
//   feedback.jsonl one line per reflection           .lock        held by the process training it
//   where.jsonl   one line per session: host, Slurm ids (where_ran.h)
//   events.out.tfevents.<time>.<host>  TensorBoard, one per session (event_file.h)
//   episodes.jsonl one line per episode: seed, actions, key frames (episode_traces.h)
//   cards/episode_<N>.png  what the feedback saw in episode N (episode_card.h)
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace lagea::experiments {

struct RunDir {
  std::filesystem::path root;

  std::filesystem::path config() const { return root / "config.toml"; }
  std::filesystem::path metrics() const { return root / "metrics.csv"; }
  std::filesystem::path eval() const { return root / "eval.csv"; }
  std::filesystem::path summary() const { return root / "summary.json"; }
  std::filesystem::path curves_png() const { return root / "curves.png"; }
  std::filesystem::path curves_svg() const { return root / "curves.svg"; }
  std::filesystem::path episodes() const { return root / "episodes.jsonl"; }
  std::filesystem::path cards() const { return root / "cards"; }
  std::filesystem::path checkpoints() const { return root / "checkpoints"; }
  std::filesystem::path latest_checkpoint() const { return checkpoints() / "latest.ckpt"; }
  // the run's wall time up to the latest checkpoint, beside it: the checkpoint holds no clock
  std::filesystem::path checkpoint_wall_s() const { return checkpoints() / "latest.wall_s"; }
  std::filesystem::path feedback() const { return root / "feedback.jsonl"; }
  std::filesystem::path lock() const { return root / ".lock"; }
  std::filesystem::path where() const { return root / "where.jsonl"; }
};

// An exclusive flock on a run directory's .lock for the life of the object, so two processes
// never train one run (a --resume of a run still going would duplicate its log rows). The
// holder's PID is written into the file; the kernel drops the lock when the process dies, so a
// killed run never leaves a stale lock behind.
class RunDirLock {
 public:
  // Throws lagea::Error naming the holder's PID when another process (or object) holds it.
  explicit RunDirLock(const RunDir& dir);
  ~RunDirLock();
  RunDirLock(const RunDirLock&) = delete;
  RunDirLock& operator=(const RunDirLock&) = delete;

 private:
  int fd_ = -1;
};

// Whether a process holds the run directory's RunDirLock now (the run is training).
bool run_dir_in_use(const RunDir& dir);

// "runs/<task>__<method>__<seed>__<YYYYmmdd-HHMMSS>", the CleanRL naming.
std::string default_run_name(const std::string& task, const std::string& method, int64_t seed);

// Cuts the file at `path` back to its first `lines` lines (what a checkpoint recorded: lines,
// not bytes, so that a checkpoint does not depend on how wide a logged clock value was).
// Returns false, changing nothing, when it has fewer lines or does not exist.
bool cut_to_lines(const std::filesystem::path& path, int64_t lines);

// A CSV file with a fixed header, written row by row and flushed after each row so a crash
// loses nothing already logged.
class CsvLog {
 public:
  // Creates the file with `header`, or, with resume_rows >= 0, cuts an existing file back to
  // its header and that many rows (what a checkpoint recorded) and appends after them. A file
  // whose header is `header` without its last columns (an earlier build's) is widened: the new
  // header, each row padded with nan there, a note on stderr. Any other header is refused, the
  // file unchanged.
  CsvLog(std::filesystem::path path, const std::vector<std::string>& header,
         int64_t resume_rows = -1);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  void row(const std::vector<double>& values);
  int64_t rows() const { return rows_; }
  int columns() const { return columns_; }

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  int columns_;
  int64_t rows_ = 0;
};

// Column name -> values, read back from a CSV log (for plots and reports).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  // Index of column `name`; throws lagea::Error naming the file's columns if absent.
  int column(const std::string& name) const;
};
CsvTable read_csv(const std::filesystem::path& path);

}  // namespace lagea::experiments
