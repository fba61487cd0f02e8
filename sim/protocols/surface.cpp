#include "sim/protocols/surface.hpp"

#include <algorithm>
#include <limits>

namespace crater::sim {

SurfaceProfile surface_profile(const Particles& p, const Box& box, double column_width,
                               double max_speed) {
  const int columns = std::max(1, static_cast<int>(std::floor(box.width / column_width)));
  SurfaceProfile s;
  s.column_width = box.width / columns;
  s.top.assign(static_cast<std::size_t>(columns), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Grain) continue;
    if (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] > max_speed * max_speed) continue;
    const int c = std::clamp(static_cast<int>((p.x[i] - box.x_min) / s.column_width), 0, columns - 1);
    auto& t = s.top[static_cast<std::size_t>(c)];
    t = std::max(t, p.y[i] + p.radius[i]);
  }
  for (double& t : s.top)
    if (!std::isfinite(t)) t = std::numeric_limits<double>::quiet_NaN();
  return s;
}

double floor_top(const Particles& p) {
  double top = -HUGE_VAL;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fixed) top = std::max(top, p.y[i] + p.radius[i]);
  return std::isfinite(top) ? top : 0.0;
}

SurfaceStats surface_stats(const SurfaceProfile& s, const Box& box) {
  return surface_stats(s, box, [](double) { return true; });
}

}  // namespace crater::sim
