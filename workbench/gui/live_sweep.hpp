#pragma once
// A sweep recipe (an impact recipe with a [sweep]) played in the workbench:
// Play runs runs::run_sweep on a worker thread, the code `crater run` runs,
// into the folder `crater run` would use (runs::default_sweep_folder), so
// its child processes, its reuse of finished runs and its results.csv are
// those of the command line. The table of points is read back from that
// folder (points.csv, runs/<label>/...), not from the children: what the
// workbench shows is what is on disk.
//
// Stopping (Reset, a new recipe, closing) asks the sweep to stop as Ctrl-C
// does (sim::request_stop): it passes the stop to its runs once, each keeps
// its checkpoint in runs/<label>.interrupted, and the next Play resumes them.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "workbench/gui/sweep_figure.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::gui {

enum class PointState { Waiting, Running, Done, Reused, Failed, Stopped };
const char* state_name(PointState s);

struct SweepRow {
  std::string label;                // its run folder's name
  std::vector<std::string> values;  // the swept keys' values, in the sweep's key order
  int member = 0;                   // with sweep.ensemble > 1: which landing spot of its point
  PointState state = PointState::Waiting;
  double depth = std::numeric_limits<double>::quiet_NaN();  // when done [d_g]
  bool at_rest = false;
};

struct SweepView {
  std::vector<std::string> keys;  // the swept keys
  int ensemble = 1;               // runs per combination of the swept values (sweep.ensemble)
  std::vector<SweepRow> rows;
  std::size_t done = 0;           // rows done or reused
  // "waiting for Play", "running", "preparing the bed or starting a run",
  // "finished", "stopped", "failed"
  std::string stage;
  std::string error;              // what stopped the sweep, if it failed
};

class LiveSweep {
 public:
  // `sets`: the workbench's edits, passed to every run as `crater run --set`.
  LiveSweep(const recipe::Recipe& sweep, std::vector<std::string> sets, std::filesystem::path cache_dir);
  ~LiveSweep();  // stops the sweep cleanly and joins the worker
  LiveSweep(const LiveSweep&) = delete;
  LiveSweep& operator=(const LiveSweep&) = delete;

  void start();  // Play: the sweep runs (once; a Reset makes a new one)
  bool started() const { return started_; }
  bool ended() const { return ended_; }

  // Once per UI frame: reads the folder at most every kPollSeconds, and
  // hands the finished points to the figure.
  void poll();
  const SweepView& view() const { return view_; }
  const SweepFigure& figure() const { return figure_; }
  const std::filesystem::path& folder() const { return dir_; }
  std::size_t points() const { return labels_.size(); }

  // Scripts: start the sweep (Play) and wait until `n` points are done and,
  // while points remain, the next run has started (or the sweep ended), and
  // for the figure of them; or for its end.
  void wait_done(std::size_t n);
  void run_to_end();

 private:
  void worker_main();
  void read_folder();

  recipe::Recipe recipe_;
  std::vector<std::string> sets_;
  std::filesystem::path cache_dir_, dir_;
  std::vector<std::string> labels_;
  std::vector<char> reusable_;  // finished before Play with this point's recipe
  std::vector<double> depth_;   // read once per finished run
  std::vector<char> at_rest_, read_;
  std::atomic<bool> started_{false}, ended_{false}, interrupted_{false};
  std::string load_error_;  // a point's recipe that does not load: the sweep cannot start
  std::mutex mutex_;        // error_
  std::string error_;       // what the worker's sweep threw
  bool read_after_end_ = false;
  std::filesystem::file_time_type started_at_{};
  std::chrono::steady_clock::time_point last_poll_{};
  SweepView view_;
  SweepFigure figure_;
  std::thread thread_;
};

}  // namespace crater::gui
