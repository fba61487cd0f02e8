#pragma once
// What accuracy costs: a sweep whose FIRST point is the reference run (the
// finest settings) and whose other points change one setting or a few
// (time step, neighbour skin, stiffness, ...). For every point, against the
// reference: the final depth and its error, the RMS difference of s(t) over
// the reference's penetration, the error of each final energy share (in
// percentage points), the closure residual, the largest overlap, and the
// cost: steps, simulated time, wall time, particle-steps per second. Read
// from the sweep folder: points.csv (the swept keys), results.csv (which
// runs finished), and each run's runs/<run>/summary.json and track.csv.
// Units: d_g = 1, g = 1; times in sqrt(d_g/g), wall times in seconds.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/chart.hpp"
#include "workbench/files/csv_table.hpp"

namespace crater::figures {

// One point of the sweep: a single run, or with sweep.ensemble = N the N runs
// that differ only in where the ball lands (figures/ensemble.hpp), whose
// numbers below are means over its finished runs (largest overlap: the
// largest; closure residual: the one largest in size).
struct AccuracyRun {
  std::string run;                  // the point's name: its first run's folder without "_x_fraction=..."
  std::vector<std::string> members; // its finished runs' folders under <sweep>/runs/, member order
  std::size_t index = 0;            // its first run's index in points.csv
  std::vector<std::string> values;  // each swept key's value, as points.csv writes it
  // The swept keys whose values differ from the reference's, "run.dt=0.0001;
  // run.skin=0.1"; "reference" for the reference, "none" for a point equal to it.
  std::string changes;
  bool is_reference = false, is_default = false;
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double depth = nan;                // the mean over its runs [d_g]
  double depth_se = nan, depth_sd = nan;  // its standard error and its runs' spread (NaN with one run)
  double depth_error_percent = nan;  // 100 (d − d_ref) / d_ref, signed
  // d − d_ref, its combined standard error √(se² + se_ref²), and the verdict:
  // within the floor when |d − d_ref| < 2 × that (both means of two or more runs).
  double depth_difference = nan, difference_se = nan;
  bool within_floor = false;
  bool floor_known() const { return std::isfinite(difference_se) && difference_se > 0.0; }
  // RMS of s(t) − s_ref(t) over the reference's samples with 0 ≤ t ≤ its
  // stopping time, this run's s interpolated linearly onto them (held at its
  // last value past the end of its track) [d_g], and in % of d_ref; member k
  // against the reference's member k (the same landing spot), averaged.
  double rms_track = nan, rms_track_percent = nan;
  bool has_shares = false;  // summary.json had final_shares
  std::vector<std::pair<std::string, double>> shares;  // final_shares (each over E0) in file order, "sum" left out
  // Per Accuracy::share_names: 100 (share − share_ref) [points]; NaN if either lacks the share.
  std::vector<double> share_error_points;
  double closure_residual_over_E0 = nan;       // NaN: the summary has none
  double max_overlap = nan;                    // [d_g]
  std::string max_overlap_class;               // "grain_grain", "projectile_grain", ...
  double stopping_time = nan;
  double steps = nan, simulated_time = nan, wall_seconds = nan;
  double particle_steps_per_second = nan;
  double speedup = nan;  // reference's wall time / this run's
  // Largest |share error| among the shares both runs have [points]; NaN if none.
  double worst_share_error_points() const;
};

struct Accuracy {
  std::filesystem::path sweep_dir;
  std::vector<std::string> swept_keys;   // points.csv's columns after index and run
  std::vector<std::string> share_names;  // every share any run's summary has, first seen first
  std::vector<AccuracyRun> runs;         // the finished runs in point order; runs[0] is the reference
  std::optional<std::size_t> default_run;  // index into runs of the point at the recipe's own values
  std::string default_note;              // how the default was found, or why none is marked
  const AccuracyRun& reference() const { return runs.front(); }
  // The floor: the reference ensemble's own spread, its runs' sd [d_g] (NaN with one run).
  double floor() const { return runs.front().depth_sd; }
};

// The verdict for one variant against the reference: fills depth_difference,
// difference_se and within_floor from the two means and standard errors.
void judge_against_reference(AccuracyRun& variant, const AccuracyRun& reference);

// The sweep recipe's own value of each swept key (the base recipe, no point
// applied), written as points.csv writes values; the point whose values all
// equal these is the default. Absent (nullptr, or a key missing): no point
// is marked default.
using SweptValues = std::map<std::string, std::string>;

// Reads the sweep folder. Throws files::CsvError or files::JsonError naming
// the file (a missing points.csv or results.csv, a reference without its
// result, a track without t or s), never for a missing optional summary key.
Accuracy analyse_accuracy(const std::filesystem::path& sweep_dir, const SweptValues* base_values,
                          const std::string& default_note = "");

// The same with results.csv's table given (the runs finished so far, while
// the sweep runs).
Accuracy analyse_accuracy(const std::filesystem::path& sweep_dir, const files::CsvTable& results,
                          const SweptValues* base_values, const std::string& default_note = "");

// The chart of accuracy.png (depth error against wall time), for the workbench.
render::LineChart accuracy_cost_chart(const Accuracy& analysis);

// Writes dir/accuracy.csv, accuracy.md, accuracy.json and the chart
// accuracy.{png,svg,gp,dat}: the signed depth error (in % of the reference's
// mean) against wall time (log), one marker per variant with bars of ± 2
// combined standard errors (a bar across zero: within the floor, drawn
// hollow), each named in the legend beside the plot by what it changes, the
// default a large star, the reference ensemble's spread as dashed lines at
// ± its sd, the reference's wall time a vertical line. Returns a one-line
// summary with the default's numbers. Throws render::RenderError if the
// chart cannot be drawn (the tables are written first).
std::string accuracy_figure(const Accuracy& analysis, const std::filesystem::path& dir);
std::string accuracy_figure(const std::filesystem::path& sweep_dir, const SweptValues* base_values,
                            const std::string& default_note = "");

}  // namespace crater::figures
