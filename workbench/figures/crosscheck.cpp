#include "workbench/figures/crosscheck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace crater::figures {

namespace {

struct Peak {
  double value = 0.0, time = 0.0;
};

Peak kinetic_peak(const EngineRun& r) {
  Peak p;
  for (std::size_t k = 0; k < r.grain_kinetic.size(); ++k)
    if (r.grain_kinetic[k] > p.value) p = {r.grain_kinetic[k], r.t[k]};
  return p;
}

double last(const std::vector<double>& v) { return v.empty() ? NAN : v.back(); }

double particle_steps_per_second(const EngineRun& r) {
  return r.wall_seconds > 0.0 ? static_cast<double>(r.particles) * static_cast<double>(r.steps) / r.wall_seconds
                              : NAN;
}

render::LineChart both(const std::vector<EngineRun>& runs, const std::string& title, const std::string& ylabel,
                       std::vector<double> EngineRun::*y) {
  render::LineChart c;
  c.title = title;
  c.xlabel = "time since release t  [(d_g/g)^{1/2}]";
  c.ylabel = ylabel;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    render::Series s;
    s.label = runs[i].engine;
    s.x = runs[i].t;
    s.y = runs[i].*y;
    s.dash = i == 0 ? 1 : 2;  // the second engine dashed over the first, so both show where they agree
    s.line_width = i == 0 ? 3.0 : 2.0;
    c.series.push_back(std::move(s));
  }
  return c;
}

}  // namespace

std::string engine_track_csv(const EngineRun& r) {
  std::string out = "t,s,s_dot,K_g\n";
  for (std::size_t k = 0; k < r.t.size(); ++k)
    out += fmt::format("{},{},{},{}\n", r.t[k], r.s[k], r.s_dot[k], r.grain_kinetic[k]);
  return out;
}

std::string comparison_csv(const std::vector<EngineRun>& runs) {
  std::string out =
      "engine,depth,stopping_time,K_g_peak,K_g_peak_time,K_g_end,steps,wall_seconds,particle_steps_per_second\n";
  for (const EngineRun& r : runs) {
    const Peak p = kinetic_peak(r);
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", r.engine, r.depth, r.stopping_time, p.value, p.time,
                       last(r.grain_kinetic), r.steps, r.wall_seconds, particle_steps_per_second(r));
  }
  return out;
}

std::string comparison_markdown(const std::vector<EngineRun>& runs, const std::string& title) {
  std::string out = "# " + title + "\n\n";
  out += "| engine | depth d [d_g] | stopping time | K_g peak (at t) | K_g at the end | steps | wall [s], one core | "
         "particle-steps/s |\n|---|---|---|---|---|---|---|---|\n";
  for (const EngineRun& r : runs) {
    const Peak p = kinetic_peak(r);
    out += fmt::format("| {} | {:.4f} | {:.3f} | {:.4g} ({:.2f}) | {:.4g} | {} | {:.1f} | {:.3g} |\n", r.engine,
                       r.depth, r.stopping_time, p.value, p.time, last(r.grain_kinetic), r.steps, r.wall_seconds,
                       particle_steps_per_second(r));
  }
  if (runs.size() == 2) {
    const EngineRun &a = runs[0], &b = runs[1];
    out += fmt::format("\n{} − {}: Δd = {:+.4f} d_g ({:+.2f} %), Δ stopping time = {:+.3f}, wall time ratio {:.2f}\n",
                       b.engine, a.engine, b.depth - a.depth, 100.0 * (b.depth - a.depth) / a.depth,
                       b.stopping_time - a.stopping_time, b.wall_seconds / a.wall_seconds);
  }
  return out;
}

render::ChartFiles track_chart(const std::vector<EngineRun>& runs, const std::string& stem, const std::string& title) {
  render::LineChart c = both(runs, title, "depth of the ball's lowest point s  [d_g]", &EngineRun::s);
  c.legend_position = "bottom right";  // s rises to its plateau: the lower right stays clear
  return render::render_chart(c, stem);
}

render::ChartFiles kinetic_chart(const std::vector<EngineRun>& runs, const std::string& stem,
                                 const std::string& title) {
  return render::render_chart(both(runs, title, "grain kinetic energy K_g  [m_g g d_g]", &EngineRun::grain_kinetic),
                              stem);
}

}  // namespace crater::figures
