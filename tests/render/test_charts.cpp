// Charts, text, montages and movies: the figure-making half of render/.
// Charts are checked through the SVG gnuplot writes, because tick labels
// there are plain text at known coordinates.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "render/chart.hpp"
#include "render/montage.hpp"
#include "render/movie.hpp"
#include "render/png_io.hpp"
#include "render/process.hpp"
#include "render/text.hpp"
#include "workbench/figures/energy_partition.hpp"

namespace fs = std::filesystem;
using namespace crater::render;
using crater::figures::energy_partition_chart;

namespace {

// A fresh folder per test, removed afterwards.
class Charts : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("crater_charts_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// Restores $PATH on scope exit, so hiding a program cannot leak into later tests.
struct PathOverride {
  explicit PathOverride(const char* value) : saved(std::getenv("PATH") ? std::getenv("PATH") : "") {
    ::setenv("PATH", value, 1);
  }
  ~PathOverride() { ::setenv("PATH", saved.c_str(), 1); }
  std::string saved;
};

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Label {
  double x, y;
  std::string text;
};

// The number a tick label shows: plain ("0.5") or a decade ("10^3", from
// gnuplot's superscript tspan); NaN for other text.
double label_value(const std::string& t) {
  static const std::regex number(R"(-?[0-9.]+(e[-+]?[0-9]+)?)"), decade(R"(10\^(-?[0-9]+))");
  std::smatch m;
  if (std::regex_match(t, m, decade)) return std::pow(10.0, std::stod(m[1]));
  if (std::regex_match(t, number)) return std::stod(t);
  return std::nan("");
}

// Numeric text labels in gnuplot's SVG with the given anchor ("middle" for
// x ticks, "end" for y ticks), grouped by the coordinate they share.
std::map<long, std::vector<Label>> numeric_labels(const std::string& svg, const std::string& anchor, bool by_y) {
  static const std::regex re(
      R"re(<g transform="translate\(([-0-9.]+),([-0-9.]+)\)"[^>]*text-anchor="([a-z]+)">\s*<text>(.*?)</text>)re");
  static const std::regex raised("</tspan><tspan[^>]*dy=\"-[^>]*>"), tag("<[^>]*>| ");
  std::map<long, std::vector<Label>> groups;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
    if ((*it)[3] != anchor) continue;
    const std::string text = std::regex_replace(std::regex_replace((*it)[4].str(), raised, "^"), tag, "");
    if (std::isnan(label_value(text))) continue;
    const Label l{std::stod((*it)[1]), std::stod((*it)[2]), text};
    groups[std::lround(by_y ? l.y : l.x)].push_back(l);
  }
  return groups;
}

// The biggest group: the tick labels of one axis.
std::vector<Label> axis_labels(const std::string& svg, bool x_axis) {
  std::vector<Label> best;
  for (auto& [key, labels] : numeric_labels(svg, x_axis ? "middle" : "end", x_axis))
    if (labels.size() > best.size()) best = labels;
  return best;
}

std::vector<std::string> texts(const std::vector<Label>& ls) {
  std::vector<std::string> t;
  for (const auto& l : ls) t.push_back(l.text);
  return t;
}

// Checks positions along one screen axis are strictly monotone and evenly spaced.
void expect_even(const std::vector<Label>& ls, bool x_axis) {
  ASSERT_GE(ls.size(), 3u);
  const auto pos = [&](std::size_t i) { return x_axis ? ls[i].x : ls[i].y; };
  const double step = pos(1) - pos(0);
  EXPECT_TRUE(x_axis ? step > 0 : step < 0) << "x ticks run left to right, y ticks bottom to top";
  for (std::size_t i = 1; i < ls.size(); ++i) EXPECT_NEAR(pos(i) - pos(i - 1), step, 0.6) << "tick " << ls[i].text;
}

Series line(const std::string& label, std::vector<double> x, std::vector<double> y) {
  Series s;
  s.label = label;
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

bool has_ink(const Image& im, int x0, int y0, int x1, int y1, Rgba bg) {
  for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x)
      if (!(im.at(x, y) == bg)) return true;
  return false;
}

}  // namespace

TEST_F(Charts, LinearTicksAreWhereTheyBelong) {
  LineChart c;
  c.title = "y = x";
  c.xlabel = "x";
  c.ylabel = "y";
  Series s;
  s.label = "y = x";
  for (int i = 0; i <= 10; ++i) s.x.push_back(i), s.y.push_back(i);
  c.series.push_back(s);
  const ChartFiles f = render_chart(c, path("linear"));
  for (const auto& p : {f.data, f.script, f.png, f.svg}) EXPECT_TRUE(fs::exists(p)) << p;
  const std::string svg = slurp(f.svg);
  const auto xs = axis_labels(svg, true), ys = axis_labels(svg, false);
  const std::vector<std::string> expected{"0", "2", "4", "6", "8", "10"};
  EXPECT_EQ(texts(xs), expected);
  EXPECT_EQ(texts(ys), expected);
  expect_even(xs, true);
  expect_even(ys, false);
  const Image png = read_png(f.png);
  EXPECT_EQ(png.width, 1200);
  EXPECT_EQ(png.height, 800);
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_NE(e.path().extension(), ".part") << e.path();
}

TEST_F(Charts, LogLogTicksAreDecades) {
  LineChart c;
  c.title = "y = x^2";
  c.log_x = c.log_y = true;
  Series s;
  s.label = "data";
  s.style = "points";
  for (double x = 1; x <= 1000; x *= 1.5) s.x.push_back(x), s.y.push_back(x * x);
  c.series.push_back(s);
  c.fits.push_back({"guide 1.0 x^{2}", 1.0, 2.0});
  c.xmin = 1;
  c.xmax = 1000;
  c.ymin = 1;
  c.ymax = 1e6;
  const ChartFiles f = render_chart(c, path("loglog"));
  const std::string svg = slurp(f.svg);
  const auto xs = axis_labels(svg, true), ys = axis_labels(svg, false);
  EXPECT_EQ(texts(xs), (std::vector<std::string>{"10^0", "10^1", "10^2", "10^3"}));
  ASSERT_EQ(ys.size(), 7u);
  for (std::size_t i = 0; i < ys.size(); ++i)
    EXPECT_NEAR(label_value(ys[i].text), std::pow(10.0, static_cast<double>(i)), 1e-9) << ys[i].text;
  expect_even(xs, true);
  expect_even(ys, false);
  EXPECT_NE(svg.find("guide 1.0 x"), std::string::npos) << "fit line in the legend";
}

TEST_F(Charts, ScriptRerunsStandalone) {
  LineChart c;
  c.title = "rerun";
  c.series.push_back(line("sin", {0, 1, 2, 3}, {0, 0.84, 0.91, 0.14}));
  fs::create_directories(dir_ / "sub");
  const ChartFiles f = render_chart(c, path("sub/rerun"));
  fs::remove(f.png);
  fs::remove(f.svg);
  // From the script's own folder, as a user would.
  const auto r = run_captured("cd " + shell_quote(path("sub")) + " && gnuplot rerun.gp");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(f.png));
  EXPECT_TRUE(fs::exists(f.svg));
  EXPECT_EQ(read_png(f.png).width, 1200);
  EXPECT_FALSE(fs::exists(dir_ / "rerun.png")) << "the script writes next to itself";
}

TEST_F(Charts, EnergyPartitionFromSyntheticCsv) {
  const std::vector<std::string> names{"t",      "U_b",    "K_b",   "K_g_trans", "K_g_rot",    "D_gg_n",  "D_gg_t",
                                       "dU_g",   "D_bg_n", "D_bg_t", "D_floor",  "dE_elastic", "residual"};
  std::ofstream csv(path("energy.csv"));
  for (std::size_t i = 0; i < names.size(); ++i) csv << (i ? "," : "") << names[i];
  for (std::size_t i = 1; i < names.size(); ++i) csv << "," << names[i] << "_over_E0";
  csv << "\n";
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k, decay = std::exp(-t);
    // Absolute columns (E0 = 100), then the normalised ones the chart reads.
    const std::vector<double> v{0.2 * decay, 0.8 * decay, 0.05 * (1 - decay), 0.01, 0.1 * (1 - decay),
                                0.5 * (1 - decay), 0.02 * t, 0.03 * (1 - decay), 0.01 * (1 - decay), 0.0, 0.0, 0.0};
    csv << t;
    for (double x : v) csv << "," << 100 * x;
    for (double x : v) csv << "," << x;
    csv << "\n";
  }
  csv.close();
  const ChartFiles f = energy_partition_chart(path("energy.csv"), path("energy_partition"), "synthetic impact");
  EXPECT_EQ(read_png(f.png).height, 800);
  const std::string svg = slurp(f.svg);
  for (const char* name : {"ball potential", "ball kinetic", "grain kinetic", "grain–grain normal damping",
                           "grain–grain friction", "grain potential", "ball–grain dissipation", "synthetic impact"})
    EXPECT_NE(svg.find(name), std::string::npos) << name;
  EXPECT_NE(slurp(f.script).find("D_{gg}^{tμ}"), std::string::npos);
  // y runs from slightly below 0 to 1.
  const auto ys = axis_labels(svg, false);
  ASSERT_FALSE(ys.empty());
  EXPECT_EQ(ys.front().text, "0");
  EXPECT_EQ(ys.back().text, "1");

  std::ofstream bad(path("bad.csv"));
  bad << "t,U_b_over_E0\n0,1\n";
  bad.close();
  try {
    energy_partition_chart(path("bad.csv"), path("bad"), "bad");
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("K_b_over_E0"), std::string::npos) << e.what();
  }
}

TEST_F(Charts, MissingOrUnwritableFolderNamesThePath) {
  LineChart c;
  c.series.push_back(line("a", {0, 1}, {0, 1}));
  const std::string missing = path("no/such/folder");
  try {
    render_chart(c, missing + "/chart");
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  // A regular file where the folder should be (root ignores chmod, so this
  // is the unwritable case that works everywhere).
  std::ofstream(path("plain_file")) << "x";
  try {
    render_chart(c, path("plain_file") + "/chart");
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path("plain_file")), std::string::npos) << e.what();
  }
  {
    const PathOverride no_path("/nonexistent");
    try {
      render_chart(c, path("chart"));
      FAIL() << "expected RenderError";
    } catch (const RenderError& e) {
      EXPECT_NE(std::string(e.what()).find("apt-get install gnuplot-nox"), std::string::npos) << e.what();
    }
  }
}

TEST_F(Charts, GnuplotErrorsAreReported) {
  LineChart c;
  c.series.push_back(line("a", {0, 1}, {0, 1}));
  c.legend_position = "nowhere at all";  // not a gnuplot key position
  try {
    render_chart(c, path("broken"));
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot failed"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path("broken.png")));
  EXPECT_FALSE(fs::exists(path("broken.png.part")));
}

TEST_F(Charts, FontInkStaysInsideTextBox) {
  const Font font(default_font_path(), 24);
  const Rgba white{255, 255, 255, 255};
  Image im(400, 80, white);
  const std::string text = "Hello, crater (t = 0.50)";
  const int x = 20, baseline = 50, w = font.text_width(text);
  ASSERT_GT(w, 100);
  EXPECT_LT(w, 380);
  font.draw(im, x, baseline, text, {0, 0, 0, 255});
  const int top = baseline - font.ascender(), bottom = baseline + font.descender();
  EXPECT_TRUE(has_ink(im, x, top, x + w, bottom, white));
  EXPECT_FALSE(has_ink(im, 0, 0, im.width, top, white)) << "above";
  EXPECT_FALSE(has_ink(im, 0, bottom, im.width, im.height, white)) << "below";
  EXPECT_FALSE(has_ink(im, 0, 0, x, im.height, white)) << "left";
  EXPECT_FALSE(has_ink(im, x + w, 0, im.width, im.height, white)) << "right";
  // Coverage is blended, so edges hold greys, not just black and white.
  bool grey = false;
  for (int yy = top; yy < bottom && !grey; ++yy)
    for (int xx = x; xx < x + w && !grey; ++xx) grey = im.at(xx, yy).r > 30 && im.at(xx, yy).r < 225;
  EXPECT_TRUE(grey);
  EXPECT_GT(font.line_height(), 24);
}

TEST_F(Charts, MontageOfTwoPanelsHasCaptionsUnderEach) {
  MontageOptions o;
  const Rgba red{200, 30, 30, 255}, white{255, 255, 255, 255};
  const std::vector<Panel> panels{{Image(120, 80, red), "t = 0"}, {Image(120, 80, red), "t = 1"}};
  const Image sheet = montage(panels, 2, o);
  const Font font(default_font_path(), o.font_size);
  EXPECT_EQ(sheet.width, 2 * o.margin + 2 * 120 + o.columns_gap);
  EXPECT_EQ(sheet.height, 2 * o.margin + 80 + o.caption_gap + font.line_height());
  const int cap_top = o.margin + 80 + o.caption_gap, cap_bottom = cap_top + font.line_height();
  for (int col = 0; col < 2; ++col) {
    const int x0 = o.margin + col * (120 + o.columns_gap);
    EXPECT_EQ(sheet.at(x0 + 60, o.margin + 40), red);
    EXPECT_TRUE(has_ink(sheet, x0, cap_top, x0 + 120, cap_bottom, white)) << "caption under panel " << col;
  }
  EXPECT_FALSE(has_ink(sheet, 0, cap_bottom, sheet.width, sheet.height, white));
  EXPECT_FALSE(has_ink(sheet, o.margin + 120, 0, o.margin + 120 + o.columns_gap, sheet.height, white));

  // Shrinking to 60 px wide halves the panels; a title adds a line on top.
  o.panel_width = 60;
  o.title = "two panels";
  const Image small = montage(panels, 1, o);
  const Font title(default_font_path(), o.title_size);
  EXPECT_EQ(small.height, 2 * o.margin + title.line_height() + o.rows_gap + 2 * (40 + o.caption_gap + font.line_height()) +
                              o.rows_gap);
}

TEST_F(Charts, DownscaleAveragesAreas) {
  Image stripes(6, 2);
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 2; ++y) stripes.set(x, y, x % 2 ? Rgba{255, 255, 255, 255} : Rgba{0, 0, 0, 255});
  const Image half = downscale(stripes, 3);
  ASSERT_EQ(half.width, 3);
  ASSERT_EQ(half.height, 1);
  for (int x = 0; x < 3; ++x) EXPECT_NEAR(half.at(x, 0).r, 128, 1);
  // Non-integer factor 6 -> 4: each sample covers 1.5 source columns.
  const Image odd = downscale(stripes, 4);
  EXPECT_NEAR(odd.at(0, 0).r, 85, 1);   // 1 black + 0.5 white over 1.5 columns
  EXPECT_NEAR(odd.at(1, 0).r, 85, 1);   // 0.5 white + 1 black
  EXPECT_NEAR(odd.at(2, 0).r, 170, 1);  // 1 white + 0.5 black
  EXPECT_NEAR(odd.at(3, 0).r, 170, 1);
}

TEST_F(Charts, ColourBarHasRampAndLabels) {
  const Rgba blue{0, 0, 255, 255}, red{255, 0, 0, 255};
  const Image bar = colour_bar({blue, red}, 0.0, 2.0, "speed", 400, 90);
  EXPECT_EQ(bar.width, 400);
  EXPECT_EQ(bar.height, 90);
  // Bar colours at the ends of a middle row of the bar: find the row by scanning.
  int blue_x = -1, red_x = -1;
  for (int x = 0; x < bar.width; ++x) {
    if (bar.at(x, 15) == blue && blue_x < 0) blue_x = x;
    if (bar.at(x, 15) == red) red_x = x;
  }
  EXPECT_GE(blue_x, 0);
  EXPECT_GT(red_x, blue_x + 300);
  EXPECT_THROW(colour_bar({blue}, 1.0, 1.0, "", 400, 90), RenderError);
  EXPECT_THROW(colour_bar({blue}, 0.0, 1.0, "x", 400, 10), RenderError);
}

TEST_F(Charts, MovieFromTinyFrames) {
  if (find_program("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg not installed";
  fs::create_directories(dir_ / "frames");
  for (int i = 0; i < 10; ++i) {
    Image f(33, 21, {static_cast<std::uint8_t>(20 * i), 100, 200, 255});  // odd size: must be padded
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    write_png(path("frames/") + name, f);
  }
  const MovieResult r = make_movie(path("frames"), "frame_%05d.png", 10.0, path("movie.mp4"));
  EXPECT_TRUE(r.made) << r.message;
  ASSERT_TRUE(fs::exists(path("movie.mp4")));
  EXPECT_GT(fs::file_size(path("movie.mp4")), 100u);
  EXPECT_FALSE(fs::exists(path("movie.part.mp4")));
  {
    const PathOverride no_path("/nonexistent");
    const MovieResult none = make_movie(path("frames"), "frame_%05d.png", 10.0, path("again.mp4"));
    EXPECT_FALSE(none.made);
    EXPECT_NE(none.message.find("ffmpeg not found"), std::string::npos) << none.message;
    EXPECT_TRUE(fs::exists(path("frames/frame_00000.png"))) << "frames are kept";
  }
}

TEST_F(Charts, MovieReportsMissingFrames) {
  const MovieResult r = make_movie(path("no_frames_here"), "frame_%05d.png", 25.0, path("m.mp4"));
  EXPECT_FALSE(r.made);
  EXPECT_NE(r.message.find("frames folder does not exist"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(path("no_frames_here")), std::string::npos) << r.message;
  fs::create_directories(dir_ / "empty");
  const MovieResult e = make_movie(path("empty"), "frame_%05d.png", 25.0, path("m.mp4"));
  EXPECT_FALSE(e.made);
  EXPECT_NE(e.message.find("no frames matching"), std::string::npos) << e.message;
  EXPECT_FALSE(fs::exists(path("m.mp4")));
}
