#pragma once
// A shell command from a test: its exit code and its output (stdout and
// stderr together when the command says 2>&1).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace crater::test {

struct CommandResult {
  int code;
  std::string output;
};

inline CommandResult run_shell(const std::string& cmd) {
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace crater::test
