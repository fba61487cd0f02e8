#include "sim/core/fixed_row.hpp"

#include <algorithm>
#include <cmath>

namespace crater::sim {

void add_fixed_row(World& w, double y, double diameter) {
  const Box& box = w.config().box;
  const int n = std::max(1, static_cast<int>(std::floor(box.width / diameter)));
  const double pitch = box.width / n;
  for (int k = 0; k < n; ++k) w.add(Kind::Fixed, box.x_min + (k + 0.5) * pitch, y, 0.5 * diameter);
}

}  // namespace crater::sim
