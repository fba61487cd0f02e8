#pragma once
// A row of fixed grains: the floor every bed stands on (a ceiling in closed
// test boxes), also what a LAMMPS granular wall becomes on import.
#include "sim/core/world.hpp"

namespace crater::sim {

// Fixed grains of one diameter at height y, evenly spaced across the periodic
// box (as many as fit, at least one).
void add_fixed_row(World& world, double y, double diameter);

}  // namespace crater::sim
