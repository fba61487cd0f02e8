// libFuzzer target: the recipe loader and validator (recipe::load_recipe_text),
// and the reload of whatever it accepts from its resolved TOML. The bed
// recipes a fuzzed impact names resolve among copies of the seed recipes
// (fuzz_entries.hpp: copy_seed_recipes), in a folder of /tmp left for a
// look after the run.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "tests/fuzz/fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path folder = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("crater-fuzz-recipes-" + std::to_string(::getpid()));
    crater::fuzz::copy_seed_recipes(CRATER_FUZZ_CORPUS_DIR "/recipe", dir);
    return dir;
  }();
  crater::fuzz::recipe({reinterpret_cast<const char*>(data), size}, folder);
  return 0;
}
