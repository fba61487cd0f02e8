// A checkpoint is only a checkpoint if continuing from it is the same run:
// an impact stopped at a step inside a sample (where a stop request ends
// World::run), written, read back and continued in a fresh world gives the
// uninterrupted run's track, energy channels and final state bit for bit,
// on one thread and on two. And a checkpoint cut short at any byte, or with
// any byte changed, is refused whole.
#include <gtest/gtest.h>

#include <string>

#include "sim/core/parallel/thread_pool.hpp"
#include "sim/core/stop_request.hpp"
#include "sim/io/checkpoint_file.hpp"
#include "sim/protocols/impact.hpp"
#include "tests/support/same_bits.hpp"
#include "tests/support/scenes.hpp"

using namespace crater::sim;
using crater::test::committed_bed;
using crater::test::same_bits;
using crater::test::same_state;

namespace {

struct Scene {
  BedFile bed;
  Material material;
  Effects effects;
  ImpactSpec spec;
  ImpactControl control;
};

Scene quick_scene(int threads) {
  Scene s;
  const World bed = committed_bed("quick_bed");
  s.bed.state = bed.state();
  s.bed.box = bed.config().box;
  s.effects = bed.config().effects;
  s.effects.energy_ledger = true;
  s.spec.diameter = 6.0;
  s.spec.density_ratio = 2.0;
  s.spec.v0 = 1.0;
  s.control.step.dt = 2e-4;
  s.control.step.threads = threads;
  s.control.max_time = 1.5;
  return s;
}

World world_of(const Scene& s) { return impact_world(s.bed.state, s.bed.box, s.material, s.effects, s.control); }

bool same_samples(const ImpactResult& a, const ImpactResult& b) {
  return same_bits(a.track, b.track) && same_bits(a.energy, b.energy);
}

// The impact stopped by a stop request raised after sample `at` (the stop
// lands at World::run's next check, inside a later sample), as its checkpoint bytes.
std::string stopped_checkpoint(const Scene& s, std::size_t at) {
  World w = world_of(s);
  std::size_t samples = 0;
  ImpactRun run(w, s.spec, s.control);
  const ImpactResult partial = run.run({}, [&](const World&, double) {
    if (++samples == at) request_stop();
  });
  clear_stop_request();
  EXPECT_TRUE(partial.interrupted);
  EXPECT_GT(run.progress().steps_into_sample, 0u) << "the stop falls inside a sample";
  Checkpoint c;
  c.recipe = "a recipe";
  c.world.state = w.state();
  c.world.box = w.config().box;
  c.ledger = w.ledger_state();
  c.impact = run.progress();
  c.runner = "runner";
  return checkpoint_bytes(c);
}

ImpactResult resumed(const Scene& s, const std::string& bytes, WorldState* end) {
  const Checkpoint c = parse_checkpoint(bytes, "checkpoint");
  World w = world_of(s);
  w.resume(c.world.state);
  w.resume_ledger(c.ledger);
  ImpactRun run(w, s.spec, s.control, c.impact);
  const ImpactResult r = run.run();
  *end = w.state();
  return r;
}

void expect_resume_is_the_same_run(int threads) {
  // Every loop shared out even on this 1,000-grain bed.
  const std::size_t items = items_per_thread();
  set_items_per_thread(64);
  const Scene s = quick_scene(threads);
  World straight_world = world_of(s);
  const ImpactResult straight = run_impact(straight_world, s.spec, s.control);
  const WorldState straight_end = straight_world.state();
  for (std::size_t at : {3u, 41u}) {
    WorldState end;
    const ImpactResult r = resumed(s, stopped_checkpoint(s, at), &end);
    EXPECT_TRUE(same_samples(r, straight)) << "stopped after sample " << at << " on " << threads << " threads";
    EXPECT_TRUE(same_state(end, straight_end)) << "stopped after sample " << at << " on " << threads << " threads";
    EXPECT_TRUE(same_bits(r.depth, straight.depth));
    EXPECT_TRUE(same_bits(r.energy.back().residual, straight.energy.back().residual));
  }
  set_items_per_thread(items);
}

}  // namespace

TEST(Checkpoint, AResumedImpactIsTheSameRunOnOneThread) { expect_resume_is_the_same_run(1); }
TEST(Checkpoint, AResumedImpactIsTheSameRunOnTwoThreads) { expect_resume_is_the_same_run(2); }

// Every prefix of the file is refused (stride through the middle, every
// byte at both ends), and so is the file with any one byte changed.
TEST(Checkpoint, ATruncatedOrAlteredCheckpointIsRefused) {
  const std::string bytes = stopped_checkpoint(quick_scene(1), 5);
  ASSERT_NO_THROW(parse_checkpoint(bytes, "whole"));
  const std::size_t n = bytes.size();
  int refused = 0, tried = 0;
  const auto expect_refused = [&](const std::string& damaged, const std::string& what) {
    ++tried;
    try {
      parse_checkpoint(damaged, "damaged");
      ADD_FAILURE() << what << " was read";
    } catch (const CheckpointError&) {
      ++refused;
    }
  };
  for (std::size_t cut = 0; cut < n; cut += (cut < 256 || cut + 256 > n) ? 1 : 499)
    expect_refused(bytes.substr(0, cut), "cut at byte " + std::to_string(cut));
  for (std::size_t at = 0; at < n; at += (at < 256 || at + 256 > n) ? 1 : 499)
    for (const int flip : {0x01, 0x80, 0xff}) {
      std::string damaged = bytes;
      damaged[at] = static_cast<char>(static_cast<unsigned char>(damaged[at]) ^ static_cast<unsigned char>(flip));
      expect_refused(damaged, "byte " + std::to_string(at) + " changed");
    }
  EXPECT_EQ(refused, tried);
  EXPECT_GT(tried, 1000);
}

// A checkpoint written by another build's layout, or something else
// altogether, says so rather than failing its checksum.
TEST(Checkpoint, AForeignFileIsNamedForWhatItIsNot) {
  std::string bytes = stopped_checkpoint(quick_scene(1), 2);
  try {
    parse_checkpoint("CRATRBED" + bytes.substr(8), "bed.bed");
    ADD_FAILURE();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("not a crater checkpoint"), std::string::npos) << e.what();
  }
  bytes[8] = 9;  // the version
  try {
    parse_checkpoint(bytes, "future.bin");
    ADD_FAILURE();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("unsupported version 9"), std::string::npos) << e.what();
  }
}
