// The interactive workbench, driven headless by scripts (and the window
// under xvfb-run): panels where the layout says, a refused edit with
// `crater check`'s message, a saved recipe that `crater run` reproduces.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "render/png_io.hpp"
#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using crater::test::contains;
using crater::test::run_crater;
using crater::test::scratch;

namespace {

// A tiny bed (300 grains) so a test prepares it in a second or two.
const std::string kTinyBed = "bed.n_grains=300; bed.width=20; preparation.pour_time=3; preparation.compaction=false";

fs::path write_script(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  const fs::path p = dir / "actions.txt";
  std::ofstream(p) << text;
  return p;
}

struct R {
  float x, y, w, h;
};
R rect_of(const std::string& json, const std::string& name) {
  const std::regex re("\"" + name + "\": \\{\"x\": ([-0-9.]+), \"y\": ([-0-9.]+), \"w\": ([-0-9.]+), \"h\": ([-0-9.]+)\\}");
  std::smatch m;
  if (!std::regex_search(json, m, re)) return {-1, -1, -1, -1};
  return {std::stof(m[1]), std::stof(m[2]), std::stof(m[3]), std::stof(m[4])};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(Workbench, HeadlessScriptDrawsThePanelsWhereTheLayoutSays) {
  const fs::path dir = scratch("wb_layout");
  const fs::path shot = dir / "bed.png";
  const fs::path script = write_script(dir, "open recipes/small_bed.toml\n"
                                            "set bed.n_grains 200\nset bed.width 20\n"
                                            "run 400\ncolour packing\npanel bed\n"
                                            "screenshot " + shot.string() + "\n");
  const auto r = run_crater("workbench --headless --script " + script.string(), "CRATER_CACHE=" + (dir / "cache").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const crater::render::Image img = crater::render::read_png(shot.string());
  EXPECT_EQ(img.width, 1600);
  EXPECT_EQ(img.height, 900);
  const std::string layout = slurp(shot.string() + ".layout.json");
  for (const char* name : {"Experiments", "Run", "Scene", "Panels", "scene_image"}) {
    const R w = rect_of(layout, name);
    EXPECT_GE(w.x, 0) << name;
    EXPECT_GE(w.y, 0) << name;
    EXPECT_GT(w.w, 100) << name;
    EXPECT_LE(w.x + w.w, static_cast<float>(img.width) + 0.5f) << name;
    EXPECT_LE(w.y + w.h, static_cast<float>(img.height) + 0.5f) << name;
  }
  // The scene image holds the bed: its centre column has particle colours,
  // not the UI's dark background nor only the view's white.
  const R s = rect_of(layout, "scene_image");
  int coloured = 0;
  const int cx = static_cast<int>(s.x + s.w / 2);
  for (int y = static_cast<int>(s.y); y < static_cast<int>(s.y + s.h); ++y) {
    const auto c = img.at(cx, y);
    if (!(c.r == c.g && c.g == c.b)) ++coloured;
  }
  EXPECT_GT(coloured, 50);
  // Inside the scene window but outside the UI chrome the view's background is light.
  const auto bg = img.at(static_cast<int>(s.x + 5), static_cast<int>(s.y + s.h - 5));
  EXPECT_GT(bg.r, 200);
  // The browser's background is the dark UI.
  const R left = rect_of(layout, "Experiments");
  const auto ui = img.at(static_cast<int>(left.x + left.w - 10), static_cast<int>(left.y + left.h - 10));
  EXPECT_LT(ui.r, 60);
}

TEST(Workbench, AnInvalidEditIsRefusedWithCraterChecksMessage) {
  const fs::path dir = scratch("wb_refuse");
  const auto check = run_crater("check recipes/small_impact.toml --set run.dt=-1");
  ASSERT_EQ(check.code, 2);
  std::string message = check.output;
  while (!message.empty() && message.back() == '\n') message.pop_back();
  const fs::path script = write_script(dir, "open recipes/small_impact.toml\nset run.dt -1\nexpect-refused " +
                                                message + "\n");
  const auto r = run_crater("workbench --headless --script " + script.string(), "CRATER_CACHE=" + (dir / "cache").string());
  EXPECT_EQ(r.code, 0) << r.output;
  // And a refusal the check would not give fails the expectation.
  const fs::path bad = write_script(dir / "b", "open recipes/small_impact.toml\nset run.dt 0.0002\nexpect-refused must be\n");
  EXPECT_NE(run_crater("workbench --headless --script " + bad.string(), "CRATER_CACHE=" + (dir / "cache").string()).code, 0);
}

TEST(Workbench, ASavedRecipeRunByCraterRunGivesTheUisDepth) {
  const fs::path dir = scratch("wb_save");
  const fs::path saved = dir / "saved.toml";
  const std::string cache = "CRATER_CACHE=" + (dir / "cache").string();
  const fs::path script = write_script(dir, "open recipes/small_impact.toml\n"
                                            "set impact.bed_set \"" + kTinyBed + "\"\n"
                                            "set impact.diameter 6\nset run.max_time 0.4\n"
                                            "save " + saved.string() + "\nfinish\n");
  const auto ui = run_crater("workbench --headless --script " + script.string(), cache);
  ASSERT_EQ(ui.code, 0) << ui.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(ui.output, m, std::regex("depth d = ([-0-9.e+]+)"))) << ui.output;
  const double ui_depth = std::stod(m[1]);
  const auto run = run_crater("run " + saved.string() + " --out " + (dir / "run").string(), cache);
  ASSERT_EQ(run.code, 0) << run.output;
  const std::string summary = slurp(dir / "run" / "summary.json");
  ASSERT_TRUE(std::regex_search(summary, m, std::regex("\"depth\": ([-0-9.e+]+)"))) << summary;
  EXPECT_NEAR(std::stod(m[1]), ui_depth, 1e-9 * std::max(1.0, std::abs(ui_depth)));
}

TEST(Workbench, WindowModeRunsFramesUnderXvfbAndExits) {
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "no xvfb-run";
  const fs::path dir = scratch("wb_window");
  // run_crater puts the executable first; xvfb-run must come before it.
  const auto r = run_crater("--version >/dev/null && xvfb-run -a " CRATER_EXE
                            " workbench --frames 300 --width 1024 --height 700",
                            "CRATER_CACHE=" + (dir / "cache").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "300 frames")) << r.output;
}
