// What the coarse-grained fields (sim/analysis/coarse_grain.hpp) of the
// dense 20,000-grain bed cost: every field on a grid over the whole bed, at
// kernel widths w = 1 and 2 d_g, Gaussian (kernel 0) and Lucy (kernel 1), at
// the default spacing w/4, on one thread and on two (the last argument); and
// what writing them as .vti (atomically, fsynced) adds.
//   ./build/tests/bench/crater_bench --benchmark_filter=CoarseGrain
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "sim/analysis/coarse_grain.hpp"
#include "sim/core/contact_walk.hpp"
#include "sim/io/vtk_image.hpp"
#include "tests/bench/dense_bed.hpp"

namespace {

namespace sim = crater::sim;

void CoarseGrainFields(benchmark::State& state) {
  sim::World world = crater::bench::cached_dense_bed(static_cast<int>(state.range(0))).world;
  world.step();  // the neighbour list built, as between the steps of a run
  const double width = static_cast<double>(state.range(1));
  const auto kernel = state.range(2) == 0 ? sim::CgKernel::Gaussian : sim::CgKernel::Lucy;
  sim::CgSpec spec = sim::covering_spec(world, kernel, width);
  spec.threads = static_cast<int>(state.range(3));
  std::size_t cells = 0;
  for (auto _ : state) {
    const sim::CgFields f = sim::compute_fields(world, spec);
    cells = f.size();
    benchmark::DoNotOptimize(f.pressure.data());
  }
  std::size_t contacts = 0;
  sim::for_each_contact(world, [&](const sim::ListedPair&) { ++contacts; });
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["contacts"] = static_cast<double>(contacts);
}

void CoarseGrainVti(benchmark::State& state) {
  sim::World world = crater::bench::cached_dense_bed(static_cast<int>(state.range(0))).world;
  world.step();
  const sim::CgFields f = sim::compute_fields(world, sim::covering_spec(world, sim::CgKernel::Gaussian, 1.0));
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("crater_fields_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "fields.vti").string();
  for (auto _ : state) sim::write_fields_vti(file, f);
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  std::filesystem::remove_all(dir);
}

}  // namespace

BENCHMARK(CoarseGrainVti)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(CoarseGrainFields)
    ->ArgsProduct({{20000}, {1, 2}, {0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
