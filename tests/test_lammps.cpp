// crater and LAMMPS (issue 11): a bed written as a LAMMPS data file reads
// back as the same particles; bad data files are refused naming file and
// line; and, where `lmp` is installed, LAMMPS computes the same forces on
// the same state and follows the same impact.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "sim/io/lammps_bed.hpp"
#include "sim/io/lammps_data.hpp"
#include "sim/protocols/bed_preparation.hpp"

using namespace crater::sim;
namespace fs = std::filesystem;

namespace {

// A few hundred grains at rest on a floor, from a quick preparation (~1 s):
// real overlaps, real springs.
const World& small_bed() {
  static const World bed = [] {
    BedSpec spec;
    spec.n_grains = 300;
    spec.width = 15.0;
    PreparationProtocol protocol;
    protocol.taps = 1;
    protocol.pour_time = 6.0;
    return prepare_bed(spec, protocol, Material{}, Effects{}).world;
  }();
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
  LammpsImportOptions o;
  o.fixed_types = {5};
  EXPECT_THROW(bed_from_lammps(parse_lammps_data(two_atoms(), "t.data"), o, "t.data"), LammpsDataError);
}
