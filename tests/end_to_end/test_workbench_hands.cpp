// The workbench as an instrument, driven headless by scripts: a run
// scrubbed back and branched replays bit for bit; a grain held by the mouse
// follows the cursor with its work booked and the ledger closed; a launch
// aimed by a drag sets the ball's keys from the drag's geometry; the Log
// tab holds every line the run printed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "tests/end_to_end/workbench_scripts.hpp"
#include "tests/support/cli_helpers.hpp"

namespace fs = std::filesystem;
using crater::test::contains;
using crater::test::run_crater;
using crater::test::scratch;
using namespace crater::test::workbench;

namespace {

crater::test::CommandResult run_script(const fs::path& dir, const std::string& name, const std::string& text) {
  return run_crater("workbench --headless --script " + write_script(dir / name, text).string(),
                    "CRATER_CACHE=" + (dir / "cache").string());
}

// A number of the readout JSON by its dotted path ("history.states").
double readout(const fs::path& p, const std::string& path) {
  const crater::files::JsonValue j = crater::files::parse_json(slurp(p), p.string());
  const crater::files::JsonValue* v = &j;
  std::istringstream parts(path);
  std::string part;
  while (v && std::getline(parts, part, '.')) v = v->find(part);
  if (v && v->type == crater::files::JsonValue::Type::Boolean) return v->boolean ? 1.0 : 0.0;
  return v && v->is_number() ? v->number : -1e300;
}

// The number a saved (resolved) recipe gives a key by its bare name ("v0"), -1e300 if absent.
double toml_number(const std::string& toml, const std::string& name) {
  const auto at = toml.find("\n" + name + " = ");
  return at == std::string::npos ? -1e300 : std::stod(toml.substr(at + name.size() + 4));
}

const Disk* by_id(const std::vector<Disk>& disks, long id) {
  for (const Disk& d : disks)
    if (d.id == id) return &d;
  return nullptr;
}

}  // namespace

// The history keeps whole states (world and the impact's progress): a run
// continued from one of them is the first pass again, to the last bit of
// every position, velocity and spin and of the final depth.
TEST(WorkbenchHands, ScrubbingBackAndBranchingReplaysTheFirstPassBitForBit) {
  const fs::path dir = scratch("wb_scrub");
  const fs::path recipe = tiny_impact_recipe(dir, 1.5);
  const auto r = run_script(dir, "a",
                            "open " + recipe.string() + "\nfinish\n"
                            "dump-world " + (dir / "first.csv").string() + "\n"
                            "dump-readout " + (dir / "first.json").string() + "\n"
                            "scrub 40\n"
                            "dump-world " + (dir / "scrubbed.csv").string() + "\n"
                            "dump-readout " + (dir / "scrubbed.json").string() + "\n"
                            "branch\nfinish\n"
                            "dump-world " + (dir / "second.csv").string() + "\n"
                            "dump-readout " + (dir / "second.json").string() + "\n");
  ASSERT_EQ(r.code, 0) << r.output;
  // The state scrubbed to is an earlier one, not the end.
  EXPECT_GT(readout(dir / "first.json", "history.states"), 40);
  EXPECT_EQ(readout(dir / "scrubbed.json", "history.scrubbed"), 40);
  EXPECT_NE(slurp(dir / "scrubbed.csv"), slurp(dir / "first.csv"));
  // Replayed from it: the same bits (the CSV has shortest round-trip digits).
  EXPECT_EQ(slurp(dir / "second.csv"), slurp(dir / "first.csv"));
  const double d1 = readout(dir / "first.json", "depth"), d2 = readout(dir / "second.json", "depth");
  EXPECT_GT(d1, 0.0);
  EXPECT_EQ(d1, d2);
  // The branch kept the states up to the branch point and added its own.
  EXPECT_EQ(readout(dir / "second.json", "history.states"), readout(dir / "first.json", "history.states"));
  EXPECT_EQ(readout(dir / "second.json", "impact_samples"), readout(dir / "first.json", "impact_samples"));
}

// The memory of the history is bounded and stated: with a budget far below
// what the impact's states take (1 MB), it never passes it and still spans
// the whole impact, thinned to every stride-th sample rather than cut.
TEST(WorkbenchHands, TheHistoryStaysWithinItsBudgetAndSpansTheWholeImpact) {
  const fs::path dir = scratch("wb_history_budget");
  const fs::path script = write_script(dir / "a", "open " + tiny_impact_recipe(dir, 1.5).string() + "\nfinish\n"
                                                  "dump-readout " + (dir / "end.json").string() + "\n");
  const auto r = run_crater("workbench --headless --history-mb 1 --script " + script.string(),
                            "CRATER_CACHE=" + (dir / "cache").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path j = dir / "end.json";
  EXPECT_EQ(readout(j, "history.budget"), 1 << 20);
  EXPECT_GT(readout(j, "history.bytes"), 0.5 * (1 << 20));
  EXPECT_LE(readout(j, "history.bytes"), 1 << 20);
  const double stride = readout(j, "history.stride");
  EXPECT_GE(stride, 2.0);  // it had to thin
  EXPECT_GE(readout(j, "history.states"), 3.0);
  EXPECT_EQ(readout(j, "history.t_first"), 0.0);  // the release is kept
  // The last state kept is within one stride of samples (0.01 apart) of the end.
  EXPECT_GE(readout(j, "history.t_last"), 1.5 - 0.01 * (stride + 1));
}

// A grain pressed on with the pull tool is held by a spring to the cursor:
// it rises toward the cursor, the hand's work is booked, and the ledger
// still closes within the tolerance every impact meets (5e-3 of what came in).
TEST(WorkbenchHands, AGrainPulledByTheMouseFollowsItWithItsWorkBooked) {
  const fs::path dir = scratch("wb_pull");
  const fs::path recipe = tiny_impact_recipe(dir, 3.0);
  const std::string start = "open " + recipe.string() + "\nrun 50\n";
  ASSERT_EQ(run_script(dir, "a", start + "dump-world " + (dir / "before.csv").string() + "\ndump-readout " +
                                     (dir / "before.json").string() + "\n")
                .code,
            0);
  // The highest grain away from the ball, and where it is on screen.
  const std::vector<Disk> before = read_world_csv(dir / "before.csv");
  const Disk* ball = largest(before);
  ASSERT_NE(ball, nullptr);
  const Disk* grain = nullptr;
  for (const Disk& d : before)
    if (d.r < 1.0 && std::fabs(d.x - ball->x) > ball->r + 3.0 && (!grain || d.y > grain->y)) grain = &d;
  ASSERT_NE(grain, nullptr);
  const fs::path j = dir / "before.json";
  const double ox = readout(j, "scene.origin_x"), oy = readout(j, "scene.origin_y"), scale = readout(j, "scene.scale");
  const double sx = readout(j, "scene.x"), sy = readout(j, "scene.y"), sh = readout(j, "scene.h");
  const auto px = [&](double x) { return sx + (x - ox) * scale; };
  const auto py = [&](double y) { return sy + sh - (y - oy) * scale; };
  const double lift = 4.0;  // [d_g] above where the grain was
  std::ostringstream s;
  s << start << "tool pull\n"
    << "mouse-down " << px(grain->x) << " " << py(grain->y) << "\n"
    << "mouse-move " << px(grain->x) << " " << py(grain->y + lift) << "\n"
    << "run 3000\n"
    << "dump-world " << (dir / "held.csv").string() << "\n"
    << "dump-readout " << (dir / "held.json").string() << "\n"
    << "mouse-up " << px(grain->x) << " " << py(grain->y + lift) << "\n"
    << "run 100\n"
    << "dump-readout " << (dir / "let_go.json").string() << "\n";
  const auto r = run_script(dir, "b", s.str());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(readout(dir / "held.json", "ledger.held"), static_cast<double>(grain->id));
  const Disk* held = by_id(read_world_csv(dir / "held.csv"), grain->id);
  ASSERT_NE(held, nullptr);
  // The spring (a period of 0.2 at half the critical damping) has brought it
  // to the cursor within a few tenths of a grain, against its weight.
  EXPECT_GT(held->y - grain->y, 0.8 * lift);
  EXPECT_NEAR(held->x, grain->x, 0.5);
  const double work = readout(dir / "held.json", "ledger.external_work");
  EXPECT_GT(work, 0.0);
  EXPECT_EQ(readout(dir / "let_go.json", "ledger.held"), -1.0);
  const double E0 = readout(dir / "let_go.json", "energy_tab.E0");
  EXPECT_LT(std::fabs(readout(dir / "let_go.json", "ledger.residual")), 5e-3 * (E0 + work));
}

// An aim is a drag from where the ball is to land along its launch
// velocity: the ball's keys come from the drag's geometry (0.5 sqrt(g d_g)
// per d_g dragged, the angle from straight down), and it launches.
TEST(WorkbenchHands, ALaunchAimedByDragSetsTheBallsKeysFromTheDrag) {
  const fs::path dir = scratch("wb_aim");
  const fs::path recipe = tiny_impact_recipe(dir, 0.5);
  // The bed prepared once (Play), then the run reset: the cached bed is on
  // screen with the ball at its release, as a user aims it.
  const std::string start = "open " + recipe.string() + "\nrun 1\nreset\n";
  ASSERT_EQ(run_script(dir, "a", start + "dump-readout " + (dir / "before.json").string() + "\n").code, 0);
  const fs::path j = dir / "before.json";
  const double ox = readout(j, "scene.origin_x"), oy = readout(j, "scene.origin_y"), scale = readout(j, "scene.scale");
  const double sx = readout(j, "scene.x"), sy = readout(j, "scene.y"), sw = readout(j, "scene.w"),
               sh = readout(j, "scene.h");
  // From a third of the way across, about 8 d_g to the right and 6 down (ImGui
  // takes the pointer at whole pixels, so the drag is made of whole pixels).
  const double x0 = std::floor(sx + sw / 3), y0 = std::floor(sy + sh / 4);
  const double x1 = x0 + std::round(8.0 * scale), y1 = y0 + std::round(6.0 * scale);
  const double v0 = 0.5 * std::hypot(x1 - x0, y1 - y0) / scale;
  const double angle = std::atan2(x1 - x0, y1 - y0) * 180.0 / 3.14159265358979323846;
  std::ostringstream s;
  s << start << "tool aim\nmouse-down " << x0 << " " << y0 << "\nmouse-move " << x1 << " " << y1 << "\nmouse-up "
    << x1 << " " << y1 << "\nframes 3\nsave " << (dir / "aimed.toml").string() << "\ndump-readout "
    << (dir / "after.json").string() << "\n";
  const auto r = run_script(dir, "b", s.str());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string saved = slurp(dir / "aimed.toml");
  const auto key = [&](const std::string& name) { return toml_number(saved, name); };
  EXPECT_NEAR(v0, 5.0, 0.05);
  EXPECT_NEAR(key("v0"), v0, 5e-4 * v0);  // the keys are typed with 4 significant digits
  EXPECT_NEAR(key("angle"), angle, 0.01);
  const double wx = ox + (x0 - sx) / scale;  // the press, in the world
  (void)oy;
  EXPECT_NEAR(key("x_fraction"), wx / 20.0, 5e-4);  // the tiny bed is 20 wide from x = 0
  EXPECT_EQ(readout(dir / "after.json", "released"), 1.0);

  // Too flat for impact.angle's range (85 degrees from straight down): the
  // aim is refused whole, the ball left where it was and not launched.
  std::ostringstream flat;
  flat << start << "tool aim\nmouse-down " << x0 << " " << y0 << "\nmouse-move " << x0 + std::round(10 * scale) << " "
       << y0 + 1 << "\nmouse-up " << x0 + std::round(10 * scale) << " " << y0 + 1 << "\nframes 3\nsave "
       << (dir / "flat.toml").string() << "\ndump-readout " << (dir / "flat.json").string() << "\ndump-log "
       << (dir / "flat_log.txt").string() << "\n";
  ASSERT_EQ(run_script(dir, "c", flat.str()).code, 0);
  const std::string kept = slurp(dir / "flat.toml");
  const auto kept_key = [&](const std::string& name) { return toml_number(kept, name); };
  EXPECT_EQ(kept_key("x_fraction"), 0.5);
  EXPECT_EQ(kept_key("v0"), 5.0);
  EXPECT_EQ(kept_key("angle"), 0.0);
  EXPECT_EQ(readout(dir / "flat.json", "released"), 0.0);
  EXPECT_TRUE(contains(slurp(dir / "flat_log.txt"), "must be in [-80, 80]")) << slurp(dir / "flat_log.txt");
}

// Every line the run printed on its worker (the bed's preparation, the
// strike) is in the Log tab, as on stderr, with the UI's own messages.
TEST(WorkbenchHands, TheLogHoldsEveryLineTheRunPrinted) {
  const fs::path dir = scratch("wb_log");
  const auto r = run_script(dir, "a",
                            "open " + tiny_impact_recipe(dir, 0.3).string() + "\nset impact.v0 6\nfinish\n"
                            "dump-log " + (dir / "log.txt").string() + "\n");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string log = slurp(dir / "log.txt");
  std::istringstream out(r.output);
  std::string line;
  int printed = 0;
  while (std::getline(out, line))
    if (line.rfind("bed: ", 0) == 0 || line.rfind("impact: ", 0) == 0) {
      ++printed;
      EXPECT_TRUE(contains(log, line + "\n")) << line;
    }
  EXPECT_GE(printed, 3);  // the bed prepared, settled, the strike's start and end
  EXPECT_TRUE(contains(log, "set impact.v0 = 6")) << log;  // the status line's message
  EXPECT_TRUE(contains(log, "impact: d = ")) << log;
}
