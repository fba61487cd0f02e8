// Every seed of the fuzz corpora (tests/fuzz/corpus/<target>/) and every input
// a fuzzer once crashed on (tests/fuzz/regressions/<target>/) goes through the
// fuzz target's own entry (fuzz_entries.hpp): each must load or be refused
// with its parser's error type, and nothing else may escape.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_entries.hpp"
#include "tests/support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kFuzzDir = CRATER_FUZZ_DIR;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// The files of corpus/<target> and regressions/<target>, sorted for a stable order.
std::vector<fs::path> inputs_of(const std::string& target, bool& has_seeds) {
  std::vector<fs::path> files;
  has_seeds = false;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = kFuzzDir / kind / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file() && entry.path().filename() != "README.md") {
        files.push_back(entry.path());
        has_seeds = has_seeds || std::string(kind) == "corpus";
      }
  }
  std::sort(files.begin(), files.end());
  return files;
}

void replay(const std::string& target, const std::function<void(const std::string&)>& entry) {
  bool has_seeds = false;
  const std::vector<fs::path> files = inputs_of(target, has_seeds);
  ASSERT_TRUE(has_seeds) << "no seeds in " << (kFuzzDir / "corpus" / target);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::string bytes = read_bytes(file);
    try {
      entry(bytes);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "escaped: " << e.what();
    } catch (...) {
      ADD_FAILURE() << "escaped: an exception of no std::exception type";
    }
  }
}

TEST(FuzzRegressions, BedFile) { replay("bed_file", crater::fuzz::bed_file); }

TEST(FuzzRegressions, LammpsData) { replay("lammps_data", crater::fuzz::lammps_data); }

TEST(FuzzRegressions, LammpsDump) { replay("lammps_dump", crater::fuzz::lammps_dump); }

TEST(FuzzRegressions, Recipe) {
  const fs::path folder = crater::test::fresh_test_folder(fs::temp_directory_path(), "crater_fuzz_");
  crater::fuzz::copy_seed_recipes(kFuzzDir / "corpus" / "recipe", folder);
  replay("recipe", [&](const std::string& text) { crater::fuzz::recipe(text, folder); });
  crater::test::drop_test_folder(folder);
}

// The checksummed bed target's mender leaves a valid file as it is: every
// seed that reads passes through it byte for byte.
TEST(FuzzRegressions, ChecksumMenderKeepsValidFiles) {
  int valid = 0;
  for (const auto& entry : fs::directory_iterator(kFuzzDir / "corpus" / "bed_file")) {
    SCOPED_TRACE(entry.path().string());
    std::string bytes = read_bytes(entry.path());
    try {
      (void)crater::sim::parse_bed_file(bytes, entry.path().string());
    } catch (const crater::sim::BedFileError&) {
      continue;
    }
    ++valid;
    const std::string before = bytes;
    crater::fuzz::fix_bed_size_and_checksum(reinterpret_cast<unsigned char*>(bytes.data()), bytes.size());
    EXPECT_EQ(bytes, before);
  }
  EXPECT_GE(valid, 5) << "the generated seeds (make_bed_seeds.py) all read";
}

}  // namespace
