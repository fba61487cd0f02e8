#pragma once
// A sweep's figure as it fills in: each time more points have finished, the
// results table so far (runs::gathered_results: what results.csv will hold)
// goes through the figure's own analysis and chart (figures/depth_scaling,
// zero_velocity, accuracy: the functions that draw the PNGs), on a thread
// of its own, since the fits take a moment. The UI draws the last chart made.
#include <cstddef>
#include <filesystem>
#include <future>
#include <string>

#include "render/chart.hpp"

namespace crater::gui {

struct SweepChart {
  std::string heading;       // "Fig. 4: sweep of 3 points, 2 done; xi = ..."
  std::string note;          // why no chart is drawn (yet), or what it leaves out
  render::LineChart chart;   // empty series: nothing to draw
  std::size_t done = 0;      // the finished points it was made from
};

class SweepFigure {
 public:
  // `chart`: the sweep's sweep.chart; `points`: how many the sweep has.
  SweepFigure(std::string chart, std::filesystem::path dir, std::size_t points);
  ~SweepFigure();
  SweepFigure(const SweepFigure&) = delete;
  SweepFigure& operator=(const SweepFigure&) = delete;

  // Starts a new chart when `done` points have finished and the last chart
  // (or the one being made) has fewer; collects a chart that is ready.
  void update(std::size_t done);
  const SweepChart& latest() const { return latest_; }
  // Blocks until a chart of at least `done` points is the latest.
  void wait(std::size_t done);

 private:
  void collect(bool block);
  std::string chart_;
  std::filesystem::path dir_;
  std::size_t points_;
  std::size_t asked_ = 0;  // the points of the chart being made or made last
  SweepChart latest_;
  std::future<SweepChart> pending_;
};

// The chart of the runs finished so far in `dir` (what SweepFigure makes on its thread).
SweepChart sweep_chart(const std::string& chart, const std::filesystem::path& dir, std::size_t points,
                       std::size_t done);

}  // namespace crater::gui
