// The VTK files ParaView opens: a world's particles and contact network
// written as .vtp with their .pvd collections, then read back by VTK's own
// XML reader (check_vtp.py, Debian's python3-vtk9): the declared numbers of
// points, cells and arrays, and every position, radius and normal force
// equal to the state's, bit for bit (raw Float64).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/core/contact_walk.hpp"
#include "sim/io/vtk_polydata.hpp"
#include "sim/protocols/bed_structure.hpp"
#include "tests/support/hex_double.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/shell.hpp"
#include "tests/support/scratch_folder.hpp"

using namespace crater::sim;

using crater::test::hex;

TEST(VtkPolyData, VtkReadsBackEveryPointCellAndArrayAsWritten) {
  const std::filesystem::path dir = crater::test::fresh_test_folder(std::filesystem::temp_directory_path(), "vtk_");
  World w = crater::test::committed_bed("quick_bed");
  w.add(Kind::Projectile, 15.0, 33.5, 3.0, 2.0);  // a ball pressed into the bed: its contacts too
  PvdCollection particles((dir / "particles.pvd").string()), contacts((dir / "contacts.pvd").string());
  for (int capture = 0; capture < 2; ++capture) {
    w.run(50);
    const GrainStructure s = grain_structure(w.particles(), w.config().box);
    const std::string name = "_0000" + std::to_string(capture) + ".vtp";
    write_particles_vtp((dir / ("particles" + name)).string(), w, {{"local_packing", &s.local_packing}, {"psi6", &s.psi6}});
    write_contacts_vtp((dir / ("contacts" + name)).string(), w);
    particles.add(w.time(), "particles" + name);
    contacts.add(w.time(), "contacts" + name);
    if (capture == 0) {  // the reference for the first capture, every double in hex
      const Particles& p = w.particles();
      std::ofstream ref(dir / "particles.csv");
      ref << "x,y,radius\n";
      for (std::size_t i = 0; i < p.size(); ++i) ref << hex(p.x[i]) << "," << hex(p.y[i]) << "," << hex(p.radius[i]) << "\n";
      std::ofstream c(dir / "contacts.csv");
      c << "normal_force\n";
      std::size_t touching = 0;
      for_each_contact(w, [&](const ListedPair& pair) {
        c << hex(pair.elastic_normal_force()) << "\n";
        ++touching;
      });
      ASSERT_GT(touching, 1000u) << "a settled bed has its contact network";
    }
  }
  const std::string cmd = std::string(CRATER_PYTHON3) + " " + CRATER_SOURCE_DIR "/tests/sim/io/check_vtp.py " +
                          dir.string() + " 2>&1";
  const auto [status, out] = crater::test::run_shell(cmd);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("ok: 1031 particles"), std::string::npos) << out;
  crater::test::drop_test_folder(dir);
}
