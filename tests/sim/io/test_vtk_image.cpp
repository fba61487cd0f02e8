// The coarse-grained fields of the quick bed as .vti (sim/io/vtk_image.hpp),
// read back by VTK's own XML reader (check_vti.py, Debian's python3-vtk9):
// the grid's dimensions, origin and spacing, and every array equal to the
// fields written, bit for bit (raw Float64).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/analysis/coarse_grain.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/vtk_image.hpp"
#include "tests/support/hex_double.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/shell.hpp"

using namespace crater::sim;

using crater::test::hex;

TEST(VtkImage, VtkReadsBackEveryFieldAsWritten) {
  const std::filesystem::path dir = crater::test::fresh_test_folder(std::filesystem::temp_directory_path(), "vti_");
  World w = crater::test::committed_bed("quick_bed");
  w.run(50);  // the lists built: the contact stress has its contacts
  const CgFields f = compute_fields(w, covering_spec(w, CgKernel::Lucy, 2.0));
  write_fields_vti((dir / "fields.vti").string(), f);
  std::ofstream ref(dir / "fields.txt");
  ref << f.nx << " " << f.ny << "\n" << hex(f.x(0)) << " " << hex(f.y(0)) << " " << hex(f.hx) << " " << hex(f.hy) << "\n";
  std::size_t nonzero = 0;
  for (const CgFields::Named& a : f.named()) {
    ref << a.name;
    for (double v : *a.values) ref << "," << hex(v), nonzero += v != 0.0;
    ref << "\n";
  }
  ref.close();
  ASSERT_GT(nonzero, f.size()) << "the fields hold the bed";
  const std::string cmd = std::string(CRATER_PYTHON3) + " " + CRATER_SOURCE_DIR "/tests/sim/io/check_vti.py " +
                          dir.string() + " 2>&1";
  const auto [status, out] = crater::test::run_shell(cmd);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("ok: " + std::to_string(f.nx) + " x " + std::to_string(f.ny) + " cells, 17 fields"),
            std::string::npos)
      << out;
  crater::test::drop_test_folder(dir);
}

TEST(VtkImage, AFolderThatIsNotThereIsAWriteError) {
  World w = crater::test::committed_bed("quick_bed");
  const CgFields f = compute_fields(w, covering_spec(w, CgKernel::Gaussian, 2.0));
  EXPECT_THROW(write_fields_vti("/nonexistent_folder_for_crater/fields.vti", f), FileWriteError);
}
