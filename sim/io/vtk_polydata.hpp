#pragma once
// A world's particles and its contact network as VTK XML PolyData (.vtp),
// the format ParaView opens (as LAMMPS, Yade and MercuryDPM write it), and
// the .pvd collection that makes a run's captures one time series.
//
// Particles: one point each (z = 0) with a vertex cell, and point data
// radius, velocity (3 components, z = 0), spin (ω), x_initial, speed, kind
// (0 grain, 1 fixed, 2 projectile, 3 wall: sim::Kind), id and coordination
// (contacts now), plus any per-particle fields the caller adds (local
// packing, |ψ6|). Contacts: one line cell per touching listed pair, from the
// centre of i to that of j taken across the periodic seam when shorter (so
// a chain over the seam is not drawn across the box), with cell data
// normal_force (k_n δ, the elastic part), tangential_force (|k_t ξ| capped
// at μ k_n δ), overlap and class (sim::ContactClass). Arrays are appended
// raw (little-endian, a UInt64 byte count before each), Float64 for
// numbers; every file is written atomically (atomic_file.hpp).
#include <string>
#include <utility>
#include <vector>

#include "sim/core/world.hpp"

namespace crater::sim {

struct ParticleField {
  std::string name;
  const std::vector<double>* values;  // by current index, one a particle
};

void write_particles_vtp(const std::string& path, const World& world, const std::vector<ParticleField>& extra = {});
void write_contacts_vtp(const std::string& path, const World& world);

// A .pvd collection: each add() rewrites it whole, with every dataset so far
// (the file names relative to the .pvd's folder) and its time.
class PvdCollection {
 public:
  explicit PvdCollection(std::string path) : path_(std::move(path)) {}
  void add(double time, const std::string& file);
  std::size_t size() const { return entries_.size(); }

 private:
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace crater::sim
