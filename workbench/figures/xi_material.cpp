// How the grains' material sets the depth law (xi_material.hpp): ξ against
// μ and e, d0/D_b against μ, and Uehara et al.'s d ∝ μ⁻¹ at a fixed H.
#include "workbench/figures/xi_material.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include "render/chart.hpp"
#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/figures/figure_style.hpp"
#include "workbench/figures/line_fit.hpp"
#include "workbench/files/output_schema.hpp"

namespace crater::figures {

namespace fs = std::filesystem;

namespace {

constexpr double kNan = EnsembleStat::nan;

// The line fitted to every run of `groups`, at x0 (NaN without a line).
double line_at(const RunGroups& groups, double x0) {
  std::vector<double> x, y;
  for (const auto& g : groups)
    for (const RunXY& r : g) x.push_back(r.x), y.push_back(r.y);
  const LineFit f = fit_line(x, y);
  return f.ok() ? f.intercept + f.slope * x0 : kNan;
}

// A restitution (or, without the column, a damping rate) as a key that
// rounding cannot split.
double key_of(double v) { return std::round(v * 1e9) / 1e9; }

std::string material_label(const XiMaterialKind& m) {
  return std::isfinite(m.restitution) ? fmt::format("μ = {:g}, e = {:.3g}", m.mu, m.restitution)
                                      : fmt::format("μ = {:g}, γ_n = {:g}", m.mu, m.gamma_n);
}

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

}  // namespace

XiMaterial analyse_xi_material(const files::CsvTable& t) {
  for (const char* c : {"diameter", "density_ratio", "v0", "depth", "H", "at_rest", "mu", "gamma_n"}) t.column(c);
  if (t.rows.empty()) throw files::CsvError(t.path + ": no runs");
  const bool has_e = t.has_column("restitution");
  XiMaterial a;
  a.source = t.path;
  const std::vector<std::size_t> point = ensemble_points(t);
  std::map<std::pair<double, double>, XiMaterialKind> materials;
  std::set<std::pair<double, double>> balls;
  std::vector<std::pair<double, double>> material_key, ball_key;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const DepthRun r = depth_run_of(t, i, point[i]);
    XiMaterialKind m;
    m.mu = t.number(i, "mu");
    m.gamma_n = t.number(i, "gamma_n");
    m.restitution = has_e ? t.number(i, "restitution") : kNan;
    materials.emplace(std::make_pair(m.mu, m.gamma_n), m);
    balls.insert({r.diameter, r.density_ratio});
    material_key.emplace_back(m.mu, m.gamma_n);
    ball_key.emplace_back(r.diameter, r.density_ratio);
    a.runs.push_back(r);
  }
  for (const auto& [key, m] : materials) a.materials.push_back(m);
  std::stable_sort(a.materials.begin(), a.materials.end(), [](const XiMaterialKind& u, const XiMaterialKind& v) {
    // Most elastic first (the smaller damping where the restitution is unknown), then by μ.
    const double eu = std::isfinite(u.restitution) ? -u.restitution : u.gamma_n;
    const double ev = std::isfinite(v.restitution) ? -v.restitution : v.gamma_n;
    return std::make_pair(eu, u.mu) < std::make_pair(ev, v.mu);
  });
  for (const auto& [D, rho] : balls) {
    XiMaterialBall b;
    b.diameter = D;
    b.density_ratio = rho;
    a.balls.push_back(b);
  }
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    for (std::size_t m = 0; m < a.materials.size(); ++m)
      if (std::make_pair(a.materials[m].mu, a.materials[m].gamma_n) == material_key[i]) a.material_of_run.push_back(m);
    a.ball_of_run.push_back(static_cast<std::size_t>(std::distance(balls.begin(), balls.find(ball_key[i]))));
  }

  // The series: the elasticity most materials share, the μ most share.
  const auto elasticity = [&](const XiMaterialKind& m) {
    return key_of(std::isfinite(m.restitution) ? m.restitution : m.gamma_n);
  };
  std::map<double, std::set<double>> mus_at, es_at;
  for (const XiMaterialKind& m : a.materials) mus_at[elasticity(m)].insert(m.mu), es_at[m.mu].insert(elasticity(m));
  std::size_t best = 0;
  for (const auto& [e, mus] : mus_at)
    if (mus.size() > best || (mus.size() == best && e > a.series_restitution))
      best = mus.size(), a.series_restitution = e;
  best = 0;
  for (const auto& [mu, es] : es_at)
    if (es.size() > best) best = es.size(), a.series_mu = mu;
  for (XiMaterialKind& m : a.materials) {
    m.in_friction_series = elasticity(m) == a.series_restitution && mus_at[a.series_restitution].size() >= 2;
    m.in_restitution_series = m.mu == a.series_mu && es_at[a.series_mu].size() >= 2;
  }

  // Each ball's H*: the geometric mean of its fitted runs' H over every material.
  for (std::size_t b = 0; b < a.balls.size(); ++b) {
    double sum = 0.0, n = 0.0;
    for (std::size_t i = 0; i < a.runs.size(); ++i)
      if (a.ball_of_run[i] == b && a.runs[i].fitted() && a.runs[i].H > 0.0) sum += std::log(a.runs[i].H), n += 1.0;
    a.balls[b].H_star = n > 0.0 ? std::exp(sum / n) : kNan;
  }

  const auto groups_of = [&](std::size_t m, std::size_t b, bool pooled, bool log_x) {
    return run_groups(a.runs, [&](const DepthRun& r) {
      const std::size_t i = static_cast<std::size_t>(&r - a.runs.data());
      return r.fitted() && a.material_of_run[i] == m && (pooled || a.ball_of_run[i] == b);
    }, [log_x](const DepthRun& r) { return RunXY{std::log(log_x ? r.scaled_energy : r.H), std::log(r.depth)}; });
  };
  for (std::size_t m = 0; m < a.materials.size(); ++m) {
    a.materials[m].xi = bootstrap(groups_of(m, 0, true, true), ols_slope);
    for (std::size_t b = 0; b < a.balls.size(); ++b) {
      XiMaterialCell c;
      c.material = m;
      c.ball = b;
      std::vector<double> d0;
      for (std::size_t i = 0; i < a.runs.size(); ++i) {
        if (a.material_of_run[i] != m || a.ball_of_run[i] != b) continue;
        ++c.n_runs;
        c.n_fitted += a.runs[i].fitted();
        if (a.runs[i].v0 == 0.0 && a.runs[i].fitted()) d0.push_back(a.runs[i].depth / a.runs[i].diameter);
      }
      c.d0_over_diameter = ensemble_stat(d0);
      const RunGroups g = groups_of(m, b, false, false);
      c.xi = bootstrap(g, ols_slope);
      const double log_H = std::log(a.balls[b].H_star);
      c.depth_at_H = bootstrap(g, [log_H](const RunGroups& s) { return std::exp(line_at(s, log_H)); });
      a.cells.push_back(c);
    }
  }

  // Uehara's d ∝ 1/μ: d(H*) = c/μ through the origin over the friction
  // series, with c resampled through the runs behind every d(H*). A replicate
  // keeps the groups in order (runs resampled within points), so group k
  // still belongs to material owner[k]; with single runs (whole points
  // resampled) there is no such order, and c has no interval.
  for (std::size_t b = 0; b < a.balls.size(); ++b) {
    RunGroups all;
    std::vector<std::size_t> owner;
    for (std::size_t m = 0; m < a.materials.size(); ++m) {
      if (!a.materials[m].in_friction_series || !(a.materials[m].mu > 0.0)) continue;
      for (auto& g : groups_of(m, b, false, false))
        if (!g.empty()) all.push_back(std::move(g)), owner.push_back(m);
    }
    const double log_H = std::log(a.balls[b].H_star);
    const auto c_of = [&](const RunGroups& s) {
      std::map<std::size_t, RunGroups> by_material;
      for (std::size_t k = 0; k < s.size(); ++k) by_material[owner[k]].push_back(s[k]);
      RunGroups xy(1);
      for (const auto& [m, groups] : by_material)
        xy[0].push_back({1.0 / a.materials[m].mu, std::exp(line_at(groups, log_H))});
      return xy[0].size() >= 2 ? slope_through_origin(xy) : kNan;
    };
    bool within = false;
    for (const auto& g : all) within = within || g.size() >= 2;
    XiMaterialBall& ball = a.balls[b];
    if (within) ball.uehara_c = bootstrap(all, c_of);
    else ball.uehara_c.estimate = c_of(all);
    double worst = 0.0;
    for (std::size_t m = 0; m < a.materials.size(); ++m) {
      const double d = a.cell(m, b).depth_at_H.estimate;
      if (!a.materials[m].in_friction_series || !(a.materials[m].mu > 0.0) || !(d > 0.0)) continue;
      worst = std::max(worst, std::fabs(d - ball.uehara_c.estimate / a.materials[m].mu) / d);
    }
    if (std::isfinite(ball.uehara_c.estimate)) ball.uehara_max_deviation = worst;
  }
  return a;
}

namespace {

// A panel's frame, as the four panels share it.
render::LineChart panel(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                        const std::string& legend) {
  render::LineChart c;
  c.title = title;
  c.xlabel = xlabel;
  c.ylabel = ylabel;
  c.font_size = 13;
  c.legend_position = legend;
  return c;
}

// Ball b's markers, in its colour and shape in every panel.
render::Series ball_markers(const XiMaterial& a, std::size_t b) {
  render::Series s;
  s.style = "points";
  s.label = series_label(a.balls[b].diameter, a.balls[b].density_ratio);
  s.colour = render::palette_colour(b);
  s.point_type = marker_types(b).first;
  return s;
}

// ξ (or d(H*)) with its interval's half-width as a symmetric bar.
double bar(const BootstrapInterval& b) { return b.ok() ? b.half_width() : 0.0; }

// The horizontal guides of the ξ panels: 2/5 (the paper, 2D) and 1/3 (3D, Uehara et al.).
void add_guides(render::LineChart& c, double x0, double x1) {
  for (const auto& [y, label, dash] : {std::tuple{0.4, "2/5 (paper, 2D)", 2}, std::tuple{1.0 / 3.0, "1/3 (3D, Uehara)", 4}}) {
    render::Series g;
    g.label = label;
    g.colour = "#777777";
    g.dash = dash;
    g.line_width = 1.5;
    g.x = {x0, x1};
    g.y = {y, y};
    c.series.push_back(std::move(g));
  }
}

// ξ of each ball and pooled against x(material) for the materials `in` accepts.
template <class In, class X>
render::LineChart xi_panel(const XiMaterial& a, const std::string& title, const std::string& xlabel, In in, X x_of) {
  render::LineChart c = panel(title, xlabel, "ξ of d ∝ X^ξ  (bars: 95 % bootstrap)", "top left");
  double lo = 1e300, hi = -1e300, y_lo = 1.0 / 3.0, y_hi = 0.4, x_span = 0.0;
  for (const XiMaterialKind& m : a.materials)
    if (in(m)) x_span = std::max(x_span, std::fabs(x_of(m)));
  for (std::size_t b = 0; b <= a.balls.size(); ++b) {  // b == balls.size(): pooled
    const bool pooled = b == a.balls.size();
    render::Series s = ball_markers(a, pooled ? 0 : b);
    if (pooled) s.label = "both balls", s.colour = "#000000", s.point_type = 5;
    for (std::size_t m = 0; m < a.materials.size(); ++m) {
      if (!in(a.materials[m])) continue;
      const BootstrapInterval& xi = pooled ? a.materials[m].xi : a.cell(m, b).xi;
      if (!std::isfinite(xi.estimate)) continue;
      // Side by side, so the bars of the balls and of both do not hide each other.
      s.x.push_back(x_of(a.materials[m]) + 0.012 * x_span * (static_cast<double>(b) - 0.5 * static_cast<double>(a.balls.size())));
      s.y.push_back(xi.estimate);
      s.y_error.push_back(bar(xi));
      lo = std::min(lo, s.x.back()), hi = std::max(hi, s.x.back());
      y_lo = std::min(y_lo, xi.estimate - bar(xi)), y_hi = std::max(y_hi, xi.estimate + bar(xi));
    }
    if (!s.x.empty()) c.series.push_back(std::move(s));
  }
  if (c.series.empty()) return c;
  const double pad = 0.1 * std::max(hi - lo, 0.1);
  c.xmin = lo - pad;
  c.xmax = hi + pad;
  add_guides(c, *c.xmin, *c.xmax);
  // Room above the data for the legend's five entries (raise_above_legend
  // would not see the bars).
  const double span = y_hi - y_lo;
  c.ymin = y_lo - 0.1 * span;
  c.ymax = y_hi + 0.6 * span;
  return c;
}

render::LineChart d0_panel(const XiMaterial& a) {
  render::LineChart c = panel("(c) Depth at v_0 = 0 against friction", "grain friction μ",
                              "d_0/D_b  (means ± standard error)", "top right");
  for (std::size_t b = 0; b < a.balls.size(); ++b) {
    render::Series s = ball_markers(a, b);
    for (std::size_t m = 0; m < a.materials.size(); ++m) {
      const XiMaterialCell& cell = a.cell(m, b);
      if (!a.materials[m].in_friction_series || cell.d0_over_diameter.n == 0) continue;
      s.x.push_back(a.materials[m].mu);
      s.y.push_back(cell.d0_over_diameter.mean);
      s.y_error.push_back(cell.d0_over_diameter.se_or_zero());
    }
    if (!s.x.empty()) c.series.push_back(std::move(s));
  }
  double mu_max = 0.0;
  for (const XiMaterialKind& m : a.materials)
    if (m.in_friction_series) mu_max = std::max(mu_max, m.mu);
  c.xmin = 0.0;
  if (mu_max > 0.0) c.xmax = 1.1 * mu_max;
  return c;
}

render::LineChart uehara_panel(const XiMaterial& a) {
  render::LineChart c = panel("(d) Depth at a fixed H against 1/μ (Uehara: d ∝ μ^{-1})", "1/μ",
                              "d(H^*)  [d_g]  (bars: 95 % bootstrap)", "top left");
  c.xmin = 0.0;
  c.ymin = 0.0;
  double x_max = 0.0, y_max = 0.0;
  std::vector<render::Series> lines;
  for (std::size_t b = 0; b < a.balls.size(); ++b) {
    render::Series s = ball_markers(a, b);
    s.label += fmt::format(", H^* = {:.3g}", a.balls[b].H_star);
    for (std::size_t m = 0; m < a.materials.size(); ++m) {
      const BootstrapInterval& d = a.cell(m, b).depth_at_H;
      if (!a.materials[m].in_friction_series || !(a.materials[m].mu > 0.0) || !std::isfinite(d.estimate)) continue;
      s.x.push_back(1.0 / a.materials[m].mu);
      s.y.push_back(d.estimate);
      s.y_error.push_back(bar(d));
      x_max = std::max(x_max, s.x.back());
      y_max = std::max(y_max, d.estimate + bar(d));
    }
    const XiMaterialBall& ball = a.balls[b];
    if (std::isfinite(ball.uehara_c.estimate) && !s.x.empty()) {
      render::Series line;
      const std::string interval = interval_text(ball.uehara_c);
      line.label = fmt::format("d = {:.3g}{}/μ, worst misfit {:.0f} %", ball.uehara_c.estimate,
                               interval.empty() ? "" : " " + interval, 100.0 * ball.uehara_max_deviation);
      line.colour = s.colour;
      line.line_width = 1.5;
      line.x = {0.0, 1.08 * x_max};
      line.y = {0.0, ball.uehara_c.estimate * 1.08 * x_max};
      y_max = std::max(y_max, line.y[1]);
      lines.push_back(std::move(line));
    }
    if (!s.x.empty()) c.series.push_back(std::move(s));
  }
  for (render::Series& l : lines) c.series.push_back(std::move(l));
  if (x_max > 0.0) c.xmax = 1.12 * x_max, c.ymax = 1.1 * y_max;
  if (c.xmax) raise_above_legend(c, true, 800, 600);
  return c;
}

std::string table_csv(const XiMaterial& a) {
  std::string s = "mu,gamma_n,restitution,ball,diameter,density_ratio,n_runs,n_fitted,xi,xi_lo,xi_hi,d0_over_Db_mean,"
                  "d0_over_Db_se,H_star,d_at_H_star,d_at_H_star_lo,d_at_H_star_hi\n";
  for (std::size_t m = 0; m < a.materials.size(); ++m) {
    const XiMaterialKind& k = a.materials[m];
    const std::string head = fmt::format("{},{},{}", k.mu, k.gamma_n, csv_number(k.restitution));
    for (std::size_t b = 0; b < a.balls.size(); ++b) {
      const XiMaterialCell& c = a.cell(m, b);
      s += fmt::format("{},D_b={:g} rho={:g},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", head, a.balls[b].diameter,
                       a.balls[b].density_ratio, a.balls[b].diameter, a.balls[b].density_ratio, c.n_runs, c.n_fitted,
                       csv_number(c.xi.estimate), csv_number(c.xi.lo), csv_number(c.xi.hi),
                       csv_number(c.d0_over_diameter.mean), csv_number(c.d0_over_diameter.se),
                       csv_number(a.balls[b].H_star), csv_number(c.depth_at_H.estimate), csv_number(c.depth_at_H.lo),
                       csv_number(c.depth_at_H.hi));
    }
    s += fmt::format("{},pooled,,,,,{},{},{},,,,,,\n", head, csv_number(k.xi.estimate), csv_number(k.xi.lo),
                     csv_number(k.xi.hi));
  }
  return s;
}

std::string table_md(const XiMaterial& a) {
  std::string s = "ξ of d ∝ X^ξ (X = (ρ_b/ρ_g)^{3/2} D_b² H) for each material and ball, with 95 % bootstrap "
                  "intervals over the runs (resampled within their ensemble points); d0/D_b at v0 = 0 (mean ± "
                  "standard error); d(H*) on each ball's fitted power law d = A H^ξ at its H* (the geometric mean "
                  "of its H over every material).\n\n"
                  "| μ | e | γ_n | ball | runs (fitted) | ξ | 95 % interval | d0/D_b | H* | d(H*) | 95 % interval |\n"
                  "| ---: | ---: | ---: | --- | ---: | ---: | --- | ---: | ---: | ---: | --- |\n";
  const auto num = [](double v, const char* f) { return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string(); };
  for (std::size_t m = 0; m < a.materials.size(); ++m) {
    const XiMaterialKind& k = a.materials[m];
    for (std::size_t b = 0; b <= a.balls.size(); ++b) {
      const bool pooled = b == a.balls.size();
      const BootstrapInterval& xi = pooled ? k.xi : a.cell(m, b).xi;
      std::string rest = "| | | | |";
      std::string runs;
      if (!pooled) {
        const XiMaterialCell& c = a.cell(m, b);
        runs = fmt::format("{} ({})", c.n_runs, c.n_fitted);
        rest = fmt::format("| {} | {} | {} | {} |",
                           c.d0_over_diameter.n ? value_with_error(c.d0_over_diameter.mean, c.d0_over_diameter.se) : "",
                           num(a.balls[b].H_star, "{:.3g}"), num(c.depth_at_H.estimate, "{:.3f}"),
                           interval_text(c.depth_at_H));
      }
      s += fmt::format("| {:g} | {} | {:g} | {} | {} | {} | {} {}\n", k.mu, num(k.restitution, "{:.3f}"), k.gamma_n,
                       pooled ? std::string("both") : series_label(a.balls[b].diameter, a.balls[b].density_ratio), runs,
                       num(xi.estimate, "{:.3f}"), interval_text(xi), rest);
    }
  }
  s += "\nUehara et al.'s d ∝ μ⁻¹ at a fixed H, over the friction series: ";
  for (const XiMaterialBall& b : a.balls)
    s += fmt::format("{}: d(H* = {:.3g}) = {:.3g} {} / μ (worst misfit {:.0f} %); ", series_label(b.diameter, b.density_ratio),
                     b.H_star, b.uehara_c.estimate, interval_text(b.uehara_c), 100.0 * b.uehara_max_deviation);
  return s + "\n";
}

}  // namespace

std::string xi_material_figure(const files::CsvTable& results, const fs::path& dir) {
  return xi_material_figure(analyse_xi_material(results), dir);
}

std::string xi_material_figure(const XiMaterial& a, const fs::path& dir) {
  files::write_csv_file(dir / "xi_material.csv", table_csv(a));
  sim::write_file_atomic(dir / "xi_material.md", table_md(a));
  render::Figure f;
  f.width = 1600;
  f.height = 1200;
  const std::string e_text = std::isfinite(a.series_restitution) ? fmt::format("e = {:.3g}", a.series_restitution)
                                                                   : fmt::format("γ_n = {:g}", a.series_restitution);
  std::vector<render::LineChart> panels = {
      xi_panel(a, "(a) ξ against friction at " + e_text, "grain (and ball) friction μ",
               [](const XiMaterialKind& m) { return m.in_friction_series; }, [](const XiMaterialKind& m) { return m.mu; }),
      xi_panel(a, fmt::format("(b) ξ against restitution at μ = {:g}", a.series_mu), "grain restitution e",
               [](const XiMaterialKind& m) { return m.in_restitution_series && std::isfinite(m.restitution); },
               [](const XiMaterialKind& m) { return m.restitution; }),
      d0_panel(a), uehara_panel(a)};
  for (std::size_t k = 0; k < panels.size(); ++k)
    if (!panels[k].series.empty())
      f.panels.push_back({panels[k], 0.5 * static_cast<double>(k % 2), k < 2 ? 0.5 : 0.0, 0.5, 0.5, false});
  if (f.panels.empty()) throw render::RenderError(a.source + ": no material with a fitted ξ to plot");
  render::render_figure(f, (dir / "xi_material").string());

  std::string s = fmt::format("ξ against material (xi_material.png, xi_material.md): {} runs, {} materials, {} balls. ",
                              a.runs.size(), a.materials.size(), a.balls.size());
  for (const XiMaterialKind& m : a.materials)
    s += fmt::format("{}: ξ = {:.3f} {}; ", material_label(m), m.xi.estimate, interval_text(m.xi));
  for (const XiMaterialBall& b : a.balls)
    if (std::isfinite(b.uehara_c.estimate))
      s += fmt::format("{}: d(H* = {:.3g}) = {:.3g}/μ {} (worst misfit {:.0f} %); ", series_label(b.diameter, b.density_ratio),
                       b.H_star, b.uehara_c.estimate, interval_text(b.uehara_c), 100.0 * b.uehara_max_deviation);
  return s + "guides: ξ = 2/5 (paper) and 1/3 (3D, Uehara et al.).";
}

}  // namespace crater::figures
