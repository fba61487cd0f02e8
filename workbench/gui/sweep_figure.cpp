#include "workbench/gui/sweep_figure.hpp"

#include <fmt/format.h>

#include <chrono>
#include <exception>
#include <utility>

#include "workbench/figures/accuracy.hpp"
#include "workbench/figures/depth_scaling.hpp"
#include "workbench/figures/zero_velocity.hpp"
#include "workbench/files/csv_table.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/gui/chart_view.hpp"
#include "workbench/runs/sweep_runner.hpp"

namespace crater::gui {

SweepChart sweep_chart(const std::string& chart, const std::filesystem::path& dir, std::size_t points,
                       std::size_t done) {
  SweepChart out;
  out.done = done;
  const std::string counted = fmt::format("sweep of {} points, {} done", points, done);
  const std::string name = chart == "depth_scaling"   ? "Fig. 4"
                           : chart == "zero_velocity" ? "Depth at v0 = 0"
                           : chart == "accuracy"      ? "Accuracy against cost"
                                                      : "Sweep";
  out.heading = name + ": " + counted;
  if (done == 0) {
    out.note = "no point has finished yet: the chart fills in as the runs end";
    return out;
  }
  try {
    const files::CsvTable results =
        files::parse_csv_table(runs::gathered_results(dir), files::run_folder::results(dir).string() + " (so far)");
    if (chart == "depth_scaling") {
      const figures::DepthScaling a = figures::analyse_depth_scaling(results);
      out.chart = figures::depth_scaling_chart(a);
      out.heading += a.log_fit.ok() ? fmt::format("; fitted xi = {:.3f} over {} runs at rest", a.xi, a.n_fitted)
                                    : "; xi is fitted from 2 runs at rest with d > 0";
    } else if (chart == "zero_velocity") {
      const figures::ZeroVelocity z = figures::analyse_zero_velocity(results);
      out.chart = figures::zero_velocity_size_chart(z);
    } else if (chart == "accuracy") {
      // The sweep recipe's own values mark the default in accuracy.png; the
      // live chart marks none.
      const figures::Accuracy a = figures::analyse_accuracy(dir, results, nullptr);
      out.chart = figures::accuracy_cost_chart(a);
    } else {
      out.note = "sweep.chart = \"" + chart + "\" is drawn by the sweep when it is whole (in " + dir.string() + ")";
    }
  } catch (const std::exception& e) {
    out.note = plain_label(e.what());
  }
  return out;
}

SweepFigure::SweepFigure(std::string chart, std::filesystem::path dir, std::size_t points)
    : chart_(std::move(chart)), dir_(std::move(dir)), points_(points) {
  latest_ = sweep_chart(chart_, dir_, points_, 0);
}

SweepFigure::~SweepFigure() {
  if (pending_.valid()) pending_.wait();
}

void SweepFigure::collect(bool block) {
  if (!pending_.valid()) return;
  if (!block && pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  latest_ = pending_.get();
}

void SweepFigure::update(std::size_t done) {
  collect(false);
  if (pending_.valid() || done == asked_) return;
  asked_ = done;
  pending_ = std::async(std::launch::async, sweep_chart, chart_, dir_, points_, done);
}

void SweepFigure::wait(std::size_t done) {
  update(done);
  collect(true);
  if (latest_.done < done) {  // the chart made was of fewer points: make this one
    update(done);
    collect(true);
  }
}

}  // namespace crater::gui
