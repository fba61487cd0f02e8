// The registry of recipe kinds and the one recipe lister, as the command line
// and the workbench's browser use them: every kind has an entry whose own
// section the schema gives it, the entry runs its own kind's runner, and the
// lister files each shipped recipe under the group a user looks for it in.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "tests/support/scratch_folder.hpp"
#include "workbench/recipe/recipe.hpp"
#include "workbench/recipe/schema.hpp"
#include "workbench/runs/kind.hpp"
#include "workbench/runs/recipe_list.hpp"

namespace fs = std::filesystem;
using namespace crater;

namespace {

const fs::path kSource = CRATER_SOURCE_DIR;

const runs::RecipeListing& listed(const std::vector<runs::RecipeListing>& list, const std::string& file) {
  const auto it = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.file == file; });
  if (it == list.end()) throw std::runtime_error(file + " is not listed");
  return *it;
}

}  // namespace

// Each kind has exactly one entry, in the schema's order of kinds, and its own
// section is a section of the schema that the kind reads (the Parameters panel
// opens it first; a kind pointing at another kind's section would open an
// empty header).
TEST(Kinds, EveryKindHasOneEntryWhoseOwnSectionItReads) {
  const auto& kinds = recipe::recipe_kinds();
  ASSERT_EQ(runs::registered_kinds().size(), kinds.size());
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    const runs::Kind& entry = runs::kind_of(kinds[k]);
    EXPECT_EQ(entry.kind, kinds[k]);
    EXPECT_EQ(runs::registered_kinds()[k], &entry) << to_string(kinds[k]);
    const auto& sections = recipe::sections();
    const auto s = std::find_if(sections.begin(), sections.end(),
                                [&](const recipe::SectionSpec& sec) { return sec.name == entry.own_section; });
    ASSERT_NE(s, sections.end()) << to_string(kinds[k]) << ": no section [" << entry.own_section << "]";
    EXPECT_TRUE(s->used_by(kinds[k])) << to_string(kinds[k]) << " does not read [" << entry.own_section << "]";
    // Its own: no other kind reads it; only the impact's own [impact] is
    // shared, by every kind that strikes a bed.
    if (kinds[k] == recipe::RecipeKind::Impact) continue;
    for (recipe::RecipeKind other : kinds) {
      if (other == kinds[k]) continue;
      EXPECT_FALSE(s->used_by(other)) << "[" << entry.own_section << "] is read by " << to_string(other) << " too";
    }
  }
}

// The entry runs the kind's own runner: the model kind's writes the curves of
// Eq. (10) and their charts into the folder, with the resolved recipe first.
TEST(Kinds, TheModelEntryRunsThePonceletRunner) {
  const fs::path dir = test::fresh_test_folder(fs::temp_directory_path(), "crater_kinds_");
  const recipe::Recipe r = recipe::load_recipe((kSource / "recipes" / "fig3_poncelet.toml").string());
  ASSERT_EQ(r.kind, recipe::RecipeKind::Poncelet);
  const runs::RunOutcome out = runs::kind_of(r.kind).run(r, dir, dir / "cache");
  EXPECT_FALSE(out.interrupted);
  EXPECT_TRUE(fs::exists(dir / "recipe.resolved.toml"));
  EXPECT_GT(fs::file_size(dir / "poncelet_curves.csv"), 1000u);
  EXPECT_TRUE(fs::exists(dir / "poncelet_3d.png"));
  EXPECT_FALSE(fs::exists(dir / "cache"));  // a model strikes no bed
  EXPECT_EQ(runs::kind_of(r.kind).live, runs::LivePlay::ModelCurves);  // the workbench draws the curves at once
  test::drop_test_folder(dir);
}

// One lister for `crater list` and the browser: the shipped recipes land in
// the groups a user looks for them in, a sweep says how many runs it makes,
// and a broken recipe is listed with its first problem, not dropped.
TEST(Kinds, TheListerGroupsTheShippedRecipes) {
  std::string error;
  const auto list = runs::list_recipes(kSource / "recipes", &error);
  ASSERT_TRUE(list) << error;
  EXPECT_TRUE(std::is_sorted(list->begin(), list->end(), [](const auto& a, const auto& b) { return a.file < b.file; }));
  EXPECT_EQ(listed(*list, "bed_preparation.toml").group, "beds");
  EXPECT_EQ(listed(*list, "fig2_energy_partition.toml").group, "impacts");
  EXPECT_EQ(listed(*list, "fig3_poncelet.toml").group, "models");
  EXPECT_EQ(listed(*list, "lammps_crosscheck.toml").group, "cross-checks");
  EXPECT_EQ(listed(*list, "box2d_settling_crosscheck.toml").group, "cross-checks");
  const runs::RecipeListing& fig4 = listed(*list, "fig4_depth_scaling.toml");
  EXPECT_EQ(fig4.group, "sweeps");
  const recipe::Recipe r = recipe::load_recipe(fig4.path);
  EXPECT_EQ(fig4.kind_label, "impact sweep of " + std::to_string(r.sweep.points.size() / 3) + " x 3");
  for (const auto& e : *list) {
    EXPECT_TRUE(e.problem.empty()) << e.file << ": " << e.problem;
    EXPECT_NE(std::find(runs::browser_groups().begin(), runs::browser_groups().end(), e.group),
              runs::browser_groups().end())
        << e.file;
  }

  const auto bad = runs::list_recipes(kSource / "tests" / "recipes", &error);
  ASSERT_TRUE(bad);
  const runs::RecipeListing& unknown = listed(*bad, "unknown_key.toml");
  EXPECT_EQ(unknown.group, "broken");
  EXPECT_NE(unknown.problem.find("unknown_key.toml"), std::string::npos) << unknown.problem;

  EXPECT_FALSE(runs::list_recipes(kSource / "no_such_folder", &error));
  EXPECT_FALSE(error.empty());
}
