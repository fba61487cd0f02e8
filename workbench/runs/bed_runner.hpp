#pragma once
// Runs a bed recipe: prepares the bed (or takes it from the cache, keyed by a
// hash of everything that shapes it) and writes the run folder.
#include <filesystem>
#include <string>

#include "sim/io/bed_file.hpp"
#include "sim/protocols/bed_preparation.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

struct BedRunResult {
  bool interrupted = false;
  bool from_cache = false;
  std::filesystem::path bed_file;  // in the run folder
};

// Cache key of a bed: the hash of its resolved recipe without the keys that
// do not change the bed (name, description, progress interval).
std::string bed_cache_key(const recipe::Recipe& r);
std::filesystem::path bed_cache_path(const std::filesystem::path& cache_dir, const recipe::Recipe& r);

class PreparationFilm;
class StateCaptures;

// What a bed recipe's own run watches of its preparation, beyond the bed.
struct PreparationWatch {
  PreparationFilm* film = nullptr;         // [frames]: the preparation on film
  StateCaptures* captures = nullptr;       // output.vtk_every, output.dump_every
  std::filesystem::path checkpoint;        // the run folder's checkpoint.bin
};

// Returns the cached bed for `r` if a valid one exists (and nothing of
// `watch` needs the preparation itself); otherwise prepares it (showing
// progress, filming and capturing it as `watch` asks), stores it in the
// cache with its timeline (bed_timeline_path, every r.timeline_every), and
// returns it. `interrupted` is set if the user stopped the preparation.
// With a checkpoint file the preparation writes checkpoints there and
// continues from one it finds (runs/preparation_checkpoints.hpp).
sim::BedFile obtain_bed(const recipe::Recipe& r, const std::filesystem::path& cache_dir,
                        bool* from_cache, bool* interrupted, const PreparationWatch& watch = {});
// The cached bed's preparation.csv, beside it (absent for a bed cached
// before timelines, or with output.timeline_every = 0).
std::filesystem::path bed_timeline_path(const std::filesystem::path& cache_dir, const recipe::Recipe& r);

// Creates the run folder and writes the resolved recipe into it first, so
// every run folder says what produced it.
void open_run_folder(const std::filesystem::path& run_dir, const recipe::Recipe& r);

// A world holding a stored bed, with the given physics and step.
sim::World world_from_bed(const sim::BedFile& bed, const sim::Material& material,
                          const sim::Effects& effects, double dt);

// A world holding a bed file alone, which carries no physics of its own:
// the schema's defaults (recipes/README.md), run.dt "auto" taken of the
// lightest free grain's contact (its default fraction of that t_c). The
// LAMMPS export of a bed file and the Python module's World.from_bed take it.
sim::World world_under_default_law(const sim::BedFile& bed);

// The whole `crater run` of a bed recipe into `run_dir`.
BedRunResult run_bed_recipe(const recipe::Recipe& r, const std::filesystem::path& run_dir,
                            const std::filesystem::path& cache_dir);

}  // namespace crater::runs
