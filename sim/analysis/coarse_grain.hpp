#pragma once
// Coarse-grained continuum fields of a World on a grid: packing, density,
// momentum and velocity, and the stress (kinetic, contact, total) with its
// pressure and shear, by the standard of Goldhirsch (Granular Matter 12, 239,
// 2010) and Weinhart et al. (Granular Matter 14, 289, 2012), as MercuryDPM's
// MercuryCG computes them, in 2D. docs/fields.md gives the equations, the
// sign convention and what the tests measure.
//
// Stress is tension-positive (continuum mechanics): a compressive contact
// gives σ_xx + σ_yy < 0 and a positive pressure P = −(σ_xx + σ_yy)/2; at rest
// under gravity, ∂σ_yy/∂y = ρ g and σ_yy is minus the weight above per width.
//
// Each point's kernel is normalised on the grid's lattice (Σ φ h_x h_y = 1
// over the cells within its cut, counted whether or not they lie inside the
// window), not by its analytic integral: the grid then holds exactly the area,
// mass, momentum and virial the particles carry, to rounding, however coarse
// the cells; the two normalisations differ by ~10⁻³ at the default spacing.
//
// Every particle counts (the floor and wall grains too, as solid), each as a
// point at its centre: a projectile much larger than the kernel is smeared
// as a point mass, not drawn as its disk. Contacts come from the world's
// lists (contact_walk.hpp), so compute_fields reads a world that has stepped
// (or evaluated its forces) since its particles last changed.
#include <cstddef>
#include <string>
#include <vector>

#include "sim/core/world.hpp"

namespace crater::sim {

enum class CgKernel {
  Gaussian,  // φ ∝ exp(−r²/2w²), w its standard deviation, cut at 3w
  Lucy,      // φ = (5/(π c²)) (1 + 3r/c)(1 − r/c)³ for r < c, with support c = w
};

struct CgSpec {
  CgKernel kernel = CgKernel::Gaussian;
  double width = 1.0;    // w [d_g]
  double spacing = 0.0;  // h [d_g]; 0: w/4 (the Lucy kernel's support spans 8 cells)
  // The window [x_min, x_max] × [y_min, y_max] the cells tile, from its
  // lower-left corner. In a periodic box the kernel wraps, the cells' x
  // spacing is h rounded so a whole number of them fits the period, and the
  // window may be at most one period wide.
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  // On this many threads of the pool (thread_pool.hpp), the same bits on any number.
  int threads = 1;
};

// A window over the whole box in x (the particles' extent in an open box)
// and the particles' extent in y, with `margin` beyond the kernel's reach on
// every open side: a grid that holds the whole of every kernel.
CgSpec covering_spec(const World& world, CgKernel kernel, double width, double margin = 1.0);

// The kernel's reach: 3w for the Gaussian, w for Lucy.
double kernel_cut(const CgSpec& spec);

struct CgFields {
  std::size_t nx = 0, ny = 0;   // cells; cell (i, j) is value [j nx + i]
  double x0 = 0.0, y0 = 0.0;    // the window's lower-left corner
  double hx = 0.0, hy = 0.0;    // cell sizes; cell centres at x0 + (i + ½) hx, y0 + (j + ½) hy
  std::vector<double> packing;                // Σ π r² φ
  std::vector<double> density;                // ρ = Σ m φ
  std::vector<double> momentum_x, momentum_y; // p = Σ m v φ
  std::vector<double> velocity_x, velocity_y; // V = p/ρ (0 where ρ = 0)
  std::vector<double> kinetic_xx, kinetic_xy, kinetic_yy;  // −Σ m v'v' φ, v' = v − V(x)
  std::vector<double> contact_xx, contact_xy, contact_yy;  // −Σ f_ij ⊗ r_ij ∫φ ds
  std::vector<double> stress_xx, stress_xy, stress_yy;     // kinetic + contact
  std::vector<double> pressure;  // −(σ_xx + σ_yy)/2
  std::vector<double> shear;     // sqrt(((σ_xx − σ_yy)/2)² + σ_xy²)

  std::size_t size() const { return nx * ny; }
  std::size_t index(std::size_t i, std::size_t j) const { return j * nx + i; }
  double x(std::size_t i) const { return x0 + (static_cast<double>(i) + 0.5) * hx; }
  double y(std::size_t j) const { return y0 + (static_cast<double>(j) + 0.5) * hy; }
  double cell_area() const { return hx * hy; }

  struct Named {
    const char* name;
    const std::vector<double>* values;
  };
  // Every field with its name, in the order above (what the .vti writer stores).
  std::vector<Named> named() const;
};

// Throws std::invalid_argument (naming the key) for a width or spacing that
// is not positive and finite, an empty or inverted window, a periodic window
// wider than the period, or more than 10⁸ cells.
CgFields compute_fields(const World& world, const CgSpec& spec);

}  // namespace crater::sim
