#pragma once
// Recipes: TOML files that say what to simulate. A recipe is checked against
// the schema (schema.hpp) as a whole, and every problem is reported with its
// file, line, key, bad value and what would be valid, so a run never starts
// from a half-understood file.
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/core/contact_law.hpp"
#include "sim/core/effects.hpp"
#include "sim/io/bed_file.hpp"
#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/bed_settling.hpp"
#include "sim/protocols/impact.hpp"
#include "workbench/recipe/recipe_kind.hpp"
#include "workbench/recipe/schema.hpp"

namespace crater::recipe {

// What an impact recipe asks to see: frames every so often (0: none), a
// movie of them, and two snapshots for a Fig. 1-like montage.
struct FrameSettings {
  double every = 0.0;           // time between frames [sqrt(d_g/g)]; 0: no frames
  int width = 1920, height = 1080;
  std::string colour = "initial_x";  // render::parse_mode's names: "initial_x" (Fig. 1 bands), "speed", "packing", ...
  double band_width = 10.0;     // [d_g]
  std::string view = "bed";     // "bed" (whole bed) or "crater" (around the ball)
  bool movie = true;
  double fps = 25.0;
  double snapshot_early = -1.0; // montage panel a at this time; < 0: none
  double snapshot_late = -1.0;  // panel b
};

// A model recipe (kind = "poncelet"): curves d(H) of Eq. (10) for a list of
// density ratios, as in the paper's Fig. 3.
struct PonceletRecipe {
  double A = 100.0;
  double B = 1.0;
  std::string shape = "both";                // "3d", "2d" or "both"
  std::string rho_g_over_rho_b = "1, 0.3, 0.1";  // comma-separated, each > 0
  double v0_max = 30.0;                      // [sqrt(g D_b)]
  int points = 60;                           // release speeds per curve, log-spaced, plus v0 = 0
};

// One run of a sweep: the keys it sets, as --set strings and as values.
struct SweepPoint {
  std::vector<std::string> overrides;  // "impact.v0=4.0", applied after the file and --set
  std::vector<std::pair<std::string, Value>> values;  // swept key path -> value, in key order
  std::string label;  // its run folder's name: "diameter=30_density_ratio=1_v0=4"
  // With sweep.ensemble = N > 1, each combination of the swept values (an
  // ensemble point) is run N times: member k lands at impact.x_fraction =
  // (k + 0.5) / N (among its overrides, not its values), and its label ends
  // in "_x_fraction=0.1667". `ensemble_point` counts the combinations in run
  // order; with N = 1 it is the point's own index and `member` is 0.
  std::size_t ensemble_point = 0;
  int member = 0;
};

// A [sweep] section: the swept keys and every point of their combination
// (rows x product of the lists), in run order. Empty: a single run.
struct Sweep {
  std::vector<std::string> keys;  // swept key paths in order of first appearance
  std::vector<SweepPoint> points;
  // Drawn when every point is done: "depth_scaling", "deceleration", "zero_velocity",
  // "accuracy" (every point against the first, figures/accuracy.hpp), "xi_material"
  // (ξ against the grains' friction and restitution, figures/xi_material.hpp).
  std::string chart = "none";
  // sweep.ensemble: the runs of each combination, differing only in where the
  // ball lands (SweepPoint::member). 1: one run each, labelled as before.
  int ensemble = 1;
};

// The numbers of a comma-separated list; throws std::invalid_argument naming the bad item.
std::vector<double> parse_number_list(const std::string& text);

// A cross-check recipe (kind = "crosscheck"): the impact its [impact],
// [material], [run] describe, run in crater and in LAMMPS.
struct LammpsSettings {
  std::string executable = "lmp";
  // Start crater's run with every tangential spring at zero too, as LAMMPS
  // starts (a data file carries none): what is left between the two runs is
  // then the engines' own difference, not the bed's contact history.
  bool zero_springs = false;
};

// A Box2D cross-check recipe (kind = "box2d_crosscheck"): the drops, each run
// on the bed in crater (run_impact, with [material], [run], [effects]) and in
// Box2D (sim/crosscheck/box2d_settling.hpp, with these settings).
struct Box2dSettings {
  // "D_b:rho_b/rho_g:v0" triples separated by ';', e.g. "20:2:0; 20:2:2; 30:1:0".
  std::string drops = "20:2:0; 20:2:2; 30:1:0; 30:2:0";
  double steps_per_time = 512.0;
  int velocity_iterations = 10;
  int position_iterations = 4;
  bool allow_sleep = false;
  double edge_copy_width = 2.0;
};

// One drop of box2d.drops.
struct Box2dDropSpec {
  double diameter = 0.0, density_ratio = 0.0, v0 = 0.0;
};
// box2d.drops read; throws std::invalid_argument naming the bad item.
std::vector<Box2dDropSpec> parse_box2d_drops(const std::string& text);

struct Recipe;

// The bed an impact recipe strikes, as load_recipe read it: its bed recipe
// (impact.bed_recipe) or its bed file (impact.bed_file, checksum verified),
// or what stopped it from loading (the checks of those keys report that).
struct LoadedBed {
  std::shared_ptr<const Recipe> recipe;
  std::shared_ptr<const sim::BedFile> file;
  std::exception_ptr error;
};

struct Recipe {
  std::string path;  // the file it was read from
  RecipeKind kind = RecipeKind::Bed;
  std::string name;
  std::string description;
  sim::BedSpec bed;
  sim::PreparationProtocol preparation;
  // [material] sets the grain law; a bed recipe has no projectile, so the
  // projectile law is a copy of it (the time-step check reads both).
  sim::Material material;
  // Each effect the recipe leaves unset follows from the values when it loads
  // (friction from the μ the scene uses, the dampings from γ_n and γ_t, the
  // ledger from output.energy); one it sets wins.
  sim::Effects effects;
  // [health]: checks during the run; the loader copies it into run and preparation.
  sim::HealthLimits health;
  double progress_interval = 5.0;  // wall-clock seconds between progress lines in a log
  // checkpoint_every (impacts, beds): wall minutes between checkpoints
  // (sim/io/checkpoint_file.hpp) in the run folder, besides the one every
  // interrupt writes; 0: only at an interrupt.
  double checkpoint_every = 30.0;
  // threads (a top-level key, every kind): the threads a run steps on, 0 every core (a sweep of -j J
  // runs gives each cores / J); the loader copies it into run and
  // preparation. Any count gives the same run bit for bit.
  int threads = 0;
  // output.energy (impact, crosscheck): energy.csv, the Fig. 2 chart and the
  // energy shares; the ledger runs for them.
  bool output_energy = true;
  // Bed recipes: preparation time between rows of preparation.csv; 0: none.
  // Each row costs about a force evaluation and a structure scan.
  double timeline_every = 0.5;
  // output.vtk_every and output.dump_every (impacts and beds): time on the
  // run's clock between captures of the particles and the contact network as
  // VTK files, and of the particles as LAMMPS text dumps
  // (runs/state_captures.hpp); 0: none.
  double vtk_every = 0.0;
  double dump_every = 0.0;
  // An impact recipe: the bed it strikes (a bed recipe, or a bed file such
  // as an imported bed or an earlier run's final.bed: exactly one of the two,
  // found relative to this recipe's folder, else to the working folder), the
  // ball, and when to stop. The ball–grain friction becomes
  // material.projectile.mu.
  std::string bed_recipe;
  std::string bed_file;
  // Overrides of the bed recipe's keys, "bed.seed=3; bed.n_grains=500": how
  // an impact (or a sweep over bed.seed) asks for a variant of its bed.
  std::string bed_set;
  // The bed recipe with bed_set applied, or the bed file, read from disk
  // once, when this recipe is loaded: the checks and the runners all use this
  // copy (bed_of, bed_file_of).
  LoadedBed loaded_bed;
  sim::ImpactSpec impact;
  double ball_mu = 0.5;
  // impact.control: the ball-free control of this strike (its bed and law,
  // no ball, run.max_time long): what the bed does by itself.
  bool impact_control = false;
  // [settle]: before the release the bed comes to rest under the strike's
  // material (cached per bed and law; sim/protocols/bed_settling.hpp), and
  // its probe measures what it still does alone. creep_limit: the bed's own
  // |ΔU_g| over the strike's duration above which check and run warn that the
  // bed would creep [m_g g d_g]; 0: 1 % of the strike's E0 (its lower bound
  // ½ m_b v0² + m_b g D_b/10 before the run).
  bool settle_enabled = true;
  sim::SettleProtocol settle;
  double creep_limit = 0.0;
  sim::ImpactControl run;
  // run.dt = "auto" (the default): run.dt is sim::auto_time_step (dt_fraction ×
  // the lightest contact's t_c, capped by the dashpots' γ dt), set when the
  // recipe loads, so the runners read a number; false: as written.
  bool dt_auto = true;
  double dt_fraction = sim::kDefaultTimeStepFraction;
  FrameSettings frames;
  PonceletRecipe model;
  LammpsSettings lammps;
  Box2dSettings box2d;
  Sweep sweep;
};

// The bed recipe of an impact recipe, with its bed_set overrides applied,
// read from disk (load_recipe does it once; use bed_of for what it read).
Recipe load_bed_recipe(const Recipe& impact);
// The bed recipe an impact recipe loaded with it; rethrows what stopped it
// from loading, and throws std::logic_error for a recipe that loaded none
// (not an impact recipe, or not made by load_recipe).
const Recipe& bed_of(const Recipe& impact);
// The bed file an impact recipe loaded with it (impact.bed_file); rethrows
// what stopped it from loading (a sim::BedFileError naming the file), and
// throws std::logic_error for a recipe that names no bed file.
const sim::BedFile& bed_file_of(const Recipe& impact);
// The lightest free grain an impact (or cross-check) recipe strikes [m_g]:
// from its bed recipe's bed.diameter_min, or the lightest free grain of its
// bed file; rethrows what stopped the bed from loading.
double lightest_grain_mass(const Recipe& impact);
// The collision time of that grain's grain–grain contact under the recipe's
// grain law, sim::collision_time(material.grain, m_min / 2): what run.dt =
// "auto" takes run.dt_fraction of, and what the summary's dt_over_tc divides by.
double lightest_contact_time(const Recipe& impact);
// "a=1; b=2" -> {"a=1", "b=2"} (blank items dropped).
std::vector<std::string> split_bed_set(const std::string& text);

// Where a file a recipe names (its bed recipe or bed file) is: beside the
// recipe if it exists there, else as written (relative to the working folder).
std::string resolve_beside(const Recipe& recipe, const std::string& path);

// Every problem of one recipe, one per line of what():
//   recipes/x.toml:12: bed.diameter_min = -0.5: must be > 0 [d_g]
//   recipes/x.toml (--set bed.n_grains=-3): bed.n_grains = -3: must be in [1, 2147483647]
class RecipeError : public std::runtime_error {
 public:
  explicit RecipeError(std::vector<std::string> messages);
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

// Reads and checks a recipe. `overrides` are "section.key=value" strings from
// the command line (--set bed.n_grains=500); the value is read as TOML, and
// as a plain string if it is not valid TOML (--set bed.insertion=random).
// Throws RecipeError listing every problem found.
// `known`: an impact recipe loaded before (a sweep's, when loading one of its
// points); if this recipe strikes the same bed (the same bed_recipe and
// bed_set), it shares that recipe's loaded bed instead of reading it again.
// Sets the recipe's thread count (threads) and copies it where the sim
// reads it (run, preparation): the loader, and crater run --threads.
void set_threads(Recipe& recipe, int threads);

Recipe load_recipe(const std::string& path, const std::vector<std::string>& overrides = {},
                   const Recipe* known = nullptr);
// After allow_long_runs(true) (`crater run --force`, `crater check --force`)
// load_recipe no longer refuses a run for its estimated wall time (more than
// a week of one core); it still refuses one that would not fit in memory.
void allow_long_runs(bool allowed);
// The same from a recipe's text already in memory (a fuzzer's input): `path`
// stands for the file in messages, and the bed it names is found beside it.
Recipe load_recipe_text(const std::string& text, const std::string& path,
                        const std::vector<std::string>& overrides = {});

// Every key with its value, defaults filled in, grouped by section, each line
// commented with its unit. load_recipe reads it back to an identical Recipe.
std::string resolved_toml(const Recipe& recipe);

}  // namespace crater::recipe
