// What accuracy costs (accuracy.hpp): every point of a sweep against its
// first, the reference, in depth, trajectory, energy shares and overlap, and
// what it cost in wall time.
#include "workbench/figures/accuracy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "render/chart.hpp"
#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/figures/figure_style.hpp"
#include "workbench/files/csv_table.hpp"
#include "workbench/files/json_reader.hpp"
#include "workbench/files/json_writer.hpp"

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

std::string csv_text(const Accuracy& a) {
  std::string s = "run,changes,depth,depth_error_percent,rms_s,rms_s_percent_of_depth";
  // append, not "," + name: GCC 12 warns falsely (-Wrestrict) on the temporary
  for (const std::string& name : a.share_names) s.append(",").append(name).append("_error_points");
  s += ",closure_residual_over_E0,max_overlap,max_overlap_class,steps,simulated_time,wall_seconds,speedup,"
       "particle_steps_per_second,default\n";
  for (const AccuracyRun& r : a.runs) {
    s += fmt::format("{},{},{},{},{},{}", r.run, r.changes, csv_number(r.depth), csv_number(r.depth_error_percent),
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
      "Accuracy against cost: every run against the reference `{}` (the sweep's first point: d = {} d_g, wall "
      "time {} s); {}.\n\n",
      ref.run, fixed(ref.depth, 3), seconds_text(ref.wall_seconds), default_text);
  std::vector<std::string> header = {"run", "changes against the reference", "depth d [d_g]", "depth error [%]",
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
    std::vector<std::string> cells = {"`" + r.run + "`", r.changes, fixed(r.depth, 3), signed3(r.depth_error_percent),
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
  s += "\nDepth error: 100 (d − d_ref)/d_ref. RMS Δs(t): s(t) − s_ref(t) over the reference's samples from release "
       "to its stopping time, each run's track interpolated linearly onto them. Share errors: each final share of "
       "E0 minus the reference's, in percentage points (empty where a run wrote no final_shares). Speed-up: the "
       "reference's wall time over the run's.\n";
  return s;
}

files::JsonObject metrics_json(const AccuracyRun& r) {
  files::JsonObject o;
  o.add("run", r.run).add("changes", r.changes);
  o.add("depth", r.depth).add("depth_error_percent", r.depth_error_percent);
  o.add("rms_s_percent_of_depth", r.rms_track_percent);
  o.add("worst_share_error_points", r.worst_share_error_points());
  o.add("closure_residual_over_E0", r.closure_residual_over_E0).add("max_overlap", r.max_overlap);
  o.add("wall_seconds", r.wall_seconds).add("speedup", r.speedup);
  return o;
}

std::string json_text(const Accuracy& a) {
  const AccuracyRun& ref = a.reference();
  files::JsonObject j;
  j.add("figure", "accuracy.png");
  j.add("reference", ref.run).add("reference_depth", ref.depth).add("reference_wall_seconds", ref.wall_seconds);
  if (a.default_run) j.add("default", a.runs[*a.default_run].run);
  else j.add_json("default", "");
  j.add("default_note", a.default_note);
  if (a.default_run) j.add("default_metrics", metrics_json(a.runs[*a.default_run]));
  else j.add_json("default_metrics", "");
  j.add("error_floor_percent", kErrorFloorPercent);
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
// is unique, numbers short, at most two keys ("kn=2e+04, kt=5714 …").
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
  if (parts.size() > 1) out += ", " + parts[1];
  if (parts.size() > 2) out += " …";
  return out;
}
std::string chart_label(const Accuracy& a, const AccuracyRun& r) {
  return chart_label(a, r, a.default_run ? a.runs[*a.default_run] : a.reference());
}

// |depth error| against wall time, log–log.
render::LineChart accuracy_chart(const Accuracy& a) {
  render::LineChart c;
  c.title = "Accuracy against cost";
  c.xlabel = "wall time  [s]";
  c.ylabel = "|depth error| against the reference  [%]";
  c.log_x = c.log_y = true;
  c.legend_position = "top right";  // cheap runs err most (top left), costly ones least (bottom right)
  c.font_size = 14;
  c.width = 1400;
  c.height = 900;
  // Neighbours in wall time alternate their labels above and below the
  // points (plain and plain_below), so close points keep readable labels.
  render::Series plain, plain_below, clamped, star;
  plain.style = plain_below.style = clamped.style = star.style = "points";
  plain.colour = plain_below.colour = clamped.colour = render::palette_colour(0);
  plain.point_type = plain_below.point_type = 7;
  clamped.point_type = 6;
  plain.point_size = plain_below.point_size = clamped.point_size = 1.6;
  plain_below.labels_below = true;
  plain.label = a.default_run ? "variant (labelled with what it changes against the default)"
                                : "variant (labelled with what it changes)";
  clamped.label = fmt::format("|error| < {:g} %, drawn at {:g} %", kErrorFloorPercent, kErrorFloorPercent);
  star.point_type = 3;
  star.point_size = 4.0;
  star.colour = render::palette_colour(1);
  std::vector<const AccuracyRun*> drawn;
  for (const AccuracyRun& r : a.runs)
    if (!r.is_reference && r.wall_seconds > 0.0 && std::isfinite(r.depth_error_percent)) drawn.push_back(&r);
  std::stable_sort(drawn.begin(), drawn.end(),
                   [](const AccuracyRun* u, const AccuracyRun* v) { return u->wall_seconds < v->wall_seconds; });
  std::vector<double> xs, ys;
  bool below = false;
  for (const AccuracyRun* run : drawn) {
    const AccuracyRun& r = *run;
    const double err = std::fabs(r.depth_error_percent);
    const double y = std::max(err, kErrorFloorPercent);
    xs.push_back(r.wall_seconds);
    ys.push_back(y);
    render::Series& into = r.is_default ? star : err < kErrorFloorPercent ? clamped : (below ? plain_below : plain);
    if (!r.is_default && err >= kErrorFloorPercent) below = !below;
    into.x.push_back(r.wall_seconds);
    into.y.push_back(y);
    const std::string changes = chart_label(a, r);
    into.point_labels.push_back(r.is_default ? "default" : changes);
    if (r.is_default)
      star.label = literal_text(fmt::format("default: {}{}", chart_label(a, r, a.reference()),
                                            err < kErrorFloorPercent ? " (drawn at the floor)" : ""));
  }
  const AccuracyRun& ref = a.reference();
  const bool ref_line = ref.wall_seconds > 0.0;
  if (ref_line) xs.push_back(ref.wall_seconds);
  const double y_lo = ys.empty() ? kErrorFloorPercent : *std::min_element(ys.begin(), ys.end());
  const double y_hi = ys.empty() ? 1.0 : *std::max_element(ys.begin(), ys.end());
  c.ymin = y_lo / 10.0;
  c.ymax = y_hi * 10.0;
  if (!xs.empty()) {
    c.xmin = *std::min_element(xs.begin(), xs.end()) / 2.0;
    c.xmax = *std::max_element(xs.begin(), xs.end()) * 3.0;  // room for the labels right of the points
    c.xtics = log_tics(*c.xmin, *c.xmax);
  }
  for (render::Series* s : {&plain, &plain_below, &clamped, &star})
    if (!s->x.empty()) c.series.push_back(std::move(*s));
  if (ref_line) {
    render::Series line;
    const std::string against = a.default_run ? chart_label(a, ref) : ref.run;
    line.label = literal_text(fmt::format("reference ({}): wall time {} s", against, seconds_text(ref.wall_seconds)));
    line.colour = "#333333";
    line.dash = 2;
    line.line_width = 1.5;
    line.x = {ref.wall_seconds, ref.wall_seconds, ref.wall_seconds};
    line.y = {kNan, kNan, kNan};  // its extent once the legend has its room (the line spans the axis)
    line.point_labels = {"", "reference", ""};  // low down, under every variant (the lowest sits 10× above ymin)
    c.series.push_back(std::move(line));
  }
  raise_above_legend(c, false, c.width, c.height);
  if (ref_line) c.series.back().y = {*c.ymin, *c.ymin * 2.5, *c.ymax};
  return c;
}

std::string summary_line(const Accuracy& a) {
  const AccuracyRun& ref = a.reference();
  std::string s = fmt::format("Accuracy (accuracy.png, accuracy.md): {} runs against the reference {} (d = {:.3f}, "
                              "{} s). ",
                              a.runs.size(), ref.run, ref.depth, seconds_text(ref.wall_seconds));
  if (!a.default_run) return s + "No default marked: " + a.default_note + ".";
  const AccuracyRun& d = a.runs[*a.default_run];
  const double worst = d.worst_share_error_points();
  return s + fmt::format("Default {}: depth {} % of the reference, shares within {} points, {} s instead of {} s "
                         "({:.2f}× faster).",
                         d.run, signed3(d.depth_error_percent),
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

Accuracy analyse_accuracy(const fs::path& dir, const SweptValues* base_values, const std::string& default_note) {
  const files::CsvTable points = files::read_csv_table(dir / "points.csv");
  if (points.header.size() < 2 || points.header[0] != "index" || points.header[1] != "run")
    throw files::CsvError(points.path + ": not a sweep's points.csv (no index,run header)");
  if (points.rows.empty()) throw files::CsvError(points.path + ": no points");
  const files::CsvTable results = files::read_csv_table(dir / "results.csv");
  results.column("run");

  Accuracy a;
  a.sweep_dir = dir;
  a.swept_keys.assign(points.header.begin() + 2, points.header.end());
  std::vector<Track> tracks;
  std::vector<bool> has_track;
  for (std::size_t p = 0; p < points.rows.size(); ++p) {
    AccuracyRun r;
    r.run = points.text(p, "run");
    r.index = p;
    r.is_reference = p == 0;
    std::size_t row = results.rows.size();
    for (std::size_t i = 0; i < results.rows.size(); ++i)
      if (results.text(i, "run") == r.run) row = i;
    if (row == results.rows.size()) {
      if (p == 0)
        throw files::CsvError(fmt::format("{}: the reference run {} (the sweep's first point) has no result",
                                          results.path, r.run));
      continue;  // not finished: left out
    }
    for (std::size_t k = 0; k < a.swept_keys.size(); ++k) r.values.push_back(points.rows[p][k + 2]);
    const fs::path run_dir = dir / "runs" / r.run;
    const files::JsonValue summary =
        fs::exists(run_dir / "summary.json") ? files::read_json_file(run_dir / "summary.json") : files::JsonValue{};
    r.depth = metric(summary, results, row, "depth");
    r.stopping_time = metric(summary, results, row, "stopping_time");
    r.steps = metric(summary, results, row, "steps");
    r.simulated_time = metric(summary, results, row, "simulated_time");
    r.wall_seconds = metric(summary, results, row, "wall_seconds");
    r.closure_residual_over_E0 = summary.number_or("closure_residual_over_E0", kNan);
    r.max_overlap = summary.number_or("max_overlap", kNan);
    r.max_overlap_class = summary.string_or("max_overlap_class", "");
    r.particle_steps_per_second = summary.number_or("particle_steps_per_second", kNan);
    if (std::isnan(r.particle_steps_per_second) && r.wall_seconds > 0.0)
      r.particle_steps_per_second = r.steps * summary.number_or("particles", kNan) / r.wall_seconds;
    if (const files::JsonValue* shares = summary.find("final_shares"); shares && shares->is_object()) {
      r.has_shares = true;
      for (std::size_t k = 0; k < shares->keys.size(); ++k)
        if (shares->keys[k] != "sum" && shares->items[k].is_number())
          r.shares.emplace_back(shares->keys[k], shares->items[k].number);
    }
    for (const auto& [name, value] : r.shares)
      if (std::find(a.share_names.begin(), a.share_names.end(), name) == a.share_names.end())
        a.share_names.push_back(name);
    const bool track = fs::exists(run_dir / "track.csv");
    if (!track && p == 0) throw files::CsvError((run_dir / "track.csv").string() + ": the reference's track is missing");
    tracks.push_back(track ? read_track(run_dir / "track.csv") : Track{});
    has_track.push_back(track);
    a.runs.push_back(std::move(r));
  }

  // Against the reference.
  const AccuracyRun& ref = a.runs.front();
  const Track& ref_track = tracks.front();
  const double t_end = std::isfinite(ref.stopping_time) ? ref.stopping_time : ref_track.t.back();
  const auto share_of = [](const AccuracyRun& r, const std::string& name) {
    for (const auto& [n, v] : r.shares)
      if (n == name) return v;
    return kNan;
  };
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    AccuracyRun& r = a.runs[i];
    std::string changes;
    for (std::size_t k = 0; k < a.swept_keys.size(); ++k)
      if (r.values[k] != ref.values[k]) changes += (changes.empty() ? "" : "; ") + a.swept_keys[k] + "=" + r.values[k];
    r.changes = r.is_reference ? "reference" : changes.empty() ? "none" : changes;
    r.depth_error_percent = 100.0 * (r.depth - ref.depth) / ref.depth;
    if (has_track[i]) {
      r.rms_track = rms_difference(ref_track, tracks[i], t_end);
      r.rms_track_percent = 100.0 * r.rms_track / ref.depth;
    }
    for (const std::string& name : a.share_names)
      r.share_error_points.push_back(100.0 * (share_of(r, name) - share_of(ref, name)));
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
  sim::write_file_atomic(dir / "accuracy.csv", csv_text(a));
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
