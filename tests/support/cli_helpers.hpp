#pragma once
// Running the `crater` executable from a test, as a user would: in the
// source folder, with its output captured and its exit code returned.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace crater::test {

struct CommandResult {
  int code;
  std::string output;  // stdout and stderr
};

inline CommandResult run_crater(const std::string& args, const std::string& env = "") {
  const std::string cmd = "cd " CRATER_SOURCE_DIR " && " + env + " " CRATER_EXE " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// An empty scratch folder for one test.
inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("crater_runs_test_" + name);
  std::filesystem::remove_all(p);
  return p;
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace crater::test
