// Recipes: every kind of bad recipe is refused with a message naming the
// file, line, key, bad value and what would be valid; good recipes load with
// their defaults filled in; the resolved recipe reads back to the same
// recipe; and recipes/README.md documents exactly the keys the parser knows.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/io/bed_file.hpp"
#include "tests/support/recipe_errors.hpp"
#include "workbench/recipe/recipe.hpp"

using namespace crater;
using recipe::load_recipe;
using recipe::Recipe;
using recipe::RecipeError;
using test::Contains;
using test::error_of;

namespace {

const std::string kSourceDir = CRATER_SOURCE_DIR;

std::string fixture(const std::string& name) { return kSourceDir + "/tests/recipes/" + name; }
std::string shipped(const std::string& name) { return kSourceDir + "/recipes/" + name; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / name).string();
}

// Every field of each settings struct, by structured binding: adding a field
// to a struct stops this compiling, which is the reminder to add it to the
// schema (and the round-trip test then checks it is read and written).
template <class Bed>
auto bed_fields(Bed& b) {
  auto& [f0, f1, f2, f3, f4, f5, f6, f7] = b;
  return std::tie(f0, f1, f2, f3, f4, f5, f6, f7);
}
template <class Protocol>
auto protocol_fields(Protocol& p) {
  // threads is the top-level key (Recipe::threads), copied in by the loader
  // (RunThreadsReachEveryWorld), not a key of [preparation].
  // Its step settings' skin is no key either: a preparation steps at the world's default skin.
  auto& [step, f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11, f12, f13, f14, f15, f16] = p;
  auto& [dt, skin, threads, health] = step;
  return std::tie(dt, f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11, f12, f13, f14, f15, f16, health);
}
template <class Law>
auto law_fields(Law& l) {
  auto& [f0, f1, f2, f3, f4] = l;
  return std::tie(f0, f1, f2, f3, f4);
}
template <class Control>
auto control_fields(Control& c) {
  auto& [step, f1, f2, f3, f4, f5] = c;
  auto& [dt, skin, threads, health] = step;  // threads: as in protocol_fields
  return std::tie(dt, f1, f2, f3, f4, f5, skin, health);
}
template <class Health>
auto health_fields(Health& h) {
  auto& [f0, f1, f2] = h;
  return std::tie(f0, f1, f2);
}
template <class Fx>
auto effects_fields(Fx& e) {
  auto& [f0, f1, f2, f3, f4, f5, f6, f7, f8, f9] = e;
  return std::tie(f0, f1, f2, f3, f4, f5, f6, f7, f8, f9);
}

// Everything but the path, which says where a recipe was read from.
void expect_same_settings(const Recipe& a, const Recipe& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_TRUE(bed_fields(a.bed) == bed_fields(b.bed));
  EXPECT_TRUE(protocol_fields(a.preparation) == protocol_fields(b.preparation));
  EXPECT_TRUE(law_fields(a.material.grain) == law_fields(b.material.grain));
  EXPECT_TRUE(law_fields(a.material.projectile) == law_fields(b.material.projectile));
  EXPECT_TRUE(effects_fields(a.effects) == effects_fields(b.effects));
  EXPECT_EQ(a.progress_interval, b.progress_interval);
  EXPECT_EQ(a.output_energy, b.output_energy);
  EXPECT_TRUE(control_fields(a.run) == control_fields(b.run));
  EXPECT_TRUE(health_fields(a.health) == health_fields(b.health));
  EXPECT_EQ(a.dt_auto, b.dt_auto);
  EXPECT_EQ(a.dt_fraction, b.dt_fraction);
}

// Moves a setting off its default, to digits that do not print short.
template <class T>
void bump(T& x) {
  if constexpr (std::is_same_v<T, bool>)
    x = !x;
  else if constexpr (std::is_integral_v<T>)
    x += 1;
  else if constexpr (std::is_floating_point_v<T>)
    x = x == 0.0 ? 0.1 : x * 1.1;
}

template <class Tuple>
void bump_all(Tuple fields) {
  std::apply([](auto&... f) { (bump(f), ...); }, fields);
}

}  // namespace

// ---- Good recipes -----------------------------------------------------------

TEST(Recipe, ShippedRecipesLoad) {
  const Recipe small = load_recipe(shipped("small_bed.toml"));
  EXPECT_EQ(small.kind, recipe::RecipeKind::Bed);
  EXPECT_EQ(small.name, "small_bed");
  EXPECT_FALSE(small.description.empty());
  EXPECT_EQ(small.bed.n_grains, 2000);
  EXPECT_EQ(small.bed.width, 40.0);

  const Recipe full = load_recipe(shipped("bed_preparation.toml"));
  EXPECT_EQ(full.name, "bed_preparation");
  EXPECT_FALSE(full.description.empty());
  EXPECT_EQ(full.bed.n_grains, 20000);
  EXPECT_EQ(full.bed.width, 100.0);
  EXPECT_EQ(full.bed.diameter_min, 0.9);
  EXPECT_EQ(full.bed.diameter_max, 1.1);
}

TEST(Recipe, DefaultsAreFilled) {
  const std::string path = temp_path("recipe_minimal.toml");
  write_text(path, "name = \"minimal\"\n[bed]\n");
  const Recipe r = load_recipe(path);
  EXPECT_EQ(r.path, path);
  EXPECT_EQ(r.kind, recipe::RecipeKind::Bed);
  EXPECT_EQ(r.description, "");
  const sim::BedSpec bed;
  const sim::PreparationProtocol protocol;
  const sim::ContactLaw law;
  const sim::Effects effects;
  EXPECT_TRUE(bed_fields(r.bed) == bed_fields(bed));
  EXPECT_TRUE(protocol_fields(r.preparation) == protocol_fields(protocol));
  EXPECT_TRUE(law_fields(r.material.grain) == law_fields(law));
  EXPECT_TRUE(law_fields(r.material.projectile) == law_fields(law));
  EXPECT_TRUE(effects_fields(r.effects) == effects_fields(effects));
  EXPECT_EQ(r.progress_interval, 5.0);
}

TEST(Recipe, ResolvedTomlRoundTrips) {
  Recipe original;
  original.name = "round \"trip\"";
  original.description = "tabs\tbackslash\\ and unicode: \xC3\xA9";
  bump_all(bed_fields(original.bed));
  original.bed.insertion = "random";
  bump_all(protocol_fields(original.preparation));
  bump_all(law_fields(original.material.grain));
  original.material.projectile = original.material.grain;
  bump_all(effects_fields(original.effects));
  // A bumped rate with its dashpot switched off is refused (a rate that
  // would be ignored); keep the dashpots on.
  original.effects.normal_damping = original.effects.tangential_damping = true;
  bump(original.progress_interval);
  bump_all(health_fields(original.health));
  original.health.max_overlap = 0.45;  // within (0, 1]
  original.run.step.health = original.preparation.step.health = original.health;  // as the loader copies it

  const std::string text = recipe::resolved_toml(original);
  const std::string path = temp_path("recipe_round_trip.toml");
  write_text(path, text);
  const Recipe loaded = load_recipe(path);
  SCOPED_TRACE(text);
  expect_same_settings(original, loaded);
  EXPECT_EQ(recipe::resolved_toml(loaded), recipe::resolved_toml(Recipe(loaded)));  // deterministic
  Recipe unpathed = loaded;
  unpathed.path.clear();
  EXPECT_EQ(recipe::resolved_toml(unpathed), text);
}

TEST(Recipe, ResolvedTomlCommentsUnits) {
  const std::string text = recipe::resolved_toml(load_recipe(shipped("small_bed.toml")));
  EXPECT_TRUE(Contains(text, "\n[bed]\n"));
  EXPECT_TRUE(Contains(text, "width = 40.0"));
  EXPECT_TRUE(Contains(text, "  # d_g\n"));
  EXPECT_TRUE(Contains(text, "dt = 0.00025"));
  EXPECT_TRUE(Contains(text, "  # sqrt(d_g/g)\n"));
  EXPECT_TRUE(Contains(text, "\n[output]\nprogress_interval = 5.0  # s\n"));
}

// ---- Overrides --------------------------------------------------------------

TEST(Recipe, OverridesApply) {
  const Recipe r = load_recipe(shipped("small_bed.toml"),
                               {"bed.n_grains=500", "bed.insertion=random", "preparation.compaction=false",
                                " material.mu = 0.25 ", "bed.width=30", "description=\"from the shell\""});
  EXPECT_EQ(r.bed.n_grains, 500);
  EXPECT_EQ(r.bed.insertion, "random");
  EXPECT_FALSE(r.preparation.compaction);
  EXPECT_EQ(r.material.grain.mu, 0.25);
  EXPECT_EQ(r.material.projectile.mu, 0.25);
  EXPECT_EQ(r.bed.width, 30.0);
  EXPECT_EQ(r.description, "from the shell");

  // Overrides can supply what the file lacks.
  const Recipe fixed = load_recipe(fixture("missing_name_and_bed.toml"), {"name=fixed", "bed.n_grains=100"});
  EXPECT_EQ(fixed.name, "fixed");
  EXPECT_EQ(fixed.bed.n_grains, 100);
}

TEST(Recipe, BadOverridesAreRefused) {
  const std::string path = shipped("small_bed.toml");
  const std::string msg = error_of(path, {"bed.n_grains=-3", "bed.n_grainz=5", "beds.width=3", "bed.width",
                                          "bed.width=abc", "preparation.taps=5.0", "bed", ""});
  EXPECT_TRUE(Contains(msg, "small_bed.toml (--set bed.n_grains=-3): bed.n_grains = -3: must be in [1, "));
  EXPECT_TRUE(
      Contains(msg, "(--set bed.n_grainz=5): bed.n_grainz: unknown key; did you mean 'bed.n_grains'?"));
  EXPECT_TRUE(Contains(msg, "(--set beds.width=3): [beds]: unknown section; did you mean [bed]?"));
  EXPECT_TRUE(Contains(msg, "(--set bed.width): expected section.key=value"));
  EXPECT_TRUE(Contains(msg, "(--set bed.width=abc): bed.width = \"abc\": expected float, got string"));
  EXPECT_TRUE(Contains(msg, "(--set preparation.taps=5.0): preparation.taps = 5.0: expected int, got float"));
  EXPECT_TRUE(Contains(msg, "(--set bed): expected section.key=value"));
  EXPECT_TRUE(Contains(msg, "(--set ): expected section.key=value"));
  // Reported in command-line order.
  EXPECT_LT(msg.find("--set bed.n_grains=-3"), msg.find("--set bed.n_grainz=5"));
  EXPECT_LT(msg.find("--set bed.width=abc"), msg.find("--set bed):"));
  const std::string section = error_of(path, {"bed=1"});
  EXPECT_TRUE(Contains(section, "(--set bed=1): bed: is a section, not a key"));
  // An override that makes the time step unstable is blamed on the override.
  const std::string stiff = error_of(path, {"material.kn=2e7"});
  EXPECT_TRUE(Contains(stiff, "(--set material.kn=2e7): preparation.dt = 0.00025:"));
  EXPECT_TRUE(Contains(stiff, "t_c"));
}

// ---- Bad recipes: one kind each ---------------------------------------------

TEST(Recipe, UnknownKeySuggestsNearest) {
  const std::string msg = error_of(fixture("unknown_key.toml"));
  EXPECT_TRUE(Contains(msg, "unknown_key.toml:5: bed.n_grain: unknown key; did you mean 'bed.n_grains'?"));
}

TEST(Recipe, KeyInTheWrongSectionSuggestsItsSection) {
  const std::string path = temp_path("recipe_wrong_section.toml");
  write_text(path, "name = \"x\"\nn_grains = 5\n[bed]\nmu = 0.3\nzzzzzzzz = 1\n");
  const std::string msg = error_of(path);
  EXPECT_TRUE(Contains(msg, ":2: n_grains: unknown key; did you mean 'bed.n_grains'?"));
  EXPECT_TRUE(Contains(msg, ":4: bed.mu: unknown key; did you mean 'material.mu'?"));
  EXPECT_TRUE(Contains(msg, ":5: bed.zzzzzzzz: unknown key; the keys in [bed] are: n_grains, width,"));
}

TEST(Recipe, UnknownSectionSuggestsNearest) {
  const std::string msg = error_of(fixture("unknown_section.toml"));
  EXPECT_TRUE(
      Contains(msg, "unknown_section.toml:6: [materials]: unknown section; did you mean [material]?"));
}

TEST(Recipe, WrongTypeNamesExpectedAndGot) {
  const std::string msg = error_of(fixture("wrong_type.toml"));
  EXPECT_TRUE(Contains(msg, "wrong_type.toml:5: bed.n_grains = 2.5: expected int, got float"));
  EXPECT_TRUE(Contains(msg, "wrong_type.toml:6: bed.width = \"wide\": expected float, got string"));
  EXPECT_FALSE(Contains(msg, "diameter_max"));  // an integer is a fine float
}

TEST(Recipe, NonScalarValueIsAWrongType) {
  const std::string path = temp_path("recipe_array.toml");
  write_text(path, "name = \"x\"\n[bed]\nwidth = [1, 2]\n[bed.extra]\n");
  const std::string msg = error_of(path);
  EXPECT_TRUE(Contains(msg, ":3: bed.width = [ 1, 2 ]: expected float, got array"));
  EXPECT_TRUE(Contains(msg, ":4: bed.extra: unknown key"));
}

TEST(Recipe, NegativeDiameterIsRefused) {
  const std::string msg = error_of(fixture("negative_diameter.toml"));
  EXPECT_EQ(msg, fixture("negative_diameter.toml") + ":5: bed.diameter_min = -0.5: must be > 0 [d_g]");
}

TEST(Recipe, NegativeFrictionIsRefused) {
  const std::string msg = error_of(fixture("negative_mu.toml"));
  EXPECT_TRUE(Contains(msg, "negative_mu.toml:7: material.mu = -0.1: must be >= 0"));
}

TEST(Recipe, PackingAboveOneIsRefused) {
  const std::string msg = error_of(fixture("packing_above_one.toml"));
  EXPECT_TRUE(Contains(msg, "packing_above_one.toml:6: bed.insertion_packing = 1.2: must be in (0, 1]"));
}

TEST(Recipe, BadEnumListsTheChoices) {
  const std::string msg = error_of(shipped("small_bed.toml"), {"bed.insertion=grid", "kind=splash"});
  EXPECT_TRUE(Contains(msg, "bed.insertion = \"grid\": must be one of \"lattice\", \"random\""));
  EXPECT_TRUE(Contains(msg, "kind = \"splash\": must be one of \"bed\", \"impact\""));
}

TEST(Recipe, ImpactRecipesLoadAndNameTheirBed) {
  const crater::recipe::Recipe r = crater::recipe::load_recipe(shipped("small_impact.toml"));
  EXPECT_EQ(r.kind, recipe::RecipeKind::Impact);
  EXPECT_NE(r.bed_recipe.find("small_bed.toml"), std::string::npos);
  EXPECT_EQ(r.material.projectile.mu, r.ball_mu);
  EXPECT_EQ(r.impact.diameter, 10.0);
  // The resolved recipe reads back the same.
  const crater::recipe::Recipe again = crater::recipe::load_recipe(shipped("fig2_energy_partition.toml"));
  EXPECT_EQ(again.impact.v0, 13.85);
}

TEST(Recipe, RunThreadsReachEveryWorld) {
  const Recipe every_core = load_recipe(shipped("small_impact.toml"));
  EXPECT_EQ(every_core.threads, 0);  // the default: every core
  EXPECT_EQ(every_core.run.step.threads, 0);
  const Recipe three = load_recipe(shipped("small_impact.toml"), {"threads=3"});
  EXPECT_EQ(three.run.step.threads, 3);
  EXPECT_EQ(three.preparation.step.threads, 3);
  const Recipe bed = load_recipe(shipped("small_bed.toml"), {"threads=2"});
  EXPECT_EQ(bed.preparation.step.threads, 2);
  const std::string bad = error_of(shipped("small_impact.toml"), {"threads=-1"});
  EXPECT_TRUE(Contains(bad, "threads = -1: must be in [0, 4096]")) << bad;
}

TEST(Recipe, ImpactRunSettingsRoundTrip) {
  Recipe original = load_recipe(shipped("small_impact.toml"));
  // Unset keys take the core's defaults: the skin is the world's own.
  EXPECT_EQ(original.run.step.skin, sim::WorldConfig{}.step.skin);
  original.dt_auto = false;  // an explicit step, so the bumped value is what is written
  bump_all(control_fields(original.run));  // dt 1.1e-4 stays below 0.1 t_c of the small bed
  const std::string text = recipe::resolved_toml(original);
  EXPECT_TRUE(Contains(text, "\nskin = 0.275 ")) << text;
  const std::string path = temp_path("recipe_run_round_trip.toml");
  write_text(path, text);
  const Recipe loaded = load_recipe(path);
  EXPECT_TRUE(control_fields(loaded.run) == control_fields(original.run)) << text;
  const std::string bad = error_of(shipped("small_impact.toml"), {"run.skin=0.0"});
  EXPECT_TRUE(Contains(bad, "run.skin = 0.0: must be > 0 [d_g]")) << bad;
}

TEST(Recipe, ImpactWithBadBedOrStepIsRefused) {
  const std::string missing = error_of(shipped("small_impact.toml"), {"impact.bed_recipe=\"nope.toml\""});
  EXPECT_TRUE(Contains(missing, "impact.bed_recipe = \"nope.toml\": does not load")) << missing;
  const std::string wrong_kind =
      error_of(shipped("small_impact.toml"), {"impact.bed_recipe=\"fig2_energy_partition.toml\""});
  EXPECT_TRUE(Contains(wrong_kind, "not a bed recipe")) << wrong_kind;
  const std::string dt = error_of(shipped("small_impact.toml"), {"run.dt=0.001"});
  EXPECT_TRUE(Contains(dt, "run.dt = 0.001")) << dt;
  EXPECT_TRUE(Contains(dt, "t_c =")) << dt;
  const std::string stray = error_of(shipped("small_impact.toml"), {"bed.n_grains=5"});
  EXPECT_TRUE(Contains(stray, "not part of a 'impact' recipe")) << stray;
}

// ---- impact.bed_file ------------------------------------------------------------

namespace {

// A tiny bed file: a row of floor grains and two grains on it, the lighter
// of diameter `d_small`.
std::string tiny_bed_file(const std::string& name, double d_small) {
  sim::World w{sim::WorldConfig{}};
  for (int k = 0; k < 10; ++k) w.add(sim::Kind::Fixed, 0.5 + 10.0 * k, 0.0, 0.5);
  w.add(sim::Kind::Grain, 30.0, 1.0, 0.5);
  w.add(sim::Kind::Grain, 40.0, 1.0, 0.5 * d_small);
  const std::string path = temp_path(name);
  sim::write_bed_file(path, sim::BedFile{w.state(), w.config().box, "", ""});
  return path;
}

std::string impact_on(const std::string& name, const std::string& impact_lines) {
  const std::string path = temp_path(name);
  write_text(path, "kind = \"impact\"\nname = \"x\"\n[impact]\n" + impact_lines);
  return path;
}

}  // namespace

TEST(Recipe, ImpactOnABedFileLoadsItOnce) {
  const std::string bed = tiny_bed_file("tiny.bed", 0.9);
  const Recipe r = load_recipe(impact_on("on_file.toml", "bed_file = \"" + bed + "\"\n"));
  EXPECT_EQ(r.bed_file, bed);
  EXPECT_TRUE(r.bed_recipe.empty());
  EXPECT_EQ(recipe::bed_file_of(r).state.particles.size(), 12u);
  EXPECT_THROW(recipe::bed_of(r), std::logic_error);
  // The resolved recipe names the file and loads back the same.
  const std::string resolved = temp_path("on_file.resolved.toml");
  write_text(resolved, recipe::resolved_toml(r));
  EXPECT_EQ(load_recipe(resolved).bed_file, bed);
}

TEST(Recipe, ImpactNeedsExactlyOneOfBedRecipeAndBedFile) {
  const std::string bed = tiny_bed_file("tiny_one.bed", 0.9);
  const std::string both = error_of(impact_on("both.toml", "bed_recipe = \"" + shipped("small_bed.toml") +
                                                               "\"\nbed_file = \"" + bed + "\"\n"));
  EXPECT_TRUE(Contains(both, "both.toml:5: impact.bed_recipe = ")) << both;
  EXPECT_TRUE(Contains(both, "give exactly one")) << both;
  const std::string neither = error_of(impact_on("neither.toml", "diameter = 4.0\n"));
  EXPECT_TRUE(Contains(neither, "neither.toml:3: impact.bed_recipe, impact.bed_file: missing")) << neither;
}

TEST(Recipe, CorruptOrMissingBedFileIsRefusedBeforeRunning) {
  const std::string bed = tiny_bed_file("corrupt.bed", 0.9);
  {
    std::fstream f(bed, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x5a');  // one byte of the payload: the checksum no longer matches
  }
  const std::string corrupt = error_of(impact_on("corrupt.toml", "bed_file = \"" + bed + "\"\n"));
  EXPECT_TRUE(Contains(corrupt, "corrupt.toml:4: impact.bed_file = \"" + bed + "\": cannot be used: " + bed))
      << corrupt;
  EXPECT_TRUE(Contains(corrupt, "checksum")) << corrupt;
  const std::string missing = error_of(impact_on("missing.toml", "bed_file = \"no_such.bed\"\n"));
  EXPECT_TRUE(Contains(missing, "missing.toml:4: impact.bed_file = \"no_such.bed\": cannot be used")) << missing;
}

TEST(Recipe, ImpactTimeStepIsCheckedAgainstTheBedFilesLightestGrain) {
  // A grain of diameter 0.1 (mass 0.01) has t_c = pi / sqrt(2e5 / 0.005 - 25^2) = 4.97e-4:
  // dt = 1e-4 is above 0.1 t_c.
  const std::string bed = tiny_bed_file("light.bed", 0.1);
  const std::string msg = error_of(impact_on("light.toml", "bed_file = \"" + bed + "\"\n[run]\ndt = 0.0001\n"));
  EXPECT_TRUE(Contains(msg, "run.dt = 0.0001: time step dt = 0.0001 is above the stable limit")) << msg;
  EXPECT_NO_THROW(load_recipe(impact_on("light_ok.toml", "bed_file = \"" + bed + "\"\n[run]\ndt = 2e-5\n")));
  // The default, "auto", takes its step from that grain: 2.5e-5, where a fixed 1e-4 would be refused.
  const Recipe automatic = load_recipe(impact_on("light_auto.toml", "bed_file = \"" + bed + "\"\n"));
  EXPECT_NEAR(automatic.run.step.dt, 2.49e-5, 0.01e-5);
}

TEST(Recipe, TimeStepIsAPositiveNumberOrAuto) {
  const std::string path = shipped("small_impact.toml");
  // (A later --set of a key replaces an earlier one: one at a time.)
  EXPECT_TRUE(Contains(error_of(path, {"run.dt=true"}),
                       "(--set run.dt=true): run.dt = true: expected a positive number or \"auto\", got bool"));
  EXPECT_TRUE(Contains(error_of(path, {"run.dt=\"fast\""}),
                       "run.dt = \"fast\": expected a positive number or \"auto\", got \"fast\""));
  EXPECT_TRUE(Contains(error_of(path, {"run.dt=-1.0"}), "run.dt = -1.0: must be > 0 [sqrt(d_g/g)] or \"auto\""));
  EXPECT_TRUE(Contains(error_of(path, {"run.dt_fraction=0.2"}), "run.dt_fraction = 0.2: must be in (0, 0.1]"));
  const std::string array = error_of(path, {"run.dt=[1e-4]"});
  EXPECT_TRUE(Contains(array, "expected a positive number or \"auto\", got array")) << array;
  EXPECT_TRUE(Contains(recipe::key_reference_markdown(),
                       "| `run.dt` | float or \"auto\" | sqrt(d_g/g) | `\"auto\"` | > 0 or \"auto\" |"));
}

// An impact recipe's resolved text says "auto" where the user asked for it
// (and the number they gave otherwise), and reads back to the same recipe,
// derived effects and all.
TEST(Recipe, ImpactResolvedTomlRoundTrips) {
  const std::vector<std::vector<std::string>> variants = {
      {},
      {"run.dt_fraction=0.03", "output.energy=false", "material.gamma_n=0.0", "material.gamma_t=4.0"},
      {"run.dt=0.00011", "material.mu=0.0", "impact.ball_mu=0.0", "effects.normal_damping=false"},
  };
  for (const auto& sets : variants) {
    const Recipe original = load_recipe(shipped("small_impact.toml"), sets);
    const std::string text = recipe::resolved_toml(original);
    SCOPED_TRACE(text);
    EXPECT_TRUE(Contains(text, original.dt_auto ? "\ndt = \"auto\"" : "\ndt = 0.00011"));
    const std::string path = temp_path("impact_round_trip.toml");
    write_text(path, text);
    const Recipe loaded = load_recipe(path);
    expect_same_settings(original, loaded);
    EXPECT_EQ(loaded.run.step.dt, original.run.step.dt);  // "auto" resolves to the very same step
    Recipe unpathed = loaded;
    unpathed.path = original.path;
    EXPECT_EQ(recipe::resolved_toml(unpathed), text);
  }
}

// impact.angle: degrees from straight down, within ±80 (a ball thrown
// nearly sideways skims the surface rather than strikes it), printed by the
// resolved recipe and read back.
TEST(Recipe, ImpactAngleIsBoundedAndRoundTrips) {
  const std::string path = shipped("small_impact.toml");
  EXPECT_EQ(load_recipe(path).impact.angle, 0.0) << "straight down unless told";
  for (const char* edge : {"impact.angle=80.0", "impact.angle=-80.0"}) EXPECT_NO_THROW(load_recipe(path, {edge}));
  const std::string steep = error_of(path, {"impact.angle=85.0"});
  EXPECT_TRUE(Contains(steep, "(--set impact.angle=85.0): impact.angle = 85.0: must be in [-80, 80] [degrees]"))
      << steep;
  EXPECT_TRUE(Contains(error_of(path, {"impact.angle=-80.5"}), "impact.angle = -80.5: must be in [-80, 80]"));
  const Recipe original = load_recipe(path, {"impact.angle=-32.5"});
  EXPECT_EQ(original.impact.angle, -32.5);
  const std::string text = recipe::resolved_toml(original);
  EXPECT_TRUE(Contains(text, "\nangle = -32.5 ")) << text;
  const std::string resolved = temp_path("impact_angle_round_trip.toml");
  write_text(resolved, text);
  EXPECT_EQ(load_recipe(resolved).impact.angle, -32.5);
}

TEST(Recipe, DiameterMinAboveMaxIsRefused) {
  const std::string msg = error_of(fixture("diameters_swapped.toml"));
  EXPECT_TRUE(
      Contains(msg, "diameters_swapped.toml:5: bed.diameter_min = 1.2: must be <= bed.diameter_max = 1.0"));
}

TEST(Recipe, MissingNameAndBedAreRefused) {
  const std::string msg = error_of(fixture("missing_name_and_bed.toml"));
  EXPECT_TRUE(Contains(msg, "missing_name_and_bed.toml:1: [bed]: missing section; a 'bed' recipe needs one"));
  EXPECT_TRUE(Contains(msg, "missing_name_and_bed.toml:1: name: missing required key (string:"));
}

TEST(Recipe, TimeStepAboveStableLimitNamesTc) {
  const std::string msg = error_of(fixture("dt_too_large.toml"));
  EXPECT_TRUE(Contains(msg, "dt_too_large.toml:7: preparation.dt = 0.001: "));
  EXPECT_TRUE(Contains(msg, "above the stable limit"));
  EXPECT_TRUE(Contains(msg, "t_c ="));
}

TEST(Recipe, InvalidTomlGivesParseErrorWithLine) {
  const std::string msg = error_of(fixture("invalid_syntax.toml"));
  EXPECT_TRUE(Contains(msg, "invalid_syntax.toml:5: invalid TOML"));
}

TEST(Recipe, MissingFileIsReported) {
  const std::string msg = error_of(fixture("no_such_recipe.toml"));
  EXPECT_TRUE(Contains(msg, "no_such_recipe.toml: cannot open"));
}

TEST(Recipe, AllErrorsAreReportedTogetherInLineOrder) {
  const std::string path = fixture("many_errors.toml");
  try {
    load_recipe(path, {"bed.n_grains=0"});
    FAIL() << "many_errors.toml loaded";
  } catch (const RecipeError& e) {
    const std::vector<std::string> expected = {
        path + ":6: bed.width = -40.0: must be > 0 [d_g]",
        path + ":7: bed.seeed: unknown key; did you mean 'bed.seed'?",
        path + ":10: material.mu = -1.0: must be >= 0",
        path + ":12: [efects]: unknown section; did you mean [effects]?",
        path + " (--set bed.n_grains=0): bed.n_grains = 0: must be in [1, 2147483647]",
    };
    EXPECT_EQ(e.messages(), expected);  // the override replaced the file's bad n_grains
    std::string joined;
    for (const auto& m : expected) joined += (joined.empty() ? "" : "\n") + m;
    EXPECT_EQ(std::string(e.what()), joined);
  }
}

// ---- The key reference in recipes/README.md ---------------------------------

TEST(Recipe, ReadmeKeyTableIsCurrent) {
  const std::string readme_path = shipped("README.md");
  const std::string readme = read_text(readme_path);
  const std::string begin = "<!-- keys:begin -->\n";
  const std::string end = "<!-- keys:end -->";
  const auto b = readme.find(begin);
  const auto e = readme.find(end);
  ASSERT_NE(b, std::string::npos) << readme_path << " lacks the line " << begin;
  ASSERT_NE(e, std::string::npos) << readme_path << " lacks the line " << end;
  ASSERT_LT(b, e);
  const std::string block = readme.substr(b + begin.size(), e - b - begin.size());
  const std::string expected = recipe::key_reference_markdown();
  if (block == expected) return;

  const char* write = std::getenv("CRATER_WRITE_REFERENCE");
  if (write && std::string(write) == "1") {
    write_text(readme_path, readme.substr(0, b + begin.size()) + expected + readme.substr(e));
    std::cout << "rewrote the key table in " << readme_path << "\n";
    return;
  }
  const std::string out = std::filesystem::absolute("recipe_keys_expected.md").string();
  write_text(out, expected);
  FAIL() << "The key table in " << readme_path << " differs from the schema.\n"
         << "Expected table written to " << out << ".\n"
         << "To update the README, run:\n"
         << "  CRATER_WRITE_REFERENCE=1 ctest --test-dir build -R Recipe.ReadmeKeyTableIsCurrent";
}

TEST(Recipe, KeyReferenceHasARowPerKey) {
  const std::string table = recipe::key_reference_markdown();
  std::size_t rows = 0;
  for (char c : table) rows += c == '\n';
  EXPECT_EQ(rows, recipe::schema().size() + 2);  // header and rule
  EXPECT_TRUE(Contains(table, "| `bed.diameter_min` | float | d_g | `0.9` | > 0 |"));
  EXPECT_TRUE(Contains(table, "| `bed.insertion_packing` | float | - | `0.35` | (0, 1] |"));
  EXPECT_TRUE(Contains(table, "| `name` | string | - | required | any |"));
}

TEST(Recipe, PonceletRecipesLoadAndCheckTheirDensityList) {
  const crater::recipe::Recipe r = crater::recipe::load_recipe(shipped("fig3_poncelet.toml"));
  EXPECT_EQ(r.kind, recipe::RecipeKind::Poncelet);
  EXPECT_EQ(crater::recipe::parse_number_list(r.model.rho_g_over_rho_b), (std::vector<double>{1.0, 0.3, 0.1}));
  const std::string bad = error_of(shipped("fig3_poncelet.toml"), {"model.rho_g_over_rho_b=\"1, x\""});
  EXPECT_TRUE(Contains(bad, "model.rho_g_over_rho_b = \"1, x\": 'x' is not a number")) << bad;
  const std::string negative = error_of(shipped("fig3_poncelet.toml"), {"model.rho_g_over_rho_b=\"1, -2\""});
  EXPECT_TRUE(Contains(negative, "every ratio must be > 0")) << negative;
}

// Refused before the run starts, with the numbers and a fix: a ball so fast
// that it would cross a tenth of the smallest grain radius per step, a
// contact so soft that a struck grain would overlap the ball by more than
// half its radius, and a damping rate given while its dashpot is switched off.
TEST(Recipe, ImpactsThatWouldGoUnstableAreRefusedWithTheNumbers) {
  const std::string path = shipped("small_impact.toml");
  EXPECT_NO_THROW(load_recipe(path, {"impact.v0=14.0"})) << "the paper's speeds pass";
  const std::string fast = error_of(path, {"impact.v0=400.0"});
  EXPECT_TRUE(Contains(fast, "would move 0.0895 d_g per step, more than 0.1 of the smallest grain radius 0.45")) << fast;
  EXPECT_TRUE(Contains(fast, "lower run.dt to at most 0.000112")) << fast;
  EXPECT_TRUE(Contains(fast, "v0 sqrt(m/k_n) = 0.805 d_g, 179 % of its radius 0.45 (at most 50 %)")) << fast;
  EXPECT_TRUE(Contains(fast, "lower impact.v0 to at most 112 or raise material.kn to at least 2.56e+06")) << fast;
  const std::string soft = error_of(path, {"material.kn=2000.0", "material.kt=571.4", "impact.v0=14.0"});
  EXPECT_TRUE(Contains(soft, "impact.v0 = 14.0: a grain struck head-on")) << soft;
  const std::string ignored = error_of(path, {"material.gamma_t=10.0", "effects.tangential_damping=false"});
  EXPECT_TRUE(Contains(ignored, "material.gamma_t = 10.0: would be ignored, effects.tangential_damping = false"))
      << ignored;
  EXPECT_NO_THROW(load_recipe(path, {"material.gamma_t=10.0"})) << "unset, the effect follows the rate";
}

// The Box2D cross-check: its drops are read as D_b:rho_b/rho_g:v0 triples,
// and a malformed list is refused at its key, before anything runs.
TEST(Recipe, Box2dCrosscheckDropsAreCheckedAndResolve) {
  const Recipe r = load_recipe(shipped("box2d_settling_crosscheck.toml"));
  EXPECT_EQ(r.kind, crater::recipe::RecipeKind::Box2dCrosscheck);
  const std::vector<crater::recipe::Box2dDropSpec> drops = crater::recipe::parse_box2d_drops(r.box2d.drops);
  ASSERT_GE(drops.size(), 4u);
  EXPECT_EQ(drops[0].diameter, 20.0);
  EXPECT_EQ(drops[0].v0, 0.0);
  for (const char* bad : {"box2d.drops=\"20:2\"", "box2d.drops=\"20:-1:0\"", "box2d.drops=\"\"",
                          "box2d.drops=\"a:b:c\""})
    EXPECT_TRUE(Contains(error_of(shipped("box2d_settling_crosscheck.toml"), {bad}), "box2d.drops")) << bad;
  EXPECT_TRUE(Contains(error_of(shipped("box2d_settling_crosscheck.toml"), {"box2d.velocity_iterations=0"}),
                       "box2d.velocity_iterations"));
  // A resolved Box2D cross-check reads back to the same drops and settings.
  const std::string text = crater::recipe::resolved_toml(r);
  EXPECT_TRUE(Contains(text, "[box2d]"));
  EXPECT_TRUE(Contains(text, "steps_per_time = 512.0"));
}

// Runs that cannot end in reason are refused before they start, with the
// estimate and the key to change, by the same checks `crater check` runs:
// a stiffness that makes the step 10⁻¹⁵¹ (which ran silently for ever), a
// bed larger than the machine's memory, a width no neighbour grid holds, a
// ball wider than its periodic box (which `crater run` used to refuse only
// at its first step).
TEST(RecipeCost, RunsThatCannotEndInReasonAreRefusedWithTheEstimate) {
  const std::string stiff = crater::test::error_of(shipped("small_impact.toml"), {"material.kn=1e300"});
  EXPECT_TRUE(crater::test::Contains(stiff, "run.max_time = 30.0 at run.dt = "));
  EXPECT_TRUE(crater::test::Contains(stiff, "years of stepping on one core"));
  EXPECT_TRUE(crater::test::Contains(stiff, "raise run.dt"));

  const std::string huge = crater::test::error_of(shipped("small_bed.toml"), {"bed.n_grains=100000000"});
  EXPECT_TRUE(crater::test::Contains(huge, "bed.n_grains = 100000000: 1e+08 particles would need about"));
  EXPECT_TRUE(crater::test::Contains(huge, "GiB, more than 80 % of this machine's"));

  // Captures every step of a 30-time-unit impact, or of a preparation, would fill the disk.
  const std::string vtk = crater::test::error_of(shipped("small_impact.toml"), {"output.vtk_every=1e-7"});
  EXPECT_TRUE(crater::test::Contains(vtk, "output.vtk_every = 1e-07, output.dump_every = 0.0: 3e+08 VTK captures"))
      << vtk;
  EXPECT_TRUE(crater::test::Contains(vtk, "GB free here")) << vtk;
  const std::string dump = crater::test::error_of(shipped("small_bed.toml"), {"output.dump_every=1e-8"});
  EXPECT_TRUE(crater::test::Contains(dump, "raise output.vtk_every or output.dump_every")) << dump;
  // The captures of the tests and the docs pass.
  EXPECT_NO_THROW(recipe::load_recipe(shipped("small_impact.toml"), {"output.vtk_every=0.5", "output.dump_every=0.5"}));

  const std::string wide = crater::test::error_of(shipped("small_bed.toml"), {"bed.width=1e9"});
  EXPECT_TRUE(crater::test::Contains(wide, "bed.width = 1000000000.0: the neighbour grid would need"));

  const std::string ball = crater::test::error_of(shipped("small_impact.toml"), {"impact.diameter=100"});
  EXPECT_TRUE(crater::test::Contains(ball, "would touch its own periodic image"));
  EXPECT_TRUE(crater::test::Contains(ball, "lower impact.diameter to at most 38.4"));
  // At the largest diameter it names, the ball fits.
  EXPECT_NO_THROW(recipe::load_recipe(shipped("small_impact.toml"), {"impact.diameter=38.4"}));
  // A month of stepping is refused, a day is not: the small impact at t_c/20
  // for 30 time units passes, for 10^7 (a month) it does not.
  EXPECT_NO_THROW(recipe::load_recipe(shipped("small_impact.toml")));
  EXPECT_TRUE(crater::test::Contains(crater::test::error_of(shipped("small_impact.toml"), {"run.max_time=1e7"}),
                                     "days of stepping"));
}

// --force lifts the wall-time estimate and nothing else: the month-long
// impact loads, the bed too large for memory is still refused.
TEST(RecipeCost, ForceLiftsTheWallTimeLimitButNeverTheMemoryLimit) {
  recipe::allow_long_runs(true);
  EXPECT_NO_THROW(recipe::load_recipe(shipped("small_impact.toml"), {"run.max_time=1e7"}));
  const std::string huge = crater::test::error_of(shipped("small_bed.toml"), {"bed.n_grains=100000000"});
  EXPECT_TRUE(crater::test::Contains(huge, "(--force does not lift this)")) << huge;
  recipe::allow_long_runs(false);
  EXPECT_TRUE(crater::test::Contains(crater::test::error_of(shipped("small_impact.toml"), {"run.max_time=1e7"}),
                                     "or give --force to run it anyway"));
}

// An impact whose bed chain comes back to itself is refused at its key, not
// loaded until the stack runs out.
TEST(RecipeCost, ABedChainThatComesBackToItselfIsRefused) {
  const std::string self = temp_path("self_bed.toml");
  write_text(self, "kind = \"impact\"\nname = \"self_bed\"\n[impact]\nbed_recipe = \"self_bed.toml\"\n"
                   "diameter = 6.0\ndensity_ratio = 2.0\nv0 = 1.0\n");
  const std::string e = crater::test::error_of(self);
  EXPECT_TRUE(crater::test::Contains(e, "impact.bed_recipe = "));
  EXPECT_TRUE(crater::test::Contains(e, "the bed chain comes back to a recipe it started from"));
  EXPECT_TRUE(crater::test::Contains(e, "self_bed.toml -> "));
}
