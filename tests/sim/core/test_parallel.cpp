// The threaded, vectorised contact forces (sim/core/parallel/contact_forces.hpp,
// pair_sweep.hpp, particle_sums.hpp) against what they claim:
//  - each pair's numbers (force, F_t, spring, ledger terms) are the scalar
//    reference kernel's (contact_kernel.hpp), the per-particle sums agree
//    with it to rounding (1e-12 of the largest force; the summation order
//    differs), the springs bit for bit;
//  - the closing half kick done in pass 2 is the scalar ClosingKick::apply, and
//    the vectorised kick and drift the scalar loop, bit for bit;
//  - every vector unit Highway can dispatch to on this CPU gives the same bits;
//  - a run gives the same bits on 1, 2 and 3 threads (positions, velocities,
//    springs, ledger), through rebuilds, reordering and a ball's own list;
//  - run(n), which fuses each step's kick-drift into the step before's pass
//    2, gives the bits of n calls of step();
//  - parallel_steal runs each item once, and the others take the list of a
//    thread that is held up.
#include <gtest/gtest.h>

#include <hwy/targets.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "sim/core/parallel/contact_forces.hpp"
#include "sim/core/parallel/kick_drift.hpp"
#include "sim/core/parallel/pair_sweep.hpp"
#include "sim/core/parallel/sweep_schedule.hpp"
#include "sim/core/parallel/thread_pool.hpp"
#include "sim/core/world.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/same_bits.hpp"

using namespace crater::sim;

namespace {

using crater::test::same_bits;


// Share out even these small scenes (1,500 grains, a few thousand pairs):
// 64 items per thread at least, instead of 2,048, so every loop is cut.
const bool kSmallShares = [] {
  set_items_per_thread(64);
  set_slots_for_waves(0);  // and in waves (sweep_schedule.hpp), as a large bed
  return true;
}();

// Two worlds' states bit for bit: order, positions, angles, velocities,
// forces, springs and the ledger.
void expect_same_bits(const World& one, const World& other, const std::string& what) {
  const WorldState a = one.state(), b = other.state();
  EXPECT_TRUE(same_bits(a.particles.id, b.particles.id)) << what << ": the order";
  for (const auto member : {&Particles::x, &Particles::y, &Particles::theta, &Particles::vx, &Particles::vy,
                            &Particles::omega, &Particles::fx, &Particles::fy, &Particles::torque})
    EXPECT_TRUE(same_bits(a.particles.*member, b.particles.*member)) << what;
  ASSERT_EQ(a.springs.size(), b.springs.size()) << what;
  for (std::size_t k = 0; k < a.springs.size(); ++k)
    ASSERT_EQ(std::memcmp(&a.springs[k].xi, &b.springs[k].xi, sizeof(double)), 0) << what << ": spring " << k;
  const EnergyReport ea = one.energy(), eb = other.energy();
  EXPECT_EQ(std::memcmp(&ea, &eb, sizeof ea), 0) << what << ": the ledger";
}

// A pile of 1,500 grains collapsing from a triangular lattice onto a floor,
// with a D = 12 ball thrown into it at 5 sqrt(g d_g): touching and open pairs, loaded, sliding and opening springs, grain,
// floor and ball contacts, several blocks of pairs (kPairBlock) in the grain list.
WorldConfig scene_config(int threads, bool ledger, bool freeze) {
  WorldConfig cfg;
  cfg.effects.freeze_at_rest = freeze;
  cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 40.0};
  cfg.effects.energy_ledger = ledger;
  cfg.sort_every_builds = 3;
  cfg.step.threads = threads;
  // The ball's law differs from the grains' (as in every impact: its own μ),
  // so a pair evaluated under the wrong law shows.
  cfg.material.grain.mu = 0.3;
  cfg.material.projectile = cfg.material.grain;
  cfg.material.projectile.mu = 0.5;
  return cfg;
}

void throw_ball(World& w, double y) {
  const auto ball = w.add(Kind::Projectile, 20.0, y, 6.0, 2.0 * kGrainDensity);
  w.particles().vy[ball] = -5.0;
}

World settled_scene(int threads, std::uint64_t steps, bool ledger, bool freeze = false) {
  if (freeze) {
    // The pile left to settle first (once: 2 time units, then 2 under a
    // background drag), so that most of it is at rest and freezes while the
    // ball strikes its middle.
    static const WorldState settled = [] {
      World w(scene_config(1, false, false));
      crater::test::add_floor(w, 0.0);
      crater::test::add_hex_grains(w, 1500, 0.9, 1.1, 0.5, 7u);
      w.run(20000);
      w.set_viscous_damping(5.0);
      w.run(20000);
      return w.state();
    }();
    World w(scene_config(threads, ledger, true));
    w.restore(settled);
    throw_ball(w, 47.0);
    if (ledger) w.reset_ledger();
    w.run(steps);
    return w;
  }
  World w(scene_config(threads, ledger, freeze));
  crater::test::add_floor(w, 0.0);
  crater::test::add_hex_grains(w, 1500, 0.9, 1.1, 0.5, 7u);
  throw_ball(w, 48.5);
  if (ledger) w.reset_ledger();
  w.run(steps);
  return w;
}

std::vector<KernelBody> bodies_of(const Particles& p) {
  std::vector<KernelBody> b(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    b[i] = KernelBody{p.x[i], p.y[i], p.vx[i], p.vy[i], p.omega[i], p.radius[i], p.inv_mass[i], 0.0};
  return b;
}

struct Evaluation {
  std::vector<KernelForce> force;
  std::vector<double> grain_springs, large_springs;
  LedgerSums sums;
  // After the closing half kick: done in pass 2, and done by the scalar
  // ClosingKick::apply from the forces pass 2 returned (fx, fy, τ, vx, vy, ω).
  std::vector<double> kicked, kicked_by_scalar;
};

ClosingKick closing_kick_of(Particles& q, const World& w) {
  return ClosingKick{q.fx.data(),   q.fy.data(),       q.torque.data(),      q.vx.data(),
                     q.vy.data(),   q.omega.data(),    q.mass.data(),        q.inv_mass.data(),
                     q.inv_inertia.data(), w.config().gravity, 0.5 * w.dt()};
}

std::vector<double> kicked_state(const Particles& q) {
  std::vector<double> all;
  for (const auto* v : {&q.fx, &q.fy, &q.torque, &q.vx, &q.vy, &q.omega}) all.insert(all.end(), v->begin(), v->end());
  return all;
}

// Both passes on a copy of the world's lists, with kernel bits `bits`, and
// the closing kick on a copy of its particles.
// Waves of `wave_rows` particles (sweep_schedule.hpp); their plan into *plan.
Evaluation two_pass(const World& w, int bits, int threads, std::size_t wave_rows = ContactForces::kWaveRows,
                    SweepSchedule* plan = nullptr) {
  NeighbourList lists = w.neighbours();
  const Particles& p = w.particles();
  Evaluation e;
  e.force.resize(p.size());
  Particles fused = p, scalar = p;
  const ClosingKick kick = closing_kick_of(fused, w);
  ContactForces forces(wave_rows);
  ForcePass pass;
  pass.kernel = KernelChoice::of_index(bits);
  pass.box = &w.config().box;
  pass.material = &w.config().material;
  pass.dt = w.dt();
  pass.threads = threads;
  pass.ledger = (bits & 1) ? &e.sums : nullptr;
  pass.out = e.force.data();
  pass.closing = &kick;
  forces.compute(lists, p, pass);
  if (plan) *plan = forces.schedule();
  e.grain_springs = lists.grains().history;
  e.large_springs = lists.large().history;
  const ClosingKick by_scalar = closing_kick_of(scalar, w);
  for (std::size_t q = 0; q < p.size(); ++q) by_scalar.apply(q, e.force[q]);
  e.kicked = kicked_state(fused);
  e.kicked_by_scalar = kicked_state(scalar);
  return e;
}

template <int Bits>
Evaluation reference(const World& w) {
  using Policy = KernelPolicy<(Bits & 8) != 0, (Bits & 4) != 0, (Bits & 2) != 0, (Bits & 1) != 0>;
  NeighbourList lists = w.neighbours();
  const Particles& p = w.particles();
  const std::vector<KernelBody> body = bodies_of(p);
  Evaluation e;
  e.force.assign(p.size(), KernelForce{0, 0, 0, 0});
  const Material& m = w.config().material;
  LedgerSums* sums = (Bits & 1) ? &e.sums : nullptr;
  accumulate_contact_forces<Policy>(lists.grains(), body.data(), e.force.data(), p.kind.data(), w.config().box,
                                    m.grain, w.dt(), sums);
  accumulate_contact_forces<Policy>(lists.large(), body.data(), e.force.data(), p.kind.data(), w.config().box,
                                    m.projectile, w.dt(), sums);
  e.grain_springs = lists.grains().history;
  e.large_springs = lists.large().history;
  return e;
}

void expect_close(const Evaluation& a, const Evaluation& b, const char* what) {
  double scale = 0.0;
  for (const KernelForce& f : b.force) scale = std::max({scale, std::fabs(f.fx), std::fabs(f.fy), std::fabs(f.torque)});
  ASSERT_GT(scale, 0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.force.size(); ++i)
    worst = std::max({worst, std::fabs(a.force[i].fx - b.force[i].fx), std::fabs(a.force[i].fy - b.force[i].fy),
                      std::fabs(a.force[i].torque - b.force[i].torque)});
  EXPECT_LT(worst, 1e-12 * scale) << what << ": the two passes' forces differ from the reference by " << worst;
  EXPECT_TRUE(same_bits(a.kicked, a.kicked_by_scalar)) << what << ": the closing kick of pass 2 is not the scalar one";
  EXPECT_TRUE(same_bits(a.grain_springs, b.grain_springs)) << what << ": grain springs";
  EXPECT_TRUE(same_bits(a.large_springs, b.large_springs)) << what << ": ball springs";
  const auto close_sums = [&](const PerClass& x, const PerClass& y, const char* channel) {
    for (int c = 0; c < kNumContactClasses; ++c)
      EXPECT_NEAR(x[c], y[c], 1e-12 * std::max(1.0, std::fabs(y[c]))) << what << ": " << channel << " class " << c;
  };
  close_sums(a.sums.normal_dissipation, b.sums.normal_dissipation, "normal dissipation");
  close_sums(a.sums.tangential_dissipation, b.sums.tangential_dissipation, "tangential dissipation");
  close_sums(a.sums.elastic, b.sums.elastic, "elastic");
}

}  // namespace

TEST(ContactForces, TwoPassesAgreeWithTheScalarReferenceKernel) {
  const World w = settled_scene(1, 12000, true);
  ASSERT_GT(w.neighbours().grains().pairs(), 3 * ContactForces::kPairBlock) << "several blocks";
  ASSERT_GT(w.neighbours().large().pairs(), 10u) << "the ball is in the bed";
  std::size_t sliding_or_loaded = 0;
  for (double xi : w.neighbours().grains().history) sliding_or_loaded += xi != 0.0;
  ASSERT_GT(sliding_or_loaded, 50u) << "springs are loaded";
  expect_close(two_pass(w, 15, 1), reference<15>(w), "friction+tangential damping+normal damping+ledger");
  expect_close(two_pass(w, 11, 1), reference<11>(w), "friction+normal damping+ledger");
  expect_close(two_pass(w, 9, 1), reference<9>(w), "friction+undamped+ledger");
  expect_close(two_pass(w, 3, 1), reference<3>(w), "frictionless+normal damping+ledger");
  expect_close(two_pass(w, 10, 1), reference<10>(w), "friction+normal damping");
  expect_close(two_pass(w, 10, 3), reference<10>(w), "friction+normal damping, 3 threads");
}

// Two evaluations bit for bit: forces, springs, the kicked state, the ledger's sums.
void expect_same_evaluation(const Evaluation& a, const Evaluation& b, const std::string& what) {
  EXPECT_EQ(std::memcmp(a.force.data(), b.force.data(), a.force.size() * sizeof(KernelForce)), 0) << what;
  EXPECT_TRUE(same_bits(a.grain_springs, b.grain_springs)) << what << ": grain springs";
  EXPECT_TRUE(same_bits(a.large_springs, b.large_springs)) << what << ": ball springs";
  EXPECT_TRUE(same_bits(a.kicked, b.kicked)) << what << ": the kicked state";
  EXPECT_EQ(std::memcmp(&a.sums, &b.sums, sizeof a.sums), 0) << what << ": the ledger's sums";
}

std::size_t steps_of(const std::vector<std::vector<SweepStep>>& side, SweepStep::Kind kind) {
  std::size_t count = 0;
  for (const auto& steps : side)
    for (const SweepStep& s : steps) count += s.kind == kind;
  return count;
}

TEST(SweepSchedule, ShortWavesKeepTheForcesInASmallRingAndChangeNoBit) {
  const World w = settled_scene(1, 12000, true);
  const std::size_t n = w.particles().size(), pairs = w.neighbours().grains().pairs();
  const Evaluation one_wave = two_pass(w, 15, 1, n);
  expect_close(one_wave, reference<15>(w), "one wave");
  expect_same_evaluation(two_pass(w, 15, 3, 0), one_wave, "3 threads, no waves");
  for (const int threads : {1, 3}) {
    SweepSchedule plan;
    const Evaluation waves = two_pass(w, 15, threads, 16, &plan);
    const std::string what = std::to_string(threads) + " threads, waves of 16 grains";
    ASSERT_EQ(plan.threads(), static_cast<std::size_t>(threads)) << what;
    EXPECT_GT(steps_of(plan.after, SweepStep::SumGroups), 20u * static_cast<std::size_t>(threads)) << what;
    // The point of the waves: the forces wait in rings holding a small part
    // of the slots (so each ring is overwritten many times in a step).
    EXPECT_LT(plan.ring_slots, pairs / 4) << what;
    expect_same_evaluation(waves, one_wave, what);
  }
}

TEST(SweepSchedule, ParticlesInAnyOrderAndALargeGrainGiveTheReferenceForces) {
  // A pile with a large grain (in the grain list: its row lists partners
  // before it) landed on it, its particles then shuffled (no spatial order:
  // a row's partners are anywhere, a ring can hold no less than everything).
  World w(scene_config(1, true, false));
  crater::test::add_floor(w, 0.0);
  crater::test::add_hex_grains(w, 1500, 0.9, 1.1, 0.5, 7u);
  const auto big = w.add(Kind::Grain, 20.0, 48.5, 6.0, 2.0 * kGrainDensity);
  w.particles().vy[big] = -5.0;
  w.run(12000);
  WorldState state = w.state();
  std::vector<std::uint32_t> order(state.particles.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(11u));
  state.particles.permute(order);
  WorldConfig cfg = scene_config(1, true, false);
  cfg.sort_every_builds = 0;
  World shuffled(cfg);
  shuffled.restore(state);
  ASSERT_EQ(shuffled.neighbours().large_particles().size(), 1u) << "the large grain";
  const std::uint32_t at = shuffled.neighbours().large_particles()[0];
  const PairList& g = shuffled.neighbours().grains();
  std::size_t before_it = 0;
  for (std::size_t k = g.row_start[at]; k < g.row_start[at + 1]; ++k) before_it += g.partner[k] < at;
  ASSERT_GT(g.row_start[at + 1] - g.row_start[at], 8u) << "the large grain is on the pile";
  ASSERT_GT(before_it, 0u) << "its row lists partners before it";
  for (const int threads : {1, 2, 3}) {
    SweepSchedule plan;
    const Evaluation waves = two_pass(shuffled, 15, threads, 16, &plan);
    const std::string what = std::to_string(threads) + " threads, shuffled";
    EXPECT_GT(steps_of(plan.before, SweepStep::GrainSlots), 0u) << what << ": rows swept before the waves";
    expect_close(waves, reference<15>(shuffled), what.c_str());
  }
}

TEST(ContactForces, EveryVectorUnitGivesTheSameBits) {
  const World w = settled_scene(1, 12000, true);
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  std::vector<Evaluation> results;
  std::vector<std::string> names;
  for (const std::int64_t t : targets) {
    hwy::SetSupportedTargetsForTest(t);
    names.emplace_back(pair_sweep_target());
    results.push_back(two_pass(w, 15, 2));
  }
  hwy::SetSupportedTargetsForTest(0);
  std::string all;
  for (const auto& n : names) all += n + " ";
  std::printf("vector units compared: %s(dispatched normally: %s)\n", all.c_str(), pair_sweep_target());
  if (targets.size() > 1) {
    EXPECT_NE(names.front(), names.back()) << "the dispatch followed the target";
  }
  for (std::size_t k = 1; k < results.size(); ++k) {
    const auto& a = results.front();
    const auto& b = results[k];
    EXPECT_EQ(std::memcmp(a.force.data(), b.force.data(), a.force.size() * sizeof(KernelForce)), 0)
        << names[k] << " forces differ from " << names[0];
    EXPECT_TRUE(same_bits(a.grain_springs, b.grain_springs)) << names[k];
    EXPECT_TRUE(same_bits(a.kicked, b.kicked)) << names[k] << " closing kick";
    EXPECT_TRUE(same_bits(b.kicked, b.kicked_by_scalar)) << names[k] << " closing kick against the scalar one";
    EXPECT_EQ(std::memcmp(&a.sums, &b.sums, sizeof(LedgerSums)), 0) << names[k] << " ledger";
  }
}

// The vectorised kick and drift against the scalar loop that serves the
// frozen region, on every vector unit: all six arrays and the largest
// displacement bit for bit, with grains placed to cross the periodic seam
// both ways and one a hair left of it (whose wrap rounds to the right edge).
TEST(KickDrift, EveryVectorUnitGivesTheScalarLoopsBits) {
  const World w = settled_scene(1, 3000, false);
  const Box& box = w.config().box;
  const double dt = w.dt();
  Particles start = w.particles();
  ASSERT_GT(start.size(), 20u);
  const double hi = box.x_min + box.width;
  start.x[3] = std::nextafter(hi, 0.0), start.vx[3] = 2.0;             // crosses to the left edge
  start.x[7] = box.x_min, start.vx[7] = -3.0;                           // crosses to the right edge
  start.x[11] = box.x_min, start.vx[11] = -1e-17 / dt, start.fx[11] = 0;  // a hair left: rounds onto hi
  const auto run = [&](Particles q, bool vector) {
    const KickDrift s =
        kick_drift_of(q, w.neighbours().x_at_build().data(), w.neighbours().y_at_build().data(), box, dt);
    std::vector<std::uint32_t> all(q.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
    const double worst = vector ? kick_drift(s, 0, q.size()) : kick_drift_indexed(s, all.data(), all.size());
    std::vector<double> state{worst};
    for (const auto* v : {&q.x, &q.y, &q.theta, &q.vx, &q.vy, &q.omega}) state.insert(state.end(), v->begin(), v->end());
    return state;
  };
  const std::vector<double> scalar = run(start, false);
  ASSERT_GT(scalar[0], 0.0) << "grains moved since the build";
  EXPECT_LT(scalar[1 + 3], box.x_min + 1.0) << "grain 3 wrapped to the left edge";
  EXPECT_GT(scalar[1 + 7], hi - 1.0) << "grain 7 wrapped to the right edge";
  EXPECT_EQ(scalar[1 + 11], box.x_min) << "grain 11 stays in the box";
  for (const std::int64_t t : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(t);
    EXPECT_TRUE(same_bits(run(start, true), scalar)) << "vector unit " << hwy::TargetName(t);
  }
  hwy::SetSupportedTargetsForTest(0);
}

// run(n) lets each step but the last do the next one's kick-drift in its
// pass 2 (World::step). That must change no bit against n calls of step(),
// on one thread and two, through rebuilds, reorderings (sort_every_builds =
// 3, whose reordering the fused rim speeds must follow), the ball's own list
// and the health checks (every 100 steps by default: those steps are not
// fused), with the ledger on.
TEST(FusedKickDrift, RunGivesTheBitsOfOneStepAtATime) {
  constexpr std::uint64_t kSteps = 6000;
  for (const int threads : {1, 2}) {
    World whole = settled_scene(threads, 0, true), single = settled_scene(threads, 0, true);
    whole.run(kSteps);
    for (std::uint64_t s = 0; s < kSteps; ++s) single.step();
    EXPECT_GT(whole.neighbours().stats().builds, 6u) << "rebuilt and reordered along the way";
    EXPECT_GT(whole.fused_kick_drifts(), kSteps * 9 / 10) << "most steps fused";
    EXPECT_EQ(single.fused_kick_drifts(), 0u) << "step() alone never fuses";
    expect_same_bits(whole, single, std::to_string(threads) + " threads");
  }
}

// The rim speeds the pair sweep reads are made by the kick-drift, before the
// step decides to rebuild; a rebuild that reorders the particles must not
// leave them in the old order. Reordering at every build (sort_every_builds
// = 1), in runs of two steps (the first fuses the second's kick-drift): after
// each, the sweep's ω r must be the last step's half-step ω (ω minus its
// closing kick, to rounding) times r, particle by particle.
TEST(FusedKickDrift, ReorderingRemakesTheRimSpeeds) {
  WorldConfig cfg = scene_config(1, false, false);
  cfg.sort_every_builds = 1;
  World w(cfg);
  crater::test::add_floor(w, 0.0);
  crater::test::add_hex_grains(w, 1500, 0.9, 1.1, 0.5, 7u);
  throw_ball(w, 48.5);
  int reordered_last = 0;
  for (int chunk = 0; chunk < 1500; ++chunk) {
    const std::vector<std::uint32_t> ids = w.particles().id;
    w.run(2);
    const Particles& p = w.particles();
    const std::vector<double>& spin = w.rim_speeds();
    ASSERT_EQ(spin.size(), p.size());
    // Built in the last step: the lists' positions are the final ones (the closing kick moves nothing).
    const bool built_last = same_bits(w.neighbours().x_at_build(), p.x) && ids != p.id;
    reordered_last += built_last;
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double half_step = p.omega[i] - 0.5 * w.dt() * p.torque[i] * p.inv_inertia[i];
      worst = std::max(worst, std::fabs(spin[i] - half_step * p.radius[i]));
      scale = std::max(scale, std::fabs(half_step * p.radius[i]));
    }
    ASSERT_LE(worst, 1e-12 * scale + 1e-300) << "chunk " << chunk << (built_last ? " (reordered)" : "");
  }
  EXPECT_GT(reordered_last, 5) << "runs that ended on a reordering step";
}

class Threads : public ::testing::TestWithParam<bool> {};

TEST_P(Threads, ARunIsBitIdenticalOnOneTwoAndThreeThreads) {
  constexpr std::uint64_t kSteps = 8000;
  const bool freeze = GetParam();
  const World one = settled_scene(1, kSteps, true, freeze);
  EXPECT_GT(one.neighbours().stats().builds, 6u) << "rebuilt and reordered along the way";
  if (freeze) {
    EXPECT_GT(one.active_region().freezes, 20u) << "grains froze (the active region's paths ran)";
  }
  for (const int threads : {2, 3}) {
    const World many = settled_scene(threads, kSteps, true, freeze);
    EXPECT_EQ(many.threads(), threads);
    expect_same_bits(one, many, std::to_string(threads) + " threads");
  }
  // And without waves, as a bed of this size runs by default: the two
  // passes in pieces that any thread may take (parallel_steal).
  struct TwoPasses {
    TwoPasses() { set_slots_for_waves(std::size_t{1} << 40); }  // more slots than any scene has
    ~TwoPasses() { set_slots_for_waves(0); }
  } two_passes;
  for (const int threads : {2, 3})
    expect_same_bits(one, settled_scene(threads, kSteps, true, freeze), std::to_string(threads) + " threads, two passes");
}

INSTANTIATE_TEST_SUITE_P(AllGrainsAndActiveRegion, Threads, ::testing::Values(false, true),
                         [](const auto& test) { return test.param ? "FreezeAtRest" : "AllGrainsMove"; });

// A rebuild in the same particle order carries springs row by row by index
// (in parallel); one after a reordering looks them up by id. Both must give
// each listed pair the same spring.
TEST(Neighbours, CarryingSpringsByIndexEqualsCarryingThemById) {
  const World w = settled_scene(1, 12000, false);
  const Particles& p = w.particles();
  // Move the grains a little, as between two builds, so pairs come and go.
  Particles moved = p;
  for (std::size_t i = 0; i < moved.size(); ++i)
    if (moved.inv_mass[i] > 0.0) moved.y[i] -= 0.05 * static_cast<double>(i % 7) / 7.0;
  NeighbourList by_index = w.neighbours(), by_id = w.neighbours();
  by_index.set_threads(2);
  by_index.build(moved, w.config().box);
  by_id.build(moved, w.config().box, w.neighbours().remember_springs(p));
  ASSERT_NE(by_index.grains().pairs(), w.neighbours().grains().pairs()) << "the pairs changed";
  EXPECT_TRUE(by_index.grains().partner == by_id.grains().partner);
  EXPECT_TRUE(same_bits(by_index.grains().history, by_id.grains().history));
  EXPECT_TRUE(same_bits(by_index.large().history, by_id.large().history));
  std::size_t carried = 0;
  for (double xi : by_index.grains().history) carried += xi != 0.0;
  EXPECT_GT(carried, 50u) << "springs were carried";
}


// parallel_steal (thread_pool.hpp), which the two passes run on: each item
// of each list exactly once, and a thread held up (as when the host takes
// its core) has the rest of its list done by the others.
TEST(ParallelSteal, EachItemRunsOnceAndAThreadHeldUpHasItsListTakenByTheOthers) {
  const std::vector<std::size_t> sizes = {60, 0, 7};
  std::vector<std::vector<std::atomic<int>>> runs(sizes.size());
  std::vector<std::vector<int>> ran_on(sizes.size());
  for (std::size_t v = 0; v < sizes.size(); ++v) {
    runs[v] = std::vector<std::atomic<int>>(sizes[v]);
    ran_on[v].assign(sizes[v], -1);
  }
  bool slept = false;  // thread 0's alone
  parallel_steal(
      3, [&](std::size_t v) { return sizes[v]; },
      [&](int t, std::size_t v, std::size_t k) {
        if (t == 0 && !slept) {  // thread 0 is held up on the first item it takes
          slept = true;
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
        }
        runs[v][k].fetch_add(1);
        ran_on[v][k] = t;  // each item is written by the one thread that runs it
      });
  std::size_t on_thread_0 = 0;
  for (std::size_t v = 0; v < sizes.size(); ++v)
    for (std::size_t k = 0; k < sizes[v]; ++k) {
      EXPECT_EQ(runs[v][k].load(), 1) << "list " << v << " item " << k;
      on_thread_0 += ran_on[v][k] == 0;
    }
  // Thread 0 starts on list 0, the longest; while it sleeps the other two
  // finish their 7 items and take the rest of its list (within 300 ms: a
  // few microseconds of work), leaving it the item it slept on.
  EXPECT_TRUE(slept);
  EXPECT_LE(on_thread_0, 3u) << "thread 0 ran " << on_thread_0 << " of the 67 items";
  const auto taken = std::count_if(ran_on[0].begin(), ran_on[0].end(), [](int t) { return t != 0; });
  EXPECT_GE(taken, 57) << "the others took " << taken << " of the 60 items of thread 0's list";
}

// Workers left out of a run (fewer tasks than the pool has workers) are woken
// for it all the same; one that wakes late must act on the run it read, never
// on the next one the caller is already writing. Runs of 4 and of 2 tasks
// alternate: every item runs exactly once in every run. ThreadSanitizer
// (tests/README.md, "Sanitizers") checks the hand-over itself: the pool once
// kept a run's worker count in a plain field, which a late worker read while
// the caller wrote the next run's.
TEST(ParallelFor, RunsOfFewerTasksThanWorkersRunEveryItemOnce) {
  std::vector<int> counts(64);
  for (int round = 0; round < 2000; ++round) {
    std::fill(counts.begin(), counts.end(), 0);
    parallel_for(round % 2 == 0 ? 4 : 2, counts.size(), 1, [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t k = begin; k < end; ++k) ++counts[k];
    });
    for (std::size_t k = 0; k < counts.size(); ++k) ASSERT_EQ(counts[k], 1) << "run " << round << ", item " << k;
  }
}
