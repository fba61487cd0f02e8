// A bed preparation stopped at any of its observer calls (pour, press, shear,
// taps, the relaxations) and continued from that point's state and progress
// ends in the uninterrupted preparation's bed bit for bit, with its
// compaction record and diagnostics; the progress a periodic checkpoint
// takes at that call is the one the interrupt returns.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/protocols/bed_preparation.hpp"
#include "tests/support/same_bits.hpp"

using namespace crater::sim;
using crater::test::same_bits;

namespace {

BedSpec small_bed() {
  BedSpec bed;
  bed.n_grains = 300;
  bed.width = 15.0;
  return bed;
}

// Short phases, a target that ends the compaction during the taps (so the
// measurements that decide it are replayed), and a drag-free relaxation that
// takes a few checks of the kinetic energy.
PreparationProtocol quick_protocol(double target) {
  PreparationProtocol p;
  p.pour_time = 2.0;
  p.press_time = 0.5;
  p.shear_time = 1.0;
  p.taps = 3;
  p.tap_period = 1.0;
  p.relax_drag_time = 0.5;
  p.max_relax_time = 1.5;
  p.ke_threshold = 1e-9;
  p.target_packing = target;
  return p;
}

void expect_every_stop_resumes_to_the_same_bed(double target) {
  const PreparationProtocol protocol = quick_protocol(target);
  std::vector<std::string> phases;  // the phase at each observer call
  const PreparedBed straight =
      prepare_bed(small_bed(), protocol, Material{}, Effects{}, [&](const std::string& phase, const World&) {
        phases.push_back(phase);
        return true;
      });
  ASSERT_GT(phases.size(), 10u);
  if (target > 0.0) {
    ASSERT_TRUE(straight.compaction.reached) << "the target ends the compaction early";
    ASSERT_NE(straight.compaction.stopped_after, "pour") << "the compaction runs, then stops at its target";
  }
  // Stops spread over the whole protocol: the first call, then about every
  // seventh, and the last.
  std::vector<std::size_t> stops;
  for (std::size_t k = 0; k < phases.size(); k += std::max<std::size_t>(1, phases.size() / 7)) stops.push_back(k);
  stops.push_back(phases.size() - 1);
  for (std::size_t stop : stops) {
    std::size_t calls = 0;
    PreparationProgress periodic;
    const PreparedBed stopped = prepare_bed(
        small_bed(), protocol, Material{}, Effects{}, [&](const std::string&, const World&) { return calls++ < stop; },
        {}, nullptr, [&](const World&, const PreparationProgress& p) { periodic = p; });
    ASSERT_TRUE(stopped.interrupted) << "stop " << stop;
    EXPECT_EQ(periodic.steps_done, stopped.progress.steps_done);
    EXPECT_TRUE(same_bits(periodic.readings, stopped.progress.readings));
    const PreparationResume resume{stopped.world.state(), stopped.progress};
    const PreparedBed resumed = prepare_bed(small_bed(), protocol, Material{}, Effects{}, {}, {}, &resume);
    const std::string where = "stopped in " + phases[stop] + " (observer call " + std::to_string(stop) + ")";
    EXPECT_FALSE(resumed.interrupted) << where;
    EXPECT_TRUE(crater::test::same_state(resumed.world.state(), straight.world.state())) << where;
    EXPECT_EQ(resumed.compaction.stopped_after, straight.compaction.stopped_after) << where;
    EXPECT_TRUE(same_bits(resumed.compaction.at_stop, straight.compaction.at_stop)) << where;
    EXPECT_TRUE(same_bits(resumed.diagnostics.packing_bulk, straight.diagnostics.packing_bulk)) << where;
    EXPECT_TRUE(same_bits(resumed.progress.readings, straight.progress.readings)) << where;
  }
}

}  // namespace

TEST(PreparationResume, EveryStopResumesToTheSameBed) { expect_every_stop_resumes_to_the_same_bed(0.0); }

// With a target the compaction ends at a tap, decided by a measurement the
// continued run must take from the stopped run's record.
TEST(PreparationResume, AStopBeforeTheTargetIsReachedResumesToTheSameBed) {
  expect_every_stop_resumes_to_the_same_bed(0.805);
}

// A progress past the protocol's end is refused, not run on an unmoved world.
TEST(PreparationResume, AProgressPastTheEndIsRefused) {
  const PreparationProtocol protocol = quick_protocol(0.0);
  const PreparedBed bed = prepare_bed(small_bed(), protocol, Material{}, Effects{});
  PreparationResume resume{bed.world.state(), bed.progress};
  resume.progress.steps_done += 1000000;
  EXPECT_THROW(prepare_bed(small_bed(), protocol, Material{}, Effects{}, {}, {}, &resume), std::invalid_argument);
}
