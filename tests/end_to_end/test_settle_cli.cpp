// The settled bed as a user meets it: crater check says whether the strike's
// bed is settled and whether it creeps, crater run settles it once per law
// and reuses it, warns when the bed alone moves by more than the limit, and
// the ball-free control writes its table.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/cli_helpers.hpp"

namespace fs = std::filesystem;
using crater::test::contains;
using crater::test::run_crater;
using crater::test::scratch;

namespace {

std::string read_all(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

// The small impact (μ = 0.3) on a 300-grain variant of its bed (made at μ = 0.5), briefly.
const std::string kStrike =
    "recipes/small_impact.toml --set 'impact.bed_set=bed.n_grains=300; bed.width=15; preparation.taps=1' "
    "--set run.max_time=0.2";

}  // namespace

TEST(SettleCli, CheckAndRunSayWhetherTheStrikesBedIsSettledAndWhetherItCreeps) {
  const std::string env = "CRATER_CACHE=" + scratch("settle_cache").string();
  const auto before = run_crater("check " + kStrike, env);
  ASSERT_EQ(before.code, 0) << before.output;
  EXPECT_TRUE(contains(before.output, "will be settled under the strike's law when the run starts")) << before.output;

  const fs::path out1 = scratch("settle_run1");
  const auto first = run_crater("run " + kStrike + " --out " + out1.string(), env);
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_TRUE(contains(first.output, "settling under the strike's law (mu = 0.3")) << first.output;
  const std::string summary = read_all(out1 / "summary.json");
  EXPECT_TRUE(contains(summary, "\"settled\": true")) << summary;
  for (const char* key : {"\"settling\"", "\"time\"", "\"max_displacement\"", "\"probe_delta_potential\"",
                          "\"bed_creep\""})
    EXPECT_TRUE(contains(summary, key)) << key << " missing from " << summary;

  // The same law: the settled bed comes from the cache, and check reads its verdict.
  const auto second = run_crater("run " + kStrike + " --out " + scratch("settle_run2").string(), env);
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_TRUE(contains(second.output, "reusing the bed settled under the strike's law")) << second.output;
  EXPECT_FALSE(contains(second.output, "settling under")) << second.output;
  const auto after = run_crater("check " + kStrike, env);
  EXPECT_TRUE(contains(after.output, "bed: settled under the strike's law in")) << after.output;
  EXPECT_FALSE(contains(after.output, "CREEPS")) << after.output;

  // A limit no bed can meet: check and run both warn, with the numbers.
  const std::string strict = " --set settle.creep_limit=1e-12";
  const auto warned = run_crater("check " + kStrike + strict, env);
  EXPECT_TRUE(contains(warned.output, "warning: settled under the strike's law")) << warned.output;
  EXPECT_TRUE(contains(warned.output, "the bed CREEPS")) << warned.output;
  EXPECT_TRUE(contains(warned.output, "settle.creep_limit 1e-12")) << warned.output;
  const fs::path out3 = scratch("settle_run3");
  const auto run_warned = run_crater("run " + kStrike + strict + " --out " + out3.string(), env);
  ASSERT_EQ(run_warned.code, 0) << run_warned.output;
  EXPECT_TRUE(contains(run_warned.output, "bed: warning:")) << run_warned.output;
  EXPECT_TRUE(contains(read_all(out3 / "summary.json"), "\"creeps\": true"));

  // Another law is another settled bed.
  const auto other = run_crater("run " + kStrike + " --set material.mu=0.2 --out " + scratch("settle_run4").string(), env);
  ASSERT_EQ(other.code, 0) << other.output;
  EXPECT_TRUE(contains(other.output, "settling under the strike's law (mu = 0.2")) << other.output;
}

TEST(SettleCli, TheBallFreeControlWritesItsTableAndVerdict) {
  const std::string env = "CRATER_CACHE=" + scratch("control_cache").string();
  const fs::path out = scratch("control_run");
  const auto r = run_crater("run " + kStrike + " --set impact.control=true --set run.max_time=1 --out " + out.string(), env);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "control: over 1.0 the bed alone")) << r.output;
  const std::string csv = read_all(out / "control.csv");
  EXPECT_EQ(csv.rfind("# crater output schema 1 (docs/output_schema.md)\n"
                      "t,dU_g,K_g,dissipated,dE_elastic,residual,max_speed\n", 0), 0u) << csv.substr(0, 200);
  std::size_t rows = 0;
  for (char c : csv) rows += c == '\n';
  EXPECT_EQ(rows, 103u);  // the schema line, the header, t = 0 and every 0.01 to 1
  const std::string summary = read_all(out / "summary.json");
  EXPECT_TRUE(contains(summary, "\"control\"")) << summary;
  EXPECT_TRUE(contains(summary, "\"max_abs_delta_potential\"")) << summary;
  EXPECT_FALSE(fs::exists(out / "track.csv")) << "a control has no ball to track";
}
