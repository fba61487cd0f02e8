// libFuzzer target: the recipe loader and validator (recipe::load_recipe_text),
// and the reload of whatever it accepts from its resolved TOML. The bed
// recipes a fuzzed impact names resolve among copies of the seed recipes
// (fuzz_entries.hpp: copy_seed_recipes), in a folder of /tmp.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

#include "tests/fuzz/fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Removed when the fuzzer exits normally (a time or run limit); kept after a crash.
  static const struct Folder {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("crater-fuzz-recipes-" + std::to_string(::getpid()));
    Folder() { crater::fuzz::copy_seed_recipes(CRATER_FUZZ_CORPUS_DIR "/recipe", path); }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } folder;
  crater::fuzz::recipe({reinterpret_cast<const char*>(data), size}, folder.path);
  return 0;
}
