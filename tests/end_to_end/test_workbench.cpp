// The interactive workbench, driven headless by scripts (and the window
// under xvfb-run): panels where the layout says, a refused edit with
// `crater check`'s message, a saved recipe that `crater run` reproduces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "render/png_io.hpp"
#include "tests/support/cli_helpers.hpp"
#include "workbench/files/json_reader.hpp"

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
// A rectangle of the layout dump: "scene_image", or a window by its title.
R rect_of(const std::string& json, const std::string& name) {
  const crater::files::JsonValue layout = crater::files::parse_json(json, "layout");
  const crater::files::JsonValue* windows = layout.find("windows");
  const crater::files::JsonValue* r = name == "scene_image" ? layout.find("scene_image")
                                      : windows                ? windows->find(name)
                                                               : nullptr;
  if (!r) return {-1, -1, -1, -1};
  const auto at = [&](const char* k) { return static_cast<float>(r->number_or(k, -1.0)); };
  return {at("x"), at("y"), at("w"), at("h")};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The UI locks the bed's keys (edit_policy.hpp), so small beds and impacts
// come as recipe files of their own.
fs::path tiny_bed_recipe(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path p = dir / "tiny_bed.toml";
  std::ofstream(p) << "kind = \"bed\"\nname = \"tiny_bed\"\n[bed]\nn_grains = 200\nwidth = 20.0\n";
  return p;
}
fs::path tiny_impact_recipe(const fs::path& dir, double max_time) {
  fs::create_directories(dir);
  const fs::path p = dir / "tiny_impact.toml";
  std::ofstream(p) << "kind = \"impact\"\nname = \"tiny_impact\"\n[impact]\nbed_recipe = \""
                   << (fs::path(CRATER_SOURCE_DIR) / "recipes" / "small_bed.toml").string() << "\"\nbed_set = \"" << kTinyBed
                   << "\"\ndiameter = 10.0\ndensity_ratio = 2.0\nv0 = 5.0\n[run]\nmax_time = " << max_time << "\n";
  return p;
}

double number(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([-0-9.e+]+)"))) return -1e300;
  return std::stod(m[1]);
}

}  // namespace

TEST(Workbench, HeadlessScriptDrawsThePanelsWhereTheLayoutSays) {
  const fs::path dir = scratch("wb_layout");
  const fs::path shot = dir / "bed.png";
  const fs::path script = write_script(dir, "open " + tiny_bed_recipe(dir).string() + "\n"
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
  const auto check = run_crater("check recipes/small_impact.toml --set impact.diameter=-1");
  ASSERT_EQ(check.code, 2);
  std::string message = check.output;
  while (!message.empty() && message.back() == '\n') message.pop_back();
  const fs::path script = write_script(dir, "open recipes/small_impact.toml\nset impact.diameter -1\nexpect-refused " +
                                                message + "\n");
  const auto r = run_crater("workbench --headless --script " + script.string(), "CRATER_CACHE=" + (dir / "cache").string());
  EXPECT_EQ(r.code, 0) << r.output;
  // And a refusal the check would not give fails the expectation.
  const fs::path bad = write_script(dir / "b", "open recipes/small_impact.toml\nset impact.diameter 8\nexpect-refused must be\n");
  EXPECT_NE(run_crater("workbench --headless --script " + bad.string(), "CRATER_CACHE=" + (dir / "cache").string()).code, 0);
}

TEST(Workbench, ASavedRecipeRunByCraterRunGivesTheUisDepth) {
  const fs::path dir = scratch("wb_save");
  const fs::path saved = dir / "saved.toml";
  const std::string cache = "CRATER_CACHE=" + (dir / "cache").string();
  const fs::path script = write_script(dir, "open " + tiny_impact_recipe(dir, 0.4).string() + "\n"
                                            "set impact.diameter 6\n"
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

TEST(Workbench, RecordWritesTheScenesFramesAndAMovie) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg";
  const fs::path dir = scratch("wb_record");
  const fs::path movie_dir = dir / "movie";
  const fs::path script = write_script(dir, "open " + tiny_bed_recipe(dir).string() + "\nspf 20\n"
                                            "record-start " + movie_dir.string() + "\nplay\nframes 10\npause\n"
                                            "frames 3\nrecord-stop\n");
  const auto r = run_crater("workbench --headless --script " + script.string(), "CRATER_CACHE=" + (dir / "cache").string());
  ASSERT_EQ(r.code, 0) << r.output;
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(movie_dir))
    if (e.path().extension() == ".png") ++pngs;
  // One frame per UI frame showing a new state: the 10 played ones (give or
  // take the one in flight at the pause), none for the 3 paused frames.
  EXPECT_GE(pngs, 9);
  EXPECT_LE(pngs, 11);
  EXPECT_TRUE(fs::exists(movie_dir / "frame_00000.png"));
  ASSERT_TRUE(fs::exists(movie_dir / "movie.mp4")) << r.output;
  EXPECT_GT(fs::file_size(movie_dir / "movie.mp4"), 1000u);
}

TEST(Workbench, OnlyTheBallBeforeReleaseAndTheCaptureKeysAreEditable) {
  const fs::path dir = scratch("wb_locks");
  const fs::path before = dir / "before.json", after = dir / "after.json", reset = dir / "reset.json";
  const fs::path script = write_script(
      dir, "open " + tiny_impact_recipe(dir, 0.2).string() + "\n"
           "set bed.n_grains 100\nexpect-refused bed.n_grains is locked in the workbench: shapes the bed\n"
           "set run.dt 0.0001\nexpect-refused run.dt is locked\n"
           "set impact.diameter 6\ndump-readout " + before.string() + "\n"
           "run 3\nset impact.diameter 7\nexpect-refused impact.diameter is locked in the workbench: the ball is in the bed\n"
           "set frames.fps 12\ndump-readout " + after.string() + "\n"
           "reset\ndump-readout " + reset.string() + "\n");
  const auto r = run_crater("workbench --headless --script " + script.string(), "CRATER_CACHE=" + (dir / "cache").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string b = slurp(before), a = slurp(after), z = slurp(reset);
  EXPECT_TRUE(contains(b, "\"released\": false")) << b;
  EXPECT_TRUE(contains(b, "\"edits\": [\"impact.diameter=6\"]")) << b;
  // The capture key is taken after release and the run is not restarted.
  EXPECT_TRUE(contains(a, "\"released\": true")) << a;
  EXPECT_TRUE(contains(a, "\"edits\": [\"impact.diameter=6\", \"frames.fps=12\"]")) << a;
  EXPECT_GT(number(a, "steps"), 0) << a;
  // Reset keeps the edits and unlocks the ball again.
  EXPECT_TRUE(contains(z, "\"released\": false")) << z;
  EXPECT_TRUE(contains(z, "\"edits\": [\"impact.diameter=6\", \"frames.fps=12\"]")) << z;
  // A refusal the lock would not give fails the expectation.
  const fs::path bad = write_script(dir / "b", "open " + tiny_impact_recipe(dir, 0.2).string() +
                                                   "\nset impact.v0 3\nexpect-refused is locked\n");
  EXPECT_NE(run_crater("workbench --headless --script " + bad.string(), "CRATER_CACHE=" + (dir / "cache").string()).code, 0);
}

TEST(Workbench, TheThroughputReadoutIsNonzeroAfterARunAndWhilePaused) {
  const fs::path dir = scratch("wb_rate");
  const fs::path out = dir / "readout.json";
  const fs::path script = write_script(dir, "open " + tiny_bed_recipe(dir).string() + "\nrun 300\nframes 5\n"
                                            "dump-readout " + out.string() + "\n");
  const auto r = run_crater("workbench --headless --script " + script.string(), "CRATER_CACHE=" + (dir / "cache").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string j = slurp(out);
  EXPECT_EQ(number(j, "steps"), 300) << j;
  EXPECT_GT(number(j, "steps_per_second"), 0) << j;
  EXPECT_GT(number(j, "particle_steps_per_second"), number(j, "steps_per_second")) << j;
}

TEST(Workbench, AClickSelectsTheGrainNearestThePointAndListsItsContacts) {
  const fs::path dir = scratch("wb_click");
  const std::string open = "open " + tiny_bed_recipe(dir).string() + "\nrun 20000\n";  // poured and settling
  const fs::path world_csv = dir / "world.csv", first = dir / "first.json", picked = dir / "picked.json";
  const std::string cache = "CRATER_CACHE=" + (dir / "cache").string();
  auto r = run_crater("workbench --headless --script " +
                          write_script(dir / "a", open + "dump-world " + world_csv.string() + "\ndump-readout " +
                                                      first.string() + "\n").string(), cache);
  ASSERT_EQ(r.code, 0) << r.output;
  struct G {
    long id;
    double x, y, r;
  };
  std::vector<G> grains;
  {
    std::ifstream in(world_csv);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      G g{};
      ASSERT_EQ(std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf", &g.id, &g.x, &g.y, &g.r), 4) << line;
      grains.push_back(g);
    }
  }
  ASSERT_GT(grains.size(), 100u);
  double mx = 0, my = 0;
  const double n = static_cast<double>(grains.size());
  for (const G& g : grains) mx += g.x / n, my += g.y / n;
  const G* target = &grains[0];
  for (const G& g : grains)
    if (std::hypot(g.x - mx, g.y - my) < std::hypot(target->x - mx, target->y - my)) target = &g;
  // Its pixel, off centre by 0.3 radii, from the scene's mapping.
  const std::string j = slurp(first);
  const double sx = number(j, "x"), sy = number(j, "y"), sh = number(j, "h");
  const double ox = number(j, "origin_x"), oy = number(j, "origin_y"), scale = number(j, "scale");
  ASSERT_GT(scale, 0) << j;
  const double px = sx + (target->x + 0.3 * target->r - ox) * scale, py = sy + sh - (target->y - oy) * scale;
  // The expected pick: the grain nearest the world point under that pixel.
  const double wx = ox + (px - sx) / scale, wy = oy + (sh - (py - sy)) / scale;
  const G* expected = &grains[0];
  for (const G& g : grains)
    if (std::hypot(g.x - wx, g.y - wy) < std::hypot(expected->x - wx, expected->y - wy)) expected = &g;
  r = run_crater("workbench --headless --script " +
                     write_script(dir / "b", open + "click " + std::to_string(px) + " " + std::to_string(py) +
                                                 "\ndump-readout " + picked.string() + "\n").string(), cache);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string p = slurp(picked);
  EXPECT_EQ(static_cast<long>(number(p, "selected_id")), expected->id) << p;
  // Its contacts are listed, and each listed grain touches it.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(p, m, std::regex("\"contacts\": \\[([0-9, ]*)\\]"))) << p;
  std::istringstream ids(std::regex_replace(std::string(m[1]), std::regex(","), " "));
  int listed = 0;
  for (long id; ids >> id; ++listed) {
    const auto o = std::find_if(grains.begin(), grains.end(), [&](const G& g) { return g.id == id; });
    ASSERT_NE(o, grains.end());
    EXPECT_LT(std::hypot(o->x - expected->x, o->y - expected->y), o->r + expected->r) << id;
  }
  EXPECT_GE(listed, 1) << p;
}

// A script stops at the first line it cannot carry out, with its line number
// and a non-zero exit: a refused `set` not answered by expect-refused on the
// next line, a negative or non-numeric count.
TEST(Workbench, AScriptStopsAtALineItCannotCarryOut) {
  const fs::path dir = scratch("wb_script_errors");
  const std::string cache = "CRATER_CACHE=" + (dir / "cache").string();
  const std::string open = "open " + tiny_impact_recipe(dir, 0.2).string() + "\n";
  const auto run_script = [&](const std::string& name, const std::string& text) {
    return run_crater("workbench --headless --script " + write_script(dir / name, open + text).string(), cache);
  };
  const auto refused = run_script("a", "set impact.diameter -1\nrun 10\n");
  EXPECT_NE(refused.code, 0) << refused.output;
  EXPECT_NE(refused.output.find("actions.txt:3: the set before this line was refused"), std::string::npos)
      << refused.output;
  const auto last = run_script("b", "run 10\nset impact.diameter -1\n");
  EXPECT_NE(last.code, 0) << last.output;
  EXPECT_NE(last.output.find("actions.txt:3: the last set was refused"), std::string::npos) << last.output;
  for (const char* bad : {"run -5", "run abc", "frames 2.5", "spf"}) {
    const auto r = run_script("c", std::string(bad) + "\n");
    EXPECT_NE(r.code, 0) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("actions.txt:2: expected a whole number >= 0 in: " + std::string(bad)), std::string::npos)
        << r.output;
  }
  // Answered, the refusal passes, and a valid script exits 0.
  EXPECT_EQ(run_script("d", "set impact.diameter -1\nexpect-refused impact.diameter\nrun 10\n").code, 0);
}
