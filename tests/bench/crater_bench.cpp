// crater_bench: throughput of the DEM core on the dense-bed scenes (tests/bench/dense_bed.hpp), reported as
// items_per_second = particle-steps per second, on one thread unless the
// name ends in the thread count (DenseBedThreaded/20000/2, the scaling and
// impact cases). Every case reports bytes_per_particle (what the world
// holds: particles, lists, the force passes' buffers).
//
//   ./build/tests/bench/crater_bench                       # all benchmarks
//   ./build/tests/bench/crater_bench --benchmark_filter=DenseBed/
//   ./build/tests/bench/crater_bench --lammps-out=out/lammps   # also write the
//        prepared bed as a LAMMPS data file (see tests/bench/lammps/README.md)
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "sim/core/parallel/pair_sweep.hpp"
#include "sim/core/parallel/sweep_schedule.hpp"
#include "sim/io/lammps_bed.hpp"
#include "tests/bench/dense_bed.hpp"

namespace {

using crater::bench::PreparedBed;

// Each prepared scene is built once per process and copied per benchmark
// (the cache is shared with render_bench.cpp).
const PreparedBed& bed(int n, double ball) { return crater::bench::cached_dense_bed(n, ball); }

// An iteration is World::run(kStepsPerIteration), as a run takes its steps
// between samples (run() lets a step's pass 2 do the next one's kick-drift):
// the times printed are per 10 steps, items_per_second per particle-step.
constexpr int kStepsPerIteration = 10;

void run_steps(benchmark::State& state, crater::sim::World world) {
  world.step();  // validation and first build outside the timed loop
  const auto builds0 = world.neighbours().stats().builds;
  for (auto _ : state) world.run(kStepsPerIteration);
  state.SetItemsProcessed(state.iterations() * kStepsPerIteration * static_cast<int64_t>(world.particles().size()));
  state.counters["particles"] = static_cast<double>(world.particles().size());
  state.counters["pairs"] = static_cast<double>(world.neighbours().stats().grain_pairs +
                                                world.neighbours().stats().large_pairs);
  state.counters["rebuilds"] = static_cast<double>(world.neighbours().stats().builds - builds0);
  state.counters["threads"] = world.threads();
  state.counters["bytes_per_particle"] =
      static_cast<double>(world.bytes()) / static_cast<double>(world.particles().size());
  state.SetLabel(crater::sim::pair_sweep_target());
}

// The same bed on N threads (state.range(1)).
void DenseBedThreaded(benchmark::State& state) {
  crater::sim::World world = bed(static_cast<int>(state.range(0)), 0.0).world;
  world.set_threads(static_cast<int>(state.range(1)));
  run_steps(state, world);
}

// Cost per particle-step against size: 5,000 grains (a bed of the same
// width, a quarter as deep), 20,000, and 80,000 and 320,000 (the 20,000 bed
// repeated 4 and 16 times side by side), on state.range(1) threads.
void DenseBedScaling(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  crater::sim::World world = n <= 20000 ? bed(n, 0.0).world : crater::bench::tiled_dense_bed(20000, n / 20000);
  world.set_threads(static_cast<int>(state.range(1)));
  run_steps(state, world);
}

// The two schedules of the force passes on the scaling beds: state.range(2)
// = 0 forces the two passes in pieces any thread may take, 1 the waves
// (sweep_schedule.hpp), whatever the size; to decide whether one serves everywhere.
void DenseBedSchedule(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  crater::sim::World world = n <= 20000 ? bed(n, 0.0).world : crater::bench::tiled_dense_bed(20000, n / 20000);
  world.set_threads(static_cast<int>(state.range(1)));
  const std::size_t before = crater::sim::slots_for_waves();
  crater::sim::set_slots_for_waves(state.range(2) != 0 ? 0 : SIZE_MAX);
  run_steps(state, world);
  crater::sim::set_slots_for_waves(before);
}

// The impact phase: a D_b = 30 ball of twice the grains' density released
// at v0 = 5 onto the 20,000 bed. 0.05 time units after the release (outside
// the timed loop) it is ploughing into the bed, and it keeps moving through
// it for the whole timed run (the counters ball_speed and ball_depth say
// where it was when timing ended): throughput while grains are thrown about
// and the lists rebuilt, to compare with DenseBedThreaded on as many threads.
void DenseBedImpact(benchmark::State& state) {
  const PreparedBed& b = bed(static_cast<int>(state.range(0)), 0.0);
  crater::sim::World world = b.world;
  world.set_threads(static_cast<int>(state.range(1)));
  constexpr double kDiameter = 30.0, kV0 = 5.0;
  const double R = 0.5 * kDiameter;
  const double y0 = crater::sim::touching_height(world, 50.0, R);
  const auto ball = world.add(crater::sim::Kind::Projectile, 50.0, y0, R, 2.0 * crater::sim::kGrainDensity);
  world.particles().vy[ball] = -kV0;
  world.run(static_cast<std::uint64_t>(0.05 / world.dt()));
  run_steps(state, world);
  const std::uint32_t i = world.index_of(world.particles().id[ball]);
  state.counters["ball_speed"] = std::hypot(world.particles().vx[i], world.particles().vy[i]);
  state.counters["ball_depth"] = y0 - world.particles().y[i];
}

void DenseBed(benchmark::State& state) {
  const PreparedBed& b = bed(static_cast<int>(state.range(0)), 0.0);
  state.counters["packing"] = b.packing_fraction;
  run_steps(state, b.world);
}

void DenseBedWithBall(benchmark::State& state) {
  const PreparedBed& b = bed(static_cast<int>(state.range(0)), 50.0);
  state.counters["packing"] = b.packing_fraction;
  run_steps(state, b.world);
}

// What switching one effect on or off costs on the same bed: each capture
// against `baseline` (friction, normal damping, no tangential damping, no
// ledger: the bed as DenseBed steps it), every one a kernel of its own
// (sim/core/effects.hpp). The counter `kernel` is not printable; the name says it.
void DenseBedEffects(benchmark::State& state, crater::sim::Effects effects) {
  crater::sim::World world = bed(static_cast<int>(state.range(0)), 0.0).world;
  world.set_effects(effects);
  if (effects.energy_ledger) world.reset_ledger();
  const std::string kernel = world.kernel_name();
  run_steps(state, world);
  state.SetLabel(kernel + " " + crater::sim::pair_sweep_target());
}

// The active region (effects.freeze_at_rest, default thresholds) on the bed
// at rest, with and without a D_b = 50 ball resting on it: how cheap a step
// becomes once the still grains are out of the loop. The grains freeze over
// the first two checks (0.1 time units), outside the timed loop; the counter
// frozen_fraction says how much of the bed was frozen when timing ended.
void DenseBedFrozen(benchmark::State& state, double ball) {
  crater::sim::World world = bed(static_cast<int>(state.range(0)), ball).world;
  crater::sim::Effects e = world.config().effects;
  e.freeze_at_rest = true;
  world.set_effects(e);
  world.run(static_cast<std::uint64_t>(0.15 / world.dt()));
  state.counters["frozen_fraction"] = static_cast<double>(world.active_region().frozen) /
                                      static_cast<double>(world.particles().size());
  run_steps(state, world);
}

// What the health checks cost (sim/core/health_check.hpp): the same bed with
// a check every `every` steps (0: off; 100 is the default every other
// benchmark here runs with). Run the captures in one sitting and compare.
void DenseBedHealth(benchmark::State& state, std::uint64_t every) {
  crater::sim::World world = bed(static_cast<int>(state.range(0)), 0.0).world;
  crater::sim::HealthLimits limits = world.config().step.health;
  limits.every = every;
  world.set_health(limits);
  run_steps(state, world);
}

}  // namespace

BENCHMARK_CAPTURE(DenseBedHealth, off, 0)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(DenseBedHealth, every_100, 100)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(DenseBedHealth, every_10, 10)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(DenseBedHealth, every_step, 1)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(DenseBedFrozen, bed, 0.0)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(DenseBedFrozen, with_ball, 50.0)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(DenseBed)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(DenseBedThreaded)->Args({20000, 1})->Args({20000, 2})->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(DenseBedScaling)
    ->ArgsProduct({{5000, 20000, 80000, 320000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(DenseBedSchedule)
    ->ArgsProduct({{5000, 20000, 80000, 320000}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(DenseBedImpact)->Args({20000, 1})->Args({20000, 2})->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(DenseBedWithBall)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(DenseBedEffects, baseline, crater::sim::Effects{})
    ->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(DenseBedEffects, ledger_on,
                  crater::sim::Effects{.energy_ledger = true})
    ->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(DenseBedEffects, frictionless,
                  crater::sim::Effects{.friction = false})
    ->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(DenseBedEffects, undamped,
                  crater::sim::Effects{.normal_damping = false})
    ->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(DenseBedEffects, tangential_damping_on,
                  crater::sim::Effects{.tangential_damping = true})
    ->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

int main(int argc, char** argv) {
  std::string lammps_dir;
  for (int a = 1; a < argc; ++a) {
    if (std::strncmp(argv[a], "--lammps-out=", 13) == 0) {
      lammps_dir = argv[a] + 13;
      for (int b = a; b + 1 < argc; ++b) argv[b] = argv[b + 1];
      --argc;
      break;
    }
  }
  if (!lammps_dir.empty()) {
    std::filesystem::create_directories(lammps_dir);
    for (const auto& [ball, name] : {std::pair{0.0, "dense_bed"}, std::pair{50.0, "dense_bed_ball"}}) {
      const crater::sim::World& w = bed(20000, ball).world;
      crater::sim::write_lammps_data(lammps_dir + "/" + name + ".data",
                                     crater::sim::lammps_data_of(w.particles(), w.config().box));
    }
    std::fprintf(stderr, "wrote %s/dense_bed.data and dense_bed_ball.data\n", lammps_dir.c_str());
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
