// LAMMPS text dumps, the trajectory OVITO reads: a world written as a dump
// parses back to the same state, bit for bit (every id, type, position,
// velocity, radius and spin, atoms sorted by id), whatever order the
// neighbour rebuilds left the particles in; and a damaged dump is refused
// with its file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "sim/io/lammps_bed.hpp"
#include "sim/io/lammps_data.hpp"
#include "sim/io/lammps_dump.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/scratch_folder.hpp"

using namespace crater::sim;

namespace {
// The quick bed with a ball pressed into it and a rough-wall grain above,
// stepped so the particles are reordered and moving.
World moving_scene() {
  World w = crater::test::committed_bed("quick_bed");
  w.add(Kind::Projectile, 15.0, 33.5, 3.0, 2.0);
  w.add(Kind::Wall, 5.0, 45.0, 0.5, 1.0);
  w.run(300);
  return w;
}

std::string expect_refused(const std::string& text) {
  try {
    parse_lammps_dump(text, "bad.lammpstrj");
  } catch (const LammpsDataError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}
}  // namespace

TEST(LammpsDump, ADumpParsesBackToTheStateBitForBit) {
  const std::filesystem::path dir = crater::test::fresh_test_folder(std::filesystem::temp_directory_path(), "dump_");
  const World w = moving_scene();
  const std::string file = (dir / "particles_00000.lammpstrj").string();
  write_lammps_dump(file, w, 300, w.time());
  const std::vector<LammpsDumpFrame> frames = read_lammps_dump(file);
  ASSERT_EQ(frames.size(), 1u);
  const LammpsDumpFrame& f = frames[0];
  EXPECT_TRUE(f.has_time);
  EXPECT_EQ(f.time, w.time());
  EXPECT_EQ(f.step, 300u);
  EXPECT_EQ(f.bounds, "pp mm pp");
  EXPECT_EQ(f.xlo, w.config().box.x_min);
  EXPECT_EQ(f.xhi, w.config().box.x_min + w.config().box.width);
  std::string columns;
  for (const std::string& c : f.columns) columns += (columns.empty() ? "" : " ") + c;
  EXPECT_EQ(columns, kLammpsDumpColumns);
  const Particles& p = w.particles();
  ASSERT_EQ(f.atoms.size(), p.size());
  std::map<double, std::size_t> index_of_id;  // the dump's id (crater id + 1) -> the state's index
  for (std::size_t i = 0; i < p.size(); ++i) index_of_id[p.id[i] + 1.0] = i;
  const std::vector<double> id = f.values("id"), type = f.values("type"), x = f.values("x"), y = f.values("y"),
                            vx = f.values("vx"), vy = f.values("vy"), r = f.values("radius"),
                            w_z = f.values("omegaz"), z = f.values("z"), vz = f.values("vz");
  std::size_t out_of_order = 0, walls = 0;
  for (std::size_t k = 0; k < f.atoms.size(); ++k) {
    if (k > 0) {
      ASSERT_LT(id[k - 1], id[k]) << "sorted by id";
    }
    ASSERT_TRUE(index_of_id.count(id[k])) << id[k];
    const std::size_t i = index_of_id[id[k]];
    out_of_order += i != k;
    const int expected_type = p.kind[i] == Kind::Wall ? kLammpsWallType : lammps_type(p.kind[i]);
    walls += p.kind[i] == Kind::Wall;
    EXPECT_EQ(type[k], expected_type) << k;
    EXPECT_EQ(x[k], p.x[i]) << k;
    EXPECT_EQ(y[k], p.y[i]) << k;
    EXPECT_EQ(vx[k], p.vx[i]) << k;
    EXPECT_EQ(vy[k], p.vy[i]) << k;
    EXPECT_EQ(r[k], p.radius[i]) << k;
    EXPECT_EQ(w_z[k], p.omega[i]) << k;
    EXPECT_EQ(z[k], 0.0);
    EXPECT_EQ(vz[k], 0.0);
  }
  EXPECT_EQ(walls, 1u);
  // The rebuilds reordered the state, so the sort by id was exercised.
  EXPECT_GT(out_of_order, 0u);
  // Every particle is inside the box the dump declares.
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GT(p.y[i] - p.radius[i], f.ylo);
    EXPECT_LT(p.y[i] + p.radius[i], f.yhi);
  }
}

TEST(LammpsDump, ADamagedDumpIsRefusedWithItsLine) {
  const std::string good =
      "ITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp mm pp\n0 10\n-1 5\n-0.5 0.5\n"
      "ITEM: ATOMS id type x y z vx vy vz radius omegaz\n1 1 0.5 0.5 0 0 0 0 0.5 0\n2 1 1.5 0.5 0 0 0 0 0.5 0\n";
  // The one LAMMPS itself writes without ITEM: TIME reads, two frames in a file too.
  const std::vector<LammpsDumpFrame> two = parse_lammps_dump(good + good, "good.lammpstrj");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_FALSE(two[1].has_time);
  EXPECT_EQ(two[1].step, 7u);
  EXPECT_EQ(two[1].values("x")[1], 1.5);

  std::string e = expect_refused(good.substr(0, good.size() - 24));  // the last row cut short
  EXPECT_NE(e.find("bad.lammpstrj:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("numbers where 10 were expected"), std::string::npos) << e;
  e = expect_refused(good.substr(0, good.rfind("2 1 1.5")));  // a row missing
  EXPECT_NE(e.find("the file ends where an atom row was expected"), std::string::npos) << e;
  std::string bad_number = good;
  bad_number.replace(bad_number.find("1.5 0.5"), 3, "1.x");
  e = expect_refused(bad_number);
  EXPECT_NE(e.find("bad.lammpstrj:11: an atom row: '1.x' is not a finite number"), std::string::npos) << e;
  std::string no_bounds = good;
  no_bounds.replace(no_bounds.find("ITEM: BOX BOUNDS"), 16, "ITEM: BOX");
  e = expect_refused(no_bounds);
  EXPECT_NE(e.find("bad.lammpstrj:5: expected 'ITEM: BOX BOUNDS'"), std::string::npos) << e;
  std::string huge = good;
  huge.replace(huge.find("\n2\n"), 3, "\n99999999999\n");
  e = expect_refused(huge);
  EXPECT_NE(e.find("more than the file can hold"), std::string::npos) << e;
  e = expect_refused("");
  EXPECT_NE(e.find("no frame"), std::string::npos) << e;
}
