#pragma once
// The structure of a granular bed, grain by grain and as a whole: what a
// physicist looks at to judge a preparation. Pure functions of the
// particles and the box, with their own neighbour search (they do not need,
// or trust, the world's Verlet lists), so they can be called on a bed file,
// a frame, or a state mid-preparation.
//
// Per grain (the debugging colour modes draw these):
//  - contacts: how many particles touch it (overlap > 0), a grain with fewer
//    than kRattlerContacts is a rattler, carrying no load;
//  - local packing: the area fraction coarse-grained with a Gaussian of
//    width kCoarseWidth (φ(r) = Σ_j π r_j² G(r − r_j), G normalised in 2D,
//    fixed and wall grains counted as solid), so a loose pocket a few
//    grains wide shows; it falls off over ~2 kCoarseWidth at the free
//    surface, where half the kernel sees air;
//  - ψ6: the local bond-orientational order |ψ6| = |(1/n) Σ_j exp(6iθ_ij)|
//    over the neighbours within kNeighbourFactor (r_i + r_j): 1 for a grain
//    in a hexagonal patch, ~0.3–0.5 on average in a random packing;
//  - overlap: its deepest contact [d_g].
// For the whole bed: the crystalline and rattler fractions, the largest void
// and the non-uniformity of the packing with height.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/box.hpp"
#include "sim/core/particles.hpp"

namespace crater::sim {

inline constexpr int kRattlerContacts = 2;
inline constexpr double kCoarseWidth = 1.5;       // [d_g]
inline constexpr double kNeighbourFactor = 1.2;   // ψ6 neighbour cutoff, in units of r_i + r_j
// A grain is crystalline when |ψ6| exceeds kCrystallineThreshold and at
// least kCrystallineBonds of its neighbours are in phase with it,
// Re(ψ6_i ψ6_j*) > kCrystallineBond: a hexagonal patch, not a grain whose few
// neighbours happen to sit 60° apart (as at the surface, or locally in a
// bidisperse glass).
inline constexpr double kCrystallineThreshold = 0.8;
inline constexpr double kCrystallineBond = 0.6;
inline constexpr int kCrystallineBonds = 4;

struct GrainStructure {
  std::vector<int> contacts;         // per particle (every kind; free grains are what count)
  std::vector<double> local_packing;
  std::vector<double> psi6;          // |ψ6|; 0 for fewer than 2 neighbours
  std::vector<int> neighbours;       // within the ψ6 cutoff
  std::vector<double> overlap;       // deepest contact [d_g]
  std::vector<std::uint8_t> crystalline;  // 1: in a hexagonal patch
};
// On `threads` threads of the pool (the same bits on any number).
GrainStructure grain_structure(const Particles& p, const Box& box, int threads = 1);

struct Void {
  double diameter = 0.0;  // of the largest empty disk that fits between the particles [d_g]
  double x = 0.0, y = 0.0;  // its centre
};

// Bed-level diagnostics, with limits past which a preparation is suspect.
struct StructureDiagnostics {
  int grains = 0;
  double crystalline_fraction = 0.0;  // free grains in hexagonal patches (GrainStructure::crystalline)
  double rattler_fraction = 0.0;      // free grains with fewer than kRattlerContacts contacts
  double mean_psi6 = 0.0;
  Void largest_void;                  // in the bulk: 2 d_g above the floor to 2 d_g below the mean surface
  // φ(y) in 5 d_g slabs, 10 d_g away from floor and surface: its standard
  // deviation and its range (max − min) over the slabs.
  double packing_spread = 0.0, packing_range = 0.0;
  int packing_slabs = 0;
  std::vector<std::string> warnings;  // plain words, one per limit passed
};

// Documented limits (docs/bed_preparation.md, "Diagnostics and their limits").
inline constexpr double kWarnCrystalline = 0.10;   // a tenth of the bed in hexagonal patches
inline constexpr double kWarnRattlers = 0.05;      // a twentieth of the grains carry no load
inline constexpr double kWarnVoid = 1.0;           // an empty pocket a whole grain fits in [d_g]
inline constexpr double kWarnPackingRange = 0.03;  // slabs that differ by this in φ

StructureDiagnostics structure_diagnostics(const Particles& p, const Box& box, const GrainStructure& g);

// The largest empty disk between the particles with its centre inside
// [y_lo, y_hi] (searched on a grid of spacing `resolution`, so the diameter is
// found to about 2·resolution).
Void largest_void(const Particles& p, const Box& box, double y_lo, double y_hi, double resolution = 0.1);

}  // namespace crater::sim
