#pragma once
// How a world steps: the same four settings wherever a world is made. The
// world's own config, an impact's control and a bed's preparation protocol
// each hold one and hand it on whole (impact_world, prepare_bed).
#include "sim/core/health_check.hpp"

namespace crater::sim {

struct StepSettings {
  double dt = 1.0e-4;   // [sqrt(d_g/g)]
  double skin = 0.25;   // Verlet neighbour skin [d_g]
  // Threads the step runs on (0: every core; parallel/threads.hpp). Any
  // count gives the same run bit for bit (parallel/contact_forces.hpp).
  int threads = 1;
  // Checks every health.every steps (health_check.hpp); a failure throws HealthError.
  HealthLimits health;
};

}  // namespace crater::sim
