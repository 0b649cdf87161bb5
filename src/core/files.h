// Whole-file reads and writes for every layer (run directories, reports, fitted encoders'
// metadata).
#pragma once

#include <filesystem>
#include <string>

namespace lagea {

// Writes `text` to `path` atomically: to `path`.tmp first, then renamed, so that an interrupted
// write never leaves a half-written file. Throws lagea::Error naming the file.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);
// The whole file; throws lagea::Error naming it when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace lagea
