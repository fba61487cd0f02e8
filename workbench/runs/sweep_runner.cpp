#include "workbench/runs/sweep_runner.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <deque>
#include <functional>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "sim/core/parallel/threads.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/files/csv_table.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/recipe/sweep_record.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/impact_bed.hpp"
#include "workbench/runs/settled_bed.hpp"
#include "workbench/runs/result_row.hpp"
#include "workbench/runs/sweep_children.hpp"
#include "workbench/runs/sweep_clock.hpp"
#include "workbench/runs/sweep_folder.hpp"
#include "workbench/figures/accuracy.hpp"
#include "workbench/figures/depth_scaling.hpp"
#include "workbench/figures/ensemble.hpp"
#include "workbench/figures/penetration.hpp"
#include "workbench/figures/xi_material.hpp"
#include "workbench/figures/zero_velocity.hpp"
#include "workbench/files/output_folder.hpp"
#include "workbench/files/output_schema.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {

// A value as a CSV cell: strings bare, commas (never in a number) replaced.
std::string cell(const recipe::Value& v) {
  std::string s = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : recipe::format_value(v);
  for (char& c : s)
    if (c == ',' || c == '\n') c = ';';
  return s;
}

// The value a point's run uses for a swept key: the point's own, or the
// recipe's where a row leaves the key alone.
recipe::Value resolved_value(const recipe::Recipe& point, const std::string& path) {
  const recipe::KeySpec& key = *recipe::find_key(path);
  const auto section = recipe::find_section(key.section());
  if (section && !section->used_by(recipe::RecipeKind::Impact)) return key.get(recipe::bed_of(point));
  return key.get(point);
}

// With an ensemble, two more columns: the combination a run belongs to and
// its member (its x_fraction is result.csv's); the figures average over the
// runs of one ensemble_point (figures/ensemble.hpp).
std::string points_csv(const recipe::Sweep& sweep, const std::vector<recipe::Recipe>& points) {
  const bool ensemble = sweep.ensemble > 1;
  std::string csv = "index,run";
  for (const auto& k : sweep.keys) csv.append(",").append(k);
  if (ensemble) csv.append(",").append(figures::kEnsemblePointColumn).append(",").append(figures::kEnsembleMemberColumn);
  csv += "\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    csv += fmt::format("{},{}", i, sweep.points[i].label);
    // append, not "," + cell(): GCC 12 warns falsely (-Wrestrict) on the temporary
    for (const auto& k : sweep.keys) csv.append(",").append(cell(resolved_value(points[i], k)));
    if (ensemble) csv += fmt::format(",{},{}", sweep.points[i].ensemble_point, sweep.points[i].member);
    csv += "\n";
  }
  return csv;
}

// points.csv read back: the header and one line (and run label) per point;
// `text` is the two joined, without the schema line, so shards written by
// builds that differ only there still merge.
struct PointsTable {
  std::string text;
  std::string header;
  std::vector<std::string> lines, labels;
};

PointsTable read_points(const fs::path& dir) {
  PointsTable t;
  const auto lines = files::csv_lines(read_text(files::run_folder::points(dir)));
  for (const std::string& line : lines) t.text += line + "\n";
  if (lines.empty() || lines.front().rfind("index,run", 0) != 0)
    throw files::OutputError((files::run_folder::points(dir)).string() + ": missing or not a sweep's points.csv");
  t.header = lines.front();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto a = lines[i].find(','), b = lines[i].find(',', a + 1);
    t.lines.push_back(lines[i]);
    t.labels.push_back(lines[i].substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1));
  }
  return t;
}

// results.csv: points.csv's columns then result.csv's, for the points `want`
// selects that have a finished run in one of `dirs` (the first wins).
std::string gather(const PointsTable& points, const std::vector<fs::path>& dirs,
                   const std::function<bool(std::size_t)>& want, std::vector<std::string>& missing) {
  std::string csv = points.header + "," + result_header() + "\n";
  for (std::size_t i = 0; i < points.lines.size(); ++i) {
    if (!want(i)) continue;
    bool found = false;
    for (const fs::path& dir : dirs) {
      const fs::path run = files::run_folder::run_of(dir, points.labels[i]);
      if (!run_finished(run)) continue;
      csv += points.lines[i] + "," + result_line(run) + "\n";
      found = true;
      break;
    }
    if (!found) missing.push_back(points.labels[i]);
  }
  return csv;
}

// The sweep recipe's own values of the swept keys (the recipe named in
// sweep.toml, loaded with no point applied), as points.csv writes values:
// the accuracy chart marks the point that has them all as the default.
// Empty, with `note` saying why, if the recipe is gone or no longer loads.
std::optional<figures::SweptValues> recipe_values(const fs::path& dir, std::string& note) {
  std::string problem;
  const std::optional<recipe::SweepRecord> record =
      recipe::read_sweep_record(files::run_folder::sweep_record(dir), &problem);
  if (!record) {
    note = "the sweep's recipe is not named: " + problem;
    return std::nullopt;
  }
  const std::string& path = record->recipe;
  try {
    const recipe::Recipe base = recipe::load_recipe(path);
    figures::SweptValues values;
    for (const std::string& key : base.sweep.keys) values[key] = cell(resolved_value(base, key));
    return values;
  } catch (const std::exception& e) {
    note = fmt::format("the sweep's recipe {} does not load here ({})", path, e.what());
    return std::nullopt;
  }
}

std::string accuracy_chart(const fs::path& dir) {
  std::string note;
  const std::optional<figures::SweptValues> values = recipe_values(dir, note);
  return figures::accuracy_figure(dir, values ? &*values : nullptr, note);
}

void draw_chart(const std::string& chart, const fs::path& dir) {
  if (chart == "none") return;
  try {
    if (chart == "accuracy") {
      std::fprintf(stderr, "chart: %s\n", accuracy_chart(dir).c_str());
      return;
    }
    const files::CsvTable results = files::read_csv_table(files::run_folder::results(dir));
    const std::string summary = chart == "depth_scaling"   ? figures::depth_scaling_figure(results, dir)
                                : chart == "zero_velocity" ? figures::zero_velocity_figure(results, dir)
                                : chart == "xi_material"   ? figures::xi_material_figure(results, dir)
                                                           : figures::deceleration_figure(results, dir);
    std::fprintf(stderr, "chart: %s\n", summary.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chart: not drawn (%s); results.csv is complete\n", e.what());
  }
}

// ensemble.csv beside a whole sweep's results.csv: each point's mean, standard
// error and spread over its runs (one run each without an ensemble).
void write_ensemble_table(const fs::path& dir) {
  try {
    files::write_csv_file(files::run_folder::ensemble(dir), figures::ensemble_csv(files::read_csv_table(files::run_folder::results(dir))));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ensemble.csv: not written (%s); results.csv is complete\n", e.what());
  }
}

std::string chart_of(const fs::path& dir) {
  const std::optional<recipe::SweepRecord> record = recipe::read_sweep_record(files::run_folder::sweep_record(dir), nullptr);
  return record ? record->chart : "none";
}

// ---- The steps of a sweep (run_sweep) -------------------------------------------

// Every point is checked before anything runs: a bad value in the last row
// should not surface an hour in. Throws RecipeError listing every problem.
std::vector<recipe::Recipe> load_points(const recipe::Recipe& r, const SweepOptions& o) {
  std::vector<recipe::Recipe> points;
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < r.sweep.points.size(); ++i) {
    try {
      points.push_back(load_sweep_point(r, o.sets, i));
    } catch (const recipe::RecipeError& e) {
      problems.insert(problems.end(), e.messages().begin(), e.messages().end());
    }
  }
  if (!problems.empty()) throw recipe::RecipeError(std::move(problems));
  return points;
}

// The sweep's definition, written before any run: points.csv and sweep.toml.
void open_sweep_folder(const fs::path& dir, const recipe::Recipe& r, const std::vector<recipe::Recipe>& points) {
  files::ensure_writable_dir(dir);
  files::write_csv_file(files::run_folder::points(dir), points_csv(r.sweep, points));
  sim::write_file_atomic(files::run_folder::sweep_record(dir), recipe::sweep_record_toml(r));
}

// --shard i/N: this process runs the points with index % N == i - 1.
bool in_shard(std::size_t index, const SweepOptions& o) { return static_cast<int>(index % o.shards) == o.shard - 1; }

// A point whose earlier run was interrupted with a checkpoint of exactly
// this point's recipe continues from it (crater run --resume) instead of
// starting over.
std::vector<char> resumable_runs(const std::vector<recipe::Recipe>& points, const recipe::Recipe& r,
                                 const fs::path& dir, const std::deque<std::size_t>& queue) {
  std::vector<char> resumable(points.size(), 0);
  for (std::size_t i : queue) {
    const fs::path stopped = files::run_folder::run_of(dir, r.sweep.points[i].label).string() + ".interrupted";
    std::error_code ec;
    resumable[i] = fs::exists(files::run_folder::checkpoint(stopped), ec) &&
                   read_text(files::run_folder::resolved_recipe(stopped)) == recipe::resolved_toml(points[i]);
  }
  return resumable;
}

// The points of this shard still to run, in order; counts the shard's runs
// and those reused into `out`, and says so.
std::deque<std::size_t> plan_runs(const recipe::Recipe& r, const std::vector<recipe::Recipe>& points,
                                  const fs::path& dir, const SweepOptions& o, SweepOutcome& out) {
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!in_shard(i, o)) continue;
    ++out.in_shard;
    if (run_reusable(files::run_folder::run_of(dir, r.sweep.points[i].label), points[i]))
      ++out.reused;
    else
      queue.push_back(i);
  }
  std::fprintf(stderr, "sweep: %zu runs%s: %zu finished before, %zu to run, %d at a time -> %s\n", out.in_shard,
               o.shards > 1 ? fmt::format(" (shard {}/{} of {})", o.shard, o.shards, out.points).c_str() : "",
               out.reused, queue.size(), o.jobs, dir.c_str());
  return queue;
}

// The beds of the queued runs, each prepared once here so no two runs
// prepare the same one. Returns false if the user stopped a preparation.
bool prepare_beds(const std::vector<recipe::Recipe>& points, const std::deque<std::size_t>& queue,
                  const fs::path& cache_dir) {
  std::set<std::string> beds;
  for (std::size_t i : queue) {
    // Each bed once, and each settled bed once per law (settled_bed.hpp).
    const recipe::Recipe& r = points[i];
    const std::string key = struck_bed_key(r);
    const std::string settled = r.settle_enabled ? settled_bed_path(cache_dir, r, key).string() : std::string();
    if (!beds.insert(key + "|" + settled).second) continue;
    if (impact_bed(r, cache_dir).interrupted) return false;
  }
  return true;
}

// results.csv (or this shard's share) from every finished run of the shard,
// the closing report, and the chart once the whole sweep is there.
void gather_results(const recipe::Recipe& r, const fs::path& dir, const SweepOptions& o,
                    SweepClock::time_point start, SweepOutcome& out) {
  std::vector<std::string> missing;
  const std::string csv = gather(read_points(dir), {dir}, [&](std::size_t i) { return in_shard(i, o); }, missing);
  const fs::path results_file = o.shards > 1 ? files::run_folder::shard_results(dir, o.shard, o.shards)
                                             : files::run_folder::results(dir);
  files::write_csv_file(results_file, csv);
  out.complete = missing.empty();
  out.wall_seconds = elapsed_since(start);
  std::fprintf(stderr, "sweep: %zu of %zu runs finished (%zu reused, %zu ran now, %zu failed) in %s wall -> %s\n",
               out.in_shard - missing.size(), out.in_shard, out.reused, out.ran, out.failed,
               clock_text(out.wall_seconds).c_str(), results_file.c_str());
  if (!out.complete)
    std::fprintf(stderr, "sweep: %zu run(s) missing; run the same command again to resume\n", missing.size());
  else if (o.shards == 1)
    write_ensemble_table(dir), draw_chart(r.sweep.chart, dir);
  else
    std::fprintf(stderr, "sweep: shard done; gather all shards with `crater merge`\n");
}

}  // namespace

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    std::size_t used_i = 0, used_n = 0;
    if (slash == std::string::npos) throw std::invalid_argument("");
    const int i = std::stoi(text.substr(0, slash), &used_i);
    const int n = std::stoi(text.substr(slash + 1), &used_n);
    if (used_i != slash || used_n != text.size() - slash - 1 || n < 1 || i < 1 || i > n)
      throw std::invalid_argument("");
    return {i, n};
  } catch (const std::exception&) {
    throw std::invalid_argument(fmt::format("--shard {}: expected i/N with 1 <= i <= N, e.g. --shard 2/8", text));
  }
}

// A run is reused only if it finished, ran exactly this point's recipe, and
// wrote the columns this version writes (an older crater's run is run again).
bool run_reusable(const fs::path& run, const recipe::Recipe& point) {
  const auto result = files::csv_lines(read_text(files::run_folder::result_row(run)));
  return run_finished(run) && read_text(files::run_folder::resolved_recipe(run)) == recipe::resolved_toml(point) &&
         !result.empty() && result.front() == result_header();
}

int default_sweep_threads(const recipe::Recipe& r, int jobs) {
  return r.threads > 0 ? r.threads : sim::threads_per_job(jobs);
}

std::string gathered_results(const fs::path& dir) {
  std::vector<std::string> missing;
  return gather(read_points(dir), {dir}, [](std::size_t) { return true; }, missing);
}

recipe::Recipe load_sweep_point(const recipe::Recipe& sweep, const std::vector<std::string>& sets,
                                std::size_t index) {
  if (index >= sweep.sweep.points.size())
    throw recipe::RecipeError({fmt::format("{}: --point {}: the sweep has points 0 to {}", sweep.path, index,
                                           sweep.sweep.points.size() - 1)});
  std::vector<std::string> all = sets;
  const recipe::SweepPoint& p = sweep.sweep.points[index];
  all.insert(all.end(), p.overrides.begin(), p.overrides.end());
  try {
    return recipe::load_recipe(sweep.path, all, &sweep);  // a point of an unswept bed shares the sweep's
  } catch (const recipe::RecipeError& e) {
    std::vector<std::string> messages;
    for (const auto& m : e.messages()) messages.push_back(fmt::format("run {} ({}): {}", index, p.label, m));
    throw recipe::RecipeError(std::move(messages));
  }
}

SweepOutcome run_sweep(const recipe::Recipe& r, const fs::path& dir, const SweepOptions& o) {
  const auto start = SweepClock::now();
  SweepOutcome out;
  out.points = r.sweep.points.size();
  const std::vector<recipe::Recipe> points = load_points(r, o);
  open_sweep_folder(dir, r, points);
  std::deque<std::size_t> queue = plan_runs(r, points, dir, o, out);
  out.interrupted = !prepare_beds(points, queue, o.cache_dir);
  if (out.interrupted) return out;
  const std::vector<char> resumable = resumable_runs(points, r, dir, queue);
  run_children(std::move(queue), resumable, r.sweep.points, dir, o, start, out);
  gather_results(r, dir, o, start, out);
  return out;
}

MergeOutcome merge_sweeps(const std::vector<fs::path>& dirs, const fs::path& out_dir, bool partial) {
  if (dirs.empty()) throw files::OutputError("merge: name at least one sweep folder");
  const PointsTable points = read_points(dirs.front());
  for (std::size_t d = 1; d < dirs.size(); ++d)
    if (read_points(dirs[d]).text != points.text)
      throw files::OutputError(fmt::format("merge: {} and {} hold different sweeps (their points.csv differ)",
                                    dirs.front().string(), dirs[d].string()));
  MergeOutcome m;
  m.points = points.lines.size();
  std::vector<std::string> missing;
  gather(points, dirs, [](std::size_t) { return true; }, missing);
  m.missing = missing;
  m.found = m.points - missing.size();
  if (!missing.empty() && !partial) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 10; ++i) list += "\n  " + missing[i];
    if (missing.size() > 10) list += fmt::format("\n  ... and {} more", missing.size() - 10);
    throw files::OutputError(fmt::format("merge: {} of {} runs have no finished result in the folders given (--partial "
                                  "merges what there is):{}",
                                  missing.size(), m.points, list));
  }

  // The merged folder is a whole sweep folder: copy in the runs it lacks.
  files::ensure_writable_dir(files::run_folder::runs_dir(out_dir));
  for (const std::string& label : points.labels) {
    const fs::path target = files::run_folder::run_of(out_dir, label);
    if (run_finished(target)) continue;
    for (const fs::path& dir : dirs) {
      const fs::path run = files::run_folder::run_of(dir, label);
      if (!run_finished(run)) continue;
      // Copied whole under a temporary name, then published in one rename.
      const fs::path part = sim::temporary_for(target);
      fs::remove_all(part);
      fs::copy(run, part, fs::copy_options::recursive);
      sim::publish(part, target);
      break;
    }
  }
  files::write_csv_file(files::run_folder::points(out_dir), points.text);
  if (!fs::exists(files::run_folder::sweep_record(out_dir))) sim::write_file_atomic(files::run_folder::sweep_record(out_dir), read_text(files::run_folder::sweep_record(dirs.front())));
  std::vector<std::string> unused;
  files::write_csv_file(files::run_folder::results(out_dir), gather(points, {out_dir}, [](std::size_t) { return true; }, unused));
  std::fprintf(stderr, "merge: %zu of %zu runs -> %s\n", m.found, m.points, (files::run_folder::results(out_dir)).c_str());
  if (missing.empty()) write_ensemble_table(out_dir), draw_chart(chart_of(out_dir), out_dir);
  return m;
}

}  // namespace crater::runs
