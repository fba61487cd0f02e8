#include "sim/io/lammps_deck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/io/atomic_file.hpp"
#include "sim/io/lammps_bed.hpp"
#include "sim/io/lammps_dump.hpp"

namespace crater::sim {

namespace {

// %.17g: every double reads back exactly.
std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// The law as the kernel applies it under `effects`: what is switched off is
// a zero coefficient for LAMMPS.
ContactLaw effective(ContactLaw law, const Effects& e) {
  if (!e.normal_damping) law.gamma_n = 0.0;
  if (!e.friction) law.kt = law.mu = law.gamma_t = 0.0;
  if (!e.tangential_damping) law.gamma_t = 0.0;
  return law;
}

bool same_law(const ContactLaw& a, const ContactLaw& b) {
  return a.kn == b.kn && a.kt == b.kt && a.gamma_n == b.gamma_n && a.gamma_t == b.gamma_t && a.mu == b.mu;
}

// gran/hooke/history's arguments: Kn Kt gamma_n gamma_t xmu dampflag.
std::string hooke_args(const ContactLaw& law) {
  return "gran/hooke/history " + num(law.kn) + " " + num(law.kt) + " " + num(law.gamma_n) + " " + num(law.gamma_t) +
         " " + num(law.mu) + " 1";
}

struct Atoms {
  std::int64_t ball_id = 0;     // 0: no ball
  double ball_radius = 0.0;
  std::int64_t reference_id = 0;  // the atom whose mass the deck checks
  double reference_mass = 0.0;
  std::size_t floor = 0, grains = 0;
};

Atoms survey(const Particles& p) {
  Atoms a;
  double far = -1.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::Projectile) {
      if (a.ball_id != 0) throw std::invalid_argument("the scene has more than one projectile; the deck tracks one ball");
      a.ball_id = static_cast<std::int64_t>(p.id[i]) + 1;
      a.ball_radius = p.radius[i];
    }
    a.floor += p.kind[i] == Kind::Fixed ? 1 : 0;
    a.grains += p.kind[i] == Kind::Grain ? 1 : 0;
    // At r = 3/4 the 2d and the 3d readings of the density give one mass, so
    // the check looks at the atom farthest from it.
    if (std::fabs(p.radius[i] - 0.75) > far) {
      far = std::fabs(p.radius[i] - 0.75);
      a.reference_id = static_cast<std::int64_t>(p.id[i]) + 1;
      a.reference_mass = p.mass[i];
    }
  }
  return a;
}

std::string header(const World& w, const LammpsDeckOptions& o, const Atoms& a) {
  std::string s;
  s += "# crater scene for LAMMPS";
  if (!o.source.empty()) s += ": " + o.source;
  s += "\n# (written by crater export lammps; docs/crosschecks.md, \"crater and LAMMPS\", says what is and is not the same)\n";
  s += "#\n#   lmp -in in.scene                    run it here, serially\n";
  s += "#   mpirun -np 4 lmp -in in.scene       the same scene on 4 MPI ranks\n";
  s += "#   -var steps N                        run N steps (default " + std::to_string(o.steps) + ")\n";
  s += "#   -var dump_forces 1                  also dump every atom's force and torque to forces.txt (at\n";
  s += "#                                       step 0 and every -var dump_every N steps; -var forces FILE)\n";
  s += "#   -var traj_every N                   a snapshot of the trajectory every N steps (0: none) into\n";
  s += "#                                       dump/particles_STEP.lammpstrj, the columns of crater's dumps\n";
  s += "#\n# " + std::to_string(w.particles().size()) + " atoms: type 1 free grains (" + std::to_string(a.grains) +
       "), type 2 the frozen floor (" + std::to_string(a.floor) + ")" +
       (a.ball_id ? ", type 3 the ball (atom " + std::to_string(a.ball_id) + ")" : std::string()) + ".\n";
  s += std::string("# The track file: ") + (a.ball_id ? kLammpsTrackColumns : kLammpsBedTrackColumns) +
       (a.ball_id ? " (s = " + num(o.surface) + " - (y - R): depth of the ball's lowest point, positive down)" : "") +
       "\n\n";
  return s;
}

std::string pair_lines(const World& w, std::vector<std::string>& notes) {
  const Effects& e = w.config().effects;
  const ContactLaw grain = effective(w.config().material.grain, e);
  const ContactLaw ball = effective(w.config().material.projectile, e);
  if (same_law(grain, ball)) {
    notes.push_back("contact law: pair_style " + hooke_args(grain) +
                    " (Kn Kt gamma_n gamma_t xmu dampflag): one law for every pair, as in crater");
    return "pair_style      " + hooke_args(grain) + "\npair_coeff      * *\n";
  }
  // gran/hooke/history has one xmu for all pairs and takes no per-type
  // coefficients; two instances under pair_style hybrid give the ball's
  // pairs (type 3 with anything) a law of their own, as crater's
  // material.projectile (pair_style granular would too, but it puts the
  // torque arm at the middle of the overlap, r - delta/2, where crater and
  // gran/hooke/history use r).
  notes.push_back("contact law: the ball's law differs from the grains' (ball mu " + num(ball.mu) + ", grains " +
                  num(grain.mu) +
                  "); gran/hooke/history has one xmu for every pair, so the deck runs two of it under "
                  "pair_style hybrid: instance 1 for grain, floor pairs, instance 2 for every pair with the ball");
  return "pair_style      hybrid " + hooke_args(grain) + " " + hooke_args(ball) +
         "\npair_coeff      1*2 1*2 gran/hooke/history 1\npair_coeff      * 3 gran/hooke/history 2\n";
}

// The variables a user may set on the command line (-var NAME VALUE).
std::string variables(const LammpsDeckOptions& o, std::uint64_t every, std::uint64_t traj_every) {
  std::string d;
  d += "variable        data index scene.data\n";
  d += "variable        steps index " + std::to_string(o.steps) + "\n";
  d += "variable        every index " + std::to_string(every) + "   # steps between rows of the track file\n";
  d += "variable        track index track.txt\n";
  d += "variable        dump_forces index 0\nvariable        forces index forces.txt\n";
  d += "variable        dump_every index 1000000000\n";
  d += "variable        traj_every index " + std::to_string(traj_every) + "   # steps between trajectory snapshots\n\n";
  return d;
}

// Units, box, the data file and the groups.
std::string system(const Box& box) {
  std::string d = "units           lj\ndimension       2\natom_style      sphere\n";
  d += std::string("boundary        ") + (box.periodic_x ? "p" : "m") +
       " m p    # y open and shrink-wrapped: an ejected grain is never lost\n";
  d += "atom_modify     map array   # the track reads the ball by its atom id\n";
  d += "comm_modify     vel yes\nnewton          on\n";
  d += "read_data       ${data}\n\n";
  d += "group           grains type 1\ngroup           floor type 2\ngroup           ball type 3\n";
  d += "group           mobile type 1 3\n\n";
  return d;
}

// Mass: density is mass per area in 2d; this LAMMPS may read it as 3d.
// Checked and fixed before the pair style exists: `set` with an atom-style
// variable refuses the values once a gran pair style is defined (29 Sep 2021).
std::string mass_check(const Atoms& a) {
  const std::string id = std::to_string(a.reference_id);
  std::string d = "# Mass check: atom " + id + " must have mass " + num(a.reference_mass) +
                  " (density pi r^2). A LAMMPS that reads\n";
  d += "# the 2d density column as a 3d density (4/3 pi r^3 rho: 29 Sep 2021 does) gets the masses reset\n";
  d += "# as discs from the density it read.\n";
  d += "compute         pa all property/atom radius omegaz\n";
  d += "variable        mref equal mass[" + id + "]\n";
  d += "variable        mbad equal \"abs(v_mref/" + num(a.reference_mass) + " - 1) > 1e-12\"\n";
  d += "variable        rho3d atom mass/(4.0/3.0*PI*c_pa[1]^3)\n";
  d += "compute         rmax all reduce max c_pa[1]   # thermo invokes it in the run 0 below, so c_pa is current\n";
  d += "thermo_style    custom step atoms c_rmax\n";
  d += "if              \"${mbad} == 1\" then &\n"
       "                \"print 'MASS CHECK: the density column was read as 3d; resetting masses with set density/disc'\" &\n"
       "                \"run 0 post no\" &\n"
       "                \"set group all density/disc v_rho3d\"\n";
  d += "print           \"MASS CHECK atom " + id + ": mass $(v_mref:%.17g), expected " + num(a.reference_mass) +
       "\"\n\n";
  return d;
}

// The contact law, neighbour lists, step, floor, gravity and integrator.
std::string physics(const WorldConfig& c, const Atoms& a, const std::string& pair, double g) {
  std::string d = "# F_n = k_n delta - gamma_n m_eff v_n; F_t = -k_t xi - gamma_t m_eff v_t, |F_t| <= mu |F_n|.\n";
  d += "# gamma_t is written explicitly: LAMMPS reads NULL as gamma_n/2, crater's default is 0.\n";
  d += pair;
  // A ball makes `bin` size every bin for its cutoff; `multi` bins by size.
  d += "neighbor        " + num(c.step.skin) + (a.ball_id ? " multi" : " bin") + "\n";
  d += "neigh_modify    delay 0 every 1 check yes exclude type 2 2\n";
  d += "timestep        " + num(c.step.dt) + "\n\n";
  d += "# The floor is frozen (never integrated, zero force); fix freeze also makes the gran\n";
  d += "# pair styles take m_eff = m_free for a contact with it, as crater's immobile partner.\n";
  d += "fix             frz floor freeze\n";
  if (g != 0.0) d += "fix             grav mobile gravity " + num(g) + " vector 0 -1 0\n";
  d += "fix             integ mobile nve/sphere disc\nfix             e2d all enforce2d\n\n";
  return d;
}

// The track file (the ball, by its atom id, and the grains' kinetic
// energy with disc inertia), the optional force dump, thermo and the run.
std::string track_and_run(const Atoms& a, double surface, std::uint64_t every) {
  std::string d = "variable        t equal step*dt\n";
  d += "variable        erot atom 0.25*mass*c_pa[1]^2*c_pa[2]^2   # disc: I = m r^2 / 2\n";
  d += "compute         keg grains ke\ncompute         kegr grains reduce sum v_erot\n";
  std::string row = "$(v_t:%.17g)";
  if (a.ball_id) {
    const std::string id = std::to_string(a.ball_id);
    d += "variable        s equal " + num(surface) + "-(y[" + id + "]-" + num(a.ball_radius) + ")\n";
    d += "variable        sdot equal -vy[" + id + "]\n";
    d += "variable        sddot equal -fy[" + id + "]/mass[" + id + "]\n";
    d += "variable        bx equal x[" + id + "]\nvariable        by equal y[" + id + "]\n";
    d += "variable        bvx equal vx[" + id + "]\nvariable        bvy equal vy[" + id + "]\n";
    for (const char* v : {"s", "sdot", "sddot", "bx", "by", "bvx", "bvy"}) row += std::string(" $(v_") + v + ":%.17g)";
  }
  row += " $(c_keg:%.17g) $(c_kegr:%.17g)";
  d += "fix             trk all print ${every} \"" + row + "\" file ${track} screen no title \"" +
       (a.ball_id ? kLammpsTrackColumns : kLammpsBedTrackColumns) + "\"\n";
  d += "if              \"${dump_forces} == 1\" then &\n"
       "                \"dump frc all custom ${dump_every} ${forces} id type fx fy tqz\" &\n"
       "                \"dump_modify frc format float %.17g sort id\"\n";
  // One file per snapshot, as crater captures them, sorted by id with
  // every digit a double has, so the two engines' runs compare line by line.
  d += std::string("if              \"${traj_every} > 0\" then &\n"
                   "                \"shell mkdir dump\" &\n"
                   "                \"dump trj all custom ${traj_every} dump/particles_*.lammpstrj ") +
       kLammpsDumpColumns + "\" &\n" +
       "                \"dump_modify trj format float %.17g sort id time yes\"\n";
  d += "thermo_style    custom step time atoms c_keg c_kegr cpu\nthermo          " + std::to_string(every * 100) +
       "\nthermo_modify   flush yes\n";
  d += "run             ${steps}\n";
  return d;
}

}  // namespace

LammpsScene lammps_scene(const World& w, const LammpsDeckOptions& o) {
  LammpsScene scene;
  const WorldConfig& c = w.config();
  scene.data = lammps_data_of(w.particles(), c.box);
  const Atoms a = survey(w.particles());
  std::vector<std::string>& notes = scene.notes;
  const std::string pair = pair_lines(w, notes);
  const double g = c.effects.gravity ? c.gravity : 0.0;
  const auto every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(o.sample_interval / c.step.dt)));
  const auto traj_every =
      o.trajectory_interval > 0.0
          ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(o.trajectory_interval / c.step.dt)))
          : std::uint64_t{0};
  scene.deck = header(w, o, a) + variables(o, every, traj_every) + system(c.box) + mass_check(a) + physics(c, a, pair, g) +
               track_and_run(a, o.surface, every);

  std::size_t springs = 0;
  for (const SpringMemory& s : w.state().springs) springs += s.xi != 0.0 ? 1 : 0;
  notes.push_back("gamma_t written explicitly (" + num(effective(c.material.grain, c.effects).gamma_t) +
                  "): LAMMPS reads NULL as gamma_n/2, crater's default is 0");
  notes.push_back("contact history: LAMMPS starts every tangential spring at zero (a data file carries none); the "
                  "crater scene carries " + std::to_string(springs) + " non-zero springs");
  notes.push_back("floor: " + std::to_string(a.floor) + " fixed grains as type 2 under fix freeze (m_eff = m_free)");
  notes.push_back("mass: checked on atom " + std::to_string(a.reference_id) +
                  " after read_data; a LAMMPS reading 2d densities as 3d gets set density/disc");
  notes.push_back("time step " + num(c.step.dt) + ", skin " + num(c.step.skin) + ", gravity " + num(g) + ", " +
                  std::to_string(o.steps) + " steps by default");
  return scene;
}

std::vector<LammpsTrackRow> read_lammps_track(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LammpsDataError(path + ": cannot open the track file LAMMPS should have written");
  std::vector<LammpsTrackRow> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;  // fix print's title line
    std::istringstream fields(line);
    LammpsTrackRow r;
    for (double* v : {&r.t, &r.s, &r.s_dot, &r.s_ddot, &r.x, &r.y, &r.vx, &r.vy, &r.grain_kinetic_trans,
                      &r.grain_kinetic_rot})
      if (!(fields >> *v))
        throw LammpsDataError(path + ":" + std::to_string(number) + ": expected the columns " + kLammpsTrackColumns);
    rows.push_back(r);
  }
  return rows;
}

void write_lammps_scene(const std::string& dir, const LammpsScene& scene) {
  const std::filesystem::path d(dir);
  write_lammps_data((d / "scene.data").string(), scene.data);
  write_file_atomic(d / "in.scene", scene.deck);
}

}  // namespace crater::sim
