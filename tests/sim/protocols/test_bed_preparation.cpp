// The paper's bed protocol on the small bed: pour, press, shear, tap, remove
// the wall, relax. The bed is asked for a bulk packing fraction in [0.80, 0.85],
// no overlap above 1% of a grain diameter, and rest.
#include <gtest/gtest.h>

#include "sim/protocols/bed_preparation.hpp"

using namespace crater::sim;

namespace {
BedSpec small_bed() {
  BedSpec bed;
  bed.n_grains = 2000;
  bed.width = 40.0;
  return bed;
}
}  // namespace

TEST(BedPreparation, SmallBedReachesDenseRestingPacking) {
  const PreparationProtocol protocol;
  std::vector<std::string> phases;
  const PreparedBed bed = prepare_bed(small_bed(), protocol, Material{}, Effects{},
                                      [&](const std::string& phase, const World&) {
                                        if (phases.empty() || phases.back() != phase)
                                          phases.push_back(phase);
                                        return true;
                                      });
  const BedDiagnostics& d = bed.diagnostics;
  EXPECT_FALSE(bed.interrupted);
  EXPECT_EQ(d.n_grains, 2000);
  EXPECT_GE(d.packing_bulk, 0.80);
  EXPECT_LE(d.packing_bulk, 0.85);
  EXPECT_LT(d.max_overlap, 0.01);  // 1% of a grain diameter
  EXPECT_TRUE(d.reached_rest);
  EXPECT_LT(d.kinetic_per_grain, protocol.ke_threshold);
  // A jammed frictional 2D packing: between isostatic (3) and frictionless (4).
  EXPECT_GT(d.coordination_nonrattlers, 3.0);
  EXPECT_LT(d.coordination_nonrattlers, 4.5);
  // Height: N grains of mean area π/4·(1 + 1/300) at φ ≈ 0.82 over width 40.
  EXPECT_NEAR(d.surface_height, 2000 * 0.7880 / (0.82 * 40.0), 3.0);
  // The wall is gone and every phase ran, in order.
  for (Kind k : bed.world.particles().kind) EXPECT_NE(k, Kind::Wall);
  const std::vector<std::string> expected_start{"pour", "press", "shear", "tap 1/5"};
  ASSERT_GE(phases.size(), expected_start.size());
  EXPECT_EQ(std::vector<std::string>(phases.begin(), phases.begin() + 4), expected_start);
  EXPECT_EQ(phases.back().substr(0, 5), "relax");
}

TEST(BedPreparation, ObserverCanInterrupt) {
  const PreparedBed bed = prepare_bed(small_bed(), PreparationProtocol{}, Material{}, Effects{},
                                      [](const std::string&, const World& w) { return w.time() < 1.0; });
  EXPECT_TRUE(bed.interrupted);
  EXPECT_LT(bed.world.time(), 1.2);
}

TEST(BedPreparation, RandomInsertionDoesNotOverlapAndSettles) {
  BedSpec bed;
  bed.n_grains = 1000;
  bed.width = 20.0;
  bed.insertion = "random";
  PreparationProtocol protocol;
  protocol.compaction = false;
  protocol.pour_time = 10.0;
  const PreparedBed out = prepare_bed(bed, protocol, Material{}, Effects{},
                                      [](const std::string& phase, const World& w) {
                                        // The first observation comes 500 steps in:
                                        // nothing can have overlapped badly yet.
                                        if (phase == "pour" && w.steps() == 500) {
                                          EXPECT_LT(measure_bed(w).max_overlap, 0.01);
                                        }
                                        return true;
                                      });
  EXPECT_TRUE(out.diagnostics.reached_rest);
  EXPECT_LT(out.diagnostics.max_overlap, 0.01);
  EXPECT_GT(out.diagnostics.packing_bulk, 0.74);
}

TEST(BedPreparation, RemovingTheWallKeepsSurvivorsSprings) {
  WorldConfig cfg;
  cfg.box.width = 10.0;
  World w(cfg);
  for (int k = 0; k < 10; ++k) w.add(Kind::Fixed, 0.5 + k, 0.0, 0.5);
  for (int k = 0; k < 10; ++k) w.add(Kind::Grain, 0.5 + k, 0.99, 0.5);
  for (int k = 0; k < 10; ++k) w.add(Kind::Wall, 0.5 + k, 1.98, 0.5);
  for (std::size_t i = 20; i < 30; ++i) w.particles().vx[i] = 0.3;  // shear: springs load up
  w.run(200);
  const auto before = w.state().springs;
  EXPECT_EQ(w.remove_kind(Kind::Wall), 10u);
  const auto after = w.state().springs;
  // Only grain–floor springs remain (ids 0..19 are unchanged by the removal).
  std::size_t survivors = 0;
  for (const auto& s : before) survivors += (s.id_a < 20 && s.id_b < 20) ? 1 : 0;
  EXPECT_GT(survivors, 0u);
  EXPECT_EQ(after.size(), survivors);
  EXPECT_EQ(w.particles().size(), 20u);
}

// ---- Reaching a target packing -----------------------------------

namespace {
// Grains dropped from random places, as the paper's "dropping 20,000
// particles", on the small bed's footprint.
BedSpec dropped_bed() {
  BedSpec bed = small_bed();
  bed.insertion = "random";
  bed.insertion_packing = 0.45;
  return bed;
}
PreparationProtocol loose_pour() {
  PreparationProtocol p;
  p.pour_time = 20.0;  // a fall of ~90 d_g takes ~13 time units
  p.pour_mu = 1.0;
  p.max_relax_time = 40.0;
  return p;
}
}  // namespace

TEST(BedPreparation, FrictionDuringThePourLoosensThePile) {
  // Deposition with more friction jams the grains earlier: a looser pile.
  PreparationProtocol p = loose_pour();
  p.compaction = false;
  p.pour_mu = 0.1;
  const double slippery = prepare_bed(dropped_bed(), p, Material{}, Effects{}).compaction.after_pour;
  p.pour_mu = 1.0;
  const double rough = prepare_bed(dropped_bed(), p, Material{}, Effects{}).compaction.after_pour;
  EXPECT_GT(slippery, rough + 0.005) << "pour_mu 0.1: " << slippery << ", pour_mu 1.0: " << rough;
}

TEST(BedPreparation, CompactionStopsAtTheTargetPacking) {
  PreparationProtocol p = loose_pour();
  p.target_packing = 0.82;
  p.taps = 20;
  p.tap_amplitude = 4.0;
  const PreparedBed bed = prepare_bed(dropped_bed(), p, Material{}, Effects{});
  const CompactionRecord& c = bed.compaction;
  EXPECT_LT(c.after_pour, p.target_packing);  // the pour left work for the compaction
  EXPECT_TRUE(c.reached) << "stopped after " << c.stopped_after << " at " << c.at_stop;
  EXPECT_NE(c.stopped_after, "protocol end");  // it stopped early, not after all 20 taps
  // One tap raises the bulk packing by a few 1e-3 here, so the check that
  // stops the compaction overshoots the target by less than 0.005.
  EXPECT_GE(c.at_stop, p.target_packing);
  EXPECT_LT(c.at_stop, p.target_packing + 0.005);
  // Removing the wall and relaxing changes the bulk packing of this small
  // bed (a 25 d_g slab of ~800 grains) by several 1e-3: within 0.006 of the
  // target on one realization, 0.0067 above it on another (the same
  // protocol with the forces summed in another order, rounding apart).
  EXPECT_NEAR(bed.diagnostics.packing_bulk, p.target_packing, 0.01);
  EXPECT_TRUE(bed.diagnostics.reached_rest);
}

TEST(BedPreparation, APourAboveTheTargetIsNotCompacted) {
  PreparationProtocol p = loose_pour();
  p.target_packing = 0.70;  // any random pile is denser
  std::vector<std::string> phases;
  const PreparedBed bed = prepare_bed(dropped_bed(), p, Material{}, Effects{},
                                      [&](const std::string& phase, const World&) {
                                        if (phases.empty() || phases.back() != phase) phases.push_back(phase);
                                        return true;
                                      });
  EXPECT_EQ(bed.compaction.stopped_after, "pour");
  EXPECT_TRUE(bed.compaction.reached);
  for (const std::string& phase : phases) EXPECT_TRUE(phase == "pour" || phase.rfind("relax", 0) == 0) << phase;
}
