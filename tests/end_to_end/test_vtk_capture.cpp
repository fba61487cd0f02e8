// An impact with output.vtk_every writes the particles and the contact
// network as VTK time series that VTK's own reader opens (as ParaView does):
// a capture each 0.5 of 2 time units and the first, each with every particle
// and its contacts' cell data, the last one's positions those of final.bed,
// bit for bit.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/io/bed_file.hpp"
#include "tests/support/cli_helpers.hpp"

namespace fs = std::filesystem;

TEST(VtkCapture, AnImpactsCapturesOpenAsTimeSeriesInVtk) {
  const fs::path dir = crater::test::scratch("vtk_capture"), run = dir / "run";
  const fs::path recipe = crater::test::quick_impact_recipe(dir, "vtk_impact", 2.0, "every = 0\n");
  const auto r = crater::test::run_crater("run " + recipe.string() + " --out " + run.string() +
                                          " --set output.vtk_every=0.5");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(crater::test::contains(r.output, "vtk: 5 captures")) << r.output;
  const crater::sim::BedFile end = crater::sim::read_bed_file((run / "final.bed").string());
  {
    std::ofstream csv(run / "final.csv");
    csv << "x,y\n";
    char a[64], b[64];
    for (std::size_t i = 0; i < end.state.particles.size(); ++i) {
      std::snprintf(a, sizeof a, "%a", end.state.particles.x[i]);
      std::snprintf(b, sizeof b, "%a", end.state.particles.y[i]);
      csv << a << "," << b << "\n";
    }
  }
  const std::string cmd = std::string(CRATER_PYTHON3) + " " CRATER_SOURCE_DIR "/tests/end_to_end/check_vtk_series.py " +
                          run.string() + " 5 2>&1";
  const auto [status, out] = crater::test::run_shell(cmd);
  EXPECT_EQ(status, 0) << out;
  EXPECT_TRUE(crater::test::contains(out, "ok: 5 captures")) << out;
}
