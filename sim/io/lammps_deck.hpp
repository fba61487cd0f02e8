#pragma once
// A crater scene for LAMMPS: the world's particles as a data file
// (lammps_bed.hpp) and an input deck that runs them with the same contact
// law, gravity, time step, skin and floor, and prints the ball's track (and
// the grains' kinetic energy) into a file, and dumps its trajectory in the
// columns of crater's own dumps (lammps_dump.hpp), so the same scene runs in LAMMPS,
// serially (`lmp -in in.scene`) or under MPI (`mpirun -np N lmp -in in.scene`).
//
// The mapping (docs/crosschecks.md, "crater and LAMMPS"):
//   F_n = k_n δ − γ_n m_eff v_n        pair_style gran/hooke/history Kn Kt gamma_n gamma_t xmu 1,
//   F_t = −k_t ξ − γ_t m_eff v_t,      one law for every pair; when the ball's law differs
//   |F_t| ≤ μ |F_n|                    (crater's impact.ball_mu) two instances of it under
//                                      pair_style hybrid, the second for the ball's pairs
//   γ_t                                written explicitly: LAMMPS reads NULL as γ_n/2, crater's
//                                      default is 0
//   immobile floor, m_eff = m_free     type 2 under fix freeze (gran styles then take m_eff = m_free)
//   disc inertia ½ m r²                fix nve/sphere disc (velocity Verlet, as crater)
//   gravity g along −y                 fix gravity g vector 0 -1 0 on the mobile atoms
//   periodic x, open y                 boundary p m p, fix enforce2d
//   Verlet skin                        neighbor skin, neigh_modify delay 0 every 1 check yes
//   mass = density π r²                checked after read_data on one atom; a LAMMPS that reads
//                                      2d densities as 3d (29 Sep 2021) gets set density/disc
// Not the same: every tangential spring starts at zero in LAMMPS (a data file
// carries no contact history), and the effects crater switches off are
// written as zero coefficients.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/io/lammps_data.hpp"

namespace crater::sim {

struct LammpsDeckOptions {
  std::uint64_t steps = 10000;      // the run's default length (-var steps N overrides)
  double sample_interval = 0.01;    // time between rows of the track file
  // Time between snapshots of the trajectory, dump/particles_STEP.lammpstrj
  // in the columns of crater's own dumps (lammps_dump.hpp); 0: none
  // (-var traj_every N sets it in steps, 0 turns it off).
  double trajectory_interval = 1.0;
  double surface = 0.0;             // the reference of s = surface − (y_b − R): the ball's lowest point at release
  std::string source;               // what the scene came from, for the deck's header
};

struct LammpsScene {
  LammpsData data;                  // scene.data
  std::string deck;                 // in.scene
  std::vector<std::string> notes;   // what is and is not the same, for the command's output
};

// The scene of `world` (its particles, box, material, effects, dt, gravity,
// skin). A world with more than one projectile is refused
// (std::invalid_argument): the track follows the ball.
LammpsScene lammps_scene(const World& world, const LammpsDeckOptions& options);

// The columns of the track file the deck writes, in order: t s s_dot s_ddot
// x y vx vy (the ball) K_g_trans K_g_rot (the free grains); without a ball,
// t K_g_trans K_g_rot.
inline constexpr const char* kLammpsTrackColumns = "t s s_dot s_ddot x y vx vy K_g_trans K_g_rot";
inline constexpr const char* kLammpsBedTrackColumns = "t K_g_trans K_g_rot";

// Writes DIR/scene.data and DIR/in.scene (each atomically).
void write_lammps_scene(const std::string& dir, const LammpsScene& scene);

// One row of the track file of a scene with a ball (kLammpsTrackColumns).
struct LammpsTrackRow {
  double t = 0, s = 0, s_dot = 0, s_ddot = 0, x = 0, y = 0, vx = 0, vy = 0, grain_kinetic_trans = 0,
         grain_kinetic_rot = 0;
};
// Reads the track file LAMMPS wrote; a row that does not parse is refused
// (LammpsDataError naming file and line).
std::vector<LammpsTrackRow> read_lammps_track(const std::string& path);

}  // namespace crater::sim
