#pragma once
// The Box2D cross-check's figures: per drop (D_b, ρ_b/ρ_g, v0) the settled
// depth, settling time and final rotation of the ball in crater and in Box2D
// and their differences (box2d_crosscheck.csv, .md), and s(t) of both engines
// on one chart per drop.
#include <string>
#include <vector>

#include "render/chart.hpp"
#include "workbench/figures/crosscheck.hpp"

namespace crater::figures {

struct SettlingRun {
  EngineRun track;          // engine name, t, s, ṡ (K_g empty: Box2D's is not measured), depth, wall, steps
  double settling_time = 0.0;  // sim::stopping_time of the track
  double final_angle = 0.0;    // the ball's rotation at the end [rad], counter-clockwise positive
  bool at_rest = false;
};

struct DropComparison {
  double diameter = 0.0, density_ratio = 0.0, v0 = 0.0;
  SettlingRun crater, box2d;
};

// "D20_r2_v0" for file names.
std::string drop_label(const DropComparison& d);

// One row per drop: D_b, density_ratio, v0, then depth, settling time, final
// angle, at rest, steps and wall seconds of crater, the same of Box2D, and the
// differences Box2D − crater (depth absolute and relative, settling time, angle).
std::string box2d_crosscheck_csv(const std::vector<DropComparison>& drops);
std::string box2d_crosscheck_markdown(const std::vector<DropComparison>& drops, const std::string& title);

// s(t) of both engines for one drop (render_chart; throws render::RenderError).
render::ChartFiles settling_chart(const DropComparison& drop, const std::string& stem);

}  // namespace crater::figures
