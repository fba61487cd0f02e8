#pragma once
// The LAMMPS cross-check's figures: one impact followed by two engines. Both
// tracks s(t) on one chart, the grains' kinetic energy K_g(t) on another,
// and a table (CSV and Markdown) of what each engine measured: the final
// depth d, the stopping time, the peak and final K_g, and the wall time of
// its run on one core.
#include <cstdint>
#include <string>
#include <vector>

#include "render/chart.hpp"

namespace crater::figures {

struct EngineRun {
  std::string engine;                              // "crater", "LAMMPS"
  std::vector<double> t, s, s_dot, grain_kinetic;  // one row per sample: time since release, the ball's
                                                   // depth and speed, K_g (translational + rotational)
  double depth = 0.0;          // s at the end [d_g]
  double stopping_time = 0.0;  // first return of ṡ to zero after the ball moved (sim::stopping_time)
  double wall_seconds = 0.0;   // the engine's run alone (no bed preparation), one core
  std::uint64_t steps = 0;
  std::size_t particles = 0;
};

// t,s,s_dot,K_g of one engine.
std::string engine_track_csv(const EngineRun& run);

// One row per engine: engine, depth, stopping_time, K_g_peak, K_g_peak_time,
// K_g_end, steps, wall_seconds, particle_steps_per_second.
std::string comparison_csv(const std::vector<EngineRun>& runs);
// The same as a Markdown table under `title`, with the differences of the
// second engine from the first below it.
std::string comparison_markdown(const std::vector<EngineRun>& runs, const std::string& title);

// s(t) of every engine on one chart; K_g(t) of every engine on another.
// Throw render::RenderError as render_chart does.
render::ChartFiles track_chart(const std::vector<EngineRun>& runs, const std::string& stem, const std::string& title);
render::ChartFiles kinetic_chart(const std::vector<EngineRun>& runs, const std::string& stem,
                                 const std::string& title);

}  // namespace crater::figures
