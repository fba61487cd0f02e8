// Ensembles (workbench/figures/ensemble.hpp): the per-point table's mean and
// standard error against numbers worked out by hand, the bootstrap interval
// of a slope against the analytic least-squares interval on data with known
// noise, and the charts drawing ensemble means with error bars. Tolerances
// are stated where they are used.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tests/scratch_folder.hpp"
#include "workbench/figures/depth_scaling.hpp"
#include "workbench/figures/ensemble.hpp"
#include "workbench/figures/line_fit.hpp"
#include "workbench/figures/penetration.hpp"
#include "workbench/figures/zero_velocity.hpp"
#include "workbench/files/csv_table.hpp"

namespace fs = std::filesystem;
using namespace crater::figures;
using crater::files::CsvTable;
using crater::files::read_csv_table;

namespace {

class Ensemble : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = crater::test::fresh_test_folder(fs::temp_directory_path(), "crater_ensemble_"); }
  // CRATER_KEEP_TEST_OUTPUT=1 keeps the folder, to look at the charts.
  void TearDown() override { crater::test::drop_test_folder(dir_); }
  fs::path dir_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The two-sided 97.5 % quantile of Student's t with `dof` degrees of
// freedom, from the Cornish-Fisher expansion about the normal's 1.959964
// (good to 1e-4 for dof >= 10).
double t975(double dof) {
  const double z = 1.959963985;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * dof) + (5 * z5 + 16 * z3 + 3 * z) / (96 * dof * dof) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * dof * dof * dof);
}

// y = 1 + 0.5 x + N(0, σ) at `points` abscissae 0, 1, ..., each sampled
// `runs` times (fixed seed), as the bootstrap sees them.
RunGroups noisy_line(int points, int runs, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  RunGroups g(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i)
    for (int k = 0; k < runs; ++k) g[static_cast<std::size_t>(i)].push_back({double(i), 1.0 + 0.5 * i + noise(rng)});
  return g;
}

// The textbook 95 % half-width of the least-squares slope over every run.
double analytic_half_width(const RunGroups& g) {
  std::vector<double> x, y;
  for (const auto& p : g)
    for (const RunXY& r : p) x.push_back(r.x), y.push_back(r.y);
  const LineFit f = fit_line(x, y);
  return t975(static_cast<double>(x.size()) - 2.0) * f.slope_stderr;
}

}  // namespace

// Two points of three runs and one of one, by hand: depths 1, 2, 4 have mean
// 7/3, sd √(((4/3)² + (1/3)² + (5/3)²)/2) = √(7/3) = 1.527525, se
// sd/√3 = 0.881917; depths 3, 3, 6: mean 4, sd √3 = 1.732051, se 1. A
// stopping time of NaN (the run never stopped) is left out of its mean, and a
// single run has a mean but no spread (empty cells).
TEST_F(Ensemble, TableHoldsEachPointsMeanAndStandardErrorWorkedOutByHand) {
  std::ofstream(dir_ / "results.csv")
      << "index,run,impact.v0,ensemble_point,ensemble_member,diameter,density_ratio,v0,depth,H,at_rest,stopping_time,"
         "x_fraction\n"
         "0,v0=1_a,1.0,0,0,10,2,1.0,1,1.5,1,5.0,0.1667\n"
         "1,v0=1_b,1.0,0,1,10,2,1.0,2,2.5,1,6.0,0.5\n"
         "2,v0=1_c,1.0,0,2,10,2,1.0,4,4.5,0,nan,0.8333\n"
         "3,v0=2_a,2.0,1,0,10,2,2.0,3,5,1,4.0,0.1667\n"
         "4,v0=2_b,2.0,1,1,10,2,2.0,3,5,1,4.0,0.5\n"
         "5,v0=2_c,2.0,1,2,10,2,2.0,6,8,1,4.0,0.8333\n"
         "6,v0=3_a,3.0,2,0,10,2,3.0,5,9.5,1,3.0,0.5\n";
  const CsvTable results = read_csv_table(dir_ / "results.csv");
  std::ofstream(dir_ / "ensemble.csv") << ensemble_csv(results);
  const CsvTable e = read_csv_table(dir_ / "ensemble.csv");
  ASSERT_EQ(e.rows.size(), 3u) << "one row per point";
  EXPECT_EQ(e.header[0], "point");
  EXPECT_EQ(e.header[1], "impact.v0") << "the swept key, and no x_fraction";
  EXPECT_FALSE(e.has_column("x_fraction_mean"));
  EXPECT_EQ(e.number(0, "n"), 3.0);
  EXPECT_EQ(e.number(0, "n_at_rest"), 2.0);
  EXPECT_NEAR(e.number(0, "depth_mean"), 7.0 / 3.0, 1e-12);
  EXPECT_NEAR(e.number(0, "depth_sd"), 1.527525, 1e-6);
  EXPECT_NEAR(e.number(0, "depth_se"), 0.881917, 1e-6);
  EXPECT_NEAR(e.number(0, "stopping_time_mean"), 5.5, 1e-12) << "the run that never stopped is left out";
  EXPECT_NEAR(e.number(0, "stopping_time_se"), 0.5, 1e-12);  // sd √0.5 over √2
  EXPECT_NEAR(e.number(0, "at_rest_mean"), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(e.number(1, "depth_mean"), 4.0, 1e-12);
  EXPECT_NEAR(e.number(1, "depth_se"), 1.0, 1e-12);
  EXPECT_NEAR(e.number(1, "H_se"), 1.0, 1e-12);
  EXPECT_EQ(e.number(2, "n"), 1.0);
  EXPECT_EQ(e.number(2, "depth_mean"), 5.0);
  EXPECT_EQ(e.text(2, "depth_se"), "") << "one run: no standard error";

  // Without the ensemble columns (a sweep of single runs) every row is a point.
  const EnsembleStat one = ensemble_stat({5.0});
  EXPECT_EQ(one.n, 1u);
  EXPECT_TRUE(std::isnan(one.se));
}

// On 30 points of 10 runs with σ = 0.3 the bootstrap's 95 % half-width of
// the slope is within 25 % of the textbook interval t_{0.975} se (the
// within-point scatter it resamples estimates σ from 270 degrees of freedom,
// ±4 %, and 2000 replicates place a percentile to a few per cent). At two
// runs a point, the case the √(n/(n − 1)) scaling is for (plain resampling
// narrows the interval by √2, to 0.71), 200 points give σ to ±5 %, and the
// tolerance is 15 %.
TEST_F(Ensemble, BootstrapIntervalOfASlopeMatchesTheAnalyticOne) {
  for (const int runs : {10, 2}) {
    const RunGroups g = noisy_line(runs == 2 ? 200 : 30, runs, 0.3, 7u + static_cast<unsigned>(runs));
    const BootstrapInterval b = bootstrap(g, ols_slope);
    ASSERT_TRUE(b.ok()) << runs;
    EXPECT_EQ(b.scheme, "runs within points");
    EXPECT_EQ(b.replicates, 2000u);
    const double analytic = analytic_half_width(g);
    EXPECT_NEAR(b.half_width() / analytic, 1.0, runs == 2 ? 0.15 : 0.25) << runs << " runs a point: " << b.half_width() << " against "
                                                      << analytic;
    EXPECT_LT(b.lo, b.estimate);
    EXPECT_GT(b.hi, b.estimate);
    // The estimate is the slope of the data themselves.
    EXPECT_NEAR(b.estimate, ols_slope(g), 1e-15);
    // A fixed seed: the same data give the same interval.
    const BootstrapInterval again = bootstrap(g, ols_slope);
    EXPECT_EQ(again.lo, b.lo);
    EXPECT_EQ(again.hi, b.hi);
  }
  // Single runs (no ensemble): whole points are resampled, and the interval
  // is again the analytic one's within 25 %.
  const RunGroups single = noisy_line(60, 1, 0.3, 11u);
  const BootstrapInterval s = bootstrap(single, ols_slope);
  EXPECT_EQ(s.scheme, "points");
  EXPECT_NEAR(s.half_width() / analytic_half_width(single), 1.0, 0.25);
}

// An ensemble sweep of three balls at four speeds, three runs each, scattered
// about d = 0.7 X^0.4 by a deterministic ±4 %: the chart draws each point's
// mean with its standard error as a bar (gnuplot yerrorbars, three columns in
// the .dat), the fit JSON carries ξ's bootstrap interval, which holds the
// fitted ξ, and each ball's own; the v0 = 0 panel of zero_velocity.png and
// the stopping-time panel draw bars as well.
TEST_F(Ensemble, ChartsDrawEnsembleMeansWithErrorBars) {
  std::ofstream out(dir_ / "results.csv");
  out.precision(17);
  out << "index,run,impact.v0,ensemble_point,ensemble_member,diameter,density_ratio,v0,depth,H,at_rest\n";
  int index = 0, point = 0;
  const double scatter[3] = {0.0, 0.04, -0.04};
  for (const auto& [D, rho] : std::vector<std::pair<double, double>>{{10, 2}, {20, 2}, {30, 1}})
    for (double v0 : {0.0, 2.0, 4.0, 8.0}) {
      const double c = std::pow(rho, 1.5) * D * D;
      double d = 1.0;
      for (int it = 0; it < 200; ++it) d = 0.7 * std::pow(c * (d + 0.5 * v0 * v0), 0.4);
      for (int k = 0; k < 3; ++k) {
        const double dk = d * (1.0 + scatter[k] * (1.0 + 0.1 * point));
        const std::string run = fmt::format("p{}_x_fraction={:.4g}", point, (k + 0.5) / 3);
        out << index++ << "," << run << "," << v0 << "," << point << "," << k << "," << D << "," << rho << "," << v0
            << "," << dk << "," << dk + 0.5 * v0 * v0 << ",1\n";
        fs::create_directories(dir_ / "runs" / run);
        std::ofstream track(dir_ / "runs" / run / "track.csv");  // stops at t = v0/a, a = 2 v0 (k-dependent)
        track << "t,s,s_dot,s_ddot\n";
        const double v = std::max(v0, 1.0), a = 2.0 * v * (1.0 + 0.05 * k);
        for (int j = 0; j <= 200; ++j) {
          const double t = 0.005 * j, tm = std::min(t, v / a);
          track << t << "," << v * tm - 0.5 * a * tm * tm << "," << v - a * tm << "," << (t < v / a ? -a : 0.0)
                << "\n";
        }
      }
      ++point;
    }
  out.close();
  const CsvTable t = read_csv_table(dir_ / "results.csv");
  const DepthScaling a = analyse_depth_scaling(t);
  ASSERT_EQ(a.runs.size(), 36u);
  ASSERT_EQ(a.points.size(), 12u) << "one point per ball and speed";
  EXPECT_EQ(a.points[0].n, 3u);
  EXPECT_GT(a.points[0].depth.se, 0.0);
  ASSERT_TRUE(a.xi_ci.ok());
  EXPECT_EQ(a.xi_ci.scheme, "runs within points");
  EXPECT_LT(a.xi_ci.lo, a.xi);
  EXPECT_GT(a.xi_ci.hi, a.xi);
  ASSERT_EQ(a.series_xi.size(), 3u);
  for (const BootstrapInterval& s : a.series_xi) EXPECT_TRUE(s.ok());
  depth_scaling_figure(a, dir_);
  const std::string gp = slurp(dir_ / "depth_scaling.gp");
  EXPECT_NE(gp.find("with yerrorbars"), std::string::npos) << gp;
  EXPECT_NE(gp.find("means of 3 runs ± standard error"), std::string::npos) << "the title says what the points are";
  // The first point's mean and standard error, as the .dat holds them.
  const DepthPoint& p0 = a.points[0];
  const std::string dat = slurp(dir_ / "depth_scaling.dat");
  EXPECT_NE(dat.find(fmt::format("{:.10g} {:.10g} {:.10g}", p0.scaled_energy.mean, p0.depth.mean, p0.depth.se)),
            std::string::npos)
      << dat.substr(0, 600);
  const std::string json = slurp(dir_ / "depth_scaling_fit.json");
  EXPECT_NE(json.find("\"xi_bootstrap\""), std::string::npos);
  EXPECT_NE(json.find("\"n_points_not_at_rest\": 0"), std::string::npos);

  zero_velocity_figure(t, dir_);
  EXPECT_NE(slurp(dir_ / "zero_velocity.gp").find("with yerrorbars"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "zero_velocity_fit.json").find("\"beta_bootstrap\""), std::string::npos);

  const PenetrationDynamics pd = analyse_penetration(t, dir_);
  ASSERT_EQ(pd.points.size(), 12u);
  EXPECT_EQ(pd.points[1].n_stopped, 3u);
  // Stopping times v/a = 1/(2 (1 + 0.05 k)): 0.5, 0.47619, 0.45455, by hand.
  EXPECT_NEAR(pd.points[1].stopping_time.mean, (0.5 + 0.5 / 1.05 + 0.5 / 1.1) / 3.0, 2e-3);
  EXPECT_GT(pd.points[1].stopping_time.se, 0.0);
  deceleration_figure(pd, dir_);
  EXPECT_NE(slurp(dir_ / "stopping.gp").find("with yerrorbars"), std::string::npos);
}
