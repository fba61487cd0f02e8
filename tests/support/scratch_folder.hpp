#pragma once
// A fresh folder per test (named after the test and the process), removed
// afterwards unless CRATER_KEEP_TEST_OUTPUT=1 asks to keep it for a look.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace crater::test {

inline std::filesystem::path fresh_test_folder(const std::filesystem::path& root, const std::string& prefix) {
  const std::filesystem::path dir =
      root / (prefix + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
              std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void drop_test_folder(const std::filesystem::path& dir) {
  if (std::getenv("CRATER_KEEP_TEST_OUTPUT"))
    std::fprintf(stderr, "kept %s\n", dir.c_str());
  else
    std::filesystem::remove_all(dir);
}

}  // namespace crater::test
