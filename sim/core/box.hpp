#pragma once
// The simulation box: optionally periodic in x (the paper's container),
// open in y (a floor of fixed grains closes it from below).
#include <cmath>

namespace crater::sim {

struct Box {
  bool periodic_x = true;
  double x_min = 0.0;
  double width = 100.0;  // period in x when periodic_x

  // Minimum-image separation along x. Written as two selects so the compiler
  // emits blends, not branches, in the contact loop.
  double wrap_dx(double dx) const {
    if (!periodic_x) return dx;
    const double half = 0.5 * width;
    dx = dx > half ? dx - width : dx;
    dx = dx < -half ? dx + width : dx;
    return dx;
  }
  // Maps an x coordinate back into [x_min, x_min + width).
  double wrap_x(double x) const {
    if (!periodic_x) return x;
    double u = x - x_min;
    u -= width * std::floor(u / width);
    return x_min + (u >= width ? 0.0 : u);
  }
};

}  // namespace crater::sim
