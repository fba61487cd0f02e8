// What accuracy costs (accuracy.hpp): every point of a sweep against its
// first, the reference, in depth, trajectory, energy shares and overlap, and
// what it cost in wall time.
#include "workbench/figures/accuracy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>

#include "render/chart.hpp"
#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/figures/ensemble.hpp"
#include "workbench/figures/figure_style.hpp"
#include "workbench/files/csv_table.hpp"
#include "workbench/files/json_reader.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/files/output_schema.hpp"

namespace crater::figures {

namespace fs = std::filesystem;

namespace {

constexpr double kNan = AccuracyRun::nan;

struct Track {
  std::vector<double> t, s;
};

Track read_track(const fs::path& file) {
  const files::CsvTable table = files::read_csv_table(file);
  table.column("t");
  table.column("s");
  if (table.rows.empty()) throw files::CsvError(file.string() + ": no samples");
  Track tr;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    tr.t.push_back(table.number(i, "t"));
    tr.s.push_back(table.number(i, "s"));
  }
  return tr;
}

// s of `tr` at time t: linear between samples, its first or last value outside them.
double s_at(const Track& tr, double t, std::size_t& hint) {
  if (t <= tr.t.front()) return tr.s.front();
  if (t >= tr.t.back()) return tr.s.back();
  while (hint + 1 < tr.t.size() && tr.t[hint + 1] < t) ++hint;
  while (hint > 0 && tr.t[hint] > t) --hint;
  const double t0 = tr.t[hint], t1 = tr.t[hint + 1];
  const double f = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return tr.s[hint] + f * (tr.s[hint + 1] - tr.s[hint]);
}

// RMS of s − s_ref over the reference's samples with 0 ≤ t ≤ t_end.
double rms_difference(const Track& ref, const Track& run, double t_end) {
  double sq = 0.0;
  std::size_t n = 0, hint = 0;
  for (std::size_t k = 0; k < ref.t.size(); ++k) {
    if (ref.t[k] < 0.0 || ref.t[k] > t_end) continue;
    const double d = s_at(run, ref.t[k], hint) - ref.s[k];
    sq += d * d;
    ++n;
  }
  return n ? std::sqrt(sq / static_cast<double>(n)) : kNan;
}

// A metric from summary.json, or results.csv's column of that name.
double metric(const files::JsonValue& summary, const files::CsvTable& results, std::size_t row,
              const std::string& name) {
  const double v = summary.number_or(name, kNan);
  if (!std::isnan(v) || !results.has_column(name)) return v;
  return results.number(row, name);
}

// ---- Formatting -------------------------------------------------------------

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }
std::string signed3(double v) { return std::isfinite(v) ? (v == 0.0 ? "0" : fmt::format("{:+.3g}", v)) : ""; }
std::string plain3(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : ""; }
std::string seconds_text(double v) {
  if (!std::isfinite(v)) return "";
  return v >= 100.0 ? fmt::format("{:.0f}", v) : fmt::format("{:.3g}", v);
}
std::string fixed(double v, int decimals) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : ""; }

// Enhanced-text markup characters made literal (run labels hold underscores).
std::string literal_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') out += '\\';
    out += c;
  }
  return out;
}

// The verdict as a table cell: within the floor, outside it, or unknown (a
// single run on either side has no standard error); the reference has none.
std::string floor_cell(const AccuracyRun& r, const char* within, const char* outside, const char* unknown) {
  if (r.is_reference) return "";
  return !r.floor_known() ? unknown : r.within_floor ? within : outside;
}

// "10.31 ± 0.05 (n = 3)", or "10.310" for a single run.
std::string depth_cell(const AccuracyRun& r) {
  if (!std::isfinite(r.depth_se)) return fixed(r.depth, 3);
  return fmt::format("{} (n = {})", value_with_error(r.depth, r.depth_se), r.members.size());
}

std::string csv_text(const Accuracy& a) {
  std::string s = "run,changes,n,depth,depth_se,depth_sd,depth_error_percent,depth_difference,difference_se,"
                  "within_floor,rms_s,rms_s_percent_of_depth";
  // append, not "," + name: GCC 12 warns falsely (-Wrestrict) on the temporary
  for (const std::string& name : a.share_names) s.append(",").append(name).append("_error_points");
  s += ",closure_residual_over_E0,max_overlap,max_overlap_class,steps,simulated_time,wall_seconds,speedup,"
       "particle_steps_per_second,default\n";
  for (const AccuracyRun& r : a.runs) {
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}", r.run, r.changes, r.members.size(), csv_number(r.depth),
                     csv_number(r.depth_se), csv_number(r.depth_sd), csv_number(r.depth_error_percent),
                     r.is_reference ? "" : csv_number(r.depth_difference),
                     r.is_reference ? "" : csv_number(r.difference_se), floor_cell(r, "1", "0", ""),
                     csv_number(r.rms_track), csv_number(r.rms_track_percent));
    for (double e : r.share_error_points) s.append(",").append(csv_number(e));
    s += fmt::format(",{},{},{},{},{},{},{},{},{}\n", csv_number(r.closure_residual_over_E0),
                     csv_number(r.max_overlap), r.max_overlap_class, csv_number(r.steps),
                     csv_number(r.simulated_time), csv_number(r.wall_seconds), csv_number(r.speedup),
                     csv_number(r.particle_steps_per_second), r.is_default ? 1 : 0);
  }
  return s;
}

std::string markdown_text(const Accuracy& a) {
  const AccuracyRun& ref = a.reference();
  const std::string default_text =
      a.default_run ? fmt::format("the default (bold) is `{}`, {}", a.runs[*a.default_run].run, a.default_note)
                    : "no default marked: " + a.default_note;
  std::string s = fmt::format(
      "Accuracy against cost: every point against the reference `{}` (the sweep's first point: d = {} d_g, wall "
      "time {} s per run); {}.\n\n",
      ref.run, depth_cell(ref), seconds_text(ref.wall_seconds), default_text);
  s += std::isfinite(a.floor())
           ? fmt::format("The floor: the reference ensemble's own spread, sd = {:.3g} d_g ({:.2g} % of its mean) over "
                         "its {} runs. A variant is **within the floor** when |d − d_ref| < 2 × √(se² + se_ref²), "
                         "the combined standard error of the two means.\n\n",
                         a.floor(), 100.0 * a.floor() / ref.depth, ref.members.size())
           : std::string("The reference is a single run: it has no spread, so no variant is judged against a floor "
                         "(set sweep.ensemble = 3 or more).\n\n");
  std::vector<std::string> header = {"point", "changes against the reference", "depth d [d_g]", "depth error [%]",
                                     "d − d_ref ± combined se [d_g]", "within the floor",
                                     "RMS Δs(t) [d_g]", "RMS Δs(t) [% of d_ref]"};
  for (const std::string& name : a.share_names) header.push_back("Δ " + name + " [points]");
  for (const char* h : {"closure residual [E0]", "largest overlap [d_g]", "steps", "simulated time [(d_g/g)^½]",
                        "wall time [s]", "speed-up", "particle-steps/s"})
    header.emplace_back(h);
  s += "|";
  for (const std::string& h : header) s += " " + h + " |";
  s += "\n|";
  for (std::size_t k = 0; k < header.size(); ++k) s += k < 2 ? " --- |" : " ---: |";
  s += "\n";
  for (const AccuracyRun& r : a.runs) {
    const std::string difference =
        r.is_reference ? std::string()
        : r.floor_known()
            ? fmt::format("{:+.3f} ± {:.3f}", r.depth_difference, r.difference_se)
            : fmt::format("{:+.3f}", r.depth_difference);
    std::vector<std::string> cells = {"`" + r.run + "`", r.changes, depth_cell(r), signed3(r.depth_error_percent),
                                      difference, floor_cell(r, "yes", "no", "—"),
                                      plain3(r.rms_track), plain3(r.rms_track_percent)};
    for (double e : r.share_error_points) cells.push_back(signed3(e));
    cells.push_back(std::isfinite(r.closure_residual_over_E0) ? fmt::format("{:.2e}", r.closure_residual_over_E0)
                                                              : "");
    cells.push_back(plain3(r.max_overlap) + (r.max_overlap_class.empty() ? "" : " (" + r.max_overlap_class + ")"));
    cells.push_back(fixed(r.steps, 0));
    cells.push_back(fixed(r.simulated_time, 2));
    cells.push_back(seconds_text(r.wall_seconds));
    cells.push_back(std::isfinite(r.speedup) ? fmt::format("{:.2f}×", r.speedup) : "");
    cells.push_back(plain3(r.particle_steps_per_second));
    s += "|";
    for (const std::string& c : cells) s += " " + (r.is_default && !c.empty() ? "**" + c + "**" : c) + " |";
    s += "\n";
  }
  s += "\nEach point's numbers are means over its runs (sweep.ensemble: the same impact landing at x_fraction "
       "(k + 0.5)/N), ± the standard error sd/√n. Depth error: 100 (d − d_ref)/d_ref of the means. RMS Δs(t): "
       "s(t) − s_ref(t) over the reference's samples from release to its stopping time, each run against the "
       "reference run at its landing spot, its track interpolated linearly onto them, averaged over the runs. Share "
       "errors: each mean final share of E0 minus the reference's, in percentage points (empty where a run wrote no "
       "final_shares). Closure residual: the largest in size among the runs; largest overlap: the largest. Wall "
       "time and steps: per run. Speed-up: the reference's wall time over the point's.\n";
  return s;
}

files::JsonObject metrics_json(const AccuracyRun& r) {
  files::JsonObject o;
  o.add("run", r.run).add("changes", r.changes);
  o.add("n", static_cast<unsigned long long>(r.members.size()));
  o.add("depth", r.depth).add("depth_se", r.depth_se).add("depth_sd", r.depth_sd);
  o.add("depth_error_percent", r.depth_error_percent);
  o.add("depth_difference", r.depth_difference).add("difference_se", r.difference_se);
  if (r.is_reference || !r.floor_known()) o.add_json("within_floor", "");
  else o.add("within_floor", r.within_floor);
  o.add("rms_s_percent_of_depth", r.rms_track_percent);
  o.add("worst_share_error_points", r.worst_share_error_points());
  o.add("closure_residual_over_E0", r.closure_residual_over_E0).add("max_overlap", r.max_overlap);
  o.add("wall_seconds", r.wall_seconds).add("speedup", r.speedup);
  return o;
}

std::string json_text(const Accuracy& a) {
  const AccuracyRun& ref = a.reference();
  files::JsonObject j = files::versioned_json();
  j.add("figure", "accuracy.png");
  j.add("reference", ref.run).add("reference_depth", ref.depth).add("reference_wall_seconds", ref.wall_seconds);
  if (a.default_run) j.add("default", a.runs[*a.default_run].run);
  else j.add_json("default", "");
  j.add("default_note", a.default_note);
  if (a.default_run) j.add("default_metrics", metrics_json(a.runs[*a.default_run]));
  else j.add_json("default_metrics", "");
  j.add("reference_n", static_cast<unsigned long long>(ref.members.size()));
  j.add("reference_depth_se", ref.depth_se).add("floor_depth_sd", a.floor());
  j.add("within_floor_rule", "|d - d_ref| < 2 sqrt(se^2 + se_ref^2), the means over each point's runs; null when "
                             "either point is a single run");
  std::vector<files::JsonObject> runs;
  for (const AccuracyRun& r : a.runs) runs.push_back(metrics_json(r));
  j.add_json("runs", json_array(runs));
  return j.str() + "\n";
}

// Tics at 1, 2, 5 × 10^k within [lo, hi] when the axis spans under two
// decades (gnuplot would label a single decade), else none (its own decades).
std::vector<double> log_tics(double lo, double hi) {
  std::vector<double> tics;
  if (!(lo > 0.0) || !(hi > lo) || hi / lo >= 100.0) return tics;
  for (int k = static_cast<int>(std::floor(std::log10(lo))); k <= static_cast<int>(std::ceil(std::log10(hi))); ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, k);
      if (v >= lo && v <= hi) tics.push_back(v);
    }
  return tics;
}

// A value as a chart shows it: a number to 4 significant digits, else as is.
std::string short_value(const std::string& cell) {
  char* end = nullptr;
  const double x = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0') return cell;
  return fmt::format("{:.4g}", x);
}

// What a point changes against `base` (the default point, else the
// reference): "dt_fraction=0.01", the section dropped where the key's name
// is unique, numbers short, every changed key named (never cut short).
std::string chart_label(const Accuracy& a, const AccuracyRun& r, const AccuracyRun& base) {
  std::vector<std::string> parts;
  for (std::size_t k = 0; k < a.swept_keys.size(); ++k) {
    if (r.values[k] == base.values[k]) continue;
    const std::string& key = a.swept_keys[k];
    const auto dot = key.find('.');
    const auto same_name = [&](const std::string& other) {
      return other != key && other.substr(other.find('.') + 1) == key.substr(dot + 1);
    };
    const bool unique = dot != std::string::npos && std::none_of(a.swept_keys.begin(), a.swept_keys.end(), same_name);
    parts.push_back((unique ? key.substr(dot + 1) : key) + "=" + short_value(r.values[k]));
  }
  if (parts.empty()) return &r == &base ? "itself" : "the same values";
  std::string out = parts[0];
  for (std::size_t k = 1; k < parts.size(); ++k) out += ", " + parts[k];
  return out;
}
std::string chart_label(const Accuracy& a, const AccuracyRun& r) {
  return chart_label(a, r, a.default_run ? a.runs[*a.default_run] : a.reference());
}

// The signed depth error against wall time (log): each variant its own
// marker, named in the legend beside the plot (labels inside it would
// overlap where variants cost alike), bars of ± 2 combined standard errors,
// so a bar across zero is within the floor (drawn hollow).
render::LineChart accuracy_chart(const Accuracy& a) {
  render::LineChart c;
  const AccuracyRun& ref = a.reference();
  const bool ensembles = std::isfinite(a.floor());
  c.title = ensembles ? fmt::format("Accuracy against cost: means of {} runs against the reference's",
                                    ref.members.size())
                      : std::string("Accuracy against cost (single runs)");
  c.xlabel = "wall time per run  [s]";
  c.ylabel = ensembles ? "depth error against the reference  [%]  (bars: ± 2 combined standard errors)"
                       : "depth error against the reference  [%]";
  c.log_x = true;
  c.legend_position = "outside right top Left reverse";  // samples first, the texts left-aligned after them
  c.font_size = 13;
  c.width = 1800;
  c.height = 900;
  const double to_percent = 100.0 / ref.depth;
  std::vector<const AccuracyRun*> drawn;
  for (const AccuracyRun& r : a.runs)
    if (!r.is_reference && r.wall_seconds > 0.0 && std::isfinite(r.depth_error_percent)) drawn.push_back(&r);
  std::stable_sort(drawn.begin(), drawn.end(),
                   [](const AccuracyRun* u, const AccuracyRun* v) { return u->wall_seconds < v->wall_seconds; });
  std::vector<double> xs, ys;
  std::size_t k = 0;
  for (const AccuracyRun* run : drawn) {
    const AccuracyRun& r = *run;
    const double err = r.depth_error_percent;
    const double bar = r.floor_known() ? 2.0 * r.difference_se * to_percent : 0.0;
    render::Series s;
    s.style = "points";
    s.x = {r.wall_seconds};
    s.y = {err};
    if (ensembles) s.y_error = {bar};
    // Hollow or filled says within or outside the floor (the last key entry),
    // so an entry names only what the point changes and its error.
    const std::string verdict = !r.floor_known() || r.within_floor ? "" : ", outside the floor";
    const std::string amount = r.floor_known() ? fmt::format("{:+.2f} ± {:.2f} %", err, bar) : fmt::format("{:+.2f} %", err);
    if (r.is_default) {
      s.point_type = 3;
      s.point_size = 3.5;
      s.line_width = 2.5;
      s.colour = "#d55e00";
      s.label = literal_text(fmt::format("default ({}): {}{}", chart_label(a, r, ref), amount, verdict));
    } else {
      const auto [filled, hollow] = marker_types(k);
      s.point_type = r.within_floor ? hollow : filled;
      s.point_size = 2.0;
      s.colour = render::palette_colour(k == 0 ? 0 : k + 1);  // palette 1 (orange) is the default's
      s.label = literal_text(fmt::format("{}: {}{}", chart_label(a, r), amount, verdict));
      ++k;
    }
    xs.push_back(r.wall_seconds);
    ys.push_back(err + bar);
    ys.push_back(err - bar);
    c.series.push_back(std::move(s));
  }
  const bool ref_line = ref.wall_seconds > 0.0;
  if (ref_line) xs.push_back(ref.wall_seconds);
  const double floor_percent = ensembles ? a.floor() * to_percent : kNan;
  ys.push_back(0.0);
  if (ensembles) ys.push_back(floor_percent), ys.push_back(-floor_percent);
  const double y_lo = *std::min_element(ys.begin(), ys.end()), y_hi = *std::max_element(ys.begin(), ys.end());
  const double pad = 0.08 * std::max(y_hi - y_lo, 1e-6);
  c.ymin = y_lo - pad;
  c.ymax = y_hi + pad;
  if (!xs.empty()) {
    c.xmin = *std::min_element(xs.begin(), xs.end()) / 1.5;
    c.xmax = *std::max_element(xs.begin(), xs.end()) * 1.5;
    c.xtics = log_tics(*c.xmin, *c.xmax);
  }
  const auto horizontal = [&](double y, const std::string& label, int dash, const std::string& colour) {
    render::Series line;
    line.label = label;
    line.colour = colour;
    line.dash = dash;
    line.line_width = 1.5;
    line.x = {*c.xmin, *c.xmax};
    line.y = {y, y};
    return line;
  };
  std::vector<render::Series> under;  // drawn first, under the markers
  if (c.xmin) {
    under.push_back(horizontal(0.0, "", 1, "#999999"));
    if (ensembles) {
      under.push_back(horizontal(floor_percent,
                                 fmt::format("the floor: the reference's spread, ± sd = ± {:.2f} %", floor_percent), 2,
                                 "#555555"));
      under.push_back(horizontal(-floor_percent, "", 2, "#555555"));
    }
  }
  if (ref_line) {
    render::Series line;
    const std::string against = a.default_run ? chart_label(a, ref) : ref.run;
    line.label = literal_text(fmt::format("reference ({}): {} s per run", against, seconds_text(ref.wall_seconds)));
    line.colour = "#333333";
    line.dash = 4;
    line.line_width = 1.5;
    line.x = {ref.wall_seconds, ref.wall_seconds};
    line.y = {*c.ymin, *c.ymax};
    under.push_back(std::move(line));
  }
  if (ensembles) {
    render::Series key;  // a legend entry only: one point gnuplot skips
    key.label = "hollow: within the floor, |Δd| < 2 combined standard errors (filled: outside)";
    key.style = "points";
    key.point_type = 6;
    key.colour = "#555555";
    key.x = key.y = {kNan};
    c.series.push_back(std::move(key));
  }
  c.series.insert(c.series.begin(), std::make_move_iterator(under.begin()), std::make_move_iterator(under.end()));
  make_room_beside(c, 900.0);
  return c;
}

std::string summary_line(const Accuracy& a) {
  const AccuracyRun& ref = a.reference();
  std::string s = fmt::format("Accuracy (accuracy.png, accuracy.md): {} points against the reference {} (d = {}, "
                              "{} s per run{}). ",
                              a.runs.size(), ref.run, depth_cell(ref), seconds_text(ref.wall_seconds),
                              std::isfinite(a.floor()) ? fmt::format("; floor: its runs' sd {:.3g}", a.floor()) : "");
  if (!a.default_run) return s + "No default marked: " + a.default_note + ".";
  const AccuracyRun& d = a.runs[*a.default_run];
  const double worst = d.worst_share_error_points();
  const std::string verdict =
      !d.floor_known() ? std::string()
                       : fmt::format(" ({} the floor: |Δd| = {:.3g} against 2 × {:.3g} combined standard error)",
                                     d.within_floor ? "within" : "outside", std::fabs(d.depth_difference),
                                     d.difference_se);
  return s + fmt::format("Default {}: depth {} % of the reference{}, shares within {} points, {} s instead of {} s "
                         "({:.2f}× faster).",
                         d.run, signed3(d.depth_error_percent), verdict,
                         std::isfinite(worst) ? plain3(worst) : std::string("(no shares)"),
                         seconds_text(d.wall_seconds), seconds_text(ref.wall_seconds), d.speedup);
}

}  // namespace

double AccuracyRun::worst_share_error_points() const {
  double worst = kNan;
  for (double e : share_error_points)
    if (std::isfinite(e)) worst = std::isnan(worst) ? std::fabs(e) : std::max(worst, std::fabs(e));
  return worst;
}

void judge_against_reference(AccuracyRun& r, const AccuracyRun& ref) {
  r.depth_difference = r.depth - ref.depth;
  r.difference_se = std::sqrt(r.depth_se * r.depth_se + ref.depth_se * ref.depth_se);  // NaN unless both have one
  r.within_floor = r.floor_known() && std::fabs(r.depth_difference) < 2.0 * r.difference_se;
}

namespace {

// A run's folder name without the ensemble's "_x_fraction=..." (recipe/sweep.cpp adds it last).
std::string point_name(const std::string& label, bool ensemble) {
  const auto at = label.rfind("_x_fraction=");
  return ensemble && at != std::string::npos ? label.substr(0, at) : label;
}

// What one finished run of a point says.
struct MemberRun {
  std::string label;
  int member = 0;
  double depth = kNan, stopping_time = kNan, steps = kNan, simulated_time = kNan, wall_seconds = kNan;
  double residual = kNan, max_overlap = kNan, particle_steps_per_second = kNan;
  std::string max_overlap_class;
  bool has_shares = false;
  std::vector<std::pair<std::string, double>> shares;
  std::optional<Track> track;
};

MemberRun read_member(const fs::path& dir, const files::CsvTable& results, std::size_t row, const std::string& label) {
  MemberRun m;
  m.label = label;
  const fs::path run_dir = files::run_folder::run_of(dir, label);
  const files::JsonValue summary =
      fs::exists(files::run_folder::summary(run_dir)) ? files::read_json_file(files::run_folder::summary(run_dir)) : files::JsonValue{};
  m.depth = metric(summary, results, row, "depth");
  m.stopping_time = metric(summary, results, row, "stopping_time");
  m.steps = metric(summary, results, row, "steps");
  m.simulated_time = metric(summary, results, row, "simulated_time");
  m.wall_seconds = metric(summary, results, row, "wall_seconds");
  m.residual = summary.number_or("closure_residual_over_E0", kNan);
  m.max_overlap = summary.number_or("max_overlap", kNan);
  m.max_overlap_class = summary.string_or("max_overlap_class", "");
  m.particle_steps_per_second = summary.number_or("particle_steps_per_second", kNan);
  if (std::isnan(m.particle_steps_per_second) && m.wall_seconds > 0.0)
    m.particle_steps_per_second = m.steps * summary.number_or("particles", kNan) / m.wall_seconds;
  if (const files::JsonValue* shares = summary.find("final_shares"); shares && shares->is_object()) {
    m.has_shares = true;
    for (std::size_t k = 0; k < shares->keys.size(); ++k)
      if (shares->keys[k] != "sum" && shares->items[k].is_number())
        m.shares.emplace_back(shares->keys[k], shares->items[k].number);
  }
  if (fs::exists(files::run_folder::track(run_dir))) m.track = read_track(files::run_folder::track(run_dir));
  return m;
}

double share_of(const std::vector<std::pair<std::string, double>>& shares, const std::string& name) {
  for (const auto& [n, v] : shares)
    if (n == name) return v;
  return kNan;
}

// A point's numbers from its finished runs: means, the largest overlap, the
// residual largest in size.
void summarise(AccuracyRun& r, const std::vector<MemberRun>& members, const std::vector<std::string>& share_names) {
  const auto mean_of = [&](double MemberRun::*field) {
    std::vector<double> v;
    for (const MemberRun& m : members) v.push_back(m.*field);
    return ensemble_stat(v);
  };
  const EnsembleStat depth = mean_of(&MemberRun::depth);
  r.depth = depth.mean;
  r.depth_se = depth.se;
  r.depth_sd = depth.sd;
  r.stopping_time = mean_of(&MemberRun::stopping_time).mean;
  r.steps = mean_of(&MemberRun::steps).mean;
  r.simulated_time = mean_of(&MemberRun::simulated_time).mean;
  r.wall_seconds = mean_of(&MemberRun::wall_seconds).mean;
  r.particle_steps_per_second = mean_of(&MemberRun::particle_steps_per_second).mean;
  for (const MemberRun& m : members) {
    r.members.push_back(m.label);
    if (std::isfinite(m.residual) && !(std::fabs(r.closure_residual_over_E0) >= std::fabs(m.residual)))
      r.closure_residual_over_E0 = m.residual;
    if (std::isfinite(m.max_overlap) && !(r.max_overlap >= m.max_overlap))
      r.max_overlap = m.max_overlap, r.max_overlap_class = m.max_overlap_class;
    r.has_shares = r.has_shares || m.has_shares;
  }
  for (const std::string& name : share_names) {
    std::vector<double> v;
    for (const MemberRun& m : members) v.push_back(share_of(m.shares, name));
    const EnsembleStat st = ensemble_stat(v);
    if (st.n > 0) r.shares.emplace_back(name, st.mean);
  }
}

}  // namespace

render::LineChart accuracy_cost_chart(const Accuracy& a) { return accuracy_chart(a); }

Accuracy analyse_accuracy(const fs::path& dir, const SweptValues* base_values, const std::string& default_note) {
  return analyse_accuracy(dir, files::read_csv_table(files::run_folder::results(dir)), base_values, default_note);
}

Accuracy analyse_accuracy(const fs::path& dir, const files::CsvTable& results, const SweptValues* base_values,
                          const std::string& default_note) {
  const files::CsvTable points = files::read_csv_table(files::run_folder::points(dir));
  if (points.header.size() < 2 || points.header[0] != "index" || points.header[1] != "run")
    throw files::CsvError(points.path + ": not a sweep's points.csv (no index,run header)");
  if (points.rows.empty()) throw files::CsvError(points.path + ": no points");
  results.column("run");
  const bool ensemble = points.has_column(kEnsemblePointColumn);

  Accuracy a;
  a.sweep_dir = dir;
  std::vector<std::size_t> key_columns;
  for (std::size_t c = 2; c < points.header.size(); ++c)
    if (points.header[c] != kEnsemblePointColumn && points.header[c] != kEnsembleMemberColumn)
      a.swept_keys.push_back(points.header[c]), key_columns.push_back(c);

  // Each point's finished runs, in member order.
  const auto groups = ensemble_groups(ensemble_points(points));
  std::vector<std::vector<MemberRun>> members;
  for (std::size_t p = 0; p < groups.size(); ++p) {
    const std::size_t first = groups[p].front();
    AccuracyRun r;
    r.run = point_name(points.text(first, "run"), ensemble);
    r.index = first;
    r.is_reference = p == 0;
    for (std::size_t c : key_columns) r.values.push_back(points.rows[first][c]);
    std::vector<MemberRun> finished;
    for (std::size_t row_in_points : groups[p]) {
      const std::string& label = points.text(row_in_points, "run");
      std::size_t row = results.rows.size();
      for (std::size_t i = 0; i < results.rows.size(); ++i)
        if (results.text(i, "run") == label) row = i;
      if (row == results.rows.size()) continue;  // not finished: left out
      MemberRun m = read_member(dir, results, row, label);
      m.member = ensemble ? static_cast<int>(points.number(row_in_points, kEnsembleMemberColumn)) : 0;
      if (p == 0 && !m.track)
        throw files::CsvError((files::run_folder::track(files::run_folder::run_of(dir, label))).string() + ": the reference's track is missing");
      finished.push_back(std::move(m));
    }
    if (finished.empty()) {
      if (p == 0)
        throw files::CsvError(fmt::format("{}: the reference run {} (the sweep's first point) has no result",
                                          results.path, r.run));
      continue;
    }
    for (const MemberRun& m : finished)
      for (const auto& [name, value] : m.shares)
        if (std::find(a.share_names.begin(), a.share_names.end(), name) == a.share_names.end())
          a.share_names.push_back(name);
    a.runs.push_back(std::move(r));
    members.push_back(std::move(finished));
  }
  for (std::size_t i = 0; i < a.runs.size(); ++i) summarise(a.runs[i], members[i], a.share_names);

  // Against the reference; each member's track against the reference member
  // that landed at the same spot (else the reference's first).
  const AccuracyRun& ref = a.runs.front();
  const std::vector<MemberRun>& ref_members = members.front();
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    AccuracyRun& r = a.runs[i];
    std::string changes;
    for (std::size_t k = 0; k < a.swept_keys.size(); ++k)
      if (r.values[k] != ref.values[k]) changes += (changes.empty() ? "" : "; ") + a.swept_keys[k] + "=" + r.values[k];
    r.changes = r.is_reference ? "reference" : changes.empty() ? "none" : changes;
    r.depth_error_percent = 100.0 * (r.depth - ref.depth) / ref.depth;
    judge_against_reference(r, ref);
    std::vector<double> rms;
    for (const MemberRun& m : members[i]) {
      if (!m.track) continue;
      const MemberRun* against = &ref_members.front();
      for (const MemberRun& rm : ref_members)
        if (rm.member == m.member) against = &rm;
      const double t_end = std::isfinite(against->stopping_time) ? against->stopping_time : against->track->t.back();
      rms.push_back(rms_difference(*against->track, *m.track, t_end));
    }
    if (!rms.empty()) {
      r.rms_track = ensemble_stat(rms).mean;
      r.rms_track_percent = 100.0 * r.rms_track / ref.depth;
    }
    for (const std::string& name : a.share_names)
      r.share_error_points.push_back(100.0 * (share_of(r.shares, name) - share_of(ref.shares, name)));
    r.speedup = ref.wall_seconds / r.wall_seconds;
  }

  // The default: the point at the recipe's own values.
  a.default_note = default_note;
  if (base_values) {
    std::string own;
    bool complete = true;
    for (const std::string& key : a.swept_keys) {
      const auto it = base_values->find(key);
      if (it == base_values->end()) {
        complete = false;
        break;
      }
      own += (own.empty() ? "" : ", ") + key + "=" + it->second;
    }
    if (!complete) {
      if (a.default_note.empty()) a.default_note = "the recipe's own values of the swept keys are not known";
    } else {
      for (std::size_t i = 0; i < a.runs.size() && !a.default_run; ++i) {
        bool same = true;
        for (std::size_t k = 0; k < a.swept_keys.size(); ++k)
          same = same && a.runs[i].values[k] == base_values->at(a.swept_keys[k]);
        if (same) a.default_run = i;
      }
      if (a.default_run) {
        a.runs[*a.default_run].is_default = true;
        a.default_note = "the point at the recipe's own values (" + own + ")";
      } else {
        a.default_note = "no finished point has the recipe's own values (" + own + ")";
      }
    }
  } else if (a.default_note.empty()) {
    a.default_note = "the recipe's own values of the swept keys are not known";
  }
  return a;
}

std::string accuracy_figure(const Accuracy& a, const fs::path& dir) {
  files::write_csv_file(dir / "accuracy.csv", csv_text(a));
  sim::write_file_atomic(dir / "accuracy.md", markdown_text(a));
  sim::write_file_atomic(dir / "accuracy.json", json_text(a));
  render::render_chart(accuracy_chart(a), (dir / "accuracy").string());
  return summary_line(a);
}

std::string accuracy_figure(const fs::path& sweep_dir, const SweptValues* base_values,
                            const std::string& default_note) {
  return accuracy_figure(analyse_accuracy(sweep_dir, base_values, default_note), sweep_dir);
}

}  // namespace crater::figures
