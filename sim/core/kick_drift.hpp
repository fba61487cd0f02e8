#pragma once
// The opening half kick and the drift of velocity Verlet over every
// particle, vectorised with Highway and dispatched at run time like the pair
// sweep (pair_sweep.hpp): v += ½dt F/m, ω += ½dt τ/I, x += dt v (wrapped
// into the periodic box), θ += dt ω, and the largest squared displacement
// since the neighbour lists were built. The vector loop is operation for
// operation the scalar one (kick_drift_indexed, which serves the moving
// grains of a frozen region), so every vector unit gives its bits; the
// maximum is the same in any order.
#include <cstddef>
#include <cstdint>

namespace crater::sim {

struct KickDrift {
  double *x = nullptr, *y = nullptr, *theta = nullptr, *vx = nullptr, *vy = nullptr, *omega = nullptr;
  const double *fx = nullptr, *fy = nullptr, *torque = nullptr, *inv_mass = nullptr, *inv_inertia = nullptr;
  const double *x_at_build = nullptr, *y_at_build = nullptr;
  double dt = 0.0;
  bool periodic = false;
  double x_min = 0.0, width = 0.0;
};

// Particles [begin, end); returns their largest squared displacement since the build.
double kick_drift(const KickDrift& s, std::size_t begin, std::size_t end);

// The same over the particles index[0, count), one at a time.
double kick_drift_indexed(const KickDrift& s, const std::uint32_t* index, std::size_t count);

}  // namespace crater::sim
