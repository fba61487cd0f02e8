// What one capture of the dense 20,000-grain bed costs, piece by piece (the
// state captures of runs/state_captures.hpp, against RenderFrame's rendered
// frame in render_bench.cpp): the local packing and |ψ6| the particle file
// carries (on one thread and on two, as a run of two threads computes it), the particles and the contact network as .vtp, and the LAMMPS
// dump, each written atomically (fsynced) to a temporary folder as a run
// writes them.
//   ./build/tests/bench/crater_bench --benchmark_filter=Capture
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "sim/io/lammps_dump.hpp"
#include "sim/io/vtk_polydata.hpp"
#include "sim/protocols/bed_structure.hpp"
#include "tests/bench/dense_bed.hpp"

namespace {

namespace sim = crater::sim;

sim::World settled_world(int n) {
  sim::World world = crater::bench::cached_dense_bed(n).world;
  world.step();  // the neighbour list built, as in a run
  return world;
}

std::string scratch_file(const char* name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("crater_capture_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void CaptureStructure(benchmark::State& state) {
  const sim::World world = settled_world(static_cast<int>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(sim::grain_structure(world.particles(), world.config().box, threads));
}

void CaptureVtkParticles(benchmark::State& state) {
  const sim::World world = settled_world(static_cast<int>(state.range(0)));
  const sim::GrainStructure s = sim::grain_structure(world.particles(), world.config().box);
  const std::string file = scratch_file("particles.vtp");
  for (auto _ : state)
    sim::write_particles_vtp(file, world, {{"local_packing", &s.local_packing}, {"psi6", &s.psi6}});
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
}

void CaptureVtkContacts(benchmark::State& state) {
  const sim::World world = settled_world(static_cast<int>(state.range(0)));
  const std::string file = scratch_file("contacts.vtp");
  for (auto _ : state) sim::write_contacts_vtp(file, world);
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
}

void CaptureLammpsDump(benchmark::State& state) {
  const sim::World world = settled_world(static_cast<int>(state.range(0)));
  const std::string file = scratch_file("particles.lammpstrj");
  for (auto _ : state) sim::write_lammps_dump(file, world, world.steps(), world.time());
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
}

}  // namespace

BENCHMARK(CaptureStructure)->Args({20000, 1})->Args({20000, 2})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(CaptureVtkParticles)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(CaptureVtkContacts)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(CaptureLammpsDump)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
