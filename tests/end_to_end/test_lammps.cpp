// crater and LAMMPS: a bed written as a LAMMPS data file reads
// back as the same particles; bad data files are refused naming file and
// line; and, where `lmp` is installed, LAMMPS computes the same forces on
// the same state and follows the same impact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "sim/io/lammps_bed.hpp"
#include "sim/io/lammps_data.hpp"
#include "sim/io/lammps_deck.hpp"
#include "sim/io/lammps_dump.hpp"
#include "sim/protocols/ball_placement.hpp"
#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/impact.hpp"
#include "tests/support/cli_helpers.hpp"
#include "tests/support/scenes.hpp"
#include "workbench/files/csv_table.hpp"

using namespace crater::sim;
namespace fs = std::filesystem;

namespace {

// A few hundred grains at rest on a floor (400 grains 12 wide, one tap):
// real overlaps, real springs, deep enough (about 35 grains) for a bulk
// density to place a ball by. Committed (tests/data/lammps_bed.bed), so the
// agreement measured on it does not move when the preparation code does.
const World& small_bed() {
  static const World bed = crater::test::committed_bed("lammps_bed");
  return bed;
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("crater_lammps_test_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string error_of(const std::string& text) {
  try {
    parse_lammps_data(text, "bad.data");
  } catch (const LammpsDataError& e) {
    return e.what();
  }
  return "(accepted)";
}

// A valid two-atom file to break one line at a time.
std::string two_atoms(const std::string& atoms = "1 1 1.0 1.2732395447351628 5.0 1.0 0\n"
                                                 "2 2 1.0 1.2732395447351628 6.0 1.0 0\n",
                      const std::string& header = "2 atoms\n2 atom types\n") {
  return "title\n\n" + header + "0 10 xlo xhi\n0 10 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n" + atoms;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// ---- Running LAMMPS ----------------------------------------------------------

bool have_lmp() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

// Runs the deck in `dir` (its log in dir/log.lammps).
void run_lmp(const fs::path& dir, const std::string& vars) {
  const std::string cmd =
      "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 lmp -in in.scene -log log.lammps -screen none " + vars;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "lmp failed; see " << (dir / "log.lammps");
}

struct DumpedForce {
  int type = 0;
  double fx = 0, fy = 0, torque = 0;
};

// The atoms of a `dump custom ... id type fx fy tqz` file, by atom id.
std::map<long, DumpedForce> read_force_dump(const fs::path& path) {
  std::ifstream in(path);
  std::map<long, DumpedForce> out;
  std::string line;
  bool atoms = false;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM:", 0) == 0) {
      atoms = line.rfind("ITEM: ATOMS", 0) == 0;
      continue;
    }
    if (!atoms) continue;
    std::istringstream f(line);
    long id = 0;
    DumpedForce d;
    f >> id >> d.type >> d.fx >> d.fy >> d.torque;
    out[id] = d;
  }
  return out;
}

// The bed's state in a world of the given physics, its springs dropped: a
// data file carries none, and LAMMPS starts every spring at zero.
World unsprung(const Material& m, const Effects& e) {
  WorldState s = small_bed().state();
  s.springs.clear();
  WorldConfig cfg = small_bed().config();
  cfg.material = m;
  cfg.effects = e;
  cfg.step.dt = 1e-4;
  World w(cfg);
  w.restore(s);
  return w;
}

void at_rest(World& w) {
  for (auto* v : {&w.particles().vx, &w.particles().vy, &w.particles().omega}) std::fill(v->begin(), v->end(), 0.0);
}

// Grains with both dashpots (γ_t = 20) and a friction too high for any
// contact to reach the Coulomb cap (see MovingGrainsEqualCratersTo1e9); the
// ball's friction `ball_mu`.
World damped_unsprung(double ball_mu) {
  Material m;
  m.grain.gamma_t = 20.0;
  m.grain.mu = 1000.0;
  m.projectile = m.grain;
  m.projectile.mu = ball_mu;
  Effects e;
  e.tangential_damping = true;
  return unsprung(m, e);
}

void random_velocities(World& w, double v, double spin, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (is_immobile(p.kind[i])) continue;
    p.vx[i] = v * u(rng);
    p.vy[i] = v * u(rng);
    p.omega[i] = spin * u(rng);
  }
}

// A scale for the force on each particle: its weight plus the magnitudes of
// every contact force on it (normal spring and both dashpots), i.e. what
// the summation rounds; the torque's scale is r times it.
std::vector<double> force_scale(const World& w) {
  const Particles& p = w.particles();
  const Box& box = w.config().box;
  const ContactLaw& law = w.config().material.grain;
  std::vector<double> scale(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    scale[i] += p.mass[i] * w.config().gravity;
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = box.wrap_dx(p.x[i] - p.x[j]), dy = p.y[i] - p.y[j];
      const double gap = std::hypot(dx, dy) - p.radius[i] - p.radius[j];
      if (gap >= 0.0) continue;
      const double m_eff = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
      const double v = std::hypot(p.vx[i] - p.vx[j], p.vy[i] - p.vy[j]) +
                       std::fabs(p.omega[i] * p.radius[i]) + std::fabs(p.omega[j] * p.radius[j]);
      const double f = law.kn * -gap + (law.gamma_n + law.gamma_t) * m_eff * v;
      scale[i] += f;
      scale[j] += f;
    }
  }
  return scale;
}

struct ForceAgreement {
  double worst = 0.0;       // largest |F_crater − F_LAMMPS| / scale over the mobile particles
  std::size_t compared = 0;
  std::string deck;         // the deck LAMMPS ran
};

// LAMMPS's forces at step 0 (`run 0`: its setup force, springs as stored,
// i.e. zero) against crater's on the same state. crater's first evaluation
// adds the step's spring increment k_t v_t dt to the stored spring (its
// kernel updates ξ before the force); at a vanishing step (dt = 1e-20,
// k_t v_t dt ~ 1e-16) it evaluates exactly the stored-spring force LAMMPS's
// setup does. Gravity is in both (fix gravity acts in LAMMPS's setup too).
ForceAgreement compare_forces(World w, const std::string& name) {
  ForceAgreement r;
  const fs::path dir = scratch(name);
  const LammpsScene scene = lammps_scene(w, LammpsDeckOptions{.steps = 0, .source = name});
  write_lammps_scene(dir.string(), scene);
  r.deck = scene.deck;
  run_lmp(dir, "-var dump_forces 1");
  const std::map<long, DumpedForce> lammps = read_force_dump(dir / "forces.txt");
  w.set_time_step(1e-20);
  w.evaluate_forces();
  const Particles& p = w.particles();
  const std::vector<double> scale = force_scale(w);
  EXPECT_EQ(lammps.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (is_immobile(p.kind[i])) continue;  // fix freeze zeroes the floor's force in LAMMPS
    const auto it = lammps.find(static_cast<long>(p.id[i]) + 1);
    if (it == lammps.end()) {
      ADD_FAILURE() << "atom " << p.id[i] + 1 << " is not in the dump";
      continue;
    }
    const DumpedForce& f = it->second;
    const double e = std::max({std::fabs(f.fx - p.fx[i]), std::fabs(f.fy - p.fy[i]),
                               std::fabs(f.torque - p.torque[i]) / p.radius[i]}) /
                     scale[i];
    r.worst = std::max(r.worst, e);
    ++r.compared;
  }
  return r;
}

}  // namespace

TEST(LammpsData, RoundTripGivesTheSameParticles) {
  World bed = small_bed();  // and a ball above it, so every kind is there
  bed.add(Kind::Projectile, 7.3, 40.0, 2.5, 2.0);
  const Particles& p = bed.particles();
  const fs::path dir = scratch("round_trip");
  write_lammps_data((dir / "bed.data").string(), lammps_data_of(p, bed.config().box));
  LammpsImportOptions options;  // the file's title says the types are crater's
  const LammpsData data = read_lammps_data((dir / "bed.data").string());
  ASSERT_TRUE(crater_types_in(data));
  options.fixed_types = {kLammpsFixedType};
  options.projectile_types = {kLammpsProjectileType};
  const LammpsImport imported = bed_from_lammps(data, options, "bed.data");
  const Particles& q = imported.bed.state.particles;
  ASSERT_EQ(q.size(), p.size());
  EXPECT_EQ(imported.bed.box.width, bed.config().box.width);
  EXPECT_EQ(imported.bed.box.x_min, bed.config().box.x_min);
  const auto relative = [](double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); };
  double worst_mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(q.id[i], p.id[i]) << i;
    ASSERT_EQ(q.kind[i], p.kind[i]) << i;
    // Positions, radii and velocities are written with 17 digits: exact.
    EXPECT_EQ(q.x[i], p.x[i]) << i;
    EXPECT_EQ(q.y[i], p.y[i]) << i;
    EXPECT_EQ(q.radius[i], p.radius[i]) << i;
    if (!is_immobile(p.kind[i])) {
      EXPECT_EQ(q.vy[i], p.vy[i]) << i;
    }
    // Mass goes through density = m / (pi r^2) and back: a rounding or two.
    worst_mass = std::max(worst_mass, relative(q.mass[i], p.mass[i]));
    EXPECT_LT(relative(q.inertia[i], p.inertia[i]), 1e-12) << i;
  }
  EXPECT_LT(worst_mass, 1e-12);
  EXPECT_TRUE(imported.bed.state.springs.empty()) << "a data file carries no springs";
  // The bed file it makes reads back whole (checksum and value checks).
  write_bed_file((dir / "bed.bed").string(), imported.bed);
  EXPECT_EQ(read_bed_file((dir / "bed.bed").string()).state.particles.size(), p.size());
}

TEST(LammpsData, FloorWallBecomesARowOfFixedGrainsBelowIt) {
  const std::string text = two_atoms("1 1 1.0 1.2732395447351628 5.0 1.5 0\n2 1 1.0 1.2732395447351628 6.0 1.5 0\n");
  LammpsImportOptions options;
  options.floor_y = 1.0;
  options.floor_diameter = 1.0;
  const LammpsImport r = bed_from_lammps(parse_lammps_data(text, "wall.data"), options, "wall.data");
  const Particles& p = r.bed.state.particles;
  ASSERT_EQ(p.size(), 12u);  // two grains and ten floor grains across the 10-wide box
  for (std::size_t i = 2; i < p.size(); ++i) {
    EXPECT_EQ(p.kind[i], Kind::Fixed);
    EXPECT_DOUBLE_EQ(p.y[i] + p.radius[i], 1.0) << "the row's tops at the wall";
  }
  EXPECT_EQ(p.kind[0], Kind::Grain);
  // Velocities: none in the file, so zero; the report says what was done.
  EXPECT_EQ(p.vx[0], 0.0);
  std::string report;
  for (const auto& line : r.report) report += line + "\n";
  EXPECT_TRUE(contains(report, "10 fixed grains")) << report;
  EXPECT_TRUE(contains(report, "x is taken as periodic")) << report;
  EXPECT_TRUE(contains(report, "no Velocities section")) << report;
  // A grain whose centre is below the wall cannot have rested on it.
  options.floor_y = 1.6;
  EXPECT_THROW(bed_from_lammps(parse_lammps_data(text, "wall.data"), options, "wall.data"), LammpsDataError);
}

TEST(LammpsData, DensityIsMassPerArea) {
  // Density 1 (mass/area) at d = 2: m = pi; crater keeps it and says the
  // density is not its unit 4/pi.
  const std::string text = two_atoms("1 1 2.0 1.0 5.0 1.5 0\n2 1 1.0 1.2732395447351628 7.0 1.5 0\n");
  const LammpsImport r = bed_from_lammps(parse_lammps_data(text, "d.data"), {}, "d.data");
  EXPECT_NEAR(r.bed.state.particles.mass[0], std::numbers::pi, 1e-15);
  EXPECT_NEAR(r.bed.state.particles.mass[1], 1.0, 1e-15);
  std::string report;
  for (const auto& line : r.report) report += line + "\n";
  EXPECT_TRUE(contains(report, "not crater's 4/pi")) << report;
}

TEST(LammpsData, VelocitiesAreRead) {
  const std::string text = two_atoms() + "\nVelocities\n\n1 0.5 -0.25 0 0 0 2.0\n2 0 0 0 0 0 0\n";
  const LammpsData d = parse_lammps_data(text, "v.data");
  ASSERT_TRUE(d.has_velocities);
  LammpsImportOptions o;
  o.fixed_types = {2};
  const Particles& p = bed_from_lammps(d, o, "v.data").bed.state.particles;
  EXPECT_EQ(p.vx[0], 0.5);
  EXPECT_EQ(p.vy[0], -0.25);
  EXPECT_EQ(p.omega[0], 2.0);
  EXPECT_EQ(p.kind[1], Kind::Fixed);
}

TEST(LammpsData, BadFilesAreRefusedWithFileAndLine) {
  // Missing Atoms section.
  EXPECT_TRUE(contains(error_of("t\n\n2 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n-0.5 0.5 zlo zhi\n"),
                       "bad.data: no Atoms section"));
  // Wrong atom style, by its hint and by its columns.
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 1 0 5 1 0\n2 1 1 0 6 1 0\n").replace(
                           two_atoms().find("# sphere"), 8, "# atomic")),
                       "bad.data:9: Atoms # atomic: atom_style atomic"));
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 5.0 1.0 0.0\n2 1 6.0 1.0 0.0\n")), "bad.data:11: 5 columns"));
  // Atom count mismatch: fewer and more lines than the header says.
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 1.0 1.0 5.0 1.0 0\n")), "ends after 1 lines; the header says 2"));
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 1.0 1.0 5.0 1.0 0\n2 1 1.0 1.0 6.0 1.0 0\n3 1 1.0 1.0 7.0 1.0 0\n")),
                       "bad.data:13: the Atoms section has more than the header's 2 atoms"));
  // Bad numbers, each named with its line.
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 1.0 1.0 5.0 1.0 0\n2 1 1.0 1.0 6.0x 1.0 0\n")),
                       "bad.data:12: x '6.0x' is not a finite number"));
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 1.0 1.0 5.0 nan 0\n2 1 1.0 1.0 6.0 1.0 0\n")),
                       "bad.data:11: y 'nan' is not a finite number"));
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 -1.0 1.0 5.0 1.0 0\n2 1 1.0 1.0 6.0 1.0 0\n")),
                       "bad.data:11: diameter -1.0"));
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 1.0 1.0 5.0 1.0 0\n2 3 1.0 1.0 6.0 1.0 0\n")),
                       "bad.data:12: atom type 3 is not in 1..2"));
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 1.0 1.0 5.0 1.0 0\n1 1 1.0 1.0 6.0 1.0 0\n")),
                       "bad.data:12: atom id 1 appears twice"));
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 1.0 1.0 5.0 1.0 0.5\n2 1 1.0 1.0 6.0 1.0 0\n")),
                       "bad.data:11: z = 0.5"));
  EXPECT_TRUE(contains(error_of(two_atoms("1 1 1.0 1.0 5.0 1.0 0\n2 1 1.0 1.0 6.0 1.0 0\n", "2 atomz\n2 atom types\n")),
                       "bad.data:3: unknown header line"));
  EXPECT_TRUE(contains(error_of(two_atoms() + "\nVelocities\n\n1 0 0 0 0 0 0\n7 0 0 0 0 0 0\n"),
                       "bad.data:17: atom id 7 is not in the Atoms section"));
  EXPECT_TRUE(contains(error_of(two_atoms() + "\nBonds\n\n1 1 1 2\n"), "section 'Bonds' is not supported"));
  // A non-periodic x, as the title says it, is refused by the import.
  const LammpsData open_x = parse_lammps_data("t boundary f m p\n" + two_atoms().substr(6), "open.data");
  EXPECT_EQ(open_x.boundary, "f m p");
  try {
    bed_from_lammps(open_x, {}, "open.data");
    ADD_FAILURE() << "a non-periodic x was accepted";
  } catch (const LammpsDataError& e) {
    EXPECT_TRUE(contains(e.what(), "open.data: boundary f m p: x is not periodic")) << e.what();
  }
  // The input's boundary, given as an option, overrides the title's.
  LammpsImportOptions shrink;
  shrink.boundary = "s m p";
  EXPECT_THROW(bed_from_lammps(parse_lammps_data("t boundary p m p\n" + two_atoms().substr(6), "p.data"), shrink,
                               "p.data"),
               LammpsDataError);
  LammpsImportOptions o;
  o.fixed_types = {5};
  EXPECT_THROW(bed_from_lammps(parse_lammps_data(two_atoms(), "t.data"), o, "t.data"), LammpsDataError);
}

// ---- The same forces ---------------------------------------------------------

// The forces are compared per particle against a scale of what the sum
// adds up (weight plus every contact force's magnitude, force_scale), to
// 1e-9. Measured: 1.7e-11 at rest, 3e-12 moving. At rest the overlaps are
// ~1e-5 of a diameter, so δ = r_i + r_j − |x_i − x_j| loses five digits to
// cancellation, and LAMMPS forms x_i − x_j across the periodic seam from a
// ghost's rounded x + L where crater takes the minimum image of x_i − x_j.

// The bed at rest: normal springs on the real overlaps of a prepared bed,
// gravity on every mobile grain with LAMMPS's masses (the 2d density fix),
// the floor frozen. pair_style gran/hooke/history.
TEST(LammpsForces, BedAtRestEqualsCratersTo1e9) {
  if (!have_lmp()) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH; setup.sh installs it";
  World w = unsprung(Material{}, Effects{});
  at_rest(w);
  const ForceAgreement a = compare_forces(w, "forces_at_rest");
  EXPECT_TRUE(contains(a.deck, "pair_style      gran/hooke/history")) << a.deck;
  EXPECT_GT(a.compared, 390u);
  EXPECT_LT(a.worst, 1e-9);
  std::printf("forces at rest: worst |dF|/scale = %.3g over %zu grains\n", a.worst, a.compared);
}

// Moving grains: the normal dashpot with m_eff (m_free against the frozen
// floor), a tangential dashpot γ_t = 20 from translation and rotation, and
// the torques. μ = 1000 keeps every contact off the Coulomb cap: with a zero
// spring LAMMPS's gran/hooke/history drops the whole tangential force of a
// contact over the cap (`fs1 = fs2 = fs3 = 0` when shrmag = 0), where crater
// keeps it on the cap.
TEST(LammpsForces, MovingGrainsEqualCratersTo1e9) {
  if (!have_lmp()) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH; setup.sh installs it";
  World w = damped_unsprung(1000.0);
  random_velocities(w, 0.1, 0.2, 7);
  const ForceAgreement a = compare_forces(w, "forces_moving");
  EXPECT_TRUE(contains(a.deck, "gran/hooke/history 200000 57142.85714285713")) << a.deck;
  EXPECT_LT(a.worst, 1e-9);
  std::printf("forces moving: worst |dF|/scale = %.3g over %zu grains\n", a.worst, a.compared);
}

// A ball pressed into the bed with a friction of its own (crater's
// impact.ball_mu): gran/hooke/history has one xmu for all pairs, so the deck
// runs two instances of it under pair_style hybrid; the forces and torques
// (the ball's included) are still crater's. (pair_style granular, the other
// way to per-type coefficients, puts the torque arm at r − δ/2: 5e-5 off
// here.)
TEST(LammpsForces, BallWithItsOwnFrictionEqualsCratersTo1e9) {
  if (!have_lmp()) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH; setup.sh installs it";
  World w = damped_unsprung(500.0);
  ImpactSpec spec;
  spec.diameter = 6.0;
  BallPlacement ball = place_ball(w, spec);
  ball.y -= 0.02;  // pressed in: overlaps of up to 0.02
  add_ball(w, ball);
  random_velocities(w, 0.1, 0.2, 8);
  const ForceAgreement a = compare_forces(w, "forces_ball");
  EXPECT_TRUE(contains(a.deck, "pair_style      hybrid gran/hooke/history")) << a.deck;
  EXPECT_TRUE(contains(a.deck, "pair_coeff      * 3 gran/hooke/history 2")) << a.deck;
  EXPECT_LT(a.worst, 1e-9);
  std::printf("forces with a ball: worst |dF|/scale = %.3g over %zu particles\n", a.worst, a.compared);
}

// ---- The same impact -----------------------------------------------------------

namespace {

// The small bed struck by a ball placed as run_impact places it
// (place_ball), both engines from one state with every spring at zero.
struct Drop {
  World world;
  double surface = 0.0;
};

Drop drop_world(double diameter, double v0, double ball_mu, bool friction) {
  Material m;
  m.grain.mu = 0.3;
  m.projectile = m.grain;
  m.projectile.mu = ball_mu;
  ImpactControl control;
  WorldState s = small_bed().state();
  s.springs.clear();
  Effects e;
  e.friction = friction;
  Drop d{impact_world(s, small_bed().config().box, m, e, control), 0.0};
  at_rest(d.world);
  ImpactSpec spec;
  spec.diameter = diameter;
  spec.v0 = v0;
  const BallPlacement ball = place_ball(d.world, spec);
  d.surface = ball.release_level();
  add_ball(d.world, ball);
  return d;
}


struct TrackAgreement {
  double worst_s = 0.0, worst_s_dot = 0.0;  // largest |crater − LAMMPS|
  double worst_kg = 0.0;  // largest |ΔK_g| over the largest K_g of the run (it starts at 0)
  double speed_lost = 0.0;  // v0 − ṡ at the end: how much of the collision the comparison covers
  std::size_t rows = 0;
};

// Both engines from one state for `steps` steps of 1e-4; crater's ball (s,
// ṡ) and grains' kinetic energy against the track LAMMPS printed.
TrackAgreement compare_tracks(Drop d, std::uint64_t steps, double v0, const std::string& name) {
  const fs::path dir = scratch(name);
  LammpsDeckOptions o;
  o.steps = steps;
  o.sample_interval = 0.01;  // a row every 100 steps
  o.surface = d.surface;
  o.source = name;
  write_lammps_scene(dir.string(), lammps_scene(d.world, o));
  run_lmp(dir, "");
  const std::vector<LammpsTrackRow> lammps = read_lammps_track((dir / "track.txt").string());
  EXPECT_EQ(lammps.size(), steps / 100 + 1);
  std::uint32_t ball = 0;
  double radius = 0.0;
  for (std::size_t i = 0; i < d.world.particles().size(); ++i)
    if (d.world.particles().kind[i] == Kind::Projectile) ball = d.world.particles().id[i], radius = d.world.particles().radius[i];
  TrackAgreement a;
  double kg_peak = 0.0;
  for (std::size_t k = 0; k < lammps.size(); ++k) {
    if (k > 0) d.world.run(100);
    const Particles& p = d.world.particles();
    const auto b = d.world.index_of(ball);
    const double s = d.surface - (p.y[b] - radius), s_dot = -p.vy[b];
    double kg = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::Grain)
        kg += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) + 0.5 * p.inertia[i] * p.omega[i] * p.omega[i];
    EXPECT_NEAR(lammps[k].t, d.world.time() - small_bed().time(), 1e-9);
    a.worst_s = std::max(a.worst_s, std::fabs(lammps[k].s - s));
    a.worst_s_dot = std::max(a.worst_s_dot, std::fabs(lammps[k].s_dot - s_dot));
    a.worst_kg = std::max(a.worst_kg, std::fabs(lammps[k].grain_kinetic_trans + lammps[k].grain_kinetic_rot - kg));
    kg_peak = std::max(kg_peak, kg);
    a.speed_lost = v0 - s_dot;
    ++a.rows;
  }
  a.worst_kg /= kg_peak;
  return a;
}

}  // namespace

// How far the two engines agree, and why. Both integrate by velocity Verlet
// from the same state, so they differ only by the order of floating-point
// operations (force summation, the minimum image of a ghost atom, masses a
// rounding apart) and, with friction, by how they discretise the tangential
// spring. Chaos amplifies any difference: on the committed bed, two crater
// runs whose grains differ by one ulp in x part in the ball's speed by 1e-11
// at 2,000 steps of this drop (D_b = 4, v0 = 3 on the 400-grain bed; 3e-11
// with friction), 1e-9 at 3,000 and 3e-4 at 6,000 (frictionless). The
// comparisons therefore stop at 2,000 steps (0.2 time units: the first
// collision, the ball loses ~2.4 of its 3 sqrt(g d_g)).
//
// Without friction LAMMPS and crater agree to roundoff: measured 6.0e-13 in
// s, 2.1e-11 in ṡ and 5.2e-11 of the peak in the grains' kinetic energy K_g
// over the 2,000 steps; the bounds, 1e-10, 1e-9 and 1e-8, leave two orders
// of magnitude for other machines and compilers.
TEST(LammpsTrajectory, FrictionlessImpactAgreesToRoundoff) {
  if (!have_lmp()) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH; setup.sh installs it";
  const TrackAgreement a = compare_tracks(drop_world(4.0, 3.0, 0.3, false), 2000, 3.0, "track_frictionless");
  EXPECT_EQ(a.rows, 21u);
  EXPECT_GT(a.speed_lost, 0.5) << "the comparison must cover the collision";
  EXPECT_LT(a.worst_s, 1e-10);
  EXPECT_LT(a.worst_s_dot, 1e-9);
  EXPECT_LT(a.worst_kg, 1e-8);
  std::printf("frictionless track: |ds| %.3g, |ds_dot| %.3g, |dK_g|/max K_g %.3g over 2000 steps\n", a.worst_s,
              a.worst_s_dot, a.worst_kg);
}

// With friction they differ systematically, if slightly, from the first
// collision on: 1.9e-9 in s and 4.4e-8 in ṡ after 100 steps. That is not the
// springs' history (both start every spring at zero here) nor the release
// (the frictionless drop, from the same release, agrees to 6e-13). It
// scales as dt²: 1.9e-9, 4.8e-10 and 1.2e-10 in s after 0.01 time units at
// dt = 1e-4, 5e-5 and 2.5e-5 (the same with μ = 1000, no contact sliding),
// so the engines discretise the frictional contact differently at the
// integrator's own order. (LAMMPS also projects its 3-vector spring onto
// the new tangent plane each step, shrinking it by cos dθ where crater
// carries its scalar ξ rigidly along t = ẑ × n; that part would scale as
// dt, and is not the leading one here.) Chaos then multiplies it by ~1e4
// over the 2,000 steps, as it does a one-ulp nudge, most of it when the
// ball, having bounced off the bed, lands again at t = 0.13: 2e-8 in s at
// t = 0.12, 1.05e-5 by 0.19. Measured on the committed bed: 1.05e-5 in s,
// 5.3e-4 in ṡ and 2.2e-4 of the peak in K_g (at dt = 5e-5: 1.3e-7, 8.7e-6
// and 4.9e-5). The bounds, 1e-4, 5e-3 and 2e-3, are ten times those. (The
// ball's friction differs from the grains', so the deck runs two
// gran/hooke/history instances under pair_style hybrid.)
TEST(LammpsTrajectory, ImpactWithFrictionAgrees) {
  if (!have_lmp()) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH; setup.sh installs it";
  const TrackAgreement a = compare_tracks(drop_world(4.0, 3.0, 0.5, true), 2000, 3.0, "track_friction");
  EXPECT_EQ(a.rows, 21u);
  EXPECT_GT(a.speed_lost, 0.5) << "the comparison must cover the collision";
  EXPECT_LT(a.worst_s, 1e-4);
  EXPECT_LT(a.worst_s_dot, 5e-3);
  EXPECT_LT(a.worst_kg, 2e-3);
  std::printf("frictional track: |ds| %.3g, |ds_dot| %.3g, |dK_g|/max K_g %.3g over 2000 steps\n", a.worst_s,
              a.worst_s_dot, a.worst_kg);
}

// The deck dumps its trajectory in crater's own dump columns, so the two
// engines' runs open side by side (in OVITO, or line by line): the same
// frictionless drop run 2,000 steps by both, snapshots every 1,000. At step
// 0 LAMMPS's dump holds exactly the state crater exported (every double of
// the data file and the dump reads back exactly); at 1,000 and 2,000 the two
// dumps hold the same atoms (ids, types, radii) at positions that agree to
// roundoff, as the ball's track does (FrictionlessImpactAgreesToRoundoff):
// measured 8.5e-11 in x, y (the grains the ball strikes, through a chain of
// collisions, part further than the ball itself); the bound, 1e-8.
TEST(LammpsTrajectory, TheDecksDumpsAreCratersDumpsOfTheSameRun) {
  if (!have_lmp()) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH; setup.sh installs it";
  Drop d = drop_world(4.0, 3.0, 0.3, false);
  const fs::path dir = scratch("deck_trajectory");
  LammpsDeckOptions o;
  o.steps = 2000;
  o.trajectory_interval = 1000 * d.world.dt();
  o.surface = d.surface;
  write_lammps_scene(dir.string(), lammps_scene(d.world, o));
  run_lmp(dir, "");
  double worst = 0.0;
  for (std::uint64_t step : {0u, 1000u, 2000u}) {
    if (step > 0) d.world.run(1000);
    const fs::path file = dir / "dump" / ("particles_" + std::to_string(step) + ".lammpstrj");
    ASSERT_TRUE(fs::exists(file)) << file;
    const LammpsDumpFrame lammps = read_lammps_dump(file.string()).at(0);
    const LammpsDumpFrame crater =
        parse_lammps_dump(lammps_dump_text(d.world, step, static_cast<double>(step) * d.world.dt()), "crater").at(0);
    EXPECT_EQ(lammps.columns, crater.columns);
    EXPECT_EQ(lammps.step, step);
    ASSERT_TRUE(lammps.has_time);
    EXPECT_NEAR(lammps.time, crater.time, 1e-12);
    EXPECT_EQ(lammps.bounds, crater.bounds);
    ASSERT_EQ(lammps.atoms.size(), crater.atoms.size());
    for (const char* same : {"id", "type", "radius", "z", "vz"}) EXPECT_EQ(lammps.values(same), crater.values(same)) << same;
    for (const char* column : {"x", "y", "vx", "vy", "omegaz"}) {
      const std::vector<double> a = lammps.values(column), b = crater.values(column);
      if (step == 0) {
        EXPECT_EQ(a, b) << column << " at step 0";
      }
      // x across the periodic seam: LAMMPS wraps a grain into the box when it reneighbours, crater when it rebuilds.
      const double period = std::string(column) == "x" ? lammps.xhi - lammps.xlo : 0.0;
      if (std::string(column) == "x" || std::string(column) == "y")
        for (std::size_t k = 0; k < a.size(); ++k)
          worst = std::max(worst, std::fabs(period > 0 ? std::remainder(a[k] - b[k], period) : a[k] - b[k]));
    }
  }
  EXPECT_LT(worst, 1e-8);
  std::printf("deck trajectory: worst |dx|, |dy| between the two engines' dumps %.3g over 2000 steps\n", worst);
}

// ---- The commands: crater import lammps, crater export lammps, a crosscheck run ----

namespace {

// One bed cache for the command tests: the quick bed is prepared once (~5 s).
std::string cli_cache() {
  return "CRATER_CACHE=" + (fs::temp_directory_path() / "crater_lammps_cli_cache").string();
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(LammpsCli, ImportRefusesABadDataFileAndWritesNothing) {
  const fs::path dir = scratch("cli_bad");
  std::ofstream(dir / "bad.data") << two_atoms("1 1 1.0 1.0 5.0 1.0 0\n");  // the header says 2 atoms
  const crater::test::CommandResult r =
      crater::test::run_crater("import lammps " + (dir / "bad.data").string() + " --out " + (dir / "bed.bed").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, (dir / "bad.data").string() + ":12: the Atoms section (line 9) ends after 1 lines"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "bed.bed"));
}

// Export an impact, import its data file, strike the imported bed
// (impact.bed_file): the ball exported with it is removed first.
TEST(LammpsCli, ExportImportAndStrikeTheImportedBed) {
  const fs::path dir = scratch("cli_round");
  const std::string recipe = "tests/recipes/small_crosscheck.toml";
  // An explicit run.dt, to find it in the deck (the default, "auto", is t_c/20 of the bed's lightest grain).
  const crater::test::CommandResult e = crater::test::run_crater(
      "export lammps " + recipe + " --set run.dt=0.0001 --out " + (dir / "scene").string(), cli_cache());
  ASSERT_EQ(e.code, 0) << e.output;
  EXPECT_TRUE(contains(e.output, "pair_style gran/hooke/history")) << e.output;
  EXPECT_TRUE(contains(e.output, "LAMMPS starts every tangential spring at zero")) << e.output;
  EXPECT_TRUE(contains(e.output, "mpirun -np N lmp -in in.scene")) << e.output;
  const std::string deck = read_all(dir / "scene" / "in.scene");
  EXPECT_TRUE(contains(deck, "fix             frz floor freeze")) << deck;
  EXPECT_TRUE(contains(deck, "timestep        0.0001")) << deck;
  const LammpsData data = read_lammps_data((dir / "scene" / "scene.data").string());
  EXPECT_EQ(data.atoms.size(), 1031u);  // 1,000 grains, 30 floor grains, the ball

  const crater::test::CommandResult i = crater::test::run_crater(
      "import lammps " + (dir / "scene" / "scene.data").string() + " --out " + (dir / "imported.bed").string());
  ASSERT_EQ(i.code, 0) << i.output;
  EXPECT_TRUE(contains(i.output, "atom type 3: 1 atoms -> the projectile")) << i.output;
  EXPECT_TRUE(contains(i.output, "crater's unit")) << i.output;

  std::ofstream(dir / "strike.toml") << "kind = \"impact\"\nname = \"strike\"\n[impact]\nbed_file = \"imported.bed\"\n"
                                        "diameter = 6.0\nv0 = 2.0\n[run]\nmax_time = 0.2\n";
  const crater::test::CommandResult s = crater::test::run_crater(
      "run " + (dir / "strike.toml").string() + " --out " + (dir / "strike").string(), cli_cache());
  ASSERT_EQ(s.code, 0) << s.output;
  EXPECT_TRUE(contains(s.output, "removed the ball of an earlier run")) << s.output;
  const std::string summary = read_all(dir / "strike" / "summary.json");
  EXPECT_TRUE(contains(summary, "\"removed_projectiles\": 1")) << summary;
  EXPECT_TRUE(contains(summary, "imported.bed")) << summary;
  EXPECT_TRUE(fs::exists(dir / "strike" / "track.csv"));
}

// An oblique ball (impact.angle) goes to LAMMPS with both components of its
// release velocity, v0 (sin θ, −cos θ), in scene.data's Velocities, which
// the deck reads and never resets (where lmp is installed, its track says
// so); importing the file back keeps them.
TEST(LammpsCli, ExportedObliqueBallCarriesBothVelocityComponents) {
  const fs::path dir = scratch("cli_oblique");
  const crater::test::CommandResult e =
      crater::test::run_crater("export lammps tests/recipes/small_crosscheck.toml --set impact.angle=30.0 --out " +
                                   (dir / "scene").string(),
                               cli_cache());
  ASSERT_EQ(e.code, 0) << e.output;
  EXPECT_TRUE(contains(e.output, "moving at v0 = 4 at 30 degrees from straight down (vx = 2, vy = -3.4641"))
      << e.output;
  const std::string deck = read_all(dir / "scene" / "in.scene");
  EXPECT_FALSE(contains(deck, "\nvelocity ")) << "no velocity command overrides the data file's" << deck;
  const double vx = 4.0 * std::sin(3.14159265358979323846 / 6.0), vy = -4.0 * std::cos(3.14159265358979323846 / 6.0);
  const LammpsData data = read_lammps_data((dir / "scene" / "scene.data").string());
  ASSERT_TRUE(data.has_velocities);
  std::size_t balls = 0;
  for (const LammpsAtom& a : data.atoms) {
    if (a.type != kLammpsProjectileType) continue;
    ++balls;
    EXPECT_NEAR(a.vx, vx, 1e-12);
    EXPECT_NEAR(a.vy, vy, 1e-12);
  }
  EXPECT_EQ(balls, 1u);
  // LAMMPS itself starts the ball so and carries it toward +x (200 steps, 0.04 time units).
  if (have_lmp()) {
    run_lmp(dir / "scene", "-var steps 200 -var traj_every 0");
    const std::vector<LammpsTrackRow> track = read_lammps_track((dir / "scene" / "track.txt").string());
    ASSERT_GE(track.size(), 2u);
    EXPECT_NEAR(track.front().vx, vx, 1e-12);
    EXPECT_NEAR(track.front().vy, vy, 1e-12);
    EXPECT_GT(track.back().x - track.front().x, 0.5 * vx * track.back().t) << "toward +x";
  }

  const crater::test::CommandResult i = crater::test::run_crater(
      "import lammps " + (dir / "scene" / "scene.data").string() + " --out " + (dir / "imported.bed").string());
  ASSERT_EQ(i.code, 0) << i.output;
  const BedFile bed = read_bed_file((dir / "imported.bed").string());
  const Particles& p = bed.state.particles;
  balls = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.kind[k] != Kind::Projectile) continue;
    ++balls;
    EXPECT_NEAR(p.vx[k], vx, 1e-12);
    EXPECT_NEAR(p.vy[k], vy, 1e-12);
  }
  EXPECT_EQ(balls, 1u);
}

TEST(LammpsCli, CrosscheckWithoutLammpsIsRefusedBeforeRunning) {
  const fs::path out = scratch("cli_no_lmp") / "run";
  const crater::test::CommandResult r =
      crater::test::run_crater("run tests/recipes/small_crosscheck.toml --out " + out.string() +
                                   " --set lammps.executable=no_such_lammps",
                               cli_cache());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "lammps.executable = \"no_such_lammps\": not found on PATH")) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing runs, nothing is written";
}

// The small cross-check recipe on the committed quick bed
// (tests/data/quick_bed.bed): the same impact in both engines, both starting
// with every spring at zero. The runs (2,250 steps of t_c/20) are past the
// first collision, where chaos has taken the two apart (see
// LammpsTrajectory), so only the physics must agree: the final depths within
// 3 % (measured 0.31 % at t = 0.5: crater 1.2674, LAMMPS 1.2635; 0.49 % at
// dt = 1e-4; with the bed's springs kept in crater, 0.56 % and 1.25 %).
TEST(LammpsCli, CrosscheckRunsBothEnginesAndCompares) {
  if (!have_lmp()) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH; setup.sh installs it";
  const fs::path out = scratch("cli_crosscheck") / "run";
  const crater::test::CommandResult r = crater::test::run_crater(
      "run tests/recipes/small_crosscheck.toml --out " + out.string() + " --set lammps.zero_springs=true", cli_cache());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"tracks.png", "kinetic.png", "comparison.csv", "comparison.md", "crater_track.csv",
                        "lammps_track.csv", "lammps/in.scene", "lammps/log.lammps", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const crater::files::CsvTable csv = crater::files::read_csv_table(out / "comparison.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  ASSERT_EQ(csv.text(0, "engine"), "crater");
  ASSERT_EQ(csv.text(1, "engine"), "LAMMPS");
  const double d_crater = csv.number(0, "depth"), d_lammps = csv.number(1, "depth");
  EXPECT_GT(d_crater, 0.5);
  EXPECT_NEAR(d_lammps, d_crater, 0.03 * d_crater);
  // Same sampling, same duration: one row per 0.01 in each track.
  const auto lines = [&](const char* f) {
    const std::string text = read_all(out / f);
    return std::count(text.begin(), text.end(), '\n');
  };
  EXPECT_EQ(lines("crater_track.csv"), lines("lammps_track.csv"));
  EXPECT_TRUE(contains(read_all(out / "comparison.md"), "LAMMPS − crater: Δd")) << read_all(out / "comparison.md");
}
