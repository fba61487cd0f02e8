// Render benchmarks: one 1920×1080 frame of the prepared 20,000-grain bed,
// coloured by initial x (the Fig. 1 bands), on the OSMesa/llvmpipe context.
//
//   ./build/tests/bench/crater_bench --benchmark_filter=Render
//
//  - RenderFrame/20000: draw + read-back + PNG encode (PngOptions::fast(),
//    written to /dev/shm), with the mean of each part as counters
//    draw_ms / readback_ms / encode_ms;
//  - RenderDraw, RenderReadBack, RenderEncode: each part alone;
//  - RenderFrameZoom/20000: the same frame with the box width across (grains
//    ~10 px in radius, the lower part of the bed cut off), for bigger disks;
//  - DenseBedFrames/20000/N: the dense bed stepped with a frame captured as
//    FrameCapture does (drawn, read back, PNG-encoded) every N steps, and a
//    sampling hook asked every step whether a frame is due; N = 0: the hook
//    alone, never due. items_per_second against DenseBedEffects/baseline is
//    what frame capture costs.
//
//   ./build/tests/bench/crater_bench --benchmark_filter=DenseBedFrames
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "render/disk_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "tests/bench/dense_bed.hpp"

namespace {

using namespace crater;
using Clock = std::chrono::steady_clock;

constexpr int kWidth = 1920, kHeight = 1080;

struct Gl {
  render::OffscreenContext context{kWidth, kHeight};
  render::DiskRenderer renderer{context};
};

Gl& gl() {
  static Gl g;
  return g;
}

std::string frame_path() {
  const std::filesystem::path shm("/dev/shm");
  const std::filesystem::path dir =
      std::filesystem::is_directory(shm) ? shm : std::filesystem::temp_directory_path();
  return (dir / "crater_render_bench.png").string();
}

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

render::Camera whole_bed(const sim::World& world) { return render::frame_world(world, kWidth, kHeight, 2.0); }

render::Camera box_across(const bench::PreparedBed& bed) {
  const double w = bed.world.config().box.width;
  const double h = w * kHeight / kWidth;
  return render::frame_region(bed.world.config().box.x_min + 0.5 * w, bed.surface_height + 4.0 - 0.5 * h,
                              w, kWidth, kHeight);
}

void frame(benchmark::State& state, const render::Camera& camera, const sim::World& world) {
  Gl& g = gl();
  const render::RenderOptions options;  // 1920×1080, initial-x bands
  const std::string path = frame_path();
  render::Image image;
  g.renderer.draw(world, camera, options);  // warm-up: shader JIT, buffer sizes
  g.context.read_back(image, kWidth, kHeight);
  double draw = 0, back = 0, encode = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    g.renderer.draw(world, camera, options);
    g.context.finish();
    const auto t1 = Clock::now();
    g.context.read_back(image, kWidth, kHeight);
    const auto t2 = Clock::now();
    render::write_png(path, image, render::PngOptions::fast());
    const auto t3 = Clock::now();
    draw += ms(t1 - t0);
    back += ms(t2 - t1);
    encode += ms(t3 - t2);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["draw_ms"] = draw / n;
  state.counters["readback_ms"] = back / n;
  state.counters["encode_ms"] = encode / n;
  state.counters["disks"] = static_cast<double>(g.renderer.last_frame().disks);
  state.counters["png_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}

void RenderFrame(benchmark::State& state) {
  const bench::PreparedBed& bed = bench::cached_dense_bed(static_cast<int>(state.range(0)));
  frame(state, whole_bed(bed.world), bed.world);
}

void RenderFrameZoom(benchmark::State& state) {
  const bench::PreparedBed& bed = bench::cached_dense_bed(static_cast<int>(state.range(0)));
  frame(state, box_across(bed), bed.world);
}

void RenderDraw(benchmark::State& state) {
  const bench::PreparedBed& bed = bench::cached_dense_bed(static_cast<int>(state.range(0)));
  Gl& g = gl();
  const render::RenderOptions options;
  const render::Camera camera = whole_bed(bed.world);
  g.renderer.draw(bed.world, camera, options);
  g.context.finish();
  for (auto _ : state) {
    g.renderer.draw(bed.world, camera, options);
    g.context.finish();
  }
  state.counters["disks"] = static_cast<double>(g.renderer.last_frame().disks);
}

void RenderReadBack(benchmark::State& state) {
  const bench::PreparedBed& bed = bench::cached_dense_bed(static_cast<int>(state.range(0)));
  Gl& g = gl();
  g.renderer.draw(bed.world, whole_bed(bed.world), render::RenderOptions{});
  g.context.finish();
  render::Image image;
  for (auto _ : state) {
    g.context.read_back(image, kWidth, kHeight);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}

void RenderEncode(benchmark::State& state) {
  const bench::PreparedBed& bed = bench::cached_dense_bed(static_cast<int>(state.range(0)));
  Gl& g = gl();
  const render::Image image =
      g.renderer.render(bed.world, whole_bed(bed.world), render::RenderOptions{});
  const std::string path = frame_path();
  for (auto _ : state) render::write_png(path, image, render::PngOptions::fast());
  state.counters["png_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}

// Stepping with frame capture every `every` steps (0: never). Real time:
// llvmpipe draws on threads of its own, which the CPU time of this one misses.
// Counters: frame_ms, the mean wall time of one frame (draw, read-back,
// PNG), and frame_share, the fraction of the loop's wall time spent in frames
// (both from the same run, so the machine's load cancels out of the share).
void DenseBedFrames(benchmark::State& state) {
  const bench::PreparedBed& bed = bench::cached_dense_bed(static_cast<int>(state.range(0)));
  const std::int64_t every = state.range(1);
  sim::World world = bed.world;
  Gl& g = gl();
  const render::RenderOptions options;
  const render::Camera camera = whole_bed(world);
  const std::string path = frame_path();
  g.renderer.render(world, camera, options);  // warm-up: shader JIT, buffer sizes
  world.step();                               // validation and first build outside the timed loop
  // The hook run_impact calls after a sample, as FrameCapture::on_sample
  // answers it: a frame when one is due, nothing otherwise.
  std::int64_t step = 0, frames = 0;
  double frame_ms = 0.0;
  const std::function<void(const sim::World&)> on_sample = [&](const sim::World& w) {
    if (every <= 0 || ++step % every != 0) return;
    const auto t0 = Clock::now();
    const render::Image image = g.renderer.render(w, camera, options);
    render::write_png(path, image, render::PngOptions::fast());
    frame_ms += ms(Clock::now() - t0);
    ++frames;
  };
  const auto start = Clock::now();
  for (auto _ : state) {
    world.step();
    on_sample(world);
  }
  const double loop_ms = ms(Clock::now() - start);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(world.particles().size()));
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["frame_ms"] = frames > 0 ? frame_ms / static_cast<double>(frames) : 0.0;
  state.counters["frame_share"] = loop_ms > 0.0 ? frame_ms / loop_ms : 0.0;
  std::filesystem::remove(path);
}

}  // namespace

BENCHMARK(DenseBedFrames)
    ->Args({20000, 0})
    ->Args({20000, 100})
    ->Args({20000, 1000})
    ->Iterations(10000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(RenderFrame)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(RenderFrameZoom)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(RenderDraw)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(RenderReadBack)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(RenderEncode)->Arg(20000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
