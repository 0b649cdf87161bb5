#include "experiments/run_dir.h"

#include <fcntl.h>
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/files.h"

namespace lagea::experiments {

namespace fs = std::filesystem;

std::string default_run_name(const std::string& task, const std::string& method, int64_t seed) {
  std::time_t now = std::time(nullptr);
  return fmt::format("{}__{}__{}__{:%Y%m%d-%H%M%S}", task, method, seed, fmt::localtime(now));
}

RunDirLock::RunDirLock(const RunDir& dir) {
  fd_ = ::open(dir.lock().c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    fail("cannot open '{}' to lock the run directory: {}", dir.lock().string(),
         std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    std::string holder = read_file(dir.lock());
    ::close(fd_);
    fail("run directory '{}' is in use by process {} (a lagea train of this run is still going)",
         dir.root.string(), holder.empty() ? "?" : holder);
  }
  std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::write(fd_, pid.data(), pid.size()) < 0) {
    // the lock holds without the PID; only the message of a refused second process is poorer
  }
}

RunDirLock::~RunDirLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

bool run_dir_in_use(const RunDir& dir) {
  int fd = ::open(dir.lock().c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;  // never trained
  bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // releases the probe's lock, if it got it
  return held;
}

bool cut_to_lines(const fs::path& path, int64_t lines) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  uintmax_t offset = 0;
  std::string line;
  for (int64_t n = 0; n < lines; ++n) {
    if (!std::getline(in, line) || in.eof()) return false;  // a last line without \n is cut
    offset += line.size() + 1;
  }
  in.close();
  fs::resize_file(path, offset);
  return true;
}

namespace {

std::vector<std::string> split_header(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

// Whether `header` is `old` with columns appended (a later build's log of an earlier run).
bool extends(const std::vector<std::string>& header, const std::vector<std::string>& old) {
  return !old.empty() && old.size() < header.size() &&
         std::equal(old.begin(), old.end(), header.begin());
}

// Rewrites the log at `path` with `header` and its first `rows` rows, each padded with nan (not
// measured when it was written) in the columns `header` adds; atomically, so that a failure
// leaves the log as it was.
void widen_log(const fs::path& path, const std::vector<std::string>& header, size_t old_columns,
               int64_t rows) {
  std::ifstream in(path, std::ios::binary);
  std::string line, padding;
  for (size_t i = old_columns; i < header.size(); ++i) padding += ",nan";
  std::string text = fmt::format("{}\n", fmt::join(header, ","));
  std::getline(in, line);
  for (int64_t n = 0; n < rows; ++n) {
    if (!std::getline(in, line) || in.eof()) {
      fail("cannot resume '{}': the checkpoint expects at least {} rows in it", path.string(),
           rows);
    }
    text += line + padding + "\n";
  }
  in.close();
  write_file_atomic(path, text);
  fmt::print(stderr,
             "lagea: note: {} gains the column(s) {} this build writes; its {} rows so far have "
             "nan there\n",
             path.string(), fmt::join(header.begin() + old_columns, header.end(), ", "), rows);
}

}  // namespace

CsvLog::CsvLog(fs::path path, const std::vector<std::string>& header, int64_t resume_rows)
    : path_(std::move(path)), columns_(static_cast<int>(header.size())) {
  const std::string header_line = fmt::format("{}", fmt::join(header, ","));
  if (resume_rows >= 0) {
    // Rows of another layout appended to this one would make a file no reader can trust; a
    // layout that only adds columns at the end is widened instead, losing nothing.
    std::ifstream in(path_);
    std::string first;
    if (std::getline(in, first) && first != header_line) {
      in.close();
      std::vector<std::string> old = split_header(first);
      if (!extends(header, old)) {
        fail(
            "cannot resume '{}': its columns ({}) are not the ones this build writes ({}); "
            "resume it with the build that started it (where.jsonl names its commit)",
            path_.string(), first, header_line);
      }
      widen_log(path_, header, old.size(), resume_rows);
    }
  }
  if (resume_rows >= 0 && !cut_to_lines(path_, resume_rows + 1)) {
    fail("cannot resume '{}': the checkpoint expects at least {} rows in it", path_.string(),
         resume_rows);
  }
  file_ = std::fopen(path_.c_str(), resume_rows >= 0 ? "ab" : "wb");
  if (!file_) fail("cannot write '{}': {}", path_.string(), std::strerror(errno));
  rows_ = std::max<int64_t>(resume_rows, 0);
  if (resume_rows < 0) {
    const std::string line = header_line + "\n";
    std::fputs(line.c_str(), file_);
    std::fflush(file_);
  }
}

CsvLog::~CsvLog() {
  if (file_) std::fclose(file_);
}

void CsvLog::row(const std::vector<double>& values) {
  LAGEA_CHECK(static_cast<int>(values.size()) == columns_);
  // shortest representation that reads back to the same double
  std::string line = fmt::format("{}\n", fmt::join(values, ","));
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0) {
    fail("cannot append to '{}': {}", path_.string(), std::strerror(errno));
  }
  ++rows_;
}

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  fail("CSV has no column '{}' (columns: {})", name, fmt::join(header, ","));
}

CsvTable read_csv(const fs::path& path) {
  std::istringstream in(read_file(path));
  CsvTable table;
  std::string line, cell;
  if (!std::getline(in, line)) fail("'{}' is empty (expected a CSV header)", path.string());
  table.header = split_header(line);
  for (int n = 2; std::getline(in, line); ++n) {
    std::vector<double> row;
    std::istringstream cells(line);
    while (std::getline(cells, cell, ',')) {
      char* end = nullptr;
      row.push_back(std::strtod(cell.c_str(), &end));
      if (end == cell.c_str()) fail("'{}' line {}: '{}' is not a number", path.string(), n, cell);
    }
    if (row.size() != table.header.size()) {
      fail("'{}' line {}: {} values for {} columns", path.string(), n, row.size(),
           table.header.size());
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace lagea::experiments
