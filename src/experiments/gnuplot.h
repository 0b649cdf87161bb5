// gnuplot (Debian's gnuplot-nox, whose cairo terminals pngcairo and svg lagea's figures use):
// running a script and quoting text into one. A C++ program gets a well-kept plotting library
// this way without a Python runtime in the loop, and the figures stay scriptable.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

namespace lagea::experiments {

// Whether gnuplot is on PATH.
bool gnuplot_available();
// Runs `script`; throws lagea::Error with a one-line hint when gnuplot is missing, or with
// gnuplot's first error line when it fails.
void run_gnuplot(const std::string& script);
// A file of ours in the temporary directory, holding `contents`, removed when this goes out of
// scope: a script, or raw pixels for a plot.
class TempFile {
 public:
  TempFile(const std::string& suffix, const std::string& contents);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The colours of lagea's figures, one per curve in turn (matplotlib's first eight).
inline constexpr std::array<const char*, 8> kGnuplotColors = {
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

// `text` as a single-quoted gnuplot string (no escapes are read inside one but ''); newlines
// become spaces.
std::string gnuplot_quote(std::string_view text);

}  // namespace lagea::experiments
