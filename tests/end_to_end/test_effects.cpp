// Effects chosen from the scene and the time step from the contact. An effect a recipe leaves unset follows from the values
// (μ = 0 everywhere: the frictionless kernel; γ_n = 0: the undamped one; the
// ledger only for output.energy), one it sets wins, and the run shows which
// kernel it ran; run.dt = "auto" is run.dt_fraction of the lightest grain
// contact's t_c. The runs are the default recipe's impact on the quick bed,
// cut short, through the `crater` command as a user runs them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/io/bed_file.hpp"
#include "tests/support/cli_helpers.hpp"
#include "tests/support/recipe_errors.hpp"
#include "workbench/files/csv_table.hpp"
#include "workbench/recipe/recipe.hpp"

namespace fs = std::filesystem;
using crater::test::contains;
using crater::test::run_crater;
using crater::test::scratch;
using namespace crater;

namespace {

const std::string kSourceDir = CRATER_SOURCE_DIR;

// One bed cache for every test here: the quick bed is prepared once (~5 s).
std::string cache_env() {
  return "CRATER_CACHE=" + (fs::temp_directory_path() / "crater_effects_test_cache").string();
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The JSON number after "key": in a summary.
double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::nan("");
  return std::stod(json.substr(at + key.size() + 4));
}

// The default recipe's impact (D_b = 8, v0 = 4 on the 1,000-grain quick bed)
// for `max_time`, without frames, with `sets`: its run folder and its log.
struct ImpactRun {
  fs::path dir;
  std::string log;
  fs::path operator/(const char* file) const { return dir / file; }
};

ImpactRun short_impact(const std::string& name, const std::string& sets, double max_time = 1.0) {
  const fs::path out = scratch("effects_" + name);
  const auto r = run_crater("run recipes/default.toml --out " + out.string() +
                                " --set frames.every=0 --set frames.snapshot_early=-1 --set frames.snapshot_late=-1"
                                " --set run.max_time=" +
                                std::to_string(max_time) + " " + sets,
                            cache_env());
  EXPECT_EQ(r.code, 0) << r.output;
  return {out, r.output};
}

// Every value of a column of energy.csv.
std::vector<double> energy_column(const ImpactRun& run, const std::string& column) {
  const files::CsvTable t = files::read_csv_table(run / "energy.csv");
  EXPECT_FALSE(t.rows.empty());
  std::vector<double> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) out.push_back(t.number(i, column));
  return out;
}

std::string impact_recipe(const std::string& name, const std::string& body) {
  const std::string path = (fs::temp_directory_path() / name).string();
  std::ofstream(path) << "kind = \"impact\"\nname = \"x\"\n[impact]\nbed_recipe = \"" + kSourceDir +
                             "/recipes/small_bed.toml\"\n" + body;
  return path;
}

}  // namespace

// μ = 0 for the grains and the ball: the kernel without the tangential
// spring runs, the summary names it, and the tangential channels are not
// merely small but exactly zero. Only the ball rough: its contacts keep
// their friction, so the friction kernel runs and the ball dissipates by it.
TEST(Effects, ZeroMuRunsTheFrictionlessKernel) {
  const ImpactRun smooth = short_impact("smooth", "--set material.mu=0.0 --set impact.ball_mu=0.0");
  const std::string summary = read_text(smooth / "summary.json");
  EXPECT_TRUE(contains(summary, "\"kernel\": \"frictionless+normal_damping+ledger\"")) << summary;
  EXPECT_TRUE(contains(read_text(smooth / "recipe.resolved.toml"), "\nfriction = false"));
  for (const char* channel : {"D_gg_t", "D_bg_t"})
    for (double d : energy_column(smooth, channel)) ASSERT_EQ(d, 0.0) << channel;
  EXPECT_GT(energy_column(smooth, "D_gg_n").back(), 0.0);

  const ImpactRun rough_ball = short_impact("rough_ball", "--set material.mu=0.0 --set impact.ball_mu=0.3");
  EXPECT_TRUE(contains(read_text(rough_ball / "summary.json"), "\"kernel\": \"friction+normal_damping+ledger\""));
  EXPECT_GT(energy_column(rough_ball, "D_bg_t").back(), 0.0) << "the ball's friction dissipates";
}

// γ_n = 0: the kernel without the normal dashpot; nothing is dissipated in
// normal damping, while friction still dissipates.
TEST(Effects, ZeroGammaNRunsTheUndampedKernel) {
  const ImpactRun run = short_impact("undamped", "--set material.gamma_n=0.0");
  const std::string summary = read_text(run / "summary.json");
  EXPECT_TRUE(contains(summary, "\"kernel\": \"friction+undamped+ledger\"")) << summary;
  for (const char* channel : {"D_gg_n", "D_bg_n"})
    for (double d : energy_column(run, channel)) ASSERT_EQ(d, 0.0) << channel;
  EXPECT_GT(energy_column(run, "D_gg_t").back(), 0.0);
}

// A key the recipe sets wins over what the values would give, and the world
// then runs that kernel; left unset, the same values give the other one.
TEST(Effects, AnExplicitEffectKeyWinsOverTheDerivedValue) {
  const auto kernel_of = [](const recipe::Recipe& r) {
    sim::WorldConfig cfg;
    cfg.material = r.material;
    cfg.effects = r.effects;
    return sim::World(cfg).kernel_name();
  };
  const std::string impact = kSourceDir + "/recipes/small_impact.toml";
  EXPECT_EQ(kernel_of(recipe::load_recipe(impact, {"material.gamma_n=0.0"})), "friction+undamped+ledger");
  EXPECT_EQ(kernel_of(recipe::load_recipe(impact, {"material.gamma_n=0.0", "effects.normal_damping=true"})),
            "friction+normal_damping+ledger");
  EXPECT_EQ(kernel_of(recipe::load_recipe(impact, {"effects.normal_damping=false"})), "friction+undamped+ledger");
  const std::vector<std::string> smooth = {"material.mu=0.0", "impact.ball_mu=0.0"};
  EXPECT_EQ(kernel_of(recipe::load_recipe(impact, smooth)), "frictionless+normal_damping+ledger");
  std::vector<std::string> forced = smooth;
  forced.push_back("effects.friction=true");
  EXPECT_EQ(kernel_of(recipe::load_recipe(impact, forced)), "friction+normal_damping+ledger");
  // γ_t > 0 switches the tangential dashpot on; an explicit false with a γ_t
  // given is refused (Recipe.ImpactsThatWouldGoUnstableAreRefusedWithTheNumbers).
  EXPECT_EQ(kernel_of(recipe::load_recipe(impact, {"material.gamma_t=10.0"})),
            "friction+tangential_damping+normal_damping+ledger");
  // A bed's pour uses preparation.pour_mu: friction stays on for it.
  const std::string bed = kSourceDir + "/recipes/small_bed.toml";
  EXPECT_TRUE(recipe::load_recipe(bed, {"material.mu=0.0"}).effects.friction);
  EXPECT_FALSE(recipe::load_recipe(bed, {"material.mu=0.0", "preparation.pour_mu=0.0"}).effects.friction);
  EXPECT_FALSE(recipe::load_recipe(bed).effects.energy_ledger) << "bed preparation runs without the ledger";
}

// The ledger can be left off only when no output needs it: an explicit
// effects.energy_ledger = false beside output.energy = true is refused where
// it is written; with output.energy = false it is what the recipe derives anyway.
TEST(Effects, LedgerOffWithEnergyOutputIsRefused) {
  const std::string path = impact_recipe("effects_ledger_off.toml", "[effects]\nenergy_ledger = false\n");
  const std::string msg = test::error_of(path);
  EXPECT_TRUE(contains(msg, path + ":6: effects.energy_ledger = false: output.energy = true needs the ledger")) << msg;
  EXPECT_TRUE(contains(msg, "set output.energy = false")) << msg;
  const recipe::Recipe quiet = recipe::load_recipe(path, {"output.energy=false"});
  EXPECT_FALSE(quiet.effects.energy_ledger);
  EXPECT_FALSE(recipe::load_recipe(path, {"effects.energy_ledger=true", "output.energy=false"}).output_energy);
  EXPECT_FALSE(recipe::load_recipe(impact_recipe("effects_quiet.toml", "[output]\nenergy = false\n"))
                   .effects.energy_ledger);
  // output.energy is an impact's (and a cross-check's) key, not a bed's.
  const std::string bed = test::error_of(kSourceDir + "/recipes/small_bed.toml", {"output.energy=false"});
  EXPECT_TRUE(contains(bed, "output.energy: not part of a 'bed' recipe (only of 'impact', 'crosscheck', 'box2d_crosscheck')")) << bed;
}

// output.energy = false: no ledger, no energy.csv, no chart, no shares, and
// the same impact to the last bit (the ledger only books what the forces do),
// so the depth is the depth of the run with the ledger.
TEST(Effects, EnergyOffWritesNoEnergyOutputsAndTheSameDepth) {
  const ImpactRun off = short_impact("energy_off", "--set output.energy=false", 2.0);
  const ImpactRun on = short_impact("energy_on", "", 2.0);
  EXPECT_TRUE(contains(off.log, "energy off (output.energy = false)")) << off.log;
  for (const char* f : {"energy.csv", "energy_partition.png", "energy_partition.gp"})
    EXPECT_FALSE(fs::exists(off / f)) << f;
  EXPECT_TRUE(fs::exists(on / "energy.csv"));
  const std::string summary = read_text(off / "summary.json");
  EXPECT_TRUE(contains(summary, "\"energy\": \"off\"")) << summary;
  EXPECT_TRUE(contains(summary, "\"kernel\": \"friction+normal_damping\"")) << summary;
  EXPECT_FALSE(contains(summary, "final_shares")) << summary;
  EXPECT_FALSE(contains(summary, "residual")) << summary;
  const std::string with_ledger = read_text(on / "summary.json");
  EXPECT_TRUE(contains(with_ledger, "\"kernel\": \"friction+normal_damping+ledger\"")) << with_ledger;
  EXPECT_GT(json_number(summary, "depth"), 0.5);
  EXPECT_EQ(json_number(summary, "depth"), json_number(with_ledger, "depth"));
  EXPECT_EQ(json_number(summary, "E0"), json_number(with_ledger, "E0"));
  EXPECT_EQ(read_text(off / "track.csv"), read_text(on / "track.csv"));
  // result.csv keeps its columns; the energy ones are empty.
  const files::CsvTable result = files::read_csv_table(off / "result.csv");
  for (const char* c : {"D_gg_t", "D_gg_n", "dU_g", "D_bg", "D_floor", "K_final", "residual"})
    EXPECT_EQ(result.text(0, c), "") << c;
  EXPECT_EQ(result.number(0, "depth"), json_number(summary, "depth"));
}

// A sweep whose runs write no energy still gathers results.csv and draws its
// chart: the depth figures read no energy column.
TEST(Effects, SweepWithoutEnergyDrawsItsChart) {
  const fs::path dir = scratch("effects_sweep");
  const auto r = run_crater("run tests/recipes/small_sweep.toml --set output.energy=false -j 1 --out " + dir.string(),
                            cache_env());
  ASSERT_EQ(r.code, 0) << r.output;
  const files::CsvTable t = files::read_csv_table(dir / "results.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.text(i, "D_gg_t"), "");
    EXPECT_GT(t.number(i, "depth"), 0.0);
  }
  for (const char* f : {"depth_scaling.png", "depth_scaling_fit.json"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
}

// run.dt = "auto" (the default) steps by run.dt_fraction of t_c of the
// lightest grain-grain contact: here a bed file whose lightest grain has
// diameter 0.8, against the collision time the world itself computes from
// its particles. The resolved recipe says "auto" and reads back to the same dt.
TEST(Effects, AutoTimeStepIsTheFractionOfTheContactTime) {
  sim::World bed{sim::WorldConfig{}};
  for (int k = 0; k < 10; ++k) bed.add(sim::Kind::Fixed, 0.5 + 10.0 * k, 0.0, 0.5);
  bed.add(sim::Kind::Grain, 30.0, 1.0, 0.5);
  bed.add(sim::Kind::Grain, 40.0, 1.0, 0.4);
  const std::string bed_path = (fs::temp_directory_path() / "effects_auto_dt.bed").string();
  sim::write_bed_file(bed_path, sim::BedFile{bed.state(), bed.config().box, "", ""});
  const std::string path = (fs::temp_directory_path() / "effects_auto_dt.toml").string();
  std::ofstream(path) << "kind = \"impact\"\nname = \"auto\"\n[impact]\nbed_file = \"" + bed_path + "\"\n";

  const auto contact_time = [&](const sim::Material& m) {
    sim::WorldConfig cfg;
    cfg.material = m;
    sim::World w(cfg);
    w.restore(bed.state());
    return w.collision_time();
  };
  const recipe::Recipe automatic = recipe::load_recipe(path);
  EXPECT_TRUE(automatic.dt_auto);
  EXPECT_NEAR(automatic.run.step.dt / (0.05 * contact_time(automatic.material)), 1.0, 1e-12);
  const recipe::Recipe stiff = recipe::load_recipe(path, {"run.dt_fraction=0.02", "material.kn=4e5"});
  EXPECT_NEAR(stiff.run.step.dt / (0.02 * contact_time(stiff.material)), 1.0, 1e-12);
  EXPECT_LT(stiff.run.step.dt, 0.5 * automatic.run.step.dt) << "a stiffer contact, a shorter t_c, a shorter step";

  const std::string resolved = recipe::resolved_toml(stiff);
  EXPECT_TRUE(contains(resolved, "\ndt = \"auto\"")) << resolved;
  EXPECT_TRUE(contains(resolved, "\ndt_fraction = 0.02")) << resolved;
  const std::string again = (fs::temp_directory_path() / "effects_auto_dt.resolved.toml").string();
  std::ofstream(again) << resolved;
  const recipe::Recipe reread = recipe::load_recipe(again);
  EXPECT_TRUE(reread.dt_auto);
  EXPECT_EQ(reread.run.step.dt, stiff.run.step.dt);
  EXPECT_EQ(reread.dt_fraction, 0.02);

  const recipe::Recipe given = recipe::load_recipe(path, {"run.dt=0.0001"});
  EXPECT_FALSE(given.dt_auto);
  EXPECT_EQ(given.run.step.dt, 1e-4);
  EXPECT_TRUE(contains(recipe::resolved_toml(given), "\ndt = 0.0001")) << recipe::resolved_toml(given);
}

// The summary records the step used, its fraction of t_c and how it was
// chosen, and the log line says it.
TEST(Effects, SummaryRecordsTheTimeStepAndItsFractionOfTc) {
  const ImpactRun automatic = short_impact("dt_auto", "", 0.2);
  EXPECT_TRUE(contains(automatic.log, "= t_c/20.0 (auto), kernel friction+normal_damping+ledger")) << automatic.log;
  const std::string summary = read_text(automatic / "summary.json");
  EXPECT_TRUE(contains(summary, "\"dt_mode\": \"auto\"")) << summary;
  EXPECT_NEAR(json_number(summary, "dt_over_tc"), 0.05, 1e-12);
  const recipe::Recipe r = recipe::load_recipe(kSourceDir + "/recipes/default.toml");
  EXPECT_EQ(json_number(summary, "dt"), r.run.step.dt);

  const ImpactRun given = short_impact("dt_given", "--set run.dt=0.0001", 0.2);
  EXPECT_TRUE(contains(given.log, "dt = 0.0001 = t_c/44.7 (explicit)")) << given.log;
  const std::string explicit_summary = read_text(given / "summary.json");
  EXPECT_TRUE(contains(explicit_summary, "\"dt_mode\": \"explicit\"")) << explicit_summary;
  EXPECT_EQ(json_number(explicit_summary, "dt"), 1e-4);
  EXPECT_NEAR(json_number(explicit_summary, "dt_over_tc"), 1e-4 / recipe::lightest_contact_time(r), 1e-12);
}
