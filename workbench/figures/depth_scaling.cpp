// Depth scaling, the paper's Fig. 4: final depth d against Uehara et al.'s
// combination X = (ρ_b/ρ_g)^{3/2} D_b² H, which collapses runs of different
// balls onto d ∝ X^ξ (paper: ξ close to 2/5, the low-energy 2D branch of
// Eq. (9); the 3D branch of Eq. (8) gives 1/3). Inset: d at v0 = 0 against
// D_b at each density ratio (linear, Eq. (2)), one line through the origin
// per density. Overlaid: the generalized Poncelet model, Eq. (10),
// with A and B fitted to the same runs.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "render/chart.hpp"
#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/figures/depth_scaling.hpp"
#include "workbench/figures/figure_style.hpp"
#include "workbench/files/output_schema.hpp"

namespace crater::figures {

namespace fs = std::filesystem;

namespace {

std::pair<int, int> markers(std::size_t series) { return marker_types(series); }

// ξ from the fitted runs whose block is not `skip` (npos: none skipped).
double fitted_xi(const DepthScaling& a, const std::vector<std::size_t>& block, std::size_t skip) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < a.runs.size(); ++i)
    if (a.runs[i].fitted() && block[i] != skip) {
      lx.push_back(std::log(a.runs[i].scaled_energy));
      ly.push_back(std::log(a.runs[i].depth));
    }
  return fit_line(lx, ly).slope;
}

// The OLS error of ξ trusts every run to scatter independently about one
// line; runs of one ball share that ball's offset from the collapse, so
// leaving out one whole series at a time (when there are three or more) is
// the honest spread. With fewer series it falls back to single runs.
void jackknife_xi(DepthScaling& a) {
  std::set<std::size_t> series;
  for (const DepthRun& r : a.runs)
    if (r.fitted()) series.insert(r.series);
  const bool by_series = series.size() >= 3;
  std::vector<std::size_t> block(a.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) block[i] = by_series ? a.runs[i].series : i;
  std::set<std::size_t> blocks;
  for (std::size_t i = 0; i < a.runs.size(); ++i)
    if (a.runs[i].fitted()) blocks.insert(block[i]);
  if (!by_series && blocks.size() < 4) return;  // three runs left per refit at least
  std::vector<double> xi;
  for (std::size_t b : blocks)
    if (const double v = fitted_xi(a, block, b); std::isfinite(v)) xi.push_back(v);
  if (xi.size() < 2) return;
  double mean = 0.0, sq = 0.0;
  for (double v : xi) mean += v;
  mean /= static_cast<double>(xi.size());
  for (double v : xi) sq += (v - mean) * (v - mean);
  const double g = static_cast<double>(xi.size());
  a.xi_jackknife_stderr = std::sqrt((g - 1.0) / g * sq);
  a.jackknife_blocks = by_series ? "series" : "runs";
}

// fit_poncelet refines from a guess; Eq. (10)'s depth changes by orders of
// magnitude across (A, B), so the guess is the best point of a coarse grid.
sim::PonceletFit fit_eq10(const std::vector<sim::PonceletSample>& samples, sim::ResistanceShape shape) {
  sim::PonceletParams best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (double A : {3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0})
    for (double B : {0.01, 0.1, 1.0, 10.0}) {
      sim::PonceletParams p;
      p.A = A;
      p.B = B;
      p.shape = shape;
      double cost = 0.0;
      for (const sim::PonceletSample& s : samples) {
        p.density_ratio = s.density_ratio;
        const double r = sim::depth_log_residual(p, s);
        cost += r * r;
      }
      if (cost < best_cost) best_cost = cost, best = p;
    }
  return sim::fit_poncelet(samples, shape, best);
}

std::string shape_name(sim::ResistanceShape s) { return s == sim::ResistanceShape::TwoD ? "2D" : "3D"; }

// d(v0) of Eq. (10) for one series' ball, mapped to Fig. 4's axes:
// v0 = 0 and log-spaced speeds up to the series' fastest run.
render::Series model_curve(const sim::PonceletParams& fitted, const DepthSeries& s, double v0_max) {
  render::Series c;
  c.style = "lines";
  c.line_width = 1.0;
  sim::PonceletParams p = fitted;
  p.density_ratio = s.density_ratio;
  std::vector<double> speeds{0.0};
  if (v0_max > 0.0)
    for (int k = 0; k <= 40; ++k) speeds.push_back(v0_max * std::pow(10.0, -2.5 + 2.5 * k / 40.0));
  for (double v0 : speeds) {
    // The fit's own step (1e-3 in scaled time): ample for a drawn curve.
    const double d = s.diameter * sim::integrate_poncelet(p, v0 / std::sqrt(s.diameter), 1e-3).depth;
    if (!(d > 0.0)) continue;  // the plateau never stops the ball
    c.x.push_back(std::pow(s.density_ratio, 1.5) * s.diameter * s.diameter * (d + 0.5 * v0 * v0));
    c.y.push_back(d);
  }
  return c;
}

files::JsonObject poncelet_json(const sim::PonceletFit& f, std::size_t n) {
  files::JsonObject o;
  if (n == 0) return o.add("fitted", false);
  o.add("fitted", true).add("A", f.A).add("B", f.B).add("rms_log_residual", f.rms).add("converged", f.converged).add("iterations", f.iterations);
  return o;
}

// The main chart: one marker per series, the ξ fit, the reference slopes
// and the 2D model curves.
render::LineChart main_chart(const DepthScaling& a) {
  render::LineChart c;
  c.title = ensemble_title("Fig. 4", a.points);
  if (a.xi_ci.resolved()) c.title += "; ξ [95 % bootstrap]";
  c.xlabel = "(ρ_b/ρ_g)^{3/2} D_b^2 H  [d_g^3]";
  c.ylabel = "final depth d  [d_g]";
  c.log_x = c.log_y = true;
  // Outside: seven series and their fits would hide data anywhere inside.
  // The plot ends at 60 % of the width; the legend and the inset share the rest.
  c.legend_position = "outside right top";
  c.plot_right = 0.57;
  c.font_size = 14;
  c.width = 1500;
  c.height = 900;
  const bool model = a.poncelet_n > 0 && a.poncelet_2d.A > 0.0;
  bool any_hollow = false;
  std::vector<render::Series> curves;  // after all markers, so the legend lists the series together
  for (std::size_t k = 0; k < a.series.size(); ++k) {
    render::Series filled, hollow;
    filled.label = series_label(a.series[k].diameter, a.series[k].density_ratio);
    if (k < a.series_xi.size() && a.series_xi[k].resolved())
      filled.label += fmt::format(": ξ = {:.3f} {}", a.series_xi[k].estimate, interval_text(a.series_xi[k]));
    filled.style = hollow.style = "points";
    filled.point_type = markers(k).first;
    hollow.point_type = markers(k).second;
    filled.colour = hollow.colour = render::palette_colour(k);
    double v0_max = 0.0;
    for (const DepthPoint& p : a.points) {  // ensemble means, ± their standard errors
      if (p.series != k || p.n == 0 || !(p.scaled_energy.mean > 0.0)) continue;
      render::Series& s = p.at_rest() ? filled : hollow;
      s.x.push_back(p.scaled_energy.mean);
      s.y.push_back(p.depth.mean);
      s.y_error.push_back(p.depth.se_or_zero());
      v0_max = std::max(v0_max, p.v0);
    }
    if (filled.x.empty() && !hollow.x.empty()) std::swap(filled.label, hollow.label);  // keep the series in the legend
    if (!filled.x.empty()) c.series.push_back(filled);
    if (!hollow.x.empty()) c.series.push_back(hollow), any_hollow = true;
    if (model && (!filled.x.empty() || !hollow.x.empty())) {
      sim::PonceletParams p;
      p.A = a.poncelet_2d.A;
      p.B = a.poncelet_2d.B;
      p.shape = sim::ResistanceShape::TwoD;
      render::Series m = model_curve(p, a.series[k], v0_max);
      m.colour = filled.colour;
      if (!m.x.empty()) curves.push_back(std::move(m));
    }
  }
  if (!curves.empty()) {
    // One entry for the thin lines, one a ball in its colour (the entry in grey).
    render::Series key;
    key.label = fmt::format("model per ball: Eq. (10) 2D, A = {:.3g}, B = {:.3g}", a.poncelet_2d.A, a.poncelet_2d.B);
    key.colour = "#555555";
    key.line_width = curves.front().line_width;
    key.x = key.y = {std::nan("")};
    curves.insert(curves.begin(), std::move(key));
  }
  for (render::Series& m : curves) c.series.push_back(std::move(m));
  if (any_hollow) c.series.push_back(hollow_marker_key());
  if (a.log_fit.ok()) {
    const std::string err = a.xi_ci.resolved() ? fmt::format("{:.3f} {}", a.xi, interval_text(a.xi_ci))
                                         : value_with_error(a.xi, a.xi_error());
    c.fits.push_back({"fit to the runs: ξ = " + err, a.prefactor, a.xi, 1, "#000000", 2.5});
    // Reference slopes through the fitted runs' centre of mass in log–log.
    double mx = 0.0, my = 0.0, n = 0.0;
    for (const DepthRun& r : a.runs)
      if (r.fitted()) mx += std::log(r.scaled_energy), my += std::log(r.depth), n += 1.0;
    mx /= n;
    my /= n;
    struct Guide {
      const char* label;
      double slope;
      int dash;
    };
    for (const Guide& g : {Guide{"slope 1/3 (3D, Eq. 8)", 1.0 / 3.0, 2}, Guide{"slope 2/5 (2D, Eq. 9)", 0.4, 4}})
      c.fits.push_back({g.label, std::exp(my - g.slope * mx), g.slope, g.dash, "#777777", 1.5});
  }
  return c;
}

// The inset: d0 against D_b for the v0 = 0 runs with the markers of the main
// chart, and for each density ratio at two or more D_b its line through the
// origin, in the colour of that density's first (smallest D_b) series: d0
// depends on ρ_b/ρ_g too, so one line pooled over densities would hide the
// linearity in D_b.
render::LineChart inset_chart(const DepthScaling& a) {
  render::LineChart c;
  // Which runs the lines are fitted to, in place of a title (which would
  // take a line of a small box): this sweep's, not the zero-velocity sweep's.
  c.xlabel = "D_b  [d_g]   (lines: d_0 = c D_b through this sweep's v_0 = 0 runs)";
  c.ylabel = "d_0, depth at v_0 = 0  [d_g]";
  c.font_size = 10;
  // Below the plot, one entry a line: entries that name their balls and
  // interval are wider than the plot of a small box.
  c.legend_position = "below Left reverse";
  c.xmin = 0.0;
  c.ymin = 0.0;
  double d_max = 0.0, y_max = 0.0;
  for (std::size_t k = 0; k < a.series.size(); ++k) {
    render::Series filled, hollow;
    filled.style = hollow.style = "points";
    filled.point_type = markers(k).first;
    hollow.point_type = markers(k).second;
    filled.colour = hollow.colour = render::palette_colour(k);
    filled.point_size = hollow.point_size = 1.0;
    add_d0_markers(a.points, k, filled, hollow, d_max, y_max);
    for (render::Series* s : {&filled, &hollow})
      if (!s->x.empty()) c.series.push_back(std::move(*s));
  }
  std::size_t drawn = 0;  // lines go first, under the markers, in order of density
  for (const ZeroVelocityLine& z : a.zero_velocity_by_density) {
    if (!z.line()) continue;
    std::size_t colour = 0;  // series are sorted by D_b: the first with this density
    while (colour < a.series.size() && a.series[colour].density_ratio != z.density_ratio) ++colour;
    double d_top = 0.0;  // to a little past this density's largest ball
    std::vector<double> balls;  // the D_b the line is fitted to, named in its entry
    for (const DepthRun& r : a.runs)
      if (r.v0 == 0.0 && r.fitted() && r.density_ratio == z.density_ratio) {
        d_top = std::max(d_top, r.diameter);
        if (std::find(balls.begin(), balls.end(), r.diameter) == balls.end()) balls.push_back(r.diameter);
      }
    std::sort(balls.begin(), balls.end());
    std::string over;
    for (double b : balls) over += fmt::format("{}{:g}", over.empty() ? "" : ", ", b);
    render::Series line;
    const std::string interval = interval_text(z.slope_ci);
    line.label = fmt::format("ρ_b/ρ_g = {:g} (D_b {}): {:.3g}{} D_b", z.density_ratio, over,
                             z.slope_through_origin, interval.empty() ? "" : " " + interval);
    line.colour = render::palette_colour(colour);
    line.line_width = 1.5;
    line.x = {0.0, 1.08 * d_top};
    line.y = {0.0, z.slope_through_origin * 1.08 * d_top};
    y_max = std::max(y_max, line.y[1]);
    c.series.insert(c.series.begin() + static_cast<std::ptrdiff_t>(drawn++), std::move(line));
  }
  if (d_max > 0.0) c.xmax = 1.12 * d_max;
  if (y_max > 0.0) c.ymax = 1.08 * y_max;  // raised above the legend once the inset's size is known
  return c;
}

// Beside the plot, under the legend, where it hides no data; if the legend
// is too long for that, in the upper left of the plot area (the data climb
// from lower left to upper right).
render::ChartPanel inset_place(const render::LineChart& main, const render::LineChart& inset) {
  std::size_t entries = 0;
  for (const render::Series& s : main.series) entries += !s.label.empty();
  for (const render::FitLine& f : main.fits) entries += !f.label.empty();
  // One legend line is about 1.85 font sizes of pixels (spacing 1.2, enhanced text).
  const double key = (1.85 * main.font_size * static_cast<double>(entries) + 16.0) / main.height;
  const double top = 0.9 - key - 0.04, bottom = 0.07;
  if (top - bottom >= 0.3) return {inset, 0.62, bottom, 0.36, top - bottom, false};
  return {inset, 0.075, 0.52, 0.28, 0.38, true};
}

std::string summary(const DepthScaling& a) {
  std::string s = fmt::format("Fig. 4 (depth_scaling.png): {} runs in {} series (D_b, ρ_b/ρ_g); ", a.runs.size(),
                              a.series.size());
  if (a.log_fit.ok()) {
    s += fmt::format("d ∝ X^ξ with ξ = {:.4f}, 95 % bootstrap interval {} ({} replicates, resampling {}; OLS "
                     "error {:.2g}, jackknife over {} {:.2g}; paper: close to 2/5) from {} runs at {} points",
                     a.xi, a.xi_ci.resolved() ? interval_text(a.xi_ci) : "(none: the runs scatter by rounding only)",
                     a.xi_ci.replicates, a.xi_ci.scheme.empty() ? "-" : a.xi_ci.scheme,
                     a.xi_stderr, a.jackknife_blocks.empty() ? "-" : a.jackknife_blocks, a.xi_jackknife_stderr,
                     a.n_fitted, a.points.size());
    s += "; each ball's own ξ: ";
    for (std::size_t k = 0; k < a.series.size(); ++k)
      s += fmt::format("{}{} {:.3f} {}", k ? ", " : "", series_label(a.series[k].diameter, a.series[k].density_ratio),
                       a.series_xi[k].estimate, interval_text(a.series_xi[k]));
  }
  else
    s += fmt::format("too few runs at rest with d > 0 ({}) to fit ξ", a.n_fitted);
  s += fmt::format("; left out of the fits: {} not at rest (hollow), {} with d ≤ 0 (not plotted). ", a.n_not_at_rest,
                   a.n_nonpositive_depth);
  if (a.zero_velocity_by_density.empty()) s += "Inset: no run at v0 = 0 with d > 0. ";
  else s += "Inset (v0 = 0, a line d0 = c D_b through the origin for each density): ";
  for (std::size_t i = 0; i < a.zero_velocity_by_density.size(); ++i) {
    const ZeroVelocityLine& z = a.zero_velocity_by_density[i];
    s += fmt::format("ρ_b/ρ_g = {:g}: ", z.density_ratio);
    if (z.line())
      s += fmt::format("d0 = {:.3g} D_b {} over {} D_b (worst deviation {:.1f} %)", z.slope_through_origin,
                       interval_text(z.slope_ci), z.n_diameters, 100.0 * z.max_relative_deviation);
    else if (z.n > 0)
      s += fmt::format("d0/D_b = {:.3g} at one D_b, no line", z.slope_through_origin);
    else
      s += "no run at rest";
    s += i + 1 < a.zero_velocity_by_density.size() ? "; " : ". ";
  }
  if (a.poncelet_n > 0) {
    for (const auto* f : {&a.poncelet_2d, &a.poncelet_3d})
      s += fmt::format("Eq. (10) {} fit: A = {:.4g}, B = {:.4g}, rms log-depth residual {:.3g}{}; ",
                       shape_name(f == &a.poncelet_2d ? sim::ResistanceShape::TwoD : sim::ResistanceShape::ThreeD),
                       f->A, f->B, f->rms, f->converged ? "" : " (not converged)");
    s += fmt::format("{} runs (the 2D curves are drawn).", a.poncelet_n);
  } else {
    s += "Eq. (10) not fitted (fewer than two runs).";
  }
  return s;
}

}  // namespace

double DepthScaling::xi_error() const {
  const bool ols = std::isfinite(xi_stderr), jack = std::isfinite(xi_jackknife_stderr);
  if (ols && jack) return std::max(xi_stderr, xi_jackknife_stderr);
  return ols ? xi_stderr : jack ? xi_jackknife_stderr : LineFit::nan;
}

render::LineChart depth_scaling_chart(const DepthScaling& a) { return main_chart(a); }

DepthScaling analyse_depth_scaling(const files::CsvTable& t) {
  for (const char* c : {"diameter", "density_ratio", "v0", "depth", "H", "at_rest"}) t.column(c);
  if (t.rows.empty()) throw files::CsvError(t.path + ": no runs");
  DepthScaling a;
  a.source = t.path;
  std::set<std::pair<double, double>> pairs;
  const std::vector<std::size_t> point = ensemble_points(t);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const DepthRun r = depth_run_of(t, i, point[i]);
    pairs.insert({r.diameter, r.density_ratio});
    a.runs.push_back(r);
  }
  for (const auto& [d, rho] : pairs) a.series.push_back({d, rho});
  for (DepthRun& r : a.runs) {
    r.series = static_cast<std::size_t>(
        std::distance(pairs.begin(), pairs.find({r.diameter, r.density_ratio})));
    a.n_not_at_rest += !r.at_rest;
    a.n_nonpositive_depth += !(r.depth > 0.0);
    a.n_fitted += r.fitted();
  }

  // Eq. (9)'s power law as a line in log–log (X > 0 follows from d > 0).
  std::vector<double> lx, ly, d0_x, d0_y;
  std::vector<sim::PonceletSample> samples;
  for (const DepthRun& r : a.runs) {
    if (!r.fitted()) continue;
    lx.push_back(std::log(r.scaled_energy));
    ly.push_back(std::log(r.depth));
    if (r.v0 == 0.0) d0_x.push_back(r.diameter), d0_y.push_back(r.depth);
    samples.push_back({r.density_ratio, r.v0 / std::sqrt(r.diameter), r.depth / r.diameter});
  }
  a.log_fit = fit_line(lx, ly);
  a.xi = a.log_fit.slope;
  a.xi_stderr = a.log_fit.slope_stderr;
  a.prefactor = std::exp(a.log_fit.intercept);
  jackknife_xi(a);
  const auto log_xy = [](const DepthRun& r) { return RunXY{std::log(r.scaled_energy), std::log(r.depth)}; };
  a.xi_ci = bootstrap(run_groups(a.runs, [](const DepthRun& r) { return r.fitted(); }, log_xy), ols_slope);
  for (std::size_t k = 0; k < a.series.size(); ++k)
    a.series_xi.push_back(
        bootstrap(run_groups(a.runs, [k](const DepthRun& r) { return r.fitted() && r.series == k; }, log_xy),
                  ols_slope));
  a.points = depth_points(a.runs);
  a.zero_velocity = fit_line(d0_x, d0_y);
  a.zero_velocity_by_density = fit_zero_velocity_lines(a.runs);
  if (samples.size() >= 2) {
    a.poncelet_n = samples.size();
    a.poncelet_2d = fit_eq10(samples, sim::ResistanceShape::TwoD);
    a.poncelet_3d = fit_eq10(samples, sim::ResistanceShape::ThreeD);
  }
  return a;
}

std::string depth_scaling_figure(const files::CsvTable& results, const fs::path& dir) {
  return depth_scaling_figure(analyse_depth_scaling(results), dir);
}

std::string depth_scaling_figure(const DepthScaling& a, const fs::path& dir) {
  const render::LineChart main = main_chart(a);
  if (main.series.empty()) throw render::RenderError(a.source + ": no run with d > 0 to plot on log axes");
  const render::LineChart inset = inset_chart(a);
  const std::string stem = (dir / "depth_scaling").string();
  if (inset.series.empty()) {
    render::render_chart(main, stem);
  } else {
    render::Figure f;
    f.width = main.width;
    f.height = main.height;
    f.panels.push_back({main, 0.0, 0.0, 1.0, 1.0, false});
    render::ChartPanel& p = f.panels.emplace_back(inset_place(main, inset));
    if (p.chart.legend_position.rfind("top", 0) == 0)
      raise_above_legend(p.chart, true, p.width * f.width, p.height * f.height);
    render::render_figure(f, stem);
  }

  files::JsonObject j = files::versioned_json();
  j.add("figure", "depth_scaling.png").add("x", "(rho_b/rho_g)^(3/2) D_b^2 H [d_g^3]").add("y", "d [d_g]");
  j.add("n_runs", static_cast<unsigned long long>(a.runs.size()));
  j.add("n_fitted", static_cast<unsigned long long>(a.n_fitted));
  j.add("n_not_at_rest", static_cast<unsigned long long>(a.n_not_at_rest));
  j.add("n_nonpositive_depth", static_cast<unsigned long long>(a.n_nonpositive_depth));
  j.add("fits_use", "runs with at_rest = 1 and d > 0; not at rest: hollow markers; d <= 0: not plotted");
  j.add("xi", a.xi).add("xi_stderr", a.xi_stderr).add("xi_jackknife_stderr", a.xi_jackknife_stderr);
  j.add("jackknife_blocks", a.jackknife_blocks).add("prefactor", a.prefactor).add("log_fit_r2", a.log_fit.r2);
  j.add("xi_interval", "95 % percentile bootstrap: the fitted runs resampled with replacement within each ensemble "
                       "point (deviations from the point's mean scaled by sqrt(n/(n-1))), xi refitted per replicate");
  j.add("xi_bootstrap", bootstrap_json(a.xi_ci));
  add_points_json(j, a.points);
  j.add("zero_velocity_fit", line_fit_json(a.zero_velocity));  // pooled over densities
  std::vector<files::JsonObject> by_density;
  for (const ZeroVelocityLine& z : a.zero_velocity_by_density) by_density.push_back(zero_velocity_line_json(z));
  j.add_json("zero_velocity_by_density", json_array(by_density));
  j.add("poncelet_n", static_cast<unsigned long long>(a.poncelet_n));
  j.add("poncelet_2d", poncelet_json(a.poncelet_2d, a.poncelet_n));
  j.add("poncelet_3d", poncelet_json(a.poncelet_3d, a.poncelet_n));
  std::vector<files::JsonObject> series;
  for (std::size_t k = 0; k < a.series.size(); ++k) {
    std::size_t n = 0, fitted = 0;
    for (const DepthRun& r : a.runs)
      if (r.series == k) ++n, fitted += r.fitted();
    files::JsonObject o;
    o.add("diameter", a.series[k].diameter).add("density_ratio", a.series[k].density_ratio);
    o.add("n_runs", static_cast<unsigned long long>(n)).add("n_fitted", static_cast<unsigned long long>(fitted));
    o.add_json("xi_bootstrap", bootstrap_json(a.series_xi[k]).str(2));
    series.push_back(std::move(o));
  }
  j.add_json("series", json_array(series));
  sim::write_file_atomic(dir / "depth_scaling_fit.json", j.str() + "\n");
  return summary(a);
}

}  // namespace crater::figures
