#pragma once
// Running the external programs render/ draws with (gnuplot for charts,
// ffmpeg for movies): finding them on $PATH, quoting their arguments for the
// shell, and capturing what they print for the error message.
#include <string>

namespace crater::render {

std::string shell_quote(const std::string& s);      // POSIX single quotes
std::string find_program(const std::string& name);  // full path on $PATH, or "" if absent

struct CommandOutput {
  int exit_code = -1;  // -1: killed by a signal
  std::string output;  // stdout and stderr interleaved
};
// Runs `shell_command` through /bin/sh and waits; throws RenderError if no
// shell can be started.
CommandOutput run_captured(const std::string& shell_command);

}  // namespace crater::render
