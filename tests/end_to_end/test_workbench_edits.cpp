// Every recipe key is editable in the workbench, and what an edit restarts
// follows from the cache keys (workbench/gui/edit_policy.hpp): a law key
// settles the cached bed afresh and then strikes as `crater run --set` does,
// a bed key prepares a new bed, a live key leaves the run going, a cancelled
// confirmation leaves everything as it was, a refused value fails the script.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "tests/end_to_end/workbench_scripts.hpp"
#include "tests/support/cli_helpers.hpp"
#include "workbench/files/json_reader.hpp"
#include "workbench/gui/edit_policy.hpp"
#include "workbench/recipe/recipe.hpp"
#include "workbench/recipe/schema.hpp"

namespace fs = std::filesystem;
using crater::gui::Stage;
using crater::test::contains;
using crater::test::run_crater;
using crater::test::scratch;
using crater::test::workbench::kTinyBed;
using crater::test::workbench::slurp;

namespace {

// A folder with an impact recipe on the tiny bed, its cache and a script runner.
struct Bench {
  fs::path dir, recipe, cache;
  explicit Bench(const std::string& name) : dir(scratch(name)), recipe(dir / "impact.toml"), cache(dir / "cache") {
    fs::create_directories(dir);
    std::ofstream(recipe) << "kind = \"impact\"\nname = \"edit_impact\"\n[impact]\nbed_recipe = \""
                          << (fs::path(CRATER_SOURCE_DIR) / "recipes" / "small_bed.toml").string()
                          << "\"\nbed_set = \"" << kTinyBed
                          << "\"\ndiameter = 10.0\ndensity_ratio = 2.0\nv0 = 5.0\n[run]\nmax_time = 0.3\n";
  }
  std::string env() const { return "CRATER_CACHE=" + cache.string(); }
  // The workbench headless on `actions` after opening the recipe.
  crater::test::CommandResult script(const std::string& name, const std::string& actions) const {
    const fs::path p = dir / name / "actions.txt";
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "open " << recipe.string() << "\n" << actions;
    return run_crater("workbench --headless --script " + p.string(), env());
  }
  fs::path out(const std::string& file) const { return dir / file; }
  crater::files::JsonValue readout(const std::string& file) const {
    return crater::files::parse_json(slurp(out(file)), file);
  }
  // The cache's beds as prepared (bed recipes' entries) and as settled for a strike.
  std::vector<fs::path> beds(bool settled) const {
    std::vector<fs::path> found;
    if (!fs::exists(cache / "beds")) return found;
    for (const auto& e : fs::directory_iterator(cache / "beds"))
      if (e.path().extension() == ".bed" && contains(e.path().filename().string(), ".settled-") == settled)
        found.push_back(e.path());
    return found;
  }
};

double printed_depth(const std::string& output) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex("depth d = ([-0-9.e+]+)"))) return -1e300;
  return std::stod(m[1]);
}

crater::gui::EditEffect probe(const crater::recipe::Recipe& r, const std::string& key, bool released,
                              const fs::path& cache) {
  return crater::gui::probed_effect(r, *crater::recipe::find_key(key), released, cache);
}

}  // namespace

// The rule of each key, from comparing the cache keys before and after a
// made-up edit: the table docs/workbench.md gives, printed whole here.
TEST(WorkbenchEdits, EachKeysRuleFollowsTheCacheKeys) {
  const Bench b("edits_rules");
  const crater::recipe::Recipe impact = crater::recipe::load_recipe(b.recipe.string());
  const std::map<std::string, Stage> want = {
      {"frames.fps", Stage::Live},           {"output.vtk_every", Stage::Live},
      {"threads", Stage::Live},              {"name", Stage::Live},
      {"impact.diameter", Stage::Ball},      {"impact.v0", Stage::Ball},
      {"impact.angle", Stage::Ball},
      {"impact.ball_mu", Stage::Release},    {"run.dt_fraction", Stage::Release},
      {"run.max_time", Stage::Release},      {"effects.energy_ledger", Stage::Release},
      {"health.max_overlap", Stage::Release}, {"settle.creep_limit", Stage::Release},
      {"material.mu", Stage::Settling},      {"material.kn", Stage::Settling},
      {"effects.gravity", Stage::Settling},  {"settle.drag", Stage::Settling},
      {"settle.enabled", Stage::Settling},   {"impact.bed_set", Stage::Bed},
      {"impact.bed_recipe", Stage::Bed}};
  for (const auto& [key, stage] : want)
    EXPECT_EQ(static_cast<int>(probe(impact, key, false, b.cache).shapes), static_cast<int>(stage)) << key;
  // After the release the ball's keys restart the impact from it.
  EXPECT_EQ(static_cast<int>(probe(impact, "impact.diameter", true, b.cache).shapes), static_cast<int>(Stage::Release));

  const crater::recipe::Recipe bed = crater::recipe::bed_of(impact);
  for (const char* key : {"bed.n_grains", "bed.seed", "material.mu", "preparation.pour_time", "effects.friction"})
    EXPECT_EQ(static_cast<int>(probe(bed, key, false, b.cache).shapes), static_cast<int>(Stage::Bed)) << key;
  // Keys the bed's cache key leaves out do not shape its preparation.
  for (const char* key : {"effects.energy_ledger", "health.every", "output.timeline_every"})
    EXPECT_EQ(static_cast<int>(probe(bed, key, false, b.cache).shapes), static_cast<int>(Stage::Live)) << key;

  for (const auto* r : {&impact, &bed})
    for (const crater::recipe::KeySpec& k : crater::recipe::schema())
      if (k.used_by(r->kind) && k.get)
        std::printf("%-6s %-30s %s\n", to_string(r->kind).c_str(), k.path.c_str(),
                    crater::gui::stage_tag(probe(*r, k.path, false, b.cache).shapes));

  // An edit the loader applied: the settled bed's key changes, the bed's does not.
  const crater::recipe::Recipe mu = crater::recipe::load_recipe(b.recipe.string(), {"material.mu=0.4"});
  const crater::gui::EditEffect e = crater::gui::edit_effect(impact, mu, "material.mu", false, b.cache);
  EXPECT_EQ(static_cast<int>(e.shapes), static_cast<int>(Stage::Settling));
  // Nothing is cached here: the bed itself must be prepared first, and the sentence says so.
  EXPECT_EQ(static_cast<int>(e.restart_from), static_cast<int>(Stage::Bed));
  EXPECT_TRUE(contains(e.what_happens, "300 grains")) << e.what_happens;
  EXPECT_TRUE(e.needs_confirmation());
  EXPECT_EQ(crater::gui::confirmation_text("material.mu", "0.4", e, 3412).substr(0, 30), "Apply material.mu = 0.4? This ");
  EXPECT_TRUE(contains(crater::gui::confirmation_text("material.mu", "0.4", e, 3412), "the 3,412 steps run so far"));
}

// material.mu on an impact whose bed is cached: the bed is not prepared
// again (its cache file untouched), it is settled afresh under the new law
// (a second settled entry), and the strike is `crater run --set`'s.
TEST(WorkbenchEdits, ALawEditSettlesTheCachedBedAfreshAndStrikesAsCraterRunDoes) {
  const Bench b("edits_law");
  ASSERT_EQ(run_crater("run " + b.recipe.string() + " --out " + b.out("first").string(), b.env()).code, 0);
  ASSERT_EQ(b.beds(false).size(), 1u);
  ASSERT_EQ(b.beds(true).size(), 1u);
  const fs::path bed = b.beds(false)[0];
  struct stat before {};
  ASSERT_EQ(::stat(bed.c_str(), &before), 0);

  const auto ui = b.script("ui", "run 300\nask material.mu 0.4\ndump-readout " + b.out("asked.json").string() +
                                     "\nconfirm\nfinish\ndump-readout " + b.out("end.json").string() + "\n");
  ASSERT_EQ(ui.code, 0) << ui.output;
  const std::string question = b.readout("asked.json").string_or("pending_edit", "");
  EXPECT_TRUE(contains(question, "Apply material.mu = 0.4? This restarts from the settling: the bed (from the cache)"))
      << question;
  EXPECT_TRUE(contains(question, "steps run so far are discarded")) << question;
  EXPECT_TRUE(contains(ui.output, "settling under the strike's law (mu = 0.4")) << ui.output;
  struct stat after {};
  ASSERT_EQ(::stat(bed.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);
  EXPECT_EQ(after.st_mtim.tv_sec, before.st_mtim.tv_sec);
  EXPECT_EQ(after.st_mtim.tv_nsec, before.st_mtim.tv_nsec);
  EXPECT_EQ(b.beds(false).size(), 1u);
  EXPECT_EQ(b.beds(true).size(), 2u);

  const auto run = run_crater("run " + b.recipe.string() + " --set material.mu=0.4 --out " + b.out("run").string(),
                              b.env());
  ASSERT_EQ(run.code, 0) << run.output;
  const double want = crater::files::parse_json(slurp(b.out("run") / "summary.json"), "summary").number_or("depth", 1e300);
  EXPECT_EQ(printed_depth(ui.output), want) << ui.output;
}

// impact.bed_set names another bed: it is prepared (a new cache entry).
TEST(WorkbenchEdits, ABedKeyEditPreparesANewBed) {
  const Bench b("edits_bed");
  ASSERT_EQ(b.script("warm", "run 1\n").code, 0);  // the bed and its settling cached
  ASSERT_EQ(b.beds(false).size(), 1u);
  const auto ui = b.script("ui", "ask impact.bed_set " + kTinyBed + "; bed.seed=7\ndump-readout " +
                                     b.out("asked.json").string() + "\nconfirm\nrun 1\n");
  ASSERT_EQ(ui.code, 0) << ui.output;
  const std::string question = b.readout("asked.json").string_or("pending_edit", "");
  EXPECT_TRUE(contains(question, "restarts from the bed preparation: the bed is prepared afresh (300 grains"))
      << question;
  EXPECT_EQ(b.beds(false).size(), 2u);
  EXPECT_EQ(b.beds(true).size(), 2u);
}

// A capture key is applied at once, without a question: the steps keep counting.
TEST(WorkbenchEdits, ALiveKeyLeavesTheRunGoing) {
  const Bench b("edits_live");
  const auto ui = b.script("ui", "run 200\ndump-readout " + b.out("a.json").string() + "\nask frames.fps 12\n" +
                                     "dump-readout " + b.out("b.json").string() + "\nrun 100\ndump-readout " +
                                     b.out("c.json").string() + "\n");
  ASSERT_EQ(ui.code, 0) << ui.output;
  const auto a = b.readout("a.json"), z = b.readout("b.json"), c = b.readout("c.json");
  EXPECT_EQ(z.string_or("pending_edit", "?"), "");
  EXPECT_TRUE(contains(slurp(b.out("b.json")), "\"edits\": [\"frames.fps=12\"]"));
  EXPECT_EQ(z.number_or("steps", -1), a.number_or("steps", -2));
  EXPECT_EQ(z.number_or("impact_samples", -1), a.number_or("impact_samples", -2));
  EXPECT_TRUE(z.find("released")->boolean);
  EXPECT_GT(c.number_or("steps", -1), z.number_or("steps", -1));
  EXPECT_GT(c.number_or("impact_samples", -1), z.number_or("impact_samples", -1));
}

// Cancel: the recipe (as saved), its edits and the run's steps as they were.
TEST(WorkbenchEdits, CancelLeavesTheRecipeItsEditsAndTheRunAsTheyWere) {
  const Bench b("edits_cancel");
  const auto ui = b.script(
      "ui", "set impact.v0 4\nrun 200\nsave " + b.out("before.toml").string() + "\ndump-readout " +
                b.out("a.json").string() + "\nask material.mu 0.4\ndump-readout " + b.out("asked.json").string() +
                "\ncancel\nsave " + b.out("after.toml").string() + "\ndump-readout " + b.out("b.json").string() +
                "\nrun 50\ndump-readout " + b.out("c.json").string() + "\n");
  ASSERT_EQ(ui.code, 0) << ui.output;
  EXPECT_NE(b.readout("asked.json").string_or("pending_edit", ""), "");
  EXPECT_EQ(slurp(b.out("after.toml")), slurp(b.out("before.toml")));
  const auto a = b.readout("a.json"), z = b.readout("b.json"), c = b.readout("c.json");
  EXPECT_EQ(z.string_or("pending_edit", "?"), "");
  EXPECT_TRUE(contains(slurp(b.out("b.json")), "\"edits\": [\"impact.v0=4\"]"));
  EXPECT_EQ(z.number_or("steps", -1), a.number_or("steps", -2));
  EXPECT_TRUE(z.find("released")->boolean);
  EXPECT_GT(c.number_or("steps", -1), z.number_or("steps", -1));  // the same run goes on
  // Nothing asked: confirm and cancel stop the script.
  const auto lone = b.script("lone", "cancel\n");
  EXPECT_NE(lone.code, 0);
  EXPECT_TRUE(contains(lone.output, "actions.txt:2: no edit is waiting for its confirmation")) << lone.output;
}

// A value the loader refuses fails the script at the next line, with
// `crater check`'s message, unless expect-refused answers it.
TEST(WorkbenchEdits, ARefusedValueFailsTheScriptNamingTheLine) {
  const Bench b("edits_refused");
  const auto check = run_crater("check " + b.recipe.string() + " --set material.mu=-1", b.env());
  ASSERT_EQ(check.code, 2);
  std::string message = check.output;
  while (!message.empty() && message.back() == '\n') message.pop_back();
  for (const char* action : {"set", "ask"}) {
    const auto r = b.script(action, std::string(action) + " material.mu -1\nrun 10\n");
    EXPECT_NE(r.code, 0) << action;
    EXPECT_TRUE(contains(r.output, "actions.txt:3: the set before this line was refused: " + message))
        << action << ": " << r.output;
    EXPECT_EQ(b.script(std::string(action) + "_answered",
                       std::string(action) + " material.mu -1\nexpect-refused " + message + "\nrun 10\n").code, 0)
        << action;
  }
}
