#pragma once
// Penetration dynamics after Ciamarra et al. 2004 (the paper's Sec. 3.1):
// after a short collisional phase the ball decelerates at a roughly constant
// rate a ∝ v0, so the stopping time does not depend on v0 and d = v0²/2a,
// Eq. (3). Read from a sweep's results.csv and each run's
// runs/<run>/track.csv; draws the smoothed deceleration and speed against
// time, and the stopping time and plateau deceleration against v0.
// Units: d_g = 1, g = 1; speeds in sqrt(g d_g), times in sqrt(d_g/g).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "workbench/figures/ensemble.hpp"
#include "workbench/figures/force_law.hpp"
#include "workbench/figures/line_fit.hpp"
#include "workbench/files/csv_table.hpp"

namespace crater::figures {

struct PenetrationRun {
  std::string run;  // folder under <sweep>/runs/
  double diameter = 0, density_ratio = 0, v0 = 0;
  std::size_t point = 0;  // its ensemble point (ensemble.hpp)
  bool first_member = true;  // the first run of its point: the one whose curves deceleration.png draws
  bool stopped = false;                    // ṡ returned to zero within the track
  double stopping_time = LineFit::nan;     // ṡ = 0, interpolated between samples
  // Over 20–80 % of the stopping time (the penetration phase, as the
  // simulation's penetration_deceleration): −slope of a line fitted to ṡ(t),
  // that line's R², and the mean and standard deviation of −s̈ itself.
  double plateau_deceleration = LineFit::nan, plateau_r2 = LineFit::nan;
  // The fit's standard error; the samples are correlated, so a lower bound.
  double plateau_stderr = LineFit::nan;
  double plateau_intercept = LineFit::nan;  // ṡ(0) of that line, to draw it
  double mean_deceleration = LineFit::nan, deceleration_std = LineFit::nan;
  std::vector<double> t, deceleration, speed;  // −s̈ smoothed by a running mean, and ṡ, for the charts
  // Katsuragi & Durian's law fitted to the run's track (force_law.hpp), and
  // the track itself (s, ṡ, s̈ at every sample) for a ball's pooled fit.
  ForceLawFit force_law;
  std::vector<sim::TrackSample> track;
};

// One ensemble point (a ball at one v0): its runs' stopping time and plateau
// deceleration as mean ± standard error, over the runs that stopped (and,
// for the deceleration, had a penetration phase to fit).
struct PenetrationPoint {
  double diameter = 0, density_ratio = 0, v0 = 0;
  std::size_t n = 0, n_stopped = 0;
  EnsembleStat stopping_time, plateau_deceleration;
  EnsembleStat d1, k_over_m;  // the force law's, over the runs it fitted
};

struct PenetrationGroup {
  double diameter = 0, density_ratio = 0;  // one ball; Ciamarra vary v0 only
  std::size_t n = 0;                       // stopped runs with v0 > 0
  LineFit deceleration_vs_v0;              // plateau deceleration = slope v0 + intercept
  double slope_through_origin = LineFit::nan;  // a = k v0, Ciamarra's proportionality
  double stopping_time_mean = LineFit::nan;
  double stopping_time_spread = LineFit::nan;  // sample std / mean (0: independent of v0)
  // One force law for every v0 > 0 of the ball, and the mean R² of the
  // runs' own fits: how much one (d₁, k) pair loses against one per run.
  ForceLawFit force_law;
  double own_fits_r2 = LineFit::nan;
};

struct PenetrationDynamics {
  std::string source;  // the results.csv read, for messages
  double smoothing_window = 0.2;  // [sqrt(d_g/g)]
  std::vector<PenetrationRun> runs;
  std::vector<PenetrationPoint> points;  // in the runs' order (by ball, then v0)
  std::vector<PenetrationGroup> groups;  // sorted by D_b, then ρ_b/ρ_g
};

// One run's track.csv (columns t, s_dot, s_ddot by name): the stopping time
// is the first return of ṡ to zero after ṡ passed a tenth of its peak (so a
// tremor at release is no stop). Throws files::CsvError naming the file and column.
PenetrationRun analyse_track(const files::CsvTable& track, double smoothing_window = 0.2);

// Every run of results.csv (columns run, diameter, density_ratio, v0),
// reading sweep_dir/runs/<run>/track.csv.
PenetrationDynamics analyse_penetration(const files::CsvTable& results, const std::filesystem::path& sweep_dir,
                                        double smoothing_window = 0.2);

// dir/deceleration.{png,...}: smoothed −s̈ and ṡ against t, one curve per
// ensemble point (its first member, the first landing spot);
// dir/stopping.{png,...}: stopping time and plateau deceleration against v0,
// each point's ensemble mean ± standard error (two panels); dir/penetration_dynamics.json. Returns a summary.
std::string deceleration_figure(const files::CsvTable& results, const std::filesystem::path& dir);
std::string deceleration_figure(const PenetrationDynamics& analysis, const std::filesystem::path& dir);

}  // namespace crater::figures
