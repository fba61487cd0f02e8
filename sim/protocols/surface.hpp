#pragma once
// The free surface of a bed as the top of the highest grain in each column.
#include <cmath>
#include <vector>

#include "sim/core/box.hpp"
#include "sim/core/particles.hpp"

namespace crater::sim {

struct SurfaceProfile {
  double column_width = 1.0;
  std::vector<double> top;  // per column; NaN where a column holds no grain
  double x_of(std::size_t c, const Box& box) const { return box.x_min + (static_cast<double>(c) + 0.5) * column_width;
  }
};

// Columns about one grain wide across the periodic box; only free grains
// count, and only those slower than `max_speed` (so grains still flying after
// a splash do not count as surface).
SurfaceProfile surface_profile(const Particles& p, const Box& box, double column_width = 1.0,
                               double max_speed = HUGE_VAL);

// The top of the fixed floor: the highest top of a fixed grain (0 without one).
double floor_top(const Particles& p);

struct SurfaceStats {
  double mean = 0.0, roughness = 0.0;  // mean top and its standard deviation
  int columns = 0;
};
// Over the columns for which `use(x)` is true (all by default).
template <class Pred>
SurfaceStats surface_stats(const SurfaceProfile& s, const Box& box, Pred use);
SurfaceStats surface_stats(const SurfaceProfile& s, const Box& box);

}  // namespace crater::sim

#include <cmath>

namespace crater::sim {
template <class Pred>
SurfaceStats surface_stats(const SurfaceProfile& s, const Box& box, Pred use) {
  SurfaceStats st;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t c = 0; c < s.top.size(); ++c) {
    if (std::isnan(s.top[c]) || !use(s.x_of(c, box))) continue;
    sum += s.top[c];
    sum2 += s.top[c] * s.top[c];
    ++st.columns;
  }
  if (st.columns > 0) {
    st.mean = sum / st.columns;
    st.roughness = std::sqrt(std::max(0.0, sum2 / st.columns - st.mean * st.mean));
  }
  return st;
}
}  // namespace crater::sim
