// Render.*: the offscreen disk renderer, its colours, and PNG files.
//
// The golden images live in tests/golden/. After an intended change of the
// drawing, regenerate them with
//   CRATER_UPDATE_GOLDEN=1 ctest --test-dir build -R Render.Golden
// and look at them before committing. A failing comparison writes the actual
// frame and a diff image (differences ×8, red where a channel is off by more
// than the tolerance) next to the test binary and prints their paths.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <utility>
#include <string>

#include "render/colouring.hpp"
#include "render/disk_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "tests/support/scenes.hpp"

namespace fs = std::filesystem;
using namespace crater;
using namespace crater::render;

namespace {

sim::WorldConfig periodic_box(double width) {
  sim::WorldConfig cfg;
  cfg.box = sim::Box{.periodic_x = true, .x_min = 0.0, .width = width};
  return cfg;
}

// The golden scene: a 20-wide periodic box, a floor of 20 fixed grains, 60
// grains on a slightly compressed triangular lattice (so neighbours overlap
// and touch) with hand-picked radii, the last of the shifted row straddling
// the seam, and a projectile of radius 3 resting on top, pressing into it.
sim::World golden_scene() {
  sim::World world(periodic_box(20.0));
  test::add_floor(world, 0.0);
  const double radii[5] = {0.5, 0.47, 0.52, 0.45, 0.5};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 20; ++col) {
      const double x = col + 0.5 + 0.5 * (row % 2);  // row 1 ends on the seam (x = 20)
      const double y = 0.96 + 0.85 * row;
      world.add(sim::Kind::Grain, x, y, radii[(col * 3 + row) % 5]);
    }
  // Shear the band pattern: the initial x of the top rows as if they had moved.
  sim::Particles& p = world.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Grain) p.x_initial[i] = p.x[i] - 0.8 * (p.y[i] - 0.96);
  world.add(sim::Kind::Projectile, 10.0, 0.96 + 0.85 * 2 + 3.4, 3.0);
  world.rebuild_neighbours();
  return world;
}

struct Comparison {
  double within = 0.0;    // fraction of pixels with every channel within tolerance
  double mean_abs = 0.0;  // over all channels
  Image diff;
};

Comparison compare(const Image& a, const Image& b, int tolerance) {
  Comparison c;
  c.diff = Image(a.width, a.height, {0, 0, 0, 255});
  std::size_t good = 0;
  double sum = 0.0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const Rgba u = a.at(x, y), v = b.at(x, y);
      const int d[4] = {std::abs(u.r - v.r), std::abs(u.g - v.g), std::abs(u.b - v.b),
                        std::abs(u.a - v.a)};
      const int worst = std::max({d[0], d[1], d[2], d[3]});
      sum += d[0] + d[1] + d[2] + d[3];
      if (worst <= tolerance) {
        ++good;
        const auto s = [](int e) { return static_cast<std::uint8_t>(std::min(255, 8 * e)); };
        c.diff.set(x, y, {s(d[0]), s(d[1]), s(d[2]), 255});
      } else {
        c.diff.set(x, y, {255, 0, 0, 255});
      }
    }
  const double n = static_cast<double>(a.width) * a.height;
  c.within = static_cast<double>(good) / n;
  c.mean_abs = sum / (4.0 * n);
  return c;
}

// Per-channel |diff| <= 8 for at least 99.5% of the pixels and a mean
// absolute difference below 1 (llvmpipe is deterministic on one machine;
// the slack absorbs other LLVM/Mesa versions rounding the edges differently).
void expect_matches_golden(const Image& actual, const std::string& name) {
  const fs::path golden = fs::path(CRATER_SOURCE_DIR) / "tests" / "golden" / (name + ".png");
  const char* update = std::getenv("CRATER_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    write_png(golden.string(), actual, PngOptions{9, true});
    std::printf("wrote reference %s\n", golden.c_str());
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << "missing reference " << golden
                                  << " (CRATER_UPDATE_GOLDEN=1 writes it)";
  const Image expected = read_png(golden.string());
  ASSERT_EQ(expected.width, actual.width);
  ASSERT_EQ(expected.height, actual.height);
  const Comparison c = compare(actual, expected, 8);
  const bool ok = c.within >= 0.995 && c.mean_abs < 1.0;
  if (!ok) {
    const fs::path dir = fs::absolute("render_failures");
    fs::create_directories(dir);
    const fs::path a = dir / (name + ".actual.png"), d = dir / (name + ".diff.png");
    write_png(a.string(), actual);
    write_png(d.string(), c.diff);
    std::printf("golden mismatch for %s:\n  actual: %s\n  diff:   %s\n  reference: %s\n", name.c_str(),
                a.c_str(), d.c_str(), golden.c_str());
  }
  EXPECT_GE(c.within, 0.995) << name << ": fraction of pixels within 8 of the reference";
  EXPECT_LT(c.mean_abs, 1.0) << name << ": mean absolute difference";
}

int grey(Rgba c) { return (c.r + c.g + c.b) / 3; }

}  // namespace

// ---------------------------------------------------------------- golden frames

TEST(Render, GoldenBands) {
  OffscreenContext gl(320, 180);
  DiskRenderer renderer(gl);
  const sim::World world = golden_scene();
  RenderOptions opt;
  opt.width = 320;
  opt.height = 180;
  opt.band_width = 5.0;
  const Image img = renderer.render(world, frame_region(10.0, 4.6, 22.0, 320, 180), opt);
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 180);
  // Orientation: the ball (red) is above the floor (dark), left and right
  // margins outside the period stay background.
  const Viewport& v = renderer.last_frame().viewport;
  const auto px = [&](double x, double y) {
    return img.at(static_cast<int>(v.column(x)), static_cast<int>(v.row(y)));
  };
  EXPECT_EQ(px(10.0, 6.0), kProjectileColour);
  EXPECT_EQ(px(9.5, 0.0), kFixedColour);
  EXPECT_EQ(px(-0.5, 2.0), opt.background);
  EXPECT_EQ(px(20.5, 2.0), opt.background);
  expect_matches_golden(img, "render_bands");
}

TEST(Render, GoldenForceChains) {
  OffscreenContext gl(320, 180);
  DiskRenderer renderer(gl);
  const sim::World world = golden_scene();
  RenderOptions opt;
  opt.width = 320;
  opt.height = 180;
  opt.mode = ColourMode::Force;
  opt.outlines = true;
  const Image img = renderer.render(world, frame_region(10.0, 4.6, 22.0, 320, 180), opt);
  EXPECT_GT(renderer.last_frame().lines, 60u);
  EXPECT_GT(renderer.last_frame().force_max, 0.0);
  EXPECT_EQ(renderer.last_frame().range.max, renderer.last_frame().force_max);
  expect_matches_golden(img, "render_force");
}

// ---------------------------------------------------------------- colours

TEST(Render, BandColourShades) {
  const double x_min = 0.0, w = 10.0;
  EXPECT_EQ(band_colour(0.0, x_min, w), kBandLight);     // left edge of band 0
  EXPECT_EQ(band_colour(5.0, x_min, w), kBandLight);
  EXPECT_EQ(band_colour(9.999, x_min, w), kBandLight);
  EXPECT_EQ(band_colour(10.0, x_min, w), kBandDark);     // band 1 starts at its edge
  EXPECT_EQ(band_colour(19.9, x_min, w), kBandDark);
  EXPECT_EQ(band_colour(20.0, x_min, w), kBandLight);
  EXPECT_NE(kBandLight, kBandDark);
  // Offsets from x_min, and positions left of it continue the alternation.
  EXPECT_EQ(band_colour(-25.0 + 3.0, -25.0, w), kBandLight);
  EXPECT_EQ(band_colour(-25.0 + 13.0, -25.0, w), kBandDark);
  EXPECT_EQ(band_colour(-0.001, x_min, w), kBandDark);   // band −1
  EXPECT_EQ(band_colour(-10.0, x_min, w), kBandDark);
  EXPECT_EQ(band_colour(-10.001, x_min, w), kBandLight);  // band −2
  // Periodic wrap: an image one period away has the shade of the original,
  // also when the period is not a multiple of two bands (30 = 3 bands).
  EXPECT_EQ(band_colour(31.0, x_min, w, 30.0), band_colour(1.0, x_min, w, 30.0));
  EXPECT_EQ(band_colour(-1.0, x_min, w, 30.0), band_colour(29.0, x_min, w, 30.0));
  EXPECT_EQ(band_colour(-1.0, x_min, w, 30.0), kBandLight);  // band 2 of the period
  EXPECT_EQ(band_colour(30.0, x_min, w, 30.0), kBandLight);
  // Through colour_of: kinds keep their own colours.
  sim::World world(periodic_box(30.0));
  world.add(sim::Kind::Grain, 12.0, 5.0, 0.5);
  world.add(sim::Kind::Fixed, 1.0, 0.0, 0.5);
  world.add(sim::Kind::Projectile, 15.0, 9.0, 3.0);
  world.add(sim::Kind::Wall, 2.0, 9.0, 0.5);
  ColourContext cc;
  cc.mode = ColourMode::InitialX;
  cc.band_width = 10.0;
  cc.x_min = 0.0;
  cc.period = 30.0;
  const sim::Particles& p = world.particles();
  EXPECT_EQ(colour_of(p, 0, cc), kBandDark);
  EXPECT_EQ(colour_of(p, 1, cc), kFixedColour);
  EXPECT_EQ(colour_of(p, 2, cc), kProjectileColour);
  EXPECT_EQ(colour_of(p, 3, cc), kWallColour);
}

TEST(Render, SequentialMaps) {
  // Speed: viridis ends, clamped outside [0, max], brighter with speed.
  EXPECT_EQ(speed_colour(0.0, 2.0), (Rgba{68, 1, 84, 255}));
  EXPECT_EQ(speed_colour(2.0, 2.0), (Rgba{253, 231, 37, 255}));
  EXPECT_EQ(speed_colour(5.0, 2.0), speed_colour(2.0, 2.0));
  EXPECT_EQ(speed_colour(-1.0, 2.0), speed_colour(0.0, 2.0));
  EXPECT_EQ(speed_colour(1.0, 0.0), speed_colour(0.0, 1.0));
  // Force: darker with force.
  int last_speed = -1, last_force = 1 << 20;
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;
    const Rgba s = speed_colour(t, 1.0), f = force_colour(t, 1.0);
    const int ls = 2 * s.r + 7 * s.g + s.b, lf = 2 * f.r + 7 * f.g + f.b;
    EXPECT_GT(ls, last_speed) << t;
    EXPECT_LT(lf, last_force) << t;
    last_speed = ls;
    last_force = lf;
  }
  EXPECT_EQ(colour_bar(ColourMode::Speed, 11).size(), 11u);
  EXPECT_EQ(colour_bar(ColourMode::Speed, 11).front(), speed_colour(0.0, 1.0));
  EXPECT_EQ(colour_bar(ColourMode::Force, 5).back(), force_colour(1.0, 1.0));
  EXPECT_EQ(colour_bar(ColourMode::InitialX, 2)[1], kBandDark);
}

TEST(Render, SpeedModeUsesTheAutomaticRange) {
  OffscreenContext gl(200, 100);
  DiskRenderer renderer(gl);
  sim::World world(periodic_box(20.0));
  const auto slow = world.add(sim::Kind::Grain, 5.0, 2.0, 1.0);
  const auto fast = world.add(sim::Kind::Grain, 15.0, 2.0, 1.0);
  world.particles().vx[slow] = 1.0;
  world.particles().vy[fast] = -3.0;
  EXPECT_DOUBLE_EQ(auto_speed_max(world), 3.0);  // 99th percentile of two speeds: the larger
  RenderOptions opt;
  opt.width = 200;
  opt.height = 100;
  opt.mode = ColourMode::Speed;
  const Image img = renderer.render(world, frame_region(10.0, 2.0, 20.0, 200, 100), opt);
  EXPECT_DOUBLE_EQ(renderer.last_frame().range.max, 3.0);
  const Viewport& v = renderer.last_frame().viewport;
  const auto px = [&](double x, double y) {
    return img.at(static_cast<int>(v.column(x)), static_cast<int>(v.row(y)));
  };
  EXPECT_EQ(px(5.0, 2.0), speed_colour(1.0, 3.0));
  EXPECT_EQ(px(15.0, 2.0), speed_colour(3.0, 3.0));
  opt.speed_max = 6.0;
  const Image fixed = renderer.render(world, frame_region(10.0, 2.0, 20.0, 200, 100), opt);
  EXPECT_EQ(fixed.at(static_cast<int>(v.column(15.0)), static_cast<int>(v.row(2.0))), speed_colour(3.0, 6.0));
}

// The debugging modes of a bed: a loose pocket cut into a
// hexagonal packing shows in the local-packing colour beyond the golden-image
// tolerance (8 per channel), and a grain touching nobody is a rattler.
TEST(Render, LoosePocketShowsInLocalPackingAndARattlerInCoordination) {
  OffscreenContext gl(400, 240);
  DiskRenderer renderer(gl);
  sim::World world(periodic_box(30.0 * 0.999));
  const double pitch = 0.999;  // touching: every grain has its six contacts
  const double cx = 15.0, cy = 7.0;
  std::size_t loose = 0, dense = 0, lonely = 0;
  for (int r = 0; r < 16; ++r)
    for (int c = 0; c < 30; ++c) {
      const double x = (c + 0.5 + 0.5 * (r % 2)) * pitch, y = 0.5 + r * pitch * std::sqrt(3.0) / 2.0;
      const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
      if (d2 < 9.0 && (r + c) % 2 == 0) continue;  // every other grain gone inside radius 3
      const std::size_t i = world.add(sim::Kind::Grain, x, y, 0.5);
      if (d2 < 1.5) loose = i;
      if (std::fabs(x - 4.0) < 0.5 && std::fabs(y - 7.0) < 0.5) dense = i;
    }
  lonely = world.add(sim::Kind::Grain, 25.0, 18.0, 0.5);  // above the packing, touching nobody
  ASSERT_GT(loose, 0u);
  ASSERT_GT(dense, 0u);
  RenderOptions opt;
  opt.width = 400;
  opt.height = 240;
  opt.mode = ColourMode::LocalPacking;
  const Image img = renderer.render(world, frame_region(15.0, 9.0, 30.0, 400, 240), opt);
  EXPECT_EQ(renderer.last_frame().range.min, kPackingLow);
  const Viewport& v = renderer.last_frame().viewport;
  const sim::Particles& p = world.particles();
  const auto px = [&](const Image& im, std::size_t i) {
    return im.at(static_cast<int>(v.column(p.x[i])), static_cast<int>(v.row(p.y[i])));
  };
  const Rgba a = px(img, loose), b = px(img, dense);
  const int diff = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
  EXPECT_GT(diff, 8) << "loose and dense grains must differ beyond the golden tolerance";
  EXPECT_LT(grey(a), grey(b)) << "viridis: the looser, the darker";
  opt.mode = ColourMode::Coordination;
  const Image coord = renderer.render(world, frame_region(15.0, 9.0, 30.0, 400, 240), opt);
  EXPECT_EQ(px(coord, lonely), kRattlerColour);
  EXPECT_NE(px(coord, dense), kRattlerColour);
}

// ---------------------------------------------------------------- geometry

TEST(Render, DisksAreRoundAndAntialiased) {
  OffscreenContext gl(400, 400);
  DiskRenderer renderer(gl);
  sim::World world(periodic_box(100.0));
  world.add(sim::Kind::Fixed, 50.3, 50.2, 20.0);  // off the pixel grid on purpose
  RenderOptions opt;
  opt.width = opt.height = 400;
  const Image img = renderer.render(world, frame_region(50.0, 50.0, 100.0, 400, 400), opt);
  const double r_px = 20.0 * renderer.last_frame().viewport.scale;  // 80 px
  ASSERT_NEAR(r_px, 80.0, 1e-9);
  const int mid = (grey(kFixedColour) + 255) / 2;
  std::size_t inside = 0, edge = 0;
  int x_lo = 400, x_hi = -1, y_lo = 400, y_hi = -1;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const int g = grey(img.at(x, y));
      if (g < mid) {
        ++inside;
        x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
        y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
      }
      if (g > grey(kFixedColour) + 10 && g < 245) ++edge;
    }
  const double area = std::numbers::pi * r_px * r_px;
  EXPECT_NEAR(static_cast<double>(inside) / area, 1.0, 0.01);
  // As wide as tall (round, not elliptic), 2 r across.
  EXPECT_NEAR(x_hi - x_lo + 1, 2 * r_px, 2.0);
  EXPECT_NEAR(y_hi - y_lo + 1, 2 * r_px, 2.0);
  // The edge is antialiased: a one-pixel ring of intermediate values
  // (the circumference is ~500 px).
  EXPECT_GT(edge, 300u);
  EXPECT_LT(edge, 1000u);
}

TEST(Render, SeamDiskAppearsOnBothSides) {
  OffscreenContext gl(400, 200);
  DiskRenderer renderer(gl);
  sim::World world(periodic_box(20.0));
  world.add(sim::Kind::Fixed, 19.7, 3.0, 1.0);  // crosses x = 20 ≡ 0
  RenderOptions opt;
  opt.width = 400;
  opt.height = 200;
  // Whole box (wider than the period: cut at the box edges).
  {
    const Image img = renderer.render(world, frame_region(10.0, 3.0, 24.0, 400, 200), opt);
    const Viewport& v = renderer.last_frame().viewport;
    const auto px = [&](double x, double y) {
      return img.at(static_cast<int>(v.column(x)), static_cast<int>(v.row(y)));
    };
    EXPECT_EQ(px(19.5, 3.0), kFixedColour);  // the disk itself
    EXPECT_EQ(px(0.3, 3.0), kFixedColour);   // its image past the seam, at the left edge
    EXPECT_EQ(px(0.3, 4.5), opt.background);
    EXPECT_EQ(px(-0.5, 3.0), opt.background);  // outside the period: not repeated
    EXPECT_EQ(px(20.5, 3.0), opt.background);
    EXPECT_EQ(renderer.last_frame().disks, 2u);
  }
  // A view narrower than the box, centred on the seam: one disk, whole.
  {
    const Image img = renderer.render(world, frame_region(0.0, 3.0, 8.0, 400, 200), opt);
    const Viewport& v = renderer.last_frame().viewport;
    const auto px = [&](double x, double y) {
      return img.at(static_cast<int>(v.column(x)), static_cast<int>(v.row(y)));
    };
    EXPECT_EQ(px(-0.3, 3.0), kFixedColour);  // the centre, seen at x − 20
    EXPECT_EQ(px(-1.2, 3.0), kFixedColour);
    EXPECT_EQ(px(0.6, 3.0), kFixedColour);
    EXPECT_EQ(px(0.8, 3.0), opt.background);
    EXPECT_EQ(px(-1.4, 3.0), opt.background);
  }
}

TEST(Render, FrameWorldShowsTheBed) {
  sim::World world(periodic_box(100.0));
  test::add_floor(world, 0.0);
  test::add_lattice_grains(world, 400, 0.9, 1.1, 0.1, 0.0, 7u);
  world.add(sim::Kind::Projectile, 50.0, 200.0, 5.0);  // far above: not framed
  const Camera c = frame_world(world, 1920, 1080, 2.0);
  EXPECT_NEAR((c.x1 - c.x0) / (c.y1 - c.y0), 1920.0 / 1080.0, 1e-9);
  EXPECT_NEAR(c.x0, -2.0, 1e-9);  // the box width across, plus the margin
  EXPECT_NEAR(c.x1, 102.0, 1e-9);
  EXPECT_LE(c.y0, -0.5 - 2.0);
  EXPECT_LT(c.y1, 100.0);
  const Camera r = frame_region(50.0, 10.0, 32.0, 320, 180);
  EXPECT_DOUBLE_EQ(r.x1 - r.x0, 32.0);
  EXPECT_DOUBLE_EQ(r.y1 - r.y0, 18.0);
  EXPECT_DOUBLE_EQ(0.5 * (r.y0 + r.y1), 10.0);
}

// ---------------------------------------------------------------- context limits

TEST(Render, ContextRefusesBadSizes) {
  EXPECT_THROW(OffscreenContext(0, 100), RenderError);
  try {
    OffscreenContext gl(100000, 10);
    ADD_FAILURE() << "a 100000-pixel-wide context was accepted";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("100000x10"), std::string::npos) << e.what();
  }
  OffscreenContext gl(64, 64);
  DiskRenderer renderer(gl);
  sim::World world(periodic_box(10.0));
  RenderOptions opt;  // 1920×1080 does not fit a 64×64 context
  EXPECT_THROW(renderer.render(world, frame_region(5, 5, 10, 64, 64), opt), RenderError);
  opt.width = opt.height = 64;
  EXPECT_THROW(renderer.render(world, Camera{0, 0, 0, 1}, opt), RenderError);
  const Image blank = renderer.render(world, frame_region(5, 5, 10, 64, 64), opt);
  EXPECT_EQ(blank.at(10, 10), opt.background);
}

// ---------------------------------------------------------------- PNG files

TEST(Render, PngWriteErrorsNameThePath) {
  const fs::path tmp = fs::temp_directory_path() / ("crater_render_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const Image img(8, 4, {10, 20, 30, 255});
  // A missing folder.
  const fs::path missing = tmp / "no_such_folder" / "frame.png";
  try {
    write_png(missing.string(), img);
    ADD_FAILURE() << "write into a missing folder succeeded";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(missing.string() + ".part"));
  EXPECT_FALSE(fs::exists(missing));
  // Under a regular file.
  const fs::path file = tmp / "plain_file";
  std::ofstream(file) << "not a folder";
  const fs::path under = file / "frame.png";
  try {
    write_png(under.string(), img);
    ADD_FAILURE() << "write under a regular file succeeded";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(under.string()), std::string::npos) << e.what();
  }
  for (const auto& entry : fs::directory_iterator(tmp))
    EXPECT_EQ(entry.path().string().find(".part"), std::string::npos) << entry.path();
  fs::remove_all(tmp);
}

TEST(Render, PngRoundTripsExactly) {
  const fs::path tmp = fs::temp_directory_path() / ("crater_render_rt_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  Image img(37, 23);  // odd sizes, every channel varying, alpha included
  std::uint32_t state = 12345u;
  for (auto& b : img.rgba) {
    state = state * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>(state >> 24);
  }
  for (const PngOptions& o : {PngOptions{}, PngOptions::fast(), PngOptions{0, false}, PngOptions{9, true}}) {
    const std::string path = (tmp / "rt.png").string();
    write_png(path, img, o);
    const Image back = read_png(path);
    EXPECT_EQ(back.width, img.width);
    EXPECT_EQ(back.height, img.height);
    EXPECT_TRUE(back.rgba == img.rgba) << "level " << o.compression_level;
    EXPECT_FALSE(fs::exists(path + ".part"));
  }
  fs::remove_all(tmp);
}

// A rendered frame also survives the trip through a file.
TEST(Render, FrameRoundTripsThroughPng) {
  OffscreenContext gl(320, 180);
  DiskRenderer renderer(gl);
  RenderOptions opt;
  opt.width = 320;
  opt.height = 180;
  opt.force_chains = true;
  const Image img = renderer.render(golden_scene(), frame_region(10.0, 4.6, 22.0, 320, 180), opt);
  const fs::path path = fs::temp_directory_path() / ("crater_frame_" + std::to_string(::getpid()) + ".png");
  write_png(path.string(), img, PngOptions::fast());
  EXPECT_TRUE(read_png(path.string()).rgba == img.rgba);
  fs::remove(path);
}

// The force colouring and chains see every touching pair of a bed at rest,
// the pairs between frozen grains too (they sit in the lists' dormant part,
// which the stepping skips): against a brute-force search over all pairs, the
// same pairs, the same largest k_n delta and the map's top at the same 99th
// percentile. A walk over the stepped lists alone missed every dormant pair,
// and so most of a frozen bed.
TEST(Render, ForceColouringSeesThePairsOfFrozenGrains) {
  sim::World w = test::committed_bed("quick_bed");
  sim::Effects e = w.config().effects;
  e.freeze_at_rest = true;
  w.set_effects(e);
  sim::Particles& p = w.particles();
  std::fill(p.vx.begin(), p.vx.end(), 0.0);
  std::fill(p.vy.begin(), p.vy.end(), 0.0);
  std::fill(p.omega.begin(), p.omega.end(), 0.0);
  w.run(static_cast<std::uint64_t>(0.5 / w.dt()));
  ASSERT_GT(w.active_region().frozen, p.size() / 2) << "the bed at rest should freeze";
  ASSERT_GT(w.neighbours().stats().dormant_pairs, 0u);

  std::vector<Contact> drawn;
  contact_forces(w, drawn);
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  double drawn_max = 0.0;
  for (const Contact& c : drawn) {
    seen.insert(std::minmax(c.i, c.j));
    drawn_max = std::max(drawn_max, c.fn);
  }
  EXPECT_EQ(seen.size(), drawn.size()) << "a pair drawn twice";
  std::size_t touching = 0;
  double brute_max = 0.0;
  std::vector<double> without_ball;
  const sim::Box& box = w.config().box;
  const sim::Material& m = w.config().material;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      if (sim::is_immobile(p.kind[i]) && sim::is_immobile(p.kind[j])) continue;  // never a pair
      const double dx = box.wrap_dx(p.x[j] - p.x[i]), dy = p.y[j] - p.y[i];
      const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy);
      if (overlap <= 0.0) continue;
      ++touching;
      EXPECT_TRUE(seen.count({i, j})) << "pair " << i << "-" << j << " (overlap " << overlap << ") not drawn";
      const bool ball = p.kind[i] == sim::Kind::Projectile || p.kind[j] == sim::Kind::Projectile;
      brute_max = std::max(brute_max, (ball ? m.projectile : m.grain).kn * overlap);
      if (!ball) without_ball.push_back(m.grain.kn * overlap);
    }
  EXPECT_EQ(drawn.size(), touching);
  EXPECT_DOUBLE_EQ(drawn_max, brute_max);
  // The map's top: the 99th percentile of the contacts without the ball
  // (sorted here, not partially), the ball's own contacts left out of it.
  ASSERT_GE(without_ball.size(), 100u);
  std::sort(without_ball.begin(), without_ball.end());
  const std::size_t k = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(without_ball.size()))) - 1;
  EXPECT_DOUBLE_EQ(auto_force_max(w), without_ball[k]);
  EXPECT_LT(auto_force_max(w), brute_max);
}

// During an impact the ball's few contacts carry forces far above the bed's
// own: the map's top is the grains' 99th percentile whatever the ball
// presses, so the chains it drives stay coloured (a range set by the ball's
// contacts left them all pale), and the ball's contacts are drawn in its colour.
TEST(Render, TheForceRangeIsTheGrainsNotTheBalls) {
  sim::World w = test::committed_bed("quick_bed");
  // A heavy ball pressed into the surface.
  w.add(sim::Kind::Projectile, 15.0, 33.2, 3.0, 40.0);
  w.run(10);
  std::vector<Contact> contacts;
  contact_forces(w, contacts);
  double ball_max = 0.0;
  std::vector<double> grains;
  for (const Contact& c : contacts) {
    if (touches_ball(w.particles(), c)) ball_max = std::max(ball_max, c.fn);
    else grains.push_back(c.fn);
  }
  ASSERT_GE(grains.size(), 100u);
  std::sort(grains.begin(), grains.end());
  const double p99 = grains[static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(grains.size()))) - 1];
  const double top = auto_force_max(w);
  EXPECT_DOUBLE_EQ(top, p99);
  EXPECT_GT(ball_max, 5.0 * top) << "the scene must have a ball pressing far harder than the bed";
  OffscreenContext gl(320, 180);
  DiskRenderer renderer(gl);
  RenderOptions opt;
  opt.width = 320;
  opt.height = 180;
  opt.mode = ColourMode::Force;
  const Image img = renderer.render(w, frame_region(15.0, 28.0, 16.0, 320, 180), opt);
  EXPECT_DOUBLE_EQ(renderer.last_frame().force_max, top);
  EXPECT_DOUBLE_EQ(renderer.last_frame().range.max, top);
  // The chains are coloured: some line pixels are at the map's dark end
  // (above half the top), not all pale.
  std::size_t dark = 0;
  const Rgba half = force_colour(0.5 * top, top);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgba c = img.at(x, y);
      dark += c.r + c.g + c.b < half.r + half.g + half.b && !(c == kFixedColour) ? 1 : 0;
    }
  EXPECT_GT(dark, 200u);
}
