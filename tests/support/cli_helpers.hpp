#pragma once
// Running the `crater` executable from a test, as a user would: in the
// source folder, with its output captured and its exit code returned.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <string>
#include <vector>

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

// An empty scratch folder for one test, named after the process too, so two
// suites run at once (a sanitizer build beside the normal one) never share
// one; all of the process's are removed when it exits, unless
// CRATER_KEEP_TEST_OUTPUT=1 asks to keep them for a look.
inline std::filesystem::path scratch(const std::string& name) {
  struct Made {
    std::vector<std::filesystem::path> paths;
    ~Made() {
      if (std::getenv("CRATER_KEEP_TEST_OUTPUT")) return;
      std::error_code ec;
      for (const auto& p : paths) std::filesystem::remove_all(p, ec);
    }
  };
  static Made made;
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("crater_runs_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  made.paths.push_back(p);
  return p;
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace crater::test
