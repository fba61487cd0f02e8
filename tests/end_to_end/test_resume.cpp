// `crater run --resume`: an impact interrupted at whatever step the signal
// finds it, and continued from the checkpoint the interrupt wrote, leaves
// the same files as the run never interrupted, byte for byte (track, energy,
// final bed, frames and movie, VTK series, LAMMPS dumps), on one thread and on two; so does one killed
// outright and continued from its last periodic checkpoint; a bed
// preparation the same. A damaged checkpoint is refused before anything is
// made.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sim/io/bed_file.hpp"
#include "tests/support/cli_helpers.hpp"
#include "tests/support/same_bits.hpp"

namespace fs = std::filesystem;

using crater::test::contains;
using crater::test::run_crater;
using crater::test::scratch;
using Result = crater::test::CommandResult;

namespace {

// Filmed, about two seconds of wall time.
fs::path filmed_impact(const fs::path& dir) {
  return crater::test::quick_impact_recipe(dir, "filmed_impact", 8.0,
                                           "every = 0.5\nwidth = 120\nheight = 100\n[output]\nvtk_every = 0.5\ndump_every = 0.5\n");
}

// `crater ARGS` sent `signal` once `when` exists.
Result stopped(const std::string& args, const std::string& when, const std::string& signal, const std::string& env,
               const fs::path& log) {
  return crater::test::run_and_signal(args, when, signal, log, env);
}

// The Nth frame (of 17) in the staging folder of the run into `run`.
std::string frame_of(const fs::path& run, int n) {
  return run.string() + ".*.part/frames/frame_" + (n < 10 ? "0000" : "000") + std::to_string(n) + ".png";
}

// Every file of folder `a` is in `b`, byte for byte, and `b` has no other.
void expect_same_files(const fs::path& a, const fs::path& b) {
  std::vector<std::string> in_a, in_b;
  for (const auto& e : fs::directory_iterator(a)) in_a.push_back(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(b)) in_b.push_back(e.path().filename().string());
  std::sort(in_a.begin(), in_a.end());
  std::sort(in_b.begin(), in_b.end());
  EXPECT_EQ(in_a, in_b) << b;
  EXPECT_FALSE(in_a.empty()) << a;
  for (const std::string& f : in_a)
    EXPECT_TRUE(crater::test::file_text(a / f) == crater::test::file_text(b / f)) << f << " differs in " << b;
}

void expect_same_run(const fs::path& a, const fs::path& b) {
  for (const char* f : {"track.csv", "energy.csv", "final.bed", "recipe.resolved.toml", "movie.mp4",
                        "frames/frame_00003.png", "frames/frame_00016.png", "particles.pvd", "contacts.pvd",
                        "vtk/particles_00003.vtp", "vtk/contacts_00016.vtp"})
    EXPECT_TRUE(crater::test::file_text(a / f) == crater::test::file_text(b / f)) << f << " differs from the uninterrupted run's";
  expect_same_files(a / "dump", b / "dump");
  EXPECT_FALSE(fs::exists(b / "checkpoint.bin")) << "a finished run keeps no checkpoint";
}

void interrupt_and_resume(int threads) {
  const fs::path dir = scratch("resume_" + std::to_string(threads));
  const fs::path recipe = filmed_impact(dir), straight = dir / "straight", run = dir / "run";
  // Every loop shared out even on this 1,000-grain bed.
  const std::string env = "CRATER_ITEMS_PER_THREAD=64";
  const std::string args = " --threads " + std::to_string(threads);
  const Result s = run_crater("run " + recipe.string() + " --out " + straight.string() + args, env);
  ASSERT_EQ(s.code, 0) << s.output;
  // Stopped twice, at whatever steps the signals find, and continued each time.
  const Result first = stopped("run " + recipe.string() + " --out " + run.string() + args, frame_of(run, 4), "INT", env,
                               dir / "first.log");
  ASSERT_EQ(first.code, 1) << first.output;
  ASSERT_TRUE(contains(first.output, "crater run --resume " + run.string() + ".interrupted")) << first.output;
  const Result second = stopped("run --resume " + run.string() + ".interrupted" + args, frame_of(run, 10), "TERM", env,
                                dir / "second.log");
  ASSERT_EQ(second.code, 1) << second.output;
  ASSERT_TRUE(contains(second.output, "continuing from")) << second.output;
  const Result last = run_crater("run --resume " + run.string() + ".interrupted" + args, env);
  ASSERT_EQ(last.code, 0) << last.output;
  expect_same_run(straight, run);
  EXPECT_FALSE(fs::exists(run.string() + ".interrupted")) << "the stopped run became the finished one";
}

}  // namespace

TEST(Resume, AnInterruptedImpactResumesToTheSameFilesOnOneThread) { interrupt_and_resume(1); }
TEST(Resume, AnInterruptedImpactResumesToTheSameFilesOnTwoThreads) { interrupt_and_resume(2); }

// Killed outright (no chance to write anything), a run continues from the
// last of its periodic checkpoints in its staging folder.
TEST(Resume, AKilledImpactResumesFromItsLastPeriodicCheckpoint) {
  const fs::path dir = scratch("resume_killed");
  const fs::path recipe = filmed_impact(dir), straight = dir / "straight", run = dir / "run";
  const std::string every = " --set checkpoint_every=0.0002";  // 12 ms of wall time
  ASSERT_EQ(run_crater("run " + recipe.string() + " --out " + straight.string() + every).code, 0);
  // Killed once a periodic checkpoint and the 6th frame are there.
  const Result killed = stopped("run " + recipe.string() + " --out " + run.string() + every,
                                run.string() + ".*.part/checkpoint.bin " + frame_of(run, 6), "KILL", "",
                                dir / "killed.log");
  ASSERT_NE(killed.code, 0);
  fs::path stage;
  for (const auto& e : fs::directory_iterator(dir))
    if (contains(e.path().filename().string(), "run.") && contains(e.path().string(), ".part")) stage = e.path();
  ASSERT_FALSE(stage.empty()) << "the killed run's staging folder";
  ASSERT_TRUE(fs::exists(stage / "checkpoint.bin")) << killed.output;
  const Result r = run_crater("run --resume " + stage.string() + " --out " + run.string());
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_run(straight, run);
}

// A checkpoint with one byte changed is refused, exit 2, and neither the run
// folder nor anything else is made; the stopped run's folder stays as it was.
TEST(Resume, ADamagedCheckpointIsRefusedAndNothingIsMade) {
  const fs::path dir = scratch("resume_damaged");
  const fs::path recipe = filmed_impact(dir), run = dir / "run", kept = dir / "run.interrupted";
  ASSERT_EQ(stopped("run " + recipe.string() + " --out " + run.string(), frame_of(run, 3), "INT", "", dir / "log").code,
            1);
  ASSERT_TRUE(fs::exists(kept / "checkpoint.bin"));
  {
    std::fstream f(kept / "checkpoint.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(1000);
    f.put('\x5a');
  }
  const Result r = run_crater("run --resume " + kept.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "checksum mismatch")) << r.output;
  EXPECT_FALSE(fs::exists(run));
  EXPECT_TRUE(fs::exists(kept / "checkpoint.bin"));
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_FALSE(contains(e.path().string(), ".part")) << e.path();
}

// What --resume cannot take is refused with what it needs.
TEST(Resume, WhatCannotBeResumedIsRefusedWithTheReason) {
  const fs::path dir = scratch("resume_refused");
  fs::create_directories(dir);
  const Result none = run_crater("run --resume " + dir.string());
  EXPECT_EQ(none.code, 2);
  EXPECT_TRUE(contains(none.output, "holds no checkpoint")) << none.output;
  const Result sets = run_crater("run --resume " + dir.string() + " --set run.max_time=3");
  EXPECT_EQ(sets.code, 2);
  EXPECT_TRUE(contains(sets.output, "--set is not taken")) << sets.output;
  const Result both = run_crater("run recipes/small_impact.toml --resume " + dir.string());
  EXPECT_EQ(both.code, 2);
  EXPECT_TRUE(contains(both.output, "a recipe is not taken as well")) << both.output;
}

// A bed preparation interrupted part way and continued ends in the
// uninterrupted preparation's bed (particles, springs, clock: the bed file's
// summary differs only in wall time), timeline and captures, byte for byte.
TEST(Resume, AnInterruptedBedPreparationResumesToTheSameBed) {
  const fs::path dir = scratch("resume_bed"), straight = dir / "straight", run = dir / "run";
  fs::create_directories(dir);
  const std::string args =
      " --set bed.n_grains=600 --set bed.width=20 --set output.vtk_every=2 --set output.dump_every=1";
  const Result s = run_crater("run recipes/small_bed.toml --out " + straight.string() + args,
                              "CRATER_CACHE=" + (dir / "cache1").string());
  ASSERT_EQ(s.code, 0) << s.output;
  const std::string cache = "CRATER_CACHE=" + (dir / "cache2").string();
  // Stopped once its first periodic checkpoint is there (every 12 ms of wall time; no result changes).
  const Result first = stopped("run recipes/small_bed.toml --out " + run.string() + args +
                                   " --set checkpoint_every=0.0002",
                               run.string() + ".*.part/checkpoint.bin", "INT", cache,
                               dir / "first.log");
  ASSERT_EQ(first.code, 1) << first.output;
  ASSERT_TRUE(contains(first.output, "bed: checkpoint at t = ")) << first.output;
  const Result last = run_crater("run --resume " + run.string() + ".interrupted", cache);
  ASSERT_EQ(last.code, 0) << last.output;
  EXPECT_TRUE(contains(last.output, "bed: continuing from")) << last.output;
  const crater::sim::BedFile a = crater::sim::read_bed_file((straight / "bed.bed").string());
  const crater::sim::BedFile b = crater::sim::read_bed_file((run / "bed.bed").string());
  EXPECT_TRUE(crater::test::same_state(a.state, b.state)) << "the continued preparation's bed differs";
  EXPECT_EQ(a.state.steps, b.state.steps);
  EXPECT_EQ(a.preparation, b.preparation);
  for (const char* f : {"preparation.csv", "packing_profile.csv", "recipe.resolved.toml", "particles.pvd", "contacts.pvd"})
    EXPECT_TRUE(crater::test::file_text(straight / f) == crater::test::file_text(run / f)) << f;
  expect_same_files(straight / "vtk", run / "vtk");
  expect_same_files(straight / "dump", run / "dump");
  EXPECT_FALSE(fs::exists(run.string() + ".interrupted"));
}

// A filmed preparation cannot be continued yet: its interrupt says so and
// writes no checkpoint.
TEST(Resume, AFilmedBedPreparationSaysItWroteNoCheckpoint) {
  const fs::path dir = scratch("resume_filmed_bed"), run = dir / "run";
  fs::create_directories(dir);
  const Result r = stopped("run recipes/small_bed.toml --out " + run.string() +
                               " --set frames.every=0.5 --set frames.width=80 --set frames.height=80",
                           run.string() + ".*.part/frames/frame_00002.png", "INT",
                           "CRATER_CACHE=" + (dir / "cache").string(), dir / "log");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "no checkpoint (a filmed preparation")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "run.interrupted" / "checkpoint.bin"));
}
