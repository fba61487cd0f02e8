// Penetration dynamics after Ciamarra et al. 2004 (the paper's Sec. 3.1):
// after a short initial phase the ball decelerates at a roughly constant
// rate a, proportional to v0, so the stopping time v0/a does not depend on v0
// and d = v0²/2a, Eq. (3). Read from each run's track.csv (s̈ is the
// downward acceleration from the force on the ball, so deceleration = −s̈).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "render/chart.hpp"
#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/figures/figure_style.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/figures/penetration.hpp"
#include "workbench/files/output_schema.hpp"

namespace crater::figures {

namespace fs = std::filesystem;

namespace {

// Centred running mean over `window` in time (not in samples, so it means
// the same whatever the track's sample interval).
std::vector<double> running_mean(const std::vector<double>& t, const std::vector<double>& y, double window) {
  std::vector<double> out(y.size());
  std::size_t lo = 0, hi = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    while (hi < y.size() && t[hi] <= t[i] + 0.5 * window) sum += y[hi++];
    while (t[lo] < t[i] - 0.5 * window) sum -= y[lo++];
    out[i] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? LineFit::nan : s / static_cast<double>(v.size());
}

// Sample standard deviation (n − 1): a handful of speeds per ball is typical.
double sample_std(const std::vector<double>& v) {
  if (v.size() < 2) return LineFit::nan;
  const double m = mean(v);
  double sq = 0.0;
  for (double x : v) sq += (x - m) * (x - m);
  return std::sqrt(sq / static_cast<double>(v.size() - 1));
}

std::string speed_label(const PenetrationRun& r, bool with_ball) {
  return (with_ball ? series_label(r.diameter, r.density_ratio) + ", " : std::string()) +
         fmt::format("v_0 = {:g}", r.v0);
}

// Left: ṡ(t), with the line fitted over 20–80 % of the stop dashed on it; a
// constant deceleration is a straight ṡ(t), which the eye judges far better
// than a flat but noisy −s̈. Right: −s̈ smoothed by a running mean.
render::Figure deceleration_chart(const PenetrationDynamics& p) {
  render::LineChart speed, decel;
  speed.title = "Speed of the ball, fitted penetration phase dashed";
  decel.title = "Deceleration (Ciamarra et al. 2004: constant when penetrating)";
  speed.xlabel = decel.xlabel = "time since release t  [(d_g/g)^{1/2}]";
  speed.ylabel = "ṡ  [(g d_g)^{1/2}]";
  decel.ylabel = fmt::format("−s̈  [g], running mean over {:g}", p.smoothing_window);
  speed.legend_position = decel.legend_position = "top right";
  speed.font_size = decel.font_size = 14;
  double lo = 0.0, hi = 0.0;
  bool ensembles = false;
  for (const PenetrationPoint& q : p.points) ensembles = ensembles || q.n > 1;
  if (ensembles) speed.title = "Speed of the ball (each point's first run), fit dashed";
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    const PenetrationRun& r = p.runs[k];
    if (r.t.empty() || !r.first_member) continue;
    render::Series v, a;
    v.label = a.label = speed_label(r, p.groups.size() > 1);
    v.colour = a.colour = render::palette_colour(k);
    v.x = a.x = r.t;
    v.y = r.speed;
    a.y = r.deceleration;
    for (double y : a.y) lo = std::min(lo, y), hi = std::max(hi, y);
    speed.series.push_back(std::move(v));
    decel.series.push_back(std::move(a));
    if (std::isfinite(r.plateau_deceleration)) {
      render::Series line;  // no label: one legend entry per run is enough
      line.colour = render::palette_colour(k);
      line.dash = 2;
      line.line_width = 2.0;
      line.x = {0.2 * r.stopping_time, 0.8 * r.stopping_time};
      line.y = {r.plateau_intercept - r.plateau_deceleration * line.x[0],
                r.plateau_intercept - r.plateau_deceleration * line.x[1]};
      speed.series.push_back(std::move(line));
    }
  }
  // A margin above and below: autoscale stops at the extreme tic, where a
  // plateau on a round number would hide in the border.
  if (hi > lo) decel.ymin = lo - 0.08 * (hi - lo), decel.ymax = hi + 0.08 * (hi - lo);
  return render::side_by_side(std::move(speed), std::move(decel), 1800, 750);
}

// Left: stopping time against v0; right: plateau deceleration (± the
// standard error of its line fit) with each ball's linear fit.
render::Figure stopping_figure(const PenetrationDynamics& p) {
  render::LineChart times, decel;
  times.title = "Stopping time (Ciamarra: independent of v_0)";
  decel.title = "Penetration-phase deceleration (Ciamarra: a ∝ v_0)";
  times.xlabel = decel.xlabel = "release speed v_0  [(g d_g)^{1/2}]";
  times.ylabel = "stopping time  [(d_g/g)^{1/2}]";
  decel.ylabel = "deceleration a  [g]";
  std::vector<std::size_t> sizes;
  for (const PenetrationPoint& q : p.points) sizes.push_back(q.n_stopped);
  times.xlabel += "; points: " + ensemble_caption(sizes);
  decel.xlabel = times.xlabel;
  times.xmin = decel.xmin = times.ymin = 0.0;
  times.legend_position = "bottom right";
  decel.legend_position = "top left";
  times.font_size = decel.font_size = 14;
  const bool many = p.groups.size() > 1;
  double t_max = 0.0;
  for (std::size_t k = 0; k < p.groups.size(); ++k) {
    const PenetrationGroup& g = p.groups[k];
    render::Series ts, as;
    ts.style = as.style = "points";
    ts.colour = as.colour = render::palette_colour(k);
    ts.point_type = as.point_type = 7 + 2 * static_cast<int>(k % 4);  // filled circle, triangles, diamond
    ts.label = as.label = many ? series_label(g.diameter, g.density_ratio) : "runs";
    double v_max = 0.0;
    for (const PenetrationPoint& q : p.points) {  // ensemble means ± standard errors
      if (q.diameter != g.diameter || q.density_ratio != g.density_ratio || q.n_stopped == 0) continue;
      ts.x.push_back(q.v0);
      ts.y.push_back(q.stopping_time.mean);
      ts.y_error.push_back(q.stopping_time.se_or_zero());
      if (q.plateau_deceleration.n > 0) {
        as.x.push_back(q.v0);
        as.y.push_back(q.plateau_deceleration.mean);
        as.y_error.push_back(q.plateau_deceleration.se_or_zero());
      }
      v_max = std::max(v_max, q.v0);
    }
    for (std::size_t i = 0; i < ts.y.size(); ++i) t_max = std::max(t_max, ts.y[i] + ts.y_error[i]);
    if (!ts.x.empty()) times.series.push_back(std::move(ts));
    if (!as.x.empty()) decel.series.push_back(std::move(as));
    if (g.deceleration_vs_v0.ok()) {
      const LineFit& f = g.deceleration_vs_v0;
      render::Series line;
      line.colour = render::palette_colour(k);
      line.line_width = 1.5;
      line.label = fmt::format("fit: a = {:.3g} v_0 {} {:.3g}, R^2 = {:.3f}", f.slope, f.intercept < 0 ? "−" : "+",
                               std::fabs(f.intercept), f.r2);
      line.x = {0.0, 1.05 * v_max};
      line.y = {f.intercept, f.intercept + f.slope * 1.05 * v_max};
      decel.series.push_back(std::move(line));
    }
  }
  if (t_max > 0.0) times.ymax = 1.15 * t_max;  // equal times must not sit on the border
  bool negative = false;  // a ball still speeding up: let the axis show it
  for (const render::Series& s : decel.series)
    for (double y : s.y) negative = negative || y < 0.0;
  if (!negative) decel.ymin = 0.0;
  return render::side_by_side(std::move(times), std::move(decel), 1600, 700);
}

files::JsonObject force_law_json(const ForceLawFit& f) {
  files::JsonObject o;
  o.add("d1", f.d1).add("d1_stderr", f.d1_stderr).add("k_over_m", f.k_over_m).add("k_over_m_stderr", f.k_over_m_stderr);
  o.add("r2", f.r2).add("n", static_cast<unsigned long long>(f.n)).add("t_end", f.t_end);
  return o;
}

files::JsonObject run_json(const PenetrationRun& r) {
  files::JsonObject o;
  o.add("run", r.run).add("diameter", r.diameter).add("density_ratio", r.density_ratio).add("v0", r.v0);
  o.add("stopped", r.stopped).add("stopping_time", r.stopping_time);
  o.add("plateau_deceleration", r.plateau_deceleration).add("plateau_r2", r.plateau_r2);
  o.add("plateau_stderr", r.plateau_stderr);
  o.add("mean_deceleration", r.mean_deceleration).add("deceleration_std", r.deceleration_std);
  o.add("force_law", force_law_json(r.force_law));
  return o;
}

files::JsonObject point_json(const PenetrationPoint& q) {
  files::JsonObject o;
  o.add("diameter", q.diameter).add("density_ratio", q.density_ratio).add("v0", q.v0);
  o.add("n", static_cast<unsigned long long>(q.n)).add("n_stopped", static_cast<unsigned long long>(q.n_stopped));
  o.add("stopping_time_mean", q.stopping_time.mean).add("stopping_time_se", q.stopping_time.se);
  o.add("stopping_time_sd", q.stopping_time.sd);
  o.add("plateau_deceleration_mean", q.plateau_deceleration.mean).add("plateau_deceleration_se", q.plateau_deceleration.se);
  o.add("plateau_deceleration_sd", q.plateau_deceleration.sd);
  o.add("force_law_d1_mean", q.d1.mean).add("force_law_d1_se", q.d1.se);
  o.add("force_law_k_over_m_mean", q.k_over_m.mean).add("force_law_k_over_m_se", q.k_over_m.se);
  return o;
}

files::JsonObject group_json(const PenetrationGroup& g) {
  const LineFit& f = g.deceleration_vs_v0;
  files::JsonObject fit;
  fit.add("slope", f.slope).add("intercept", f.intercept).add("r2", f.r2);
  fit.add("slope_stderr", f.slope_stderr).add("intercept_stderr", f.intercept_stderr);
  fit.add("n", static_cast<unsigned long long>(f.n));
  files::JsonObject o;
  o.add("diameter", g.diameter).add("density_ratio", g.density_ratio).add("n", static_cast<unsigned long long>(g.n));
  o.add("deceleration_fit", fit).add("slope_through_origin", g.slope_through_origin);
  o.add("stopping_time_mean", g.stopping_time_mean).add("stopping_time_spread", g.stopping_time_spread);
  o.add("force_law_one_pair", force_law_json(g.force_law)).add("force_law_own_fits_r2_mean", g.own_fits_r2);
  return o;
}

std::string summary(const PenetrationDynamics& p, bool stopping_drawn) {
  std::size_t stopped = 0;
  for (const PenetrationRun& r : p.runs) stopped += r.stopped;
  std::string s = fmt::format("Penetration dynamics (deceleration.png{}): {} runs, {} stopped within their track. ",
                              stopping_drawn ? ", stopping.png" : "", p.runs.size(), stopped);
  for (const PenetrationGroup& g : p.groups) {
    s += series_label(g.diameter, g.density_ratio) + ": ";
    const LineFit& f = g.deceleration_vs_v0;
    if (f.ok())
      s += fmt::format("plateau deceleration a = {:.3g} v0 {:+.3g} (R² = {:.3f}; through the origin a = {:.3g} v0; "
                       "Ciamarra: a ∝ v0), ",
                       f.slope, f.intercept, f.r2, g.slope_through_origin);
    else
      s += "too few speeds for a fit of a(v0), ";
    s += fmt::format("stopping time {:.3g} with spread {:.1f} % over {} runs with v0 > 0 (Ciamarra: independent "
                     "of v0); per v0 (mean ± standard error over its runs): ",
                     g.stopping_time_mean, 100.0 * g.stopping_time_spread, g.n);
    for (const PenetrationPoint& q : p.points)
      if (q.diameter == g.diameter && q.density_ratio == g.density_ratio && q.n_stopped > 0)
        s += fmt::format("v0 = {:g}: t = {}, a = {} (n = {}); ", q.v0,
                         value_with_error(q.stopping_time.mean, q.stopping_time.se_or_zero()),
                         value_with_error(q.plateau_deceleration.mean, q.plateau_deceleration.se_or_zero()),
                         q.n_stopped);
    if (g.force_law.ok()) {
      s += fmt::format("Katsuragi & Durian's law m s̈ = m g − m ṡ²/d1 − k s, one pair for every v0 > 0: d1 = {}, "
                       "k/m = {} (R² = {:.3f}; each run's own fit: mean R² = {:.3f}); per v0 (mean ± standard error): ",
                       value_with_error(g.force_law.d1, g.force_law.d1_stderr),
                       value_with_error(g.force_law.k_over_m, g.force_law.k_over_m_stderr), g.force_law.r2,
                       g.own_fits_r2);
      for (const PenetrationPoint& q : p.points)
        if (q.diameter == g.diameter && q.density_ratio == g.density_ratio && q.d1.n > 0)
          s += fmt::format("v0 = {:g}: d1 = {}, k/m = {}; ", q.v0, value_with_error(q.d1.mean, q.d1.se_or_zero()),
                           value_with_error(q.k_over_m.mean, q.k_over_m.se_or_zero()));
    }
  }
  return s;
}

}  // namespace

PenetrationRun analyse_track(const files::CsvTable& track, double window) {
  for (const char* c : {"t", "s_dot", "s_ddot"}) track.column(c);
  if (track.rows.size() < 2) throw files::CsvError(track.path + ": fewer than two samples");
  std::vector<double> t, v, decel;
  PenetrationRun r;
  const bool has_depth = track.has_column("s");
  for (std::size_t i = 0; i < track.rows.size(); ++i) {
    t.push_back(track.number(i, "t"));
    v.push_back(track.number(i, "s_dot"));
    decel.push_back(-track.number(i, "s_ddot"));
    if (has_depth) r.track.push_back({t.back(), track.number(i, "s"), v.back(), -decel.back()});
  }
  if (has_depth) r.force_law = fit_force_law(r.track);
  const double peak = *std::max_element(v.begin(), v.end());
  bool moved = false;
  for (std::size_t k = 1; k < v.size() && !r.stopped && peak > 0.0; ++k) {
    if (v[k - 1] > 0.1 * peak) moved = true;
    if (moved && v[k] <= 0.0) {
      r.stopped = true;
      r.stopping_time = t[k - 1] + v[k - 1] / (v[k - 1] - v[k]) * (t[k] - t[k - 1]);
    }
  }
  if (r.stopped) {
    std::vector<double> tw, vw, aw;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= 0.2 * r.stopping_time && t[k] <= 0.8 * r.stopping_time)
        tw.push_back(t[k]), vw.push_back(v[k]), aw.push_back(decel[k]);
    if (tw.size() >= 3) {
      const LineFit f = fit_line(tw, vw);
      r.plateau_deceleration = -f.slope;
      r.plateau_r2 = f.r2;
      r.plateau_stderr = f.slope_stderr;
      r.plateau_intercept = f.intercept;
      r.mean_deceleration = mean(aw);
      r.deceleration_std = sample_std(aw);
    }
  }
  // The chart shows the stop and a little after; the smoothed curve is
  // thinned to a quarter window, which loses nothing it shows.
  const std::vector<double> smooth = running_mean(t, decel, window);
  const double t_end = r.stopped ? 1.25 * r.stopping_time : t.back();
  double next = t.front();
  for (std::size_t k = 0; k < t.size() && t[k] <= t_end; ++k)
    if (t[k] >= next) {
      r.t.push_back(t[k]);
      r.deceleration.push_back(smooth[k]);
      r.speed.push_back(v[k]);
      next = t[k] + 0.25 * window;
    }
  return r;
}

PenetrationDynamics analyse_penetration(const files::CsvTable& results, const fs::path& sweep_dir, double window) {
  for (const char* c : {"run", "diameter", "density_ratio", "v0"}) results.column(c);
  if (results.rows.empty()) throw files::CsvError(results.path + ": no runs");
  PenetrationDynamics p;
  p.source = results.path;
  p.smoothing_window = window;
  const std::vector<std::size_t> point = ensemble_points(results);
  std::vector<bool> seen(results.rows.size(), false);
  for (std::size_t i = 0; i < results.rows.size(); ++i) {
    const std::string& name = results.text(i, "run");
    PenetrationRun r = analyse_track(files::read_csv_table(files::run_folder::track(files::run_folder::run_of(sweep_dir, name))), window);
    r.run = name;
    r.point = point[i];
    r.first_member = !seen[point[i]];
    seen[point[i]] = true;
    r.diameter = results.number(i, "diameter");
    r.density_ratio = results.number(i, "density_ratio");
    r.v0 = results.number(i, "v0");
    p.runs.push_back(std::move(r));
  }
  // Chart and legend order: by ball, then by speed.
  std::stable_sort(p.runs.begin(), p.runs.end(), [](const PenetrationRun& a, const PenetrationRun& b) {
    return std::tie(a.diameter, a.density_ratio, a.v0) < std::tie(b.diameter, b.density_ratio, b.v0);
  });
  std::map<std::size_t, std::vector<const PenetrationRun*>> members;
  std::vector<std::size_t> order;
  for (const PenetrationRun& r : p.runs) {
    if (!members.contains(r.point)) order.push_back(r.point);
    members[r.point].push_back(&r);
  }
  for (std::size_t id : order) {
    PenetrationPoint q;
    q.diameter = members[id].front()->diameter;
    q.density_ratio = members[id].front()->density_ratio;
    q.v0 = members[id].front()->v0;
    std::vector<double> ts, a;
    for (const PenetrationRun* r : members[id]) {
      ++q.n;
      if (!r->stopped) continue;
      ++q.n_stopped;
      ts.push_back(r->stopping_time);
      a.push_back(r->plateau_deceleration);
    }
    std::vector<double> d1, k;
    for (const PenetrationRun* r : members[id])
      if (r->force_law.ok() && r->v0 > 0.0) d1.push_back(r->force_law.d1), k.push_back(r->force_law.k_over_m);
    q.stopping_time = ensemble_stat(ts);
    q.plateau_deceleration = ensemble_stat(a);
    q.d1 = ensemble_stat(d1);
    q.k_over_m = ensemble_stat(k);
    p.points.push_back(q);
  }
  std::map<std::pair<double, double>, std::vector<const PenetrationRun*>> balls;
  for (const PenetrationRun& r : p.runs) balls[{r.diameter, r.density_ratio}].push_back(&r);
  for (const auto& [ball, runs] : balls) {
    PenetrationGroup g;
    g.diameter = ball.first;
    g.density_ratio = ball.second;
    // Ciamarra's statements are about impacts: v0 = 0 runs are drawn but not fitted.
    std::vector<double> v0, a, ts;
    double va = 0.0, vv = 0.0;
    for (const PenetrationRun* r : runs) {
      if (!r->stopped || !(r->v0 > 0.0)) continue;
      ts.push_back(r->stopping_time);
      if (!std::isfinite(r->plateau_deceleration)) continue;
      v0.push_back(r->v0);
      a.push_back(r->plateau_deceleration);
      va += r->v0 * r->plateau_deceleration;
      vv += r->v0 * r->v0;
    }
    g.n = ts.size();
    g.deceleration_vs_v0 = fit_line(v0, a);
    if (vv > 0.0) g.slope_through_origin = va / vv;
    g.stopping_time_mean = mean(ts);
    g.stopping_time_spread = sample_std(ts) / g.stopping_time_mean;
    std::vector<const std::vector<sim::TrackSample>*> impacts;
    std::vector<double> own_r2;
    for (const PenetrationRun* r : runs)
      if (r->v0 > 0.0 && r->force_law.ok()) impacts.push_back(&r->track), own_r2.push_back(r->force_law.r2);
    g.force_law = fit_force_law(impacts);
    g.own_fits_r2 = own_r2.empty() ? LineFit::nan : mean(own_r2);
    p.groups.push_back(g);
  }
  return p;
}

std::string deceleration_figure(const files::CsvTable& results, const fs::path& dir) {
  return deceleration_figure(analyse_penetration(results, dir), dir);
}

std::string deceleration_figure(const PenetrationDynamics& p, const fs::path& dir) {
  const render::Figure decel = deceleration_chart(p);
  if (decel.panels[0].chart.series.empty()) throw render::RenderError(p.source + ": no track samples to plot");
  render::render_figure(decel, (dir / "deceleration").string());
  render::Figure stopping = stopping_figure(p);
  // Without a single stopped run there is nothing to put against v0; without
  // a penetration phase long enough to fit, only the stopping times.
  const bool stopping_drawn = !stopping.panels[0].chart.series.empty();
  if (stopping.panels[1].chart.series.empty()) {
    stopping.panels.pop_back();
    stopping.panels[0].width = 1.0;
  }
  if (stopping_drawn) render::render_figure(stopping, (dir / "stopping").string());

  std::size_t stopped = 0;
  std::vector<files::JsonObject> runs, groups;
  for (const PenetrationRun& r : p.runs) runs.push_back(run_json(r)), stopped += r.stopped;
  for (const PenetrationGroup& g : p.groups) groups.push_back(group_json(g));
  files::JsonObject j = files::versioned_json();
  j.add("figures", stopping_drawn ? "deceleration.png, stopping.png" : "deceleration.png");
  j.add("smoothing_window", p.smoothing_window);
  j.add("plateau_window", "20-80 % of the stopping time");
  j.add("n_runs", static_cast<unsigned long long>(p.runs.size()));
  j.add("n_stopped", static_cast<unsigned long long>(stopped));
  std::vector<files::JsonObject> points;
  for (const PenetrationPoint& q : p.points) points.push_back(point_json(q));
  j.add("points", "per (ball, v0): mean, standard error (sd/sqrt(n)) and sd over its runs; the curves of "
                  "deceleration.png are each point's first run");
  j.add_json("ensemble_points", json_array(points));
  j.add_json("runs", json_array(runs));
  j.add_json("groups", json_array(groups));
  sim::write_file_atomic(dir / "penetration_dynamics.json", j.str() + "\n");
  return summary(p, stopping_drawn);
}

}  // namespace crater::figures
