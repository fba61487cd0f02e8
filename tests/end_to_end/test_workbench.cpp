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
           "set impact.diameter 6\nset impact.angle 30\ndump-readout " + before.string() + "\n"
           "run 3\nset impact.diameter 7\nexpect-refused impact.diameter is locked in the workbench: the ball is in the bed\n"
           "set impact.angle 20\nexpect-refused impact.angle is locked in the workbench: the ball is in the bed\n"
           "set frames.fps 12\ndump-readout " + after.string() + "\n"
           "reset\ndump-readout " + reset.string() + "\n");
  const auto r = run_crater("workbench --headless --script " + script.string(), "CRATER_CACHE=" + (dir / "cache").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string b = slurp(before), a = slurp(after), z = slurp(reset);
  EXPECT_TRUE(contains(b, "\"released\": false")) << b;
  EXPECT_TRUE(contains(b, "\"edits\": [\"impact.diameter=6\", \"impact.angle=30\"]")) << b;
  // The capture key is taken after release and the run is not restarted.
  EXPECT_TRUE(contains(a, "\"released\": true")) << a;
  EXPECT_TRUE(contains(a, "\"edits\": [\"impact.diameter=6\", \"impact.angle=30\", \"frames.fps=12\"]")) << a;
  EXPECT_GT(number(a, "steps"), 0) << a;
  // Reset keeps the edits and unlocks the ball again.
  EXPECT_TRUE(contains(z, "\"released\": false")) << z;
  EXPECT_TRUE(contains(z, "\"edits\": [\"impact.diameter=6\", \"impact.angle=30\", \"frames.fps=12\"]")) << z;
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

namespace {

struct Disk {
  long id;
  double x, y, r;
};
std::vector<Disk> read_world_csv(const fs::path& p) {
  std::vector<Disk> out;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // id,x,y,radius
  while (std::getline(in, line)) {
    Disk d{};
    if (std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf", &d.id, &d.x, &d.y, &d.r) == 4) out.push_back(d);
  }
  return out;
}

const Disk* largest(const std::vector<Disk>& disks) {
  const Disk* b = nullptr;
  for (const Disk& d : disks)
    if (!b || d.r > b->r) b = &d;
  return b;
}

}  // namespace

// Opening an impact whose bed is cached shows that bed at once, settled as
// the run takes it, with the ball where the run releases it: the state on
// screen before Play is the state the first sample starts from. A bed not
// yet cached is said to be prepared by Play.
TEST(Workbench, TheCachedBedIsOnScreenBeforePlayWithTheBallAtItsRelease) {
  const fs::path dir = scratch("wb_cached_bed");
  const std::string cache = "CRATER_CACHE=" + (dir / "cache").string();
  const std::string open = "open " + tiny_impact_recipe(dir, 0.3).string() + "\n";
  const fs::path fresh = dir / "fresh.json", before = dir / "before.json";
  const fs::path pre = dir / "pre.csv", post = dir / "post.csv";
  // A fresh cache: nothing to show, and the note says Play prepares the bed.
  auto r = run_crater("workbench --headless --script " +
                          write_script(dir / "a", open + "dump-readout " + fresh.string() + "\nrun 1\n").string(),
                      cache);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto f = crater::files::parse_json(slurp(fresh), "fresh");
  EXPECT_EQ(f.number_or("particles", -1), 0.0) << slurp(fresh);
  EXPECT_TRUE(contains(f.string_or("bed_note", ""), "not in the cache")) << slurp(fresh);
  // The bed and its settling are cached now: open again, look without running, then take one sample.
  r = run_crater("workbench --headless --script " +
                     write_script(dir / "b", open + "dump-world " + pre.string() + "\ndump-readout " +
                                                 before.string() + "\nstep\ndump-world " + post.string() + "\n")
                         .string(),
                 cache);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto b = crater::files::parse_json(slurp(before), "before");
  EXPECT_EQ(b.string_or("stage", ""), "waiting for Play") << slurp(before);
  EXPECT_TRUE(contains(b.string_or("bed_note", ""), "cached bed")) << slurp(before);
  const std::vector<Disk> shown = read_world_csv(pre), struck = read_world_csv(post);
  ASSERT_GT(shown.size(), 300u);  // the tiny bed's 300 grains and its floor
  EXPECT_EQ(b.number_or("particles", -1), static_cast<double>(shown.size()));
  ASSERT_EQ(shown.size(), struck.size());
  // The ball (D_b = 10) where the run releases it: the same x, and one
  // sample (0.01 at v0 = 5) above where it is after that sample.
  const Disk* ball = largest(shown);
  const Disk* ball_after = largest(struck);
  ASSERT_NEAR(ball->r, 5.0, 1e-12);
  EXPECT_EQ(ball->id, ball_after->id);
  EXPECT_NEAR(ball->x, ball_after->x, 1e-3);
  EXPECT_NEAR(ball->y - ball_after->y, 5.0 * 0.01, 0.01);
  // The grains are the settled bed the run struck: nearly all still in place after one sample.
  std::size_t still = 0;
  for (std::size_t i = 0; i < shown.size(); ++i)
    if (shown[i].id == struck[i].id && std::hypot(shown[i].x - struck[i].x, shown[i].y - struck[i].y) < 1e-3) ++still;
  EXPECT_GE(static_cast<double>(still), 0.95 * static_cast<double>(shown.size()));
}

// One clock: the Energy tab's last sample sits at the Run panel's t (the
// clock runs on from the bed's preparation, so t exceeds the time since
// release), and at the end the tab's shares are energy.csv's *_over_E0 of
// `crater run` on the same recipe.
TEST(Workbench, TheEnergyTabKeepsTheRunPanelsClockAndEndsOnEnergyCsvsShares) {
  const fs::path dir = scratch("wb_clock_shares");
  const std::string cache = "CRATER_CACHE=" + (dir / "cache").string();
  const fs::path recipe = tiny_impact_recipe(dir, 0.4);
  const fs::path mid = dir / "mid.json", end = dir / "end.json";
  const auto ui = run_crater("workbench --headless --script " +
                                 write_script(dir, "open " + recipe.string() + "\npanel energy\nrun 1500\ndump-readout " +
                                                       mid.string() + "\nfinish\ndump-readout " + end.string() + "\n")
                                     .string(),
                             cache);
  ASSERT_EQ(ui.code, 0) << ui.output;
  const auto m = crater::files::parse_json(slurp(mid), "mid");
  const auto* run_panel = m.find("run_panel");
  const auto* energy_tab = m.find("energy_tab");
  ASSERT_TRUE(run_panel && energy_tab) << slurp(mid);
  EXPECT_EQ(run_panel->string_or("stage", ""), "impact");
  const double t = run_panel->number_or("t", -1), since = run_panel->number_or("since_release", -1);
  EXPECT_NEAR(energy_tab->number_or("last_sample_t", 1e300), t, 1e-9) << slurp(mid);
  EXPECT_NEAR(energy_tab->number_or("last_sample_since_release", 1e300), since, 1e-9) << slurp(mid);
  EXPECT_GT(since, 0.0);
  EXPECT_GT(t, since + 1.0) << "the run's clock starts with the bed's preparation";
  EXPECT_EQ(run_panel->string_or("text", "a"), energy_tab->string_or("text", "b"));

  const auto run = run_crater("run " + recipe.string() + " --out " + (dir / "run").string(), cache);
  ASSERT_EQ(run.code, 0) << run.output;
  std::ifstream csv(dir / "run" / "energy.csv");
  std::string header, line, last;
  while (std::getline(csv, line)) {
    if (line.empty() || line[0] == '#') continue;  // the schema line
    (header.empty() ? header : last) = line;
  }
  std::vector<std::string> names, values;
  for (std::stringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  for (std::stringstream v(last); std::getline(v, line, ',');) values.push_back(line);
  ASSERT_EQ(names.size(), values.size());
  const auto e = crater::files::parse_json(slurp(end), "end");
  const auto* shares = e.find("energy_tab") ? e.find("energy_tab")->find("shares") : nullptr;
  ASSERT_TRUE(shares) << slurp(end);
  int compared = 0;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (!contains(names[k], "_over_E0")) continue;
    const double want = std::stod(values[k]);
    const crater::files::JsonValue* got = shares->find(names[k]);
    ASSERT_TRUE(got) << names[k] << " missing in " << slurp(end);
    ++compared;
    if (std::isnan(want)) {  // a channel without the ledger: null in the dump
      EXPECT_FALSE(got->is_number()) << names[k];
      continue;
    }
    EXPECT_NEAR(shares->number_or(names[k], 1e300), want, 1e-9) << names[k];
  }
  EXPECT_EQ(compared, 13);
}
