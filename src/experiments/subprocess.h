// Running a command line tool (sbatch, squeue, sacct) and reading what it printed.
#pragma once

#include <string>
#include <vector>

namespace lagea::experiments {

struct CommandResult {
  int status = -1;  // exit status; 127 when it could not be started, 128+n when killed by signal n
  std::string out, err;
};

// Runs args[0], looked up on PATH, with stdin from /dev/null, and waits for it.
CommandResult run_command(const std::vector<std::string>& args);

// Whether `program` is an executable file in a directory of PATH.
bool on_path(const std::string& program);

// argv for exec/posix_spawn: pointers into `args`, then a null.
std::vector<char*> exec_argv(const std::vector<std::string>& args);

// The first non-empty line of `text`, trimmed ("" if none): a tool's one-line answer.
std::string first_line(const std::string& text);

}  // namespace lagea::experiments
