#include "experiments/gnuplot.h"

#include <unistd.h>

#include <filesystem>

#include "core/error.h"
#include "core/files.h"
#include "experiments/run_dir.h"
#include "experiments/subprocess.h"

namespace lagea::experiments {
namespace fs = std::filesystem;

TempFile::TempFile(const std::string& suffix, const std::string& contents) {
  std::string name = (fs::temp_directory_path() / ("lagea-XXXXXX" + suffix)).string();
  int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0) fail("cannot create a file in '{}'", fs::temp_directory_path().string());
  ::close(fd);
  path_ = name;
  write_file_atomic(path_, contents);
}

TempFile::~TempFile() {
  std::error_code ignored;
  fs::remove(path_, ignored);
}

bool gnuplot_available() { return on_path("gnuplot"); }

void run_gnuplot(const std::string& script) {
  if (!gnuplot_available()) {
    fail("gnuplot is not installed (apt-get install gnuplot-nox); it draws lagea's figures");
  }
  TempFile file(".gp", script);
  CommandResult r = run_command({"gnuplot", file.path().string()});
  if (r.status != 0) fail("gnuplot failed: {}", first_line(r.err));
}

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "''";
    else
      out += c == '\n' ? ' ' : c;  // a newline would end the script line
  }
  return out + "'";
}

}  // namespace lagea::experiments
