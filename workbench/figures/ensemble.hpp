#pragma once
// Ensembles: one impact is one sample of a chaotic system (its depth moves by
// ~0.4 % on the full bed, ~8 % on a small one, when only the order of a
// floating-point sum changes), so a sweep point that stands for a
// measurement is the mean over runs that differ only in where the ball lands
// (sweep.ensemble = N: member k at impact.x_fraction = (k + 0.5)/N). Every
// chart takes its means, standard errors and bootstrap intervals from here.
//
//   mean, sd (sample, n − 1), se = sd / √n
//   bootstrap: B replicates (fixed seed) of a statistic of the runs, each
//   replicate drawing the runs of every point with replacement from that
//   point's own runs; the 95 % interval is the 2.5 and 97.5 percentiles.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "workbench/files/csv_table.hpp"

namespace crater::figures {

// points.csv's (and so results.csv's) columns of an ensemble sweep.
inline constexpr const char* kEnsemblePointColumn = "ensemble_point";    // the combination, 0, 1, ...
inline constexpr const char* kEnsembleMemberColumn = "ensemble_member";  // k of its N runs

struct EnsembleStat {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t n = 0;  // the finite values
  double mean = nan;
  double sd = nan;  // sample standard deviation (n − 1); NaN with n < 2
  double se = nan;  // sd / √n: the standard error of the mean; NaN with n < 2
  double se_or_zero() const { return se == se ? se : 0.0; }  // an error bar: none for a single run
};

// Mean, std and se of the finite values (NaN and ±inf are left out, so a run
// that never stopped does not spoil its point's mean stopping time).
EnsembleStat ensemble_stat(const std::vector<double>& values);

// The ensemble point of each row of a results.csv: its ensemble_point column
// renumbered 0, 1, ... in order of first appearance; without the column
// (a sweep of single runs, or a table written by hand) each row is its own point.
std::vector<std::size_t> ensemble_points(const files::CsvTable& results);
// The rows of each point, in order of first appearance.
std::vector<std::vector<std::size_t>> ensemble_groups(const std::vector<std::size_t>& point_of_row);

// ensemble.csv: one row per ensemble point, the swept keys (results.csv's
// columns between run and ensemble_point, impact.x_fraction left out), the
// ball (diameter, density_ratio, v0, mu, ball_mu, gamma_n: those present),
// n, n_at_rest, then mean, se and std of each quantity results.csv has among
// kEnsembleQuantities (at_rest's mean: the fraction at rest).
extern const std::vector<std::string> kEnsembleQuantities;
std::string ensemble_csv(const files::CsvTable& results);

// What a chart's points are, for its title: "single runs", "means of 3 runs
// ± standard error", "means of 2–3 runs ± standard error" (from each point's size).
std::string ensemble_caption(const std::vector<std::size_t>& sizes);

// ---- Bootstrap intervals of statistics of runs --------------------------------------

struct RunXY {
  double x = 0.0, y = 0.0;  // one run in the coordinates of a fit (log X, log d; D_b, d0; ...)
};
using RunGroups = std::vector<std::vector<RunXY>>;  // the runs of each ensemble point

struct BootstrapOptions {
  std::size_t replicates = 2000;
  std::uint64_t seed = 20050407;  // fixed: the same data give the same interval
  double level = 0.95;
};

struct BootstrapInterval {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double estimate = nan;     // the statistic of the runs themselves
  double lo = nan, hi = nan;  // percentile interval at `level`
  double std_error = nan;    // the replicates' standard deviation
  std::size_t replicates = 0;  // those with a finite statistic
  double level = 0.95;
  // "runs within points": each point's runs drawn from its own (points with
  // one run held fixed); "points": every point has a single run, so whole
  // points are drawn from all of them (case resampling); "": too few runs.
  std::string scheme;
  bool ok() const { return lo == lo && hi == hi; }
  // An interval wider than rounding (exact data give one of zero width, which says nothing).
  bool resolved() const { return ok() && hi - lo > 1e-9 * (estimate < 0 ? -estimate : estimate); }
  double half_width() const { return 0.5 * (hi - lo); }
};

// A run drawn within its point enters the replicate as its point's mean plus
// √(n/(n − 1)) times its deviation from it, so the replicate mean of a point
// of n runs varies as s²/n (plain resampling gives (n − 1)/n of that, which at
// n = 3 narrows every interval by a fifth; Davison & Hinkley 1997, Sec. 2.3).
BootstrapInterval bootstrap(const RunGroups& groups, const std::function<double(const RunGroups&)>& statistic,
                            const BootstrapOptions& options = {});

// Statistics for `bootstrap`: the least-squares slope over every run, and the
// slope c of y = c x through the origin (Σ x y / Σ x²). NaN when undefined.
double ols_slope(const RunGroups& groups);
double slope_through_origin(const RunGroups& groups);

// "[0.381, 0.402]": an interval as the charts and summaries print it; "" unless resolved().
std::string interval_text(const BootstrapInterval& b);

}  // namespace crater::figures
