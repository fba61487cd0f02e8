#include "workbench/gui/live_sweep.hpp"

#include <exception>
#include <system_error>
#include <utility>

#include "sim/core/stop_request.hpp"
#include "workbench/files/csv_table.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/runs/run_recipe.hpp"
#include "workbench/runs/sweep_folder.hpp"
#include "workbench/runs/sweep_runner.hpp"

namespace crater::gui {

namespace fs = std::filesystem;

namespace {
// The folder is read at most this often: a few file tests per point.
constexpr double kPollSeconds = 0.2;
// Runs at a time: `crater run`'s default.
constexpr int kJobs = 1;

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

// Written since the sweep started (file times may be coarser than the clock: a second's margin).
bool written_since(const fs::path& p, fs::file_time_type since) {
  std::error_code ec;
  const auto t = fs::last_write_time(p, ec);
  return !ec && t >= since;
}
}  // namespace

const char* state_name(PointState s) {
  switch (s) {
    case PointState::Waiting: return "waiting";
    case PointState::Running: return "running";
    case PointState::Done: return "done";
    case PointState::Reused: return "reused";
    case PointState::Failed: return "failed";
    case PointState::Stopped: return "stopped";
  }
  return "?";
}

LiveSweep::LiveSweep(const recipe::Recipe& sweep, std::vector<std::string> sets, fs::path cache_dir)
    : recipe_(sweep),
      sets_(std::move(sets)),
      cache_dir_(std::move(cache_dir)),
      dir_(runs::default_sweep_folder(sweep)),
      figure_(sweep.sweep.chart, dir_, sweep.sweep.points.size()) {
  const std::size_t n = recipe_.sweep.points.size();
  view_.keys = recipe_.sweep.keys;
  view_.ensemble = recipe_.sweep.ensemble;
  reusable_.assign(n, 0);
  depth_.assign(n, std::numeric_limits<double>::quiet_NaN());
  at_rest_.assign(n, 0);
  read_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const recipe::SweepPoint& p = recipe_.sweep.points[i];
    labels_.push_back(p.label);
    SweepRow row;
    row.label = p.label;
    row.member = p.member;
    // A row of [[sweep.rows]] may leave a swept key alone: the recipe's own value holds there.
    for (const std::string& key : recipe_.sweep.keys) {
      std::string shown = "(recipe)";
      for (const auto& [k, value] : p.values)
        if (k == key) shown = recipe::format_value(value);
      row.values.push_back(shown);
    }
    view_.rows.push_back(std::move(row));
  }
  // What the sweep will take as it is (runs::run_reusable, as run_sweep asks
  // it): those points show "reused" before Play too.
  try {
    for (std::size_t i = 0; i < n; ++i)
      reusable_[i] = runs::run_reusable(files::run_folder::run_of(dir_, labels_[i]),
                                        runs::load_sweep_point(recipe_, sets_, i));
  } catch (const std::exception& e) {
    load_error_ = e.what();
  }
  view_.stage = load_error_.empty() ? "waiting for Play" : "failed";
  view_.error = load_error_;
  read_folder();
}

LiveSweep::~LiveSweep() {
  if (!thread_.joinable()) return;
  // As a Ctrl-C does: the sweep passes the stop to its runs once and waits
  // for them to keep their checkpoints.
  if (!ended_) sim::request_stop();
  thread_.join();
  sim::clear_stop_request();
}

void LiveSweep::start() {
  if (started_ || !load_error_.empty()) return;
  started_ = true;
  started_at_ = fs::file_time_type::clock::now() - std::chrono::seconds(1);
  view_.stage = "running";
  thread_ = std::thread([this] { worker_main(); });
}

void LiveSweep::worker_main() {
  try {
    runs::SweepOptions o;
    o.recipe_path = recipe_.path;
    o.sets = sets_;
    o.jobs = kJobs;
    o.threads = runs::default_sweep_threads(recipe_, kJobs);
    o.cache_dir = cache_dir_;
    const runs::SweepOutcome out = runs::run_sweep(recipe_, dir_, o);
    interrupted_ = out.interrupted;
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    error_ = e.what();
  }
  ended_ = true;
}

void LiveSweep::read_folder() {
  const bool running = started_ && !ended_;
  std::size_t done = 0;
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    const fs::path run = files::run_folder::run_of(dir_, labels_[i]);
    SweepRow& row = view_.rows[i];
    if (runs::run_finished(run)) {
      if (!read_[i]) {
        // Read once: a finished run's folder does not change.
        try {
          const files::CsvTable t = files::read_csv_table(files::run_folder::result_row(run));
          depth_[i] = t.number(0, "depth");
          at_rest_[i] = t.number(0, "at_rest") != 0.0;
        } catch (const std::exception&) {
        }
        read_[i] = 1;
      }
      row.depth = depth_[i];
      row.at_rest = at_rest_[i] != 0;
      const bool before = reusable_[i] && (!started_ || !written_since(run, started_at_));
      row.state = before ? PointState::Reused : PointState::Done;
      ++done;
      continue;
    }
    // Where run_recipe keeps a run that did not finish (an earlier one's before Play).
    const fs::path failed_run = run.string() + ".failed", stopped_run = run.string() + ".interrupted";
    const bool failed = present(failed_run) && (!started_ || written_since(failed_run, started_at_));
    const bool stopped = present(stopped_run);
    if (running && present(files::run_folder::run_log_while_running(dir_, labels_[i])))
      row.state = PointState::Running;
    else if (failed || (ended_ && !interrupted_))
      row.state = PointState::Failed;
    else if (stopped)
      row.state = PointState::Stopped;
    else
      row.state = PointState::Waiting;
  }
  view_.done = done;
  if (running) {
    bool any = false;
    for (const SweepRow& r : view_.rows) any = any || r.state == PointState::Running;
    // Before its first run the sweep prepares (or reads) the beds, in this process.
    view_.stage = any ? "running" : "preparing the bed or starting a run";
  }
  if (ended_) {
    std::lock_guard lock(mutex_);
    view_.error = error_;
    read_after_end_ = true;
    view_.stage = !error_.empty() ? "failed" : interrupted_ ? "stopped" : "finished";
  }
  figure_.update(done);
}

void LiveSweep::poll() {
  const auto now = std::chrono::steady_clock::now();
  const bool end_unread = ended_ && !read_after_end_;
  if (std::chrono::duration<double>(now - last_poll_).count() < kPollSeconds && !end_unread) {
    figure_.update(view_.done);  // a chart made meanwhile is shown at once
    return;
  }
  last_poll_ = now;
  read_folder();
}

void LiveSweep::wait_done(std::size_t n) {
  start();
  for (;;) {
    read_folder();
    bool next_started = view_.done == view_.rows.size();
    for (const SweepRow& r : view_.rows) next_started = next_started || r.state == PointState::Running;
    if ((view_.done >= n && next_started) || ended_ || !load_error_.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  read_folder();
  figure_.wait(view_.done);
}

void LiveSweep::run_to_end() {
  start();
  if (thread_.joinable()) thread_.join();
  read_folder();
  figure_.wait(view_.done);
}

}  // namespace crater::gui
