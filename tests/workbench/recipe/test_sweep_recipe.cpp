// Sweeps in recipes: lists, ranges and explicit rows expand into the runs a
// physicist expects (rows x product, last list fastest), each run's recipe
// is the sweep file with the point's values, a bed key reaches the bed
// recipe, and every bad sweep is refused with file, line, key and what is valid.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "tests/support/recipe_errors.hpp"
#include "workbench/runs/sweep_runner.hpp"
#include "workbench/recipe/recipe.hpp"

using namespace crater;
using recipe::load_recipe;
using recipe::Recipe;
using recipe::RecipeError;
using test::Contains;
using test::error_of;

namespace {

const std::string kSmallBed = std::string(CRATER_SOURCE_DIR) + "/recipes/small_bed.toml";

// An impact recipe on the small bed with `sweep` appended.
std::string sweep_file(const std::string& name, const std::string& sweep) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / (name + ".toml")).string();
  std::ofstream(path) << "kind = \"impact\"\nname = \"" << name << "\"\n[impact]\nbed_recipe = \"" << kSmallBed
                      << "\"\ndiameter = 10.0\n" << sweep;
  return path;
}

std::vector<std::string> labels(const Recipe& r) {
  std::vector<std::string> out;
  for (const auto& p : r.sweep.points) out.push_back(p.label);
  return out;
}

}  // namespace

TEST(SweepRecipe, ProductVariesTheLastListFastest) {
  const Recipe r = load_recipe(sweep_file("product", "[sweep]\nimpact.v0 = [1.0, 2.0]\nmaterial.mu = [0.1, 0.3, 0.5]\n"));
  ASSERT_EQ(r.sweep.points.size(), 6u);
  EXPECT_EQ(r.sweep.keys, (std::vector<std::string>{"impact.v0", "material.mu"}));
  EXPECT_EQ(labels(r).front(), "v0=1.0_mu=0.1");
  EXPECT_EQ(r.sweep.points[1].label, "v0=1.0_mu=0.3");
  EXPECT_EQ(r.sweep.points[3].label, "v0=2.0_mu=0.1");
  EXPECT_EQ(r.sweep.chart, "none");
}

TEST(SweepRecipe, RowsCombineWithListsAndKeepTheirOrder) {
  const Recipe r = load_recipe(sweep_file("rows", R"(
[sweep]
chart = "depth_scaling"
impact.v0 = [0.0, 4.0]
[[sweep.rows]]
impact.diameter = 30.0
impact.density_ratio = 1.0
[[sweep.rows]]
impact.diameter = 10.0
impact.density_ratio = 7
)"));
  ASSERT_EQ(r.sweep.points.size(), 4u);
  EXPECT_EQ(r.sweep.chart, "depth_scaling");
  EXPECT_EQ(r.sweep.keys, (std::vector<std::string>{"impact.diameter", "impact.density_ratio", "impact.v0"}));
  EXPECT_EQ(labels(r), (std::vector<std::string>{"diameter=30.0_density_ratio=1.0_v0=0.0",
                                                 "diameter=30.0_density_ratio=1.0_v0=4.0",
                                                 "diameter=10.0_density_ratio=7.0_v0=0.0",
                                                 "diameter=10.0_density_ratio=7.0_v0=4.0"}));
  // A point's recipe is the file with the point's values on top.
  const Recipe p = runs::load_sweep_point(r, {}, 3);
  EXPECT_EQ(p.impact.diameter, 10.0);
  EXPECT_EQ(p.impact.density_ratio, 7.0);  // an integer literal is a fine float
  EXPECT_EQ(p.impact.v0, 4.0);
  EXPECT_EQ(p.kind, recipe::RecipeKind::Impact);
}

TEST(SweepRecipe, RangesAreLinearOrGeometricWithExactEnds) {
  const Recipe lin =
      load_recipe(sweep_file("lin", "[sweep]\nimpact.v0 = { from = 0.0, to = 3.0, count = 4 }\n"));
  ASSERT_EQ(lin.sweep.points.size(), 4u);
  EXPECT_EQ(runs::load_sweep_point(lin, {}, 2).impact.v0, 2.0);
  EXPECT_EQ(runs::load_sweep_point(lin, {}, 3).impact.v0, 3.0);
  const Recipe geo =
      load_recipe(sweep_file("geo", "[sweep]\nimpact.v0 = { from = 1.0, to = 16.0, count = 5, spacing = \"log\" }\n"));
  ASSERT_EQ(geo.sweep.points.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k)
    EXPECT_NEAR(runs::load_sweep_point(geo, {}, k).impact.v0, std::pow(2.0, static_cast<double>(k)), 1e-12);
  EXPECT_EQ(runs::load_sweep_point(geo, {}, 4).impact.v0, 16.0);  // exactly, not 15.999...
}

TEST(SweepRecipe, BedKeysReachTheBedRecipe) {
  const Recipe r = load_recipe(sweep_file("seeds", "[sweep]\nbed.seed = { from = 3, to = 5, count = 3 }\n"));
  ASSERT_EQ(r.sweep.points.size(), 3u);
  const Recipe p = runs::load_sweep_point(r, {}, 1);
  EXPECT_EQ(p.bed_set, "bed.seed=4");
  EXPECT_EQ(recipe::load_bed_recipe(p).bed.seed, 4u);
  EXPECT_EQ(recipe::load_bed_recipe(p).bed.n_grains, load_recipe(kSmallBed).bed.n_grains);
}

TEST(SweepRecipe, UserOverridesApplyToEveryPoint) {
  const Recipe r = load_recipe(sweep_file("sets", "[sweep]\nimpact.v0 = [1.0, 2.0]\n"));
  const Recipe p = runs::load_sweep_point(r, {"material.mu=0.2"}, 1);
  EXPECT_EQ(p.material.grain.mu, 0.2);
  EXPECT_EQ(p.impact.v0, 2.0);
}

TEST(SweepRecipe, BadSweepsNameLineKeyAndWhatIsValid) {
  const std::string path = sweep_file("bad", R"([sweep]
chart = "fig4"
impact.v0 = [0.0, -2.0, "fast"]
impact.diamter = [1.0]
material.mu = { from = 0.1, to = 0.5 }
impact.density_ratio = 3.0
impact.x_fraction = []
)");
  const std::string e = error_of(path);
  EXPECT_TRUE(Contains(e, path + ":7: sweep.chart = \"fig4\": must be one of \"none\", \"depth_scaling\""));
  EXPECT_TRUE(Contains(e, path + ":8: sweep.impact.v0 = -2.0: must be >= 0"));
  EXPECT_TRUE(Contains(e, path + ":8: sweep.impact.v0 = \"fast\": expected float, got string"));
  EXPECT_TRUE(Contains(e, path + ":9: sweep.impact.diamter: unknown key; did you mean 'impact.diameter'?"));
  EXPECT_TRUE(Contains(e, path + ":10: sweep.material.mu: 'count' must be an integer"));
  EXPECT_TRUE(Contains(e, path + ":11: sweep.impact.density_ratio: expected a list"));
  EXPECT_TRUE(Contains(e, path + ":12: sweep.impact.x_fraction: the list is empty"));
}

// Four ranges of 65,536 values: 2^64 runs, refused with their number (the
// count once wrapped to 0 and the sweep was accepted, with no run in it).
TEST(SweepRecipe, ASweepOfTwoToTheSixtyFourRunsIsRefused) {
  const std::string path = sweep_file("huge", R"([sweep]
impact.v0 = { from = 1.0, to = 2.0, count = 65536 }
impact.diameter = { from = 4.0, to = 8.0, count = 65536 }
impact.density_ratio = { from = 1.0, to = 3.0, count = 65536 }
material.mu = { from = 0.1, to = 0.5, count = 65536 }
)");
  EXPECT_TRUE(Contains(error_of(path), "[sweep]: 18446744073709551616 runs; at most 100000 per sweep"));
}

TEST(SweepRecipe, ConflictsAndDuplicatesAreRefused) {
  EXPECT_TRUE(Contains(error_of(sweep_file("twice", "[sweep]\nimpact.v0 = [1.0]\n[[sweep.rows]]\nimpact.v0 = 2.0\n")),
                       "sweep.impact.v0: also set by [[sweep.rows]]"));
  EXPECT_TRUE(Contains(error_of(sweep_file("dup", "[sweep]\nimpact.v0 = [1.0, 1.0]\n")), "listed twice"));
  EXPECT_TRUE(Contains(error_of(sweep_file("fixed", "[sweep]\nimpact.bed_recipe = [\"a.toml\"]\n")),
                       "cannot be swept"));
  EXPECT_TRUE(Contains(error_of(sweep_file("log0", "[sweep]\nimpact.v0 = { from = 0.0, to = 1.0, count = 3, "
                                                   "spacing = \"log\" }\n")),
                       "a log range needs from > 0"));
  EXPECT_TRUE(Contains(error_of(sweep_file("intrange", "[sweep]\nbed.seed = { from = 1, to = 2, count = 3 }\n")),
                       "1.5 is not an integer"));
  EXPECT_TRUE(Contains(error_of(sweep_file("empty", "[sweep]\nchart = \"none\"\n")), "no swept keys"));
}

TEST(SweepRecipe, OnlyImpactRecipesSweep) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "bed_sweep.toml").string();
  std::ofstream(path) << "kind = \"bed\"\nname = \"b\"\n[bed]\nn_grains = 100\n[sweep]\nbed.seed = [1, 2]\n";
  EXPECT_TRUE(Contains(error_of(path), path + ":5: [sweep]: only an impact recipe sweeps"));
}

TEST(SweepRecipe, PointOutOfRangeIsRefused) {
  const Recipe r = load_recipe(sweep_file("range", "[sweep]\nimpact.v0 = [1.0, 2.0]\n"));
  EXPECT_THROW(runs::load_sweep_point(r, {}, 2), RecipeError);
}

TEST(SweepRecipe, ShardTextIsChecked) {
  EXPECT_EQ(runs::parse_shard("2/8"), std::make_pair(2, 8));
  EXPECT_EQ(runs::parse_shard("1/1"), std::make_pair(1, 1));
  for (const char* bad : {"0/2", "3/2", "2", "a/b", "1/2x", "-1/2"})
    EXPECT_THROW(runs::parse_shard(bad), std::invalid_argument) << bad;
}

TEST(SweepRecipe, ShippedSweepsExpand) {
  const Recipe fig4 = load_recipe(std::string(CRATER_SOURCE_DIR) + "/recipes/fig4_depth_scaling.toml");
  EXPECT_EQ(fig4.sweep.points.size(), 126u);  // the paper's seven balls x six speeds, three landing spots each
  EXPECT_EQ(fig4.sweep.ensemble, 3);
  EXPECT_EQ(fig4.sweep.chart, "depth_scaling");
  const Recipe pen = load_recipe(std::string(CRATER_SOURCE_DIR) + "/recipes/penetration_dynamics.toml");
  EXPECT_EQ(pen.sweep.points.size(), 21u);
  EXPECT_EQ(pen.sweep.chart, "deceleration");
  // ξ against material: 6 materials x 2 balls as rows, 3 speeds, 3 landing spots.
  const Recipe xi = load_recipe(std::string(CRATER_SOURCE_DIR) + "/recipes/xi_material.toml");
  EXPECT_EQ(xi.sweep.points.size(), 108u);
  EXPECT_EQ(xi.sweep.chart, "xi_material");
  for (std::size_t i = 0; i < xi.sweep.points.size(); i += 3) {
    const Recipe p = runs::load_sweep_point(xi, {}, i);
    EXPECT_EQ(p.ball_mu, p.material.grain.mu) << "the ball's friction follows the grains': " << i;
    // γ_n was computed from e for the lightest grain pair: it gives e back (to the 3 decimals it was written with).
    const double e = sim::restitution_coefficient(p.material.grain, 0.5 * recipe::lightest_grain_mass(p));
    if (p.material.grain.gamma_n != 50.0) {
      EXPECT_TRUE(std::fabs(e - 0.5) < 1e-4 || std::fabs(e - 0.7) < 1e-4 || std::fabs(e - 0.88) < 1e-4) << e;
    }
  }
  for (const char* name : {"zero_velocity_depth", "accuracy_vs_cost", "accuracy_vs_cost_small"})
    EXPECT_EQ(load_recipe(std::string(CRATER_SOURCE_DIR) + "/recipes/" + name + ".toml").sweep.ensemble, 3) << name;
}

// sweep.ensemble = 3: each combination runs three times, next to each other,
// landing at x_fraction = 1/6, 1/2, 5/6 (exactly (k + 0.5)/3), labelled by
// the landing spot; every other key as the combination's.
TEST(SweepRecipe, EnsembleRunsEachPointAtEvenlySpreadLandingSpots) {
  const Recipe r = load_recipe(sweep_file("ensemble", "[sweep]\nensemble = 3\nimpact.v0 = [1.0, 2.0]\n"));
  EXPECT_EQ(r.sweep.ensemble, 3);
  ASSERT_EQ(r.sweep.points.size(), 6u);
  EXPECT_EQ(r.sweep.keys, (std::vector<std::string>{"impact.v0"})) << "x_fraction is no swept key";
  EXPECT_EQ(labels(r), (std::vector<std::string>{"v0=1.0_x_fraction=0.1667", "v0=1.0_x_fraction=0.5",
                                                 "v0=1.0_x_fraction=0.8333", "v0=2.0_x_fraction=0.1667",
                                                 "v0=2.0_x_fraction=0.5", "v0=2.0_x_fraction=0.8333"}));
  for (std::size_t i = 0; i < 6; ++i) {
    const Recipe p = runs::load_sweep_point(r, {}, i);
    const int k = static_cast<int>(i % 3);
    EXPECT_EQ(p.impact.x_fraction, (k + 0.5) / 3.0) << i;
    EXPECT_EQ(p.impact.v0, i < 3 ? 1.0 : 2.0) << i;
    EXPECT_EQ(r.sweep.points[i].ensemble_point, i / 3) << i;
    EXPECT_EQ(r.sweep.points[i].member, k) << i;
  }
  // N = 1 is the default: one run per point, labelled as ever.
  const Recipe one = load_recipe(sweep_file("ensemble1", "[sweep]\nensemble = 1\nimpact.v0 = [1.0, 2.0]\n"));
  EXPECT_EQ(labels(one), (std::vector<std::string>{"v0=1.0", "v0=2.0"}));
  EXPECT_EQ(runs::load_sweep_point(one, {}, 1).impact.x_fraction, load_recipe(kSmallBed).impact.x_fraction);
}

// An ensemble over rows: the landing spots are spread for every row, the
// spots of N = 4 are 1/8, 3/8, 5/8, 7/8.
TEST(SweepRecipe, EnsembleSpreadsEveryRow) {
  const Recipe r = load_recipe(sweep_file("ensemble_rows", R"([sweep]
ensemble = 4
[[sweep.rows]]
impact.diameter = 20.0
[[sweep.rows]]
impact.diameter = 30.0
)"));
  ASSERT_EQ(r.sweep.points.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    const Recipe p = runs::load_sweep_point(r, {}, i);
    EXPECT_DOUBLE_EQ(p.impact.x_fraction, (2.0 * static_cast<double>(i % 4) + 1.0) / 8.0) << i;
    EXPECT_EQ(p.impact.diameter, i < 4 ? 20.0 : 30.0) << i;
  }
}

TEST(SweepRecipe, EnsembleAndASweptLandingSpotAreRefused) {
  const std::string listed = sweep_file("ensemble_x", "[sweep]\nensemble = 3\nimpact.x_fraction = [0.2, 0.4]\n");
  EXPECT_TRUE(Contains(error_of(listed), listed + ":7: sweep.ensemble = 3: the sweep also sweeps impact.x_fraction "
                                                  "(line 8), which an ensemble spreads itself"));
  const std::string rows =
      sweep_file("ensemble_xrow", "[sweep]\nensemble = 2\n[[sweep.rows]]\nimpact.x_fraction = 0.3\n");
  EXPECT_TRUE(Contains(error_of(rows), rows + ":7: sweep.ensemble = 2: the sweep also sweeps impact.x_fraction "
                                              "(line 9)"));
  // With N = 1 a sweep over the landing spot is an ordinary sweep.
  EXPECT_EQ(load_recipe(sweep_file("x_one", "[sweep]\nensemble = 1\nimpact.x_fraction = [0.2, 0.4]\n"))
                .sweep.points.size(),
            2u);
  for (const char* bad : {"0", "-2", "2.5", "\"3\"", "1001"}) {
    const std::string path = sweep_file("ensemble_bad", std::string("[sweep]\nensemble = ") + bad + "\nimpact.v0 = [1.0]\n");
    EXPECT_TRUE(Contains(error_of(path), path + ":7: sweep.ensemble = " + bad + ": must be an integer in [1, 1000]"))
        << bad;
  }
}

// recipes/README.md documents the keys of [sweep] itself with the table
// sweep_key_reference_markdown() makes (`crater keys` prints it too).
TEST(SweepRecipe, ReadmeSweepKeyTableIsCurrent) {
  std::ifstream in(std::string(CRATER_SOURCE_DIR) + "/recipes/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string begin = "<!-- sweep-keys:begin -->\n", end = "<!-- sweep-keys:end -->";
  const auto b = readme.find(begin), e = readme.find(end);
  ASSERT_NE(b, std::string::npos) << "recipes/README.md has no " << begin;
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(readme.substr(b + begin.size(), e - b - begin.size()), recipe::sweep_key_reference_markdown())
      << "paste recipe::sweep_key_reference_markdown() (crater keys prints it last) between the markers";
}

// impact.angle sweeps as any numeric key does, each value checked against
// the key's range as in the file.
TEST(SweepRecipe, ImpactAngleSweeps) {
  const Recipe r = load_recipe(sweep_file("angles", "[sweep]\nimpact.angle = [-45.0, 0.0, 45.0]\n"));
  EXPECT_EQ(r.sweep.keys, (std::vector<std::string>{"impact.angle"}));
  EXPECT_EQ(labels(r), (std::vector<std::string>{"angle=-45.0", "angle=0.0", "angle=45.0"}));
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(runs::load_sweep_point(r, {}, i).impact.angle, -45.0 + 45.0 * static_cast<double>(i)) << i;
  const std::string steep = error_of(sweep_file("angles_steep", "[sweep]\nimpact.angle = [0.0, 85.0]\n"));
  EXPECT_TRUE(Contains(steep, "must be in [-80, 80]")) << steep;
}
