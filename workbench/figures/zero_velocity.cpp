// The depth d0 of a ball released at v0 = 0. The paper (Fig. 4 inset, and
// Eq. (1) with H = d) finds d0 linear in the ball size D_b; in our runs d0
// also depends strongly on the density ratio, so linearity is judged at each
// ρ_b/ρ_g on its own: a line d0 = c D_b through the origin, its worst relative
// misfit, and with three or more sizes a free line whose intercept measures a
// departure from proportionality. Across densities, d0/D_b = k (ρ_b/ρ_g)^β;
// setting H = d in the small-depth branches of Eq. (9) (2D: (d/D_b)^{3/2} ∝
// ρ_b/ρ_g) and Eq. (8) (3D: (d/D_b)² ∝ ρ_b/ρ_g) gives β = 2/3 and 1/2.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <iterator>
#include <map>
#include <set>
#include <utility>

#include "render/chart.hpp"
#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/figures/figure_style.hpp"
#include "workbench/figures/zero_velocity.hpp"
#include "workbench/files/output_schema.hpp"

namespace crater::figures {

namespace fs = std::filesystem;

std::vector<DepthPoint> depth_points(const std::vector<DepthRun>& runs) {
  std::vector<DepthPoint> points;
  std::map<std::size_t, std::vector<const DepthRun*>> members;
  std::vector<std::size_t> order;
  for (const DepthRun& r : runs) {
    if (!members.contains(r.point)) order.push_back(r.point);
    members[r.point].push_back(&r);
  }
  for (std::size_t id : order) {
    DepthPoint p;
    const DepthRun& first = *members[id].front();
    p.series = first.series;
    p.diameter = first.diameter;
    p.density_ratio = first.density_ratio;
    p.v0 = first.v0;
    std::vector<double> d, H, X;
    for (const DepthRun* r : members[id]) {
      if (!(r->depth > 0.0)) continue;
      ++p.n;
      p.n_at_rest += r->at_rest;
      d.push_back(r->depth), H.push_back(r->H), X.push_back(r->scaled_energy);
    }
    p.depth = ensemble_stat(d);
    p.H = ensemble_stat(H);
    p.scaled_energy = ensemble_stat(X);
    points.push_back(p);
  }
  return points;
}

DepthRun depth_run_of(const files::CsvTable& t, std::size_t i, std::size_t point) {
  DepthRun r;
  r.point = point;
  r.diameter = t.number(i, "diameter");
  r.density_ratio = t.number(i, "density_ratio");
  r.v0 = t.number(i, "v0");
  r.depth = t.number(i, "depth");
  r.H = t.number(i, "H");
  r.at_rest = t.number(i, "at_rest") != 0.0;
  if (!(r.diameter > 0.0) || !(r.density_ratio > 0.0))
    throw files::CsvError(t.path + " line " + std::to_string(t.lines[i]) + ": diameter and density_ratio must be positive");
  r.scaled_energy = std::pow(r.density_ratio, 1.5) * r.diameter * r.diameter * r.H;
  return r;
}

std::string ensemble_title(const std::string& title, const std::vector<DepthPoint>& points) {
  std::vector<std::size_t> sizes;
  for (const DepthPoint& p : points) sizes.push_back(p.n);
  return title + ": " + ensemble_caption(sizes);
}

void add_d0_markers(const std::vector<DepthPoint>& points, std::size_t k, render::Series& filled,
                    render::Series& hollow, double& d_max, double& y_max) {
  for (const DepthPoint& p : points) {
    if (p.series != k || p.v0 != 0.0 || p.n == 0) continue;
    render::Series& into = p.at_rest() ? filled : hollow;
    into.x.push_back(p.diameter);
    into.y.push_back(p.depth.mean);
    into.y_error.push_back(p.depth.se_or_zero());
    d_max = std::max(d_max, p.diameter);
    y_max = std::max(y_max, p.depth.mean + p.depth.se_or_zero());
  }
}

void add_points_json(files::JsonObject& j, const std::vector<DepthPoint>& points) {
  j.add("points", "ensemble means over the runs of each (D_b, rho_b/rho_g, v0), bars: standard error sd/sqrt(n)");
  j.add("n_points", static_cast<unsigned long long>(points.size()));
  std::vector<files::JsonObject> moving;
  for (const DepthPoint& p : points)
    if (!p.at_rest()) {
      files::JsonObject o;
      o.add("diameter", p.diameter).add("density_ratio", p.density_ratio).add("v0", p.v0);
      o.add("n", static_cast<unsigned long long>(p.n)).add("n_at_rest", static_cast<unsigned long long>(p.n_at_rest));
      moving.push_back(std::move(o));
    }
  j.add("n_points_not_at_rest", static_cast<unsigned long long>(moving.size()));
  j.add_json("points_not_at_rest", json_array(moving));
}

files::JsonObject bootstrap_json(const BootstrapInterval& b) {
  const BootstrapOptions o;
  files::JsonObject j;
  j.add("estimate", b.estimate).add("lo", b.lo).add("hi", b.hi).add("level", b.level);
  j.add("std_error", b.std_error).add("replicates", static_cast<unsigned long long>(b.replicates));
  j.add("scheme", b.scheme.empty() ? "not computed (fewer than three runs)" : b.scheme);
  j.add("seed", static_cast<unsigned long long>(o.seed));
  return j;
}

std::vector<ZeroVelocityLine> fit_zero_velocity_lines(const std::vector<DepthRun>& runs) {
  std::map<double, std::vector<const DepthRun*>> by_density;
  for (const DepthRun& r : runs)
    if (r.v0 == 0.0 && r.depth > 0.0) by_density[r.density_ratio].push_back(&r);
  std::vector<ZeroVelocityLine> lines;
  for (const auto& [rho, members] : by_density) {
    ZeroVelocityLine z;
    z.density_ratio = rho;
    std::vector<double> D, d;
    std::set<double> sizes;
    for (const DepthRun* r : members) {
      if (!r->fitted()) {
        ++z.n_not_at_rest;
        continue;
      }
      D.push_back(r->diameter);
      d.push_back(r->depth);
      sizes.insert(r->diameter);
    }
    z.n = D.size();
    z.n_diameters = sizes.size();
    if (z.n > 0) {
      double dd = 0.0, DD = 0.0;
      for (std::size_t i = 0; i < z.n; ++i) dd += D[i] * d[i], DD += D[i] * D[i];
      const double c = dd / DD;
      double ssr = 0.0, worst = 0.0;
      for (std::size_t i = 0; i < z.n; ++i) {
        const double r = d[i] - c * D[i];
        ssr += r * r;
        worst = std::max(worst, std::fabs(r) / d[i]);
      }
      z.slope_through_origin = c;
      if (z.n >= 2) z.slope_stderr = std::sqrt(ssr / static_cast<double>(z.n - 1) / DD);
      z.max_relative_deviation = worst;
      if (z.n_diameters >= 3) z.free_fit = fit_line(D, d);
      const auto keep = [&](const DepthRun& r) { return r.v0 == 0.0 && r.fitted() && r.density_ratio == rho; };
      const RunGroups groups = run_groups(runs, keep, [](const DepthRun& r) { return RunXY{r.diameter, r.depth}; });
      z.slope_ci = bootstrap(groups, slope_through_origin);
    }
    lines.push_back(std::move(z));
  }
  return lines;
}

files::JsonObject zero_velocity_line_json(const ZeroVelocityLine& z) {
  files::JsonObject o;
  o.add("density_ratio", z.density_ratio).add("n", static_cast<unsigned long long>(z.n));
  o.add("n_diameters", static_cast<unsigned long long>(z.n_diameters));
  o.add("n_not_at_rest", static_cast<unsigned long long>(z.n_not_at_rest));
  o.add("line_drawn", z.line());
  o.add("slope_through_origin", z.slope_through_origin).add("slope_stderr", z.slope_stderr);
  o.add_json("slope_bootstrap", bootstrap_json(z.slope_ci).str(2));
  // Laid out for an element of json_array (one level in); null with
  // fewer than three distinct D_b.
  o.add_json("free_fit", z.free_fit.ok() ? line_fit_json(z.free_fit).str(2) : "");
  o.add("max_relative_deviation", z.max_relative_deviation);
  return o;
}

namespace {

// 1, 2, 5 times the decades inside [lo, hi]; finer steps when that gives
// fewer than three labels.
std::vector<double> log_tics(double lo, double hi) {
  std::vector<double> tics;
  for (const auto& steps : {std::vector<double>{1, 2, 5}, std::vector<double>{1, 1.5, 2, 3, 4, 5, 6, 7, 8, 9}}) {
    tics.clear();
    for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e)
      for (double m : steps) {
        // Rounded to 12 significant digits: 3 × 10^-1 prints as 0.3.
        const double v = std::stod(fmt::format("{:.12g}", m * std::pow(10.0, e)));
        if (v >= lo && v <= hi) tics.push_back(v);
      }
    if (tics.size() >= 3) break;
  }
  return tics;
}

std::string density_label(double rho) { return fmt::format("ρ_b/ρ_g = {:g}", rho); }

// "0.3482" when the error is at rounding level (exact data), else "0.348 ± 0.004".
std::string with_error(double v, double err) {
  if (!(err > 1e-9 * std::fabs(v))) return fmt::format("{:.4g}", v);
  return value_with_error(v, err);
}

// "0.348 D_b, 95 % [0.344, 0.352]" (the bootstrap interval), else
// "(0.348 ± 0.004) D_b" (the fit's error), or "0.3482 D_b" without an error to show.
std::string slope_text(const ZeroVelocityLine& l) {
  if (l.slope_ci.resolved())
    return fmt::format("{:.4g} {} D_b", l.slope_through_origin, interval_text(l.slope_ci));
  const std::string v = with_error(l.slope_through_origin, l.slope_stderr);
  return (v.find("±") == std::string::npos ? v : "(" + v + ")") + " D_b";
}

// β with its bootstrap interval, as a legend or summary prints it.
std::string beta_text(const ZeroVelocity& z) {
  if (z.beta_ci.resolved()) return fmt::format("{:.3g} {}", z.beta, interval_text(z.beta_ci));
  return with_error(z.beta, z.beta_stderr);
}

// Panel (a): d0 against D_b, one marker shape and colour per density, each
// density's line through the origin in its colour (under the markers).
render::LineChart size_panel(const ZeroVelocity& z) {
  render::LineChart c;
  c.title = ensemble_title("(a) Depth at v_0 = 0", z.points);
  c.xlabel = "ball diameter D_b  [d_g]";
  c.ylabel = "final depth d_0  [d_g]";
  c.font_size = 14;
  // Below, as panel (b)'s (three entries each), so the two plots are one height.
  c.legend_position = "below reverse Left";
  c.xmin = 0.0;
  c.ymin = 0.0;
  double d_max = 0.0, y_max = 0.0;
  bool any_hollow = false;
  std::vector<render::Series> lines;  // drawn first, under the markers
  for (std::size_t k = 0; k < z.lines.size(); ++k) {
    const ZeroVelocityLine& l = z.lines[k];
    render::Series filled, hollow;
    filled.style = hollow.style = "points";
    filled.point_type = marker_types(k).first;
    hollow.point_type = marker_types(k).second;
    filled.colour = hollow.colour = render::palette_colour(k);
    double d_top = 0.0;
    add_d0_markers(z.points, k, filled, hollow, d_max, y_max);
    for (const DepthPoint& p : z.points)
      if (p.series == k && p.n_at_rest > 0) d_top = std::max(d_top, p.diameter);
    if (l.line()) {
      render::Series line;
      line.label = density_label(l.density_ratio) + ": d_0 = " + slope_text(l);
      line.colour = filled.colour;
      line.line_width = 1.5;
      line.x = {0.0, 1.08 * d_top};
      line.y = {0.0, l.slope_through_origin * 1.08 * d_top};
      y_max = std::max(y_max, line.y[1]);
      lines.push_back(std::move(line));
    } else if (l.n > 0) {
      filled.label =
          density_label(l.density_ratio) + fmt::format(": d_0/D_b = {:.3g}{} (one D_b)", l.slope_through_origin,
                                                       l.slope_ci.resolved() ? " " + interval_text(l.slope_ci) : "");
    } else {
      hollow.label = density_label(l.density_ratio) + " (none at rest)";
    }
    if (filled.x.empty() && hollow.label.empty()) std::swap(filled.label, hollow.label);  // keep the density in the legend
    if (!filled.x.empty()) c.series.push_back(std::move(filled));
    if (!hollow.x.empty()) c.series.push_back(std::move(hollow)), any_hollow = true;
  }
  c.series.insert(c.series.begin(), std::make_move_iterator(lines.begin()), std::make_move_iterator(lines.end()));
  if (any_hollow) c.series.push_back(hollow_marker_key());
  c.xmax = 1.12 * d_max;
  c.ymax = 1.08 * y_max;
  return c;
}

// Panel (b): d0/D_b of every run against ρ_b/ρ_g in log–log, the power-law
// fit (a straight segment in log–log, drawn under the markers) and the
// reference slopes through the fitted runs' centre.
render::LineChart density_panel(const ZeroVelocity& z) {
  render::LineChart c;
  c.title = "(b) d_0/D_b against density ratio";
  c.xlabel = "density ratio ρ_b/ρ_g";
  c.ylabel = "d_0/D_b";
  c.font_size = 14;
  c.log_x = c.log_y = true;
  // Below the plot: inside, the key hid the densest runs and the fit wherever it went.
  c.legend_position = "below reverse Left";
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = 0.0, y_lo = x_lo, y_hi = 0.0;
  for (std::size_t k = 0; k < z.lines.size(); ++k) {
    render::Series filled, hollow;
    filled.style = hollow.style = "points";
    filled.point_type = marker_types(k).first;
    hollow.point_type = marker_types(k).second;
    filled.colour = hollow.colour = render::palette_colour(k);
    for (const DepthPoint& p : z.points) {
      if (p.series != k || p.n == 0) continue;
      const double y = p.depth.mean / p.diameter, e = p.depth.se_or_zero() / p.diameter;
      render::Series& into = p.at_rest() ? filled : hollow;
      into.x.push_back(p.density_ratio);
      into.y.push_back(y);
      into.y_error.push_back(e);
      x_lo = std::min(x_lo, p.density_ratio), x_hi = std::max(x_hi, p.density_ratio);
      y_lo = std::min(y_lo, y - e), y_hi = std::max(y_hi, y + e);
    }
    if (!filled.x.empty()) c.series.push_back(std::move(filled));
    if (!hollow.x.empty()) c.series.push_back(std::move(hollow));
  }
  c.xmin = x_lo / 1.3;
  c.xmax = x_hi * 1.3;
  c.ymin = y_lo / 1.25;
  c.ymax = y_hi * 1.25;
  if (z.power_law.ok()) {
    render::Series fit;
    fit.label = fmt::format("fit: d_0/D_b ∝ (ρ_b/ρ_g)^β, β = {}", beta_text(z));
    fit.colour = "#000000";
    fit.line_width = 2.5;
    // Sampled across the axis: gnuplot leaves out a segment whose two ends
    // both lie outside the y range, which a steep fit's two ends may.
    for (int i = 0; i <= 32; ++i) {
      const double x = *c.xmin * std::pow(*c.xmax / *c.xmin, i / 32.0);
      fit.x.push_back(x);
      fit.y.push_back(z.k * std::pow(x, z.beta));
    }
    c.series.insert(c.series.begin(), std::move(fit));
    double mx = 0.0, my = 0.0, n = 0.0;
    for (const DepthRun& r : z.runs)
      if (r.fitted()) mx += std::log(r.density_ratio), my += std::log(r.depth / r.diameter), n += 1.0;
    mx /= n;
    my /= n;
    struct Guide {
      const char* label;
      double slope;
      int dash;
    };
    for (const Guide& g : {Guide{"slope 2/3 (2D, Eq. 9 at H = d)", 2.0 / 3.0, 2},
                           Guide{"slope 1/2 (3D, Eq. 8 at H = d)", 0.5, 4}})
      c.fits.push_back({g.label, std::exp(my - g.slope * mx), g.slope, g.dash, "#777777", 1.5});
  }
  // The densities themselves label the x axis (a log axis would label decades only).
  std::set<double> densities;
  for (const ZeroVelocityLine& l : z.lines) densities.insert(l.density_ratio);
  if (densities.size() <= 10) c.xtics.assign(densities.begin(), densities.end());
  return c;
}

files::JsonObject power_law_json(const LineFit& f) {
  files::JsonObject o;
  o.add("beta", f.slope).add("beta_stderr", f.slope_stderr).add("k", std::exp(f.intercept)).add("r2", f.r2);
  o.add("n", static_cast<unsigned long long>(f.n));
  return o;
}

std::string summary(const ZeroVelocity& z, bool density_panel_drawn) {
  std::string s = fmt::format(
      "Depth at v0 = 0 (zero_velocity.png): {} of {} runs released at v0 = 0, {} at rest with d > 0 in the fits "
      "({} not at rest, hollow; {} with d ≤ 0, not plotted). ",
      z.runs.size(), z.n_rows, z.n_fitted, z.n_not_at_rest, z.n_nonpositive_depth);
  s += "Linear in D_b at fixed density? ";
  for (const ZeroVelocityLine& l : z.lines) {
    s += density_label(l.density_ratio) + ": ";
    if (l.line()) {
      s += fmt::format("d0 = {} through the origin from {} runs at {} D_b, worst deviation from that line {:.2g} %",
                       slope_text(l), l.n, l.n_diameters, 100.0 * l.max_relative_deviation);
      if (l.free_fit.ok()) {
        const LineFit& f = l.free_fit;
        s += fmt::format("; free fit d0 = {:.3g} D_b {} {} d_g, R² = {:.4f}", f.slope, f.intercept < 0 ? "−" : "+",
                         with_error(std::fabs(f.intercept), f.intercept_stderr), f.r2);
      }
      s += ". ";
    } else if (l.n > 0) {
      s += fmt::format("one D_b only, d0/D_b = {:.3g}{} ({} runs): no line. ", l.slope_through_origin,
                       l.slope_ci.resolved() ? " " + interval_text(l.slope_ci) : "", l.n);
    } else {
      s += "no run at rest. ";
    }
  }
  if (z.power_law.ok()) {
    s += fmt::format("Across densities d0/D_b = {:.3g} (ρ_b/ρ_g)^β with β = {} over {} runs{}", z.k, beta_text(z),
                     z.power_law.n,
                     z.beta_ci.resolved() ? fmt::format(" (95 % bootstrap interval, {} replicates, resampling {})",
                                                  z.beta_ci.replicates, z.beta_ci.scheme)
                                    : std::string());
    if (z.power_law_of_slopes.ok())
      s += fmt::format(" ({} over the {} densities' slopes)",
                       with_error(z.power_law_of_slopes.slope, z.power_law_of_slopes.slope_stderr),
                       z.power_law_of_slopes.n);
    s += "; H = d in Eq. (9) (2D) gives β = 2/3, in Eq. (8) (3D) 1/2.";
  } else {
    s += density_panel_drawn ? "Too few runs at rest across densities to fit β."
                             : "One density ratio: no fit of d0/D_b against ρ_b/ρ_g.";
  }
  return s;
}

}  // namespace

render::LineChart zero_velocity_size_chart(const ZeroVelocity& z) { return size_panel(z); }

ZeroVelocity analyse_zero_velocity(const files::CsvTable& t) {
  for (const char* c : {"diameter", "density_ratio", "v0", "depth", "at_rest"}) t.column(c);
  if (t.rows.empty()) throw files::CsvError(t.path + ": no runs");
  ZeroVelocity z;
  z.source = t.path;
  z.n_rows = t.rows.size();
  const std::vector<std::size_t> point = ensemble_points(t);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.number(i, "v0") != 0.0) continue;  // only the v0 = 0 rows are read further
    DepthRun r;
    r.point = point[i];
    r.diameter = t.number(i, "diameter");
    r.density_ratio = t.number(i, "density_ratio");
    r.depth = r.H = t.number(i, "depth");
    r.at_rest = t.number(i, "at_rest") != 0.0;
    if (!(r.diameter > 0.0) || !(r.density_ratio > 0.0))
      throw files::CsvError(t.path + " line " + std::to_string(t.lines[i]) + ": diameter and density_ratio must be positive");
    z.n_not_at_rest += !r.at_rest;
    z.n_nonpositive_depth += !(r.depth > 0.0);
    z.n_fitted += r.fitted();
    z.runs.push_back(r);
  }
  z.lines = fit_zero_velocity_lines(z.runs);
  for (DepthRun& r : z.runs) {
    r.series = z.lines.size();  // d ≤ 0 at a density with no d > 0: in no series
    for (std::size_t k = 0; k < z.lines.size(); ++k)
      if (z.lines[k].density_ratio == r.density_ratio) r.series = k;
  }
  z.points = depth_points(z.runs);
  std::vector<double> lx, ly;
  for (const DepthRun& r : z.runs)
    if (r.fitted()) lx.push_back(std::log(r.density_ratio)), ly.push_back(std::log(r.depth / r.diameter));
  z.power_law = fit_line(lx, ly);
  z.beta = z.power_law.slope;
  z.beta_stderr = z.power_law.slope_stderr;
  z.beta_ci = bootstrap(run_groups(z.runs, [](const DepthRun& r) { return r.fitted(); },
                                   [](const DepthRun& r) {
                                     return RunXY{std::log(r.density_ratio), std::log(r.depth / r.diameter)};
                                   }),
                        ols_slope);
  z.k = std::exp(z.power_law.intercept);
  lx.clear();
  ly.clear();
  for (const ZeroVelocityLine& l : z.lines)
    if (l.n > 0) lx.push_back(std::log(l.density_ratio)), ly.push_back(std::log(l.slope_through_origin));
  z.power_law_of_slopes = fit_line(lx, ly);
  return z;
}

std::string zero_velocity_figure(const files::CsvTable& results, const fs::path& dir) {
  return zero_velocity_figure(analyse_zero_velocity(results), dir);
}

std::string zero_velocity_figure(const ZeroVelocity& z, const fs::path& dir) {
  if (z.lines.empty()) throw render::RenderError(z.source + ": no run at v0 = 0 with d > 0 to plot");
  // With one density ratio there is nothing to put against it.
  const bool two = z.lines.size() >= 2;
  constexpr int kHeight = 700;
  const int panel_width = two ? 800 : 900;  // the legend estimate needs each panel's pixel size
  const auto raise = [&](render::LineChart& c) { raise_above_legend(c, true, panel_width, kHeight); };
  render::LineChart sizes = size_panel(z);
  raise(sizes);
  if (two) {
    render::LineChart densities = density_panel(z);
    raise(densities);
    densities.ytics = log_tics(*densities.ymin, *densities.ymax);
    render::render_figure(render::side_by_side(std::move(sizes), std::move(densities), 2 * panel_width, kHeight),
                          (dir / "zero_velocity").string());
  } else {
    render::Figure f;
    f.width = panel_width;
    f.height = kHeight;
    f.panels.push_back({sizes, 0.0, 0.0, 1.0, 1.0, false});
    render::render_figure(f, (dir / "zero_velocity").string());
  }

  files::JsonObject j = files::versioned_json();
  j.add("figure", "zero_velocity.png");
  j.add("panels", two ? "(a) d0 [d_g] against D_b [d_g]; (b) d0/D_b against rho_b/rho_g, log-log"
                      : "(a) d0 [d_g] against D_b [d_g] (one density ratio: no panel b)");
  j.add("n_rows", static_cast<unsigned long long>(z.n_rows));
  j.add("n_runs_v0_zero", static_cast<unsigned long long>(z.runs.size()));
  j.add("n_ignored_v0_nonzero", static_cast<unsigned long long>(z.n_rows - z.runs.size()));
  j.add("n_fitted", static_cast<unsigned long long>(z.n_fitted));
  j.add("n_not_at_rest", static_cast<unsigned long long>(z.n_not_at_rest));
  j.add("n_nonpositive_depth", static_cast<unsigned long long>(z.n_nonpositive_depth));
  j.add("fits_use", "rows with v0 = 0, at_rest = 1 and d > 0; not at rest: hollow markers; d <= 0: not plotted");
  j.add("line_fit", "d0 = c D_b through the origin per density ratio (drawn with two or more distinct D_b); "
                    "free_fit d0 = slope D_b + intercept [d_g] with three or more, else null; "
                    "max_relative_deviation = max |d0 - c D_b| / d0");
  j.add("n_densities", static_cast<unsigned long long>(z.lines.size()));
  std::vector<files::JsonObject> lines;
  for (const ZeroVelocityLine& l : z.lines) lines.push_back(zero_velocity_line_json(l));
  j.add_json("densities", json_array(lines));
  j.add("power_law_form", "d0/D_b = k (rho_b/rho_g)^beta, least squares in log-log");
  j.add("power_law", power_law_json(z.power_law));                      // over the fitted runs
  j.add("beta_bootstrap", bootstrap_json(z.beta_ci));
  add_points_json(j, z.points);
  j.add("power_law_of_slopes", power_law_json(z.power_law_of_slopes));  // over the densities' c
  files::JsonObject ref;
  ref.add("beta_2d_eq9", 2.0 / 3.0).add("beta_3d_eq8", 0.5);
  j.add("reference_slopes", ref);
  sim::write_file_atomic(dir / "zero_velocity_fit.json", j.str() + "\n");
  return summary(z, two);
}

}  // namespace crater::figures
