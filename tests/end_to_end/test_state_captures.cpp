// An impact or a bed preparation with output.vtk_every and
// output.dump_every writes its particles and contact network as VTK time
// series that VTK's own reader opens (as ParaView does), and its particles
// as LAMMPS text dumps (as OVITO reads them): a capture at every interval
// and one of the end state, the last one's positions those of the run's
// final bed, bit for bit, in both formats. ParaView itself (pvpython)
// opens an impact's series and counts its points at two times, and draws
// its contact network.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/io/bed_file.hpp"
#include "sim/io/lammps_bed.hpp"
#include "sim/io/lammps_dump.hpp"
#include "tests/support/cli_helpers.hpp"

namespace fs = std::filesystem;
using namespace crater::sim;

namespace {

// The end state's positions in hex, by index, for check_vtk_series.py.
void write_final_csv(const BedFile& end, const fs::path& file) {
  std::ofstream csv(file);
  csv << "x,y\n";
  char a[64], b[64];
  for (std::size_t i = 0; i < end.state.particles.size(); ++i) {
    std::snprintf(a, sizeof a, "%a", end.state.particles.x[i]);
    std::snprintf(b, sizeof b, "%a", end.state.particles.y[i]);
    csv << a << "," << b << "\n";
  }
}

void expect_vtk_series(const fs::path& run, int captures, const BedFile& end) {
  write_final_csv(end, run / "final.csv");
  const std::string cmd = std::string(CRATER_PYTHON3) + " " CRATER_SOURCE_DIR "/tests/end_to_end/check_vtk_series.py " +
                          run.string() + " " + std::to_string(captures) + " 2>&1";
  const auto [status, out] = crater::test::run_shell(cmd);
  EXPECT_EQ(status, 0) << out;
  EXPECT_TRUE(crater::test::contains(out, "ok: " + std::to_string(captures) + " captures")) << out;
}

fs::path dump_file(const fs::path& run, int k) {
  char name[64];
  std::snprintf(name, sizeof name, "particles_%05d.lammpstrj", k);
  return run / "dump" / name;
}

// The dump holds `end`'s particles, bit for bit, matched by id.
void expect_dump_is(const fs::path& file, const BedFile& end) {
  const LammpsDumpFrame f = read_lammps_dump(file.string()).at(0);
  const Particles& p = end.state.particles;
  ASSERT_EQ(f.atoms.size(), p.size()) << file;
  std::map<double, std::size_t> index_of_id;
  for (std::size_t i = 0; i < p.size(); ++i) index_of_id[p.id[i] + 1.0] = i;
  const auto id = f.values("id"), type = f.values("type"), x = f.values("x"), y = f.values("y"), vx = f.values("vx"),
             vy = f.values("vy"), r = f.values("radius"), w = f.values("omegaz");
  std::size_t differ = 0;
  for (std::size_t k = 0; k < id.size(); ++k) {
    ASSERT_TRUE(index_of_id.count(id[k])) << file << ": id " << id[k];
    const std::size_t i = index_of_id[id[k]];
    const int t = p.kind[i] == Kind::Wall ? kLammpsWallType : lammps_type(p.kind[i]);
    differ += type[k] != t || x[k] != p.x[i] || y[k] != p.y[i] || vx[k] != p.vx[i] || vy[k] != p.vy[i] ||
              r[k] != p.radius[i] || w[k] != p.omega[i];
  }
  EXPECT_EQ(differ, 0u) << file << ": particles that are not the end state's";
  EXPECT_EQ(f.time, end.state.time) << file;
}

int count_of(const std::string& output, const std::string& before) {
  const auto at = output.find(before);
  return at == std::string::npos ? -1 : std::stoi(output.substr(at + before.size()));
}

}  // namespace

TEST(StateCaptures, AnImpactsCapturesOpenInVtkAndAsLammpsDumps) {
  const fs::path dir = crater::test::scratch("state_captures"), run = dir / "run";
  const fs::path recipe = crater::test::quick_impact_recipe(dir, "captured_impact", 2.0, "every = 0\n");
  const auto r = crater::test::run_crater("run " + recipe.string() + " --out " + run.string() +
                                          " --set output.vtk_every=0.5 --set output.dump_every=0.5");
  ASSERT_EQ(r.code, 0) << r.output;
  // At 0, 0.5, 1, 1.5 and 2: the last sample is the end state, so no extra capture.
  EXPECT_TRUE(crater::test::contains(r.output, "vtk: 5 captures")) << r.output;
  EXPECT_TRUE(crater::test::contains(r.output, "dump: 5 LAMMPS dumps")) << r.output;
  const BedFile end = read_bed_file((run / "final.bed").string());
  expect_vtk_series(run, 5, end);
  EXPECT_FALSE(fs::exists(dump_file(run, 5)));
  // Dump k is at t = 0.5 k since release (at the first sample, every 0.01,
  // at or after it), its time step counted from the release too: t / step
  // is the one time step of the run.
  const LammpsDumpFrame one = read_lammps_dump(dump_file(run, 1).string()).at(0);
  const double dt = one.time / static_cast<double>(one.step);
  for (int k = 0; k < 5; ++k) {
    const LammpsDumpFrame f = read_lammps_dump(dump_file(run, k).string()).at(0);
    EXPECT_NEAR(f.time, 0.5 * k, 0.011) << k;
    EXPECT_NEAR(static_cast<double>(f.step) * dt, f.time, 1e-9) << k;
  }
  // The end state's clock runs on from the bed's preparation; the dump's from the release.
  BedFile at_release_clock = end;
  at_release_clock.state.time = read_lammps_dump(dump_file(run, 4).string()).at(0).time;
  expect_dump_is(dump_file(run, 4), at_release_clock);
}

TEST(StateCaptures, ABedPreparationsCapturesOpenInVtkAndAsLammpsDumps) {
  const fs::path dir = crater::test::scratch("state_captures_bed"), run = dir / "run";
  fs::create_directories(dir);
  const auto r = crater::test::run_crater("run recipes/quick_bed.toml --out " + run.string() +
                                              " --set output.vtk_every=4 --set output.dump_every=2",
                                          "CRATER_CACHE=" + (dir / "cache").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(crater::test::contains(r.output, "prepared afresh")) << r.output;
  const int vtk = count_of(r.output, "vtk: "), dumps = count_of(r.output, "dump: ");
  const BedFile end = read_bed_file((run / "bed.bed").string());
  // One at 0 (the inserted grains), one each interval of the preparation, one of the end.
  const int intervals_vtk = static_cast<int>(std::ceil(end.state.time / 4 - 1e-9)),
            intervals_dump = static_cast<int>(std::ceil(end.state.time / 2 - 1e-9));
  EXPECT_EQ(vtk, intervals_vtk + 1) << r.output;
  EXPECT_EQ(dumps, intervals_dump + 1) << r.output;
  ASSERT_GT(dumps, 5) << r.output;
  expect_vtk_series(run, vtk, end);
  const LammpsDumpFrame first = read_lammps_dump(dump_file(run, 0).string()).at(0);
  EXPECT_EQ(first.time, 0.0);
  EXPECT_EQ(first.step, 0u);
  // Walls and the poured grains: the preparation's first state is not its last.
  EXPECT_NE(first.values("y"), read_lammps_dump(dump_file(run, dumps - 1).string()).at(0).values("y"));
  expect_dump_is(dump_file(run, dumps - 1), end);
  EXPECT_EQ(read_lammps_dump(dump_file(run, dumps - 1).string()).at(0).step, end.state.steps);
}

// What a ParaView user sees: tools/paraview/contact_network.py under
// ParaView's own pvpython opens the series, counts the particles and
// contacts at the first and last capture (the particles are final.bed's
// count at both; the contacts differ, the network having changed), and
// draws the last capture offscreen into a PNG.
TEST(StateCaptures, ParaViewOpensAnImpactsSeriesAndCountsItsPointsAtTwoTimes) {
  if (std::string(CRATER_PVPYTHON).empty() || std::string(CRATER_XVFB_RUN).empty())
    GTEST_SKIP() << "pvpython (python3-paraview) or xvfb-run is not installed; setup.sh installs both";
  const fs::path dir = crater::test::scratch("state_captures_paraview"), run = dir / "run";
  const fs::path recipe = crater::test::quick_impact_recipe(dir, "paraview_impact", 2.0, "every = 0\n");
  const auto r = crater::test::run_crater("run " + recipe.string() + " --out " + run.string() +
                                          " --set output.vtk_every=1");
  ASSERT_EQ(r.code, 0) << r.output;
  const BedFile end = read_bed_file((run / "final.bed").string());
  const std::string n = std::to_string(end.state.particles.size());
  // A server number of its own to start from: two xvfb-run -a started at
  // once (ctest -j2 runs the workbench's too) may both pick the first free
  // one. A 24-bit screen: xvfb-run's default is 8 bits, which OpenGL cannot use.
  const std::string server = std::to_string(200 + ::getpid() % 700);
  const std::string cmd = std::string(CRATER_XVFB_RUN) + " -a -n " + server + " -s '-screen 0 1280x1024x24' " +
                          CRATER_PVPYTHON + " --force-offscreen-rendering " CRATER_SOURCE_DIR
                          "/tools/paraview/contact_network.py " + run.string() + " --png " +
                          (dir / "network.png").string() + " --size 400 300 2>&1";
  // Here about one start in four of pvpython under xvfb-run finds no X
  // server to open its window on ("bad X server connection"), with nothing
  // of the run at fault: that, and only that, is tried again.
  crater::test::CommandResult attempt = crater::test::run_shell(cmd);
  for (int retry = 0; retry < 4 && attempt.code != 0 && crater::test::contains(attempt.output, "bad X server connection");
       ++retry)
    attempt = crater::test::run_shell(cmd);
  const auto& [status, out] = attempt;
  ASSERT_EQ(status, 0) << out;
  // At 0 and 1, and the end (the run stops at the first sample past max_time).
  EXPECT_TRUE(crater::test::contains(out, "3 captures, t = 0 .. 2")) << out;
  std::vector<int> contacts;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("t = ", 0) == 0) {
      EXPECT_TRUE(crater::test::contains(line, ": " + n + " particles, ")) << line;
      contacts.push_back(count_of(line, " particles, "));
    }
  ASSERT_EQ(contacts.size(), 2u) << out;
  EXPECT_GT(contacts[0], static_cast<int>(end.state.particles.size())) << out;
  EXPECT_NE(contacts[0], contacts[1]) << out;
  ASSERT_TRUE(fs::exists(dir / "network.png")) << out;
  EXPECT_GT(fs::file_size(dir / "network.png"), 10000u) << "a drawn network, not an empty frame";
}
