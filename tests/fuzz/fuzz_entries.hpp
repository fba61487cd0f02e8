#pragma once
// The one entry per fuzzed parser, shared by the libFuzzer targets
// (fuzz_*.cpp, built with CRATER_FUZZ=ON) and the regression suite the normal
// tests run (test_fuzz_regressions.cpp), so a crash the fuzzer found replays
// through exactly the code it crashed.
//
// Each entry returns normally when the parser accepts the input or refuses it
// with its own error type (the documented way to refuse); anything else that
// escapes (another exception type, a broken round trip: FuzzFinding) is a bug.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "sim/io/bed_file.hpp"
#include "sim/io/lammps_data.hpp"
#include "sim/io/lammps_dump.hpp"

#ifdef CRATER_FUZZ_RECIPE
#include "workbench/recipe/recipe.hpp"
#endif

namespace crater::fuzz {

// A property the parser promises that an input broke (distinct from the
// parsers' own errors, so it is never mistaken for a refusal).
struct FuzzFinding : std::logic_error {
  using std::logic_error::logic_error;
};

// ---- Bed files ------------------------------------------------------------

inline void bed_file(std::string_view bytes) {
  try {
    (void)sim::parse_bed_file(bytes, "fuzz.bed");
  } catch (const sim::BedFileError&) {
  }
}

// What the checksummed variant of the bed target does to each mutant before
// the parser sees it, so the fuzzer reaches the value checks behind the size
// and checksum gates: the summary length takes up whatever length the other
// counts leave (a mutant that changed the file's length stays consistent),
// and the trailing FNV-1a 64 is recomputed. Offsets: bed_file.hpp's layout.
inline void fix_bed_size_and_checksum(unsigned char* data, std::size_t size) {
  constexpr std::size_t kChecksum = 8;
  if (size < 16 + kChecksum || std::memcmp(data, "CRATRBED", 8) != 0) return;
  std::uint32_t version;
  std::memcpy(&version, data + 8, 4);
  const std::uint64_t header = version >= 2 ? 96 : 88;
  if ((version == 1 || version == 2) && size >= header + kChecksum) {
    std::uint64_t n, m, prep;
    std::memcpy(&n, data + 16, 8);
    std::memcpy(&m, data + 24, 8);
    std::memcpy(&prep, data + 72, 8);
    const std::uint64_t record = 8 * (version >= 2 ? 17 : 15) + 4 + 1;
    const std::uint64_t room = size - kChecksum - header;
    // Only counts that fit the file (no overflow: each is bounded first).
    if (n <= room / record && m <= (room - n * record) / 16 && prep <= room - n * record - m * 16) {
      const std::uint64_t summary = room - n * record - m * 16 - prep;
      std::memcpy(data + 80, &summary, 8);
    }
  }
  const std::string body(reinterpret_cast<const char*>(data), size - kChecksum);
  const std::uint64_t sum = std::stoull(sim::content_hash(body), nullptr, 16);
  std::memcpy(data + size - kChecksum, &sum, kChecksum);
}

// ---- LAMMPS data files ----------------------------------------------------

// Whatever the reader accepts, the writer's text of it reads back to the
// same atoms (lammps_data.hpp: 17 significant digits, every double exact).
inline void lammps_data(std::string_view text) {
  sim::LammpsData data;
  try {
    data = sim::parse_lammps_data(text, "fuzz.data");
  } catch (const sim::LammpsDataError&) {
    return;
  }
  sim::LammpsData again;
  try {
    again = sim::parse_lammps_data(sim::lammps_data_text(data), "fuzz-rewritten.data");
  } catch (const sim::LammpsDataError& e) {
    throw FuzzFinding(std::string("an accepted data file, rewritten, is refused: ") + e.what());
  }
  if (again.atoms.size() != data.atoms.size() || again.has_velocities != data.has_velocities)
    throw FuzzFinding("an accepted data file, rewritten, reads back different atoms");
  for (std::size_t i = 0; i < data.atoms.size(); ++i) {
    const sim::LammpsAtom &a = data.atoms[i], &b = again.atoms[i];
    if (a.id != b.id || a.type != b.type || a.diameter != b.diameter || a.density != b.density || a.x != b.x ||
        a.y != b.y || a.image_x != b.image_x || a.vx != b.vx || a.vy != b.vy || a.omega != b.omega)
      throw FuzzFinding("an accepted data file, rewritten, reads back atom " + std::to_string(i) + " differently");
  }
}

// ---- LAMMPS text dumps ----------------------------------------------------

// Whatever the reader accepts holds what it declared: every frame as many
// rows as its NUMBER OF ATOMS, each as many finite numbers as ATOMS names
// columns (lammps_dump.hpp).
inline void lammps_dump(std::string_view text) {
  std::vector<sim::LammpsDumpFrame> frames;
  try {
    frames = sim::parse_lammps_dump(text, "fuzz.lammpstrj");
  } catch (const sim::LammpsDataError&) {
    return;
  }
  for (const sim::LammpsDumpFrame& f : frames) {
    if (f.columns.empty()) throw FuzzFinding("an accepted dump frame names no columns");
    for (const std::vector<double>& row : f.atoms) {
      if (row.size() != f.columns.size()) throw FuzzFinding("an accepted dump row has another field count");
      for (double v : row)
        if (!std::isfinite(v)) throw FuzzFinding("an accepted dump row holds a number that is not finite");
    }
  }
}

// ---- Recipes --------------------------------------------------------------

#ifdef CRATER_FUZZ_RECIPE
// A recipe is loaded as if it were `folder`/fuzz.toml, where `folder` holds
// copies of the seed recipes (the shipped ones, put there by this), so a
// fuzzed impact that names "small_bed.toml" loads a real bed recipe, and any
// other name does not resolve. Nothing is ever written there but the copies.
inline void copy_seed_recipes(const std::filesystem::path& seeds, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  for (const auto& entry : std::filesystem::directory_iterator(seeds))
    if (entry.path().extension() == ".toml")
      std::filesystem::copy_file(entry.path(), folder / entry.path().filename(),
                                 std::filesystem::copy_options::overwrite_existing);
}

// Whatever loads, its resolved TOML loads again (recipe.hpp: "load_recipe
// reads it back to an identical Recipe"; here: it is not refused).
inline void recipe(std::string_view text, const std::filesystem::path& folder) {
  const std::string path = (folder / "fuzz.toml").string();
  recipe::Recipe r;
  try {
    r = recipe::load_recipe_text(std::string(text), path);
  } catch (const recipe::RecipeError&) {
    return;
  }
  try {
    (void)recipe::load_recipe_text(recipe::resolved_toml(r), path);
  } catch (const recipe::RecipeError& e) {
    throw FuzzFinding(std::string("an accepted recipe's resolved TOML is refused: ") + e.what());
  }
}
#endif

}  // namespace crater::fuzz
