#pragma once
// Particle arrays handed to Python as numpy copies ordered by particle id.
// The world reorders its particles along the neighbour grid as it steps
// (every few list builds), and a bed file stores them in the order of the
// run that wrote it, so an index means nothing from one step or file to
// the next; the id does. Row k of every array is the particle of id k.
#include <cstdint>
#include <vector>

#include "python/pybind.hpp"
#include "sim/core/particles.hpp"

namespace crater::python {

// index_of[id]: the current index of the particle of that id.
std::vector<std::uint32_t> index_of_ids(const sim::Particles& p);

// Every per-particle array, by id: positions and velocities (n, 2), radii,
// angles (theta), spins (omega), forces (n, 2), torques, masses, x_initial,
// kinds (uint8, sim::Kind) and ids (0..n-1).
pybind11::dict particle_arrays(const sim::Particles& p);

}  // namespace crater::python
