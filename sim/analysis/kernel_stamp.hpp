#pragma once
// One point's coarse-graining kernel on the grid's lattice, normalised there:
// the weights φ_k of the cells within the kernel's cut, scaled so that
// Σ_k φ_k h_x h_y = 1 (coarse_grain.hpp says why the lattice and not the
// analytic integral). A Patch gathers the stamps of one particle, or of the
// quadrature points along one branch vector, over a rectangle of lattice
// cells; its columns and rows are the lattice's, unbounded (the caller wraps
// and clips them to the grid).
#include <vector>

#include "sim/analysis/coarse_grain.hpp"

namespace crater::sim {

// The lattice the cells sit on, extended beyond the window in every direction.
struct Lattice {
  double x0 = 0.0, y0 = 0.0, hx = 1.0, hy = 1.0;  // cell (k, l) centre at x0 + (k + ½) hx, y0 + (l + ½) hy
  CgKernel kernel = CgKernel::Gaussian;
  double width = 1.0;
  double cut = 3.0;  // kernel_cut
};

class Patch {
 public:
  // Empties it and sizes it to the cells any point of [ax, bx] × [ay, by] reaches.
  void reset(const Lattice& lat, double ax, double ay, double bx, double by);
  // Adds `factor` times the point's normalised kernel.
  void add_point(const Lattice& lat, double px, double py, double factor);

  long c0 = 0, r0 = 0;  // lattice column and row of value[0]
  int columns = 0, rows = 0;
  std::vector<double> value;  // row-major, columns × rows

 private:
  std::vector<double> ex_, ey_, gx_, gy_, scratch_;
  std::vector<int> first_, last_;
};

}  // namespace crater::sim
