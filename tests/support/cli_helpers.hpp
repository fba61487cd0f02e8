#pragma once
// Running the `crater` executable from a test, as a user would: in the
// source folder, with its output captured and its exit code returned.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/support/shell.hpp"

namespace crater::test {

inline CommandResult run_crater(const std::string& args, const std::string& env = "") {
  return run_shell("cd " CRATER_SOURCE_DIR " && " + env + " " CRATER_EXE " " + args + " 2>&1");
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

// `crater ARGS` (run from the source folder, with `env`) in the background,
// sent `signal` ("INT", "TERM", "KILL") as soon as a file matching the shell
// pattern `when` exists (what the run writes as it goes: its Nth frame, a
// periodic checkpoint in its staging folder), so the signal lands at a point
// of the run's progress, not of the wall clock, on a fast machine as on a
// loaded one; its exit code and its output, which `log` keeps. A run that
// ends before `when` appears is not signalled (and its exit code says so).
inline CommandResult run_and_signal(const std::string& args, const std::string& when, const std::string& signal,
                                    const std::filesystem::path& log, const std::string& env = "") {
  const std::string cmd = std::string("cd " CRATER_SOURCE_DIR " && (") + env + " " CRATER_EXE " " + args + " >" +
                          log.string() + " 2>&1 & pid=$!; until ls " + when +
                          " >/dev/null 2>&1 || ! kill -0 $pid 2>/dev/null; do sleep 0.01; done; kill -" + signal +
                          " $pid 2>/dev/null; wait $pid)";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log, std::ios::binary);
  std::stringstream out;
  out << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out.str()};
}

// An impact recipe NAME.toml in `dir` on the committed quick bed
// (tests/data/quick_bed.bed, 1,030 particles): D_b = 6, ρ_b/ρ_g = 2, v0 = 1,
// struck as stored, with `max_time` and these [frames] lines. A few seconds.
inline std::filesystem::path quick_impact_recipe(const std::filesystem::path& dir, const std::string& name,
                                                 double max_time, const std::string& frames) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path recipe = dir / (name + ".toml");
  std::ofstream(recipe) << "kind = \"impact\"\nname = \"" << name << "\"\n[impact]\nbed_file = \""
                        << CRATER_SOURCE_DIR << "/tests/data/quick_bed.bed\"\ndiameter = 6.0\ndensity_ratio = 2.0\n"
                        << "v0 = 1.0\n[run]\nmax_time = " << max_time << "\n[settle]\nenabled = false\n[frames]\n"
                        << frames;
  return recipe;
}

// A file's bytes ("" if it cannot be read).
inline std::string file_text(const std::filesystem::path& f) {
  std::stringstream ss;
  ss << std::ifstream(f, std::ios::binary).rdbuf();
  return ss.str();
}

}  // namespace crater::test
