#include "workbench/cli/sweep_runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "workbench/cli/atomic_file.hpp"
#include "workbench/cli/bed_runner.hpp"
#include "workbench/cli/progress.hpp"
#include "workbench/cli/result_row.hpp"
#include "workbench/cli/sweep_charts.hpp"
#include "workbench/cli/sweep_folder.hpp"

extern char** environ;

namespace crater::cli {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double elapsed_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string clock_text(double seconds) {
  const auto s = static_cast<long>(seconds);
  return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
}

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

std::string points_csv(const recipe::Sweep& sweep, const std::vector<recipe::Recipe>& points) {
  std::string csv = "index,run";
  for (const auto& k : sweep.keys) csv.append(",").append(k);
  csv += "\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    csv += fmt::format("{},{}", i, sweep.points[i].label);
    // append, not "," + cell(): GCC 12 warns falsely (-Wrestrict) on the temporary
    for (const auto& k : sweep.keys) csv.append(",").append(cell(resolved_value(points[i], k)));
    csv += "\n";
  }
  return csv;
}

// points.csv read back: the header and one line (and run label) per point.
struct PointsTable {
  std::string text;
  std::string header;
  std::vector<std::string> lines, labels;
};

PointsTable read_points(const fs::path& dir) {
  PointsTable t;
  t.text = read_text(dir / "points.csv");
  const auto lines = lines_of(t.text);
  if (lines.empty() || lines.front().rfind("index,run", 0) != 0)
    throw OutputError((dir / "points.csv").string() + ": missing or not a sweep's points.csv");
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
      const fs::path run = dir / "runs" / points.labels[i];
      if (!run_finished(run)) continue;
      csv += points.lines[i] + "," + result_line(run) + "\n";
      found = true;
      break;
    }
    if (!found) missing.push_back(points.labels[i]);
  }
  return csv;
}

void draw_chart(const std::string& chart, const fs::path& dir) {
  if (chart == "none") return;
  try {
    const CsvTable results = read_csv_table(dir / "results.csv");
    const std::string summary = chart == "depth_scaling"   ? depth_scaling_figure(results, dir)
                                : chart == "zero_velocity" ? zero_velocity_figure(results, dir)
                                                           : deceleration_figure(results, dir);
    std::fprintf(stderr, "chart: %s\n", summary.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chart: not drawn (%s); results.csv is complete\n", e.what());
  }
}

std::string sweep_toml(const recipe::Recipe& r) {
  return fmt::format("# A crater sweep folder; `crater merge` reads this.\nrecipe = {}\nname = {}\nchart = {}\npoints = {}\n",
                     recipe::quote_toml(r.path), recipe::quote_toml(r.name), recipe::quote_toml(r.sweep.chart),
                     r.sweep.points.size());
}

std::string chart_of(const fs::path& dir) {
  try {
    const toml::table t = toml::parse_file((dir / "sweep.toml").string());
    return t["chart"].value_or(std::string("none"));
  } catch (const toml::parse_error&) {
    return "none";
  }
}

// ---- Child processes ----------------------------------------------------------

// Starts `crater run RECIPE --point K --out RUN` with its output in RUN/log.txt,
// in a process group of its own: a Ctrl-C reaches the sweep, which passes it
// on once, so each run stops cleanly instead of being killed by a second one.
pid_t spawn_point(const std::string& exe, const SweepOptions& o, std::size_t index, const fs::path& run) {
  fs::create_directories(run);
  std::vector<std::string> args = {exe, "run", o.recipe_path, "--point", std::to_string(index), "--out", run.string()};
  for (const auto& s : o.sets) args.insert(args.end(), {"--set", s});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const std::string log = (run / "log.txt").string();
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, exe.c_str(), &files, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (err != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", exe, std::strerror(err)));
  return pid;
}

std::string tail_of(const fs::path& file, std::size_t n) {
  const auto lines = lines_of(read_text(file));
  std::string out;
  for (std::size_t i = lines.size() > n ? lines.size() - n : 0; i < lines.size(); ++i) out += "    " + lines[i] + "\n";
  return out;
}

// "d = 12.3, H = 40.1, at rest, 83 s" from a finished run's result row.
std::string result_brief(const fs::path& run) {
  std::vector<std::string> names, values;
  std::istringstream h(result_header()), v(result_line(run));
  for (std::string s; std::getline(h, s, ',');) names.push_back(s);
  for (std::string s; std::getline(v, s, ',');) values.push_back(s);
  std::map<std::string, std::string> m;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) m[names[i]] = values[i];
  return fmt::format("d = {:.2f}, H = {:.1f}, {}, {:.0f} s wall", std::stod(m["depth"]), std::stod(m["H"]),
                     m["at_rest"] == "1" ? "at rest" : "NOT at rest (max_time)", std::stod(m["wall_seconds"]));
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
  const auto start = Clock::now();
  SweepOutcome out;
  out.points = r.sweep.points.size();

  // Every point is checked before anything runs: a bad value in the last
  // row should not surface an hour in.
  std::vector<recipe::Recipe> points;
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < out.points; ++i) {
    try {
      points.push_back(load_sweep_point(r, o.sets, i));
    } catch (const recipe::RecipeError& e) {
      problems.insert(problems.end(), e.messages().begin(), e.messages().end());
    }
  }
  if (!problems.empty()) throw recipe::RecipeError(std::move(problems));

  ensure_writable_dir(dir);
  write_text_atomic(dir / "points.csv", points_csv(r.sweep, points));
  write_text_atomic(dir / "sweep.toml", sweep_toml(r));

  const auto in_shard = [&](std::size_t i) { return static_cast<int>(i % o.shards) == o.shard - 1; };
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < out.points; ++i) {
    if (!in_shard(i)) continue;
    ++out.in_shard;
    const fs::path run = dir / "runs" / r.sweep.points[i].label;
    // Reused only if it finished, ran exactly this point's recipe, and wrote
    // the columns this version writes (an older crater's run is run again).
    const auto result = lines_of(read_text(run / "result.csv"));
    if (run_finished(run) && read_text(run / "recipe.resolved.toml") == recipe::resolved_toml(points[i]) &&
        !result.empty() && result.front() == result_header())
      ++out.reused;
    else
      queue.push_back(i);
  }
  std::fprintf(stderr, "sweep: %zu runs%s: %zu finished before, %zu to run, %d at a time -> %s\n", out.in_shard,
               o.shards > 1 ? fmt::format(" (shard {}/{} of {})", o.shard, o.shards, out.points).c_str() : "",
               out.reused, queue.size(), o.jobs, dir.c_str());

  // The beds, each prepared once here so no two runs prepare the same one.
  std::set<std::string> beds;
  for (std::size_t i : queue) {
    const recipe::Recipe& bed = recipe::bed_of(points[i]);
    if (!beds.insert(bed_cache_key(bed)).second) continue;
    bool from_cache = false;
    obtain_bed(bed, o.cache_dir, &from_cache, &out.interrupted);
    if (out.interrupted) return out;
  }

  ::setenv("CRATER_CACHE", o.cache_dir.c_str(), 1);
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  std::map<pid_t, std::size_t> running;
  const std::size_t to_run = queue.size();
  std::size_t ended = 0;
  while (!queue.empty() || !running.empty()) {
    if (interrupt_requested() && !out.interrupted) {
      out.interrupted = true;
      std::fprintf(stderr, "sweep: stopping; waiting for %zu running run(s) to stop cleanly\n", running.size());
      for (const auto& [pid, i] : running) ::kill(pid, SIGINT);
      queue.clear();
    }
    while (!out.interrupted && static_cast<int>(running.size()) < o.jobs && !queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      running[spawn_point(exe, o, i, dir / "runs" / r.sweep.points[i].label)] = i;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    if (pid < 0) throw std::runtime_error(fmt::format("waiting for the runs: {}", std::strerror(errno)));
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    ++ended;
    const std::string& label = r.sweep.points[i].label;
    const fs::path run = dir / "runs" / label;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && run_finished(run);
    if (ok) {
      ++out.ran;
      const double wall = elapsed_since(start);
      const double eta = wall / static_cast<double>(ended) * static_cast<double>(to_run - ended);
      std::fprintf(stderr, "sweep: [%zu/%zu] %s: %s   elapsed %s, ETA %s\n", out.reused + out.ran, out.in_shard,
                   label.c_str(), result_brief(run).c_str(), clock_text(wall).c_str(), clock_text(eta).c_str());
    } else if (out.interrupted) {
      std::fprintf(stderr, "sweep: %s stopped; it will rerun on resume\n", label.c_str());
    } else {
      ++out.failed;
      std::fprintf(stderr, "sweep: %s FAILED (%s); last lines of %s:\n%s", label.c_str(),
                   WIFEXITED(status) ? fmt::format("exit {}", WEXITSTATUS(status)).c_str()
                                     : fmt::format("signal {}", WTERMSIG(status)).c_str(),
                   (run / "log.txt").c_str(), tail_of(run / "log.txt", 5).c_str());
    }
  }

  std::vector<std::string> missing;
  const std::string csv = gather(read_points(dir), {dir}, in_shard, missing);
  const std::string results_name =
      o.shards > 1 ? fmt::format("results-shard-{}-of-{}.csv", o.shard, o.shards) : std::string("results.csv");
  write_text_atomic(dir / results_name, csv);
  out.complete = missing.empty();
  out.wall_seconds = elapsed_since(start);
  std::fprintf(stderr, "sweep: %zu of %zu runs finished (%zu reused, %zu ran now, %zu failed) in %s wall -> %s\n",
               out.in_shard - missing.size(), out.in_shard, out.reused, out.ran, out.failed,
               clock_text(out.wall_seconds).c_str(), (dir / results_name).c_str());
  if (!out.complete)
    std::fprintf(stderr, "sweep: %zu run(s) missing; run the same command again to resume\n", missing.size());
  else if (o.shards == 1)
    draw_chart(r.sweep.chart, dir);
  else
    std::fprintf(stderr, "sweep: shard done; gather all shards with `crater merge`\n");
  return out;
}

MergeOutcome merge_sweeps(const std::vector<fs::path>& dirs, const fs::path& out_dir, bool partial) {
  if (dirs.empty()) throw OutputError("merge: name at least one sweep folder");
  const PointsTable points = read_points(dirs.front());
  for (std::size_t d = 1; d < dirs.size(); ++d)
    if (read_points(dirs[d]).text != points.text)
      throw OutputError(fmt::format("merge: {} and {} hold different sweeps (their points.csv differ)",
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
    throw OutputError(fmt::format("merge: {} of {} runs have no finished result in the folders given (--partial "
                                  "merges what there is):{}",
                                  missing.size(), m.points, list));
  }

  // The merged folder is a whole sweep folder: copy in the runs it lacks.
  ensure_writable_dir(out_dir / "runs");
  for (const std::string& label : points.labels) {
    const fs::path target = out_dir / "runs" / label;
    if (run_finished(target)) continue;
    for (const fs::path& dir : dirs) {
      const fs::path run = dir / "runs" / label;
      if (!run_finished(run)) continue;
      const fs::path part = out_dir / "runs" / (label + ".part");
      fs::remove_all(part);
      fs::copy(run, part, fs::copy_options::recursive);
      fs::remove_all(target);
      fs::rename(part, target);
      break;
    }
  }
  write_text_atomic(out_dir / "points.csv", points.text);
  if (!fs::exists(out_dir / "sweep.toml")) write_text_atomic(out_dir / "sweep.toml", read_text(dirs.front() / "sweep.toml"));
  std::vector<std::string> unused;
  write_text_atomic(out_dir / "results.csv", gather(points, {out_dir}, [](std::size_t) { return true; }, unused));
  std::fprintf(stderr, "merge: %zu of %zu runs -> %s\n", m.found, m.points, (out_dir / "results.csv").c_str());
  if (missing.empty()) draw_chart(chart_of(out_dir), out_dir);
  return m;
}

}  // namespace crater::cli
