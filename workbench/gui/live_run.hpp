#pragma once
// One experiment running live for the workbench: a bed recipe's preparation
// protocol (sim::prepare_bed) or an impact recipe's run (its bed from the
// cache or prepared, then sim::run_impact), on a worker thread so the UI
// never waits for the physics.
//
// The UI paces it: grant(n) lets the worker advance about n more steps, then
// it blocks in the protocol's own hook (the bed's per-step sampler, the
// impact's per-sample hook) until the next grant. Each time a grant is used
// up the worker publishes a copy of the world and the live measurements
// under a mutex; the UI draws only those copies. The hooks read the world
// and never change it, so a run watched here gives exactly what `crater
// run` gives for the same recipe.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <limits>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/impact.hpp"
#include "workbench/gui/message_log.hpp"
#include "workbench/gui/run_history.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::gui {

// Bed-preparation measurements at one instant (the bed panel's plots).
struct BedSample {
  double t = 0.0;
  double packing_bulk = 0.0;
  double coordination = 0.0;
  double kinetic_per_grain = 0.0;
  double max_overlap = 0.0;
  double wall_height = 0.0;  // mean height of the wall grains; NaN without a wall
  double wall_force = 0.0;   // their total vertical contact force [m_g g]
};

// Impact measurements at one instant (the energy panel's plots): the ball's
// depth below its release point and its sinking speed, and the Fig. 2
// channels as the impact's energy.csv samples them (sim::energy_sample; the
// ball's potential still to release is known only at the end, so 0 here),
// in m_g g d_g.
struct ImpactSample {
  double depth = 0.0, speed = 0.0;
  sim::EnergySample energy{};
  double hand_work = 0.0;  // work done so far by a hand holding a grain (the ledger's external_work)
};

// What the UI shows besides the world.
struct LiveStatus {
  // The stage on the run's one clock: "waiting for Play", "bed preparation",
  // "settling", "impact", "finished".
  std::string stage = "starting";
  std::string phase;               // the preparation's phase
  double sim_time = 0.0;           // the run's clock: it runs on from the bed's preparation into the impact
  // The run's clock at the ball's release (NaN before): impact time since
  // release, the energy plots' axis, is sim_time - release_time.
  double release_time = std::numeric_limits<double>::quiet_NaN();
  // What the scene shows before Play, or what Play must do first (bed_preview.hpp).
  std::string bed_note;
  // For the ledger's shares while the impact runs: the ball's mass [m_g],
  // g and v0, so E0 so far = ½ m_b v0² + m_b g s(t) (at the end: the run's E0).
  double ball_mass = 0.0, gravity = 1.0, v0 = 0.0;
  std::uint64_t steps = 0;
  double progress = 0.0;        // 0..1 of the planned duration (the relaxation may end sooner)
  bool finished = false;
  std::string error;            // what stopped the run, if it failed
  std::optional<sim::BedDiagnostics> bed;  // the last measured (profile etc.)
  std::vector<double> overlap_histogram;   // grain contacts per overlap bin
  double overlap_bin = 0.0;                // bin width [d_g]
  std::vector<BedSample> bed_samples;
  std::vector<ImpactSample> impact_samples;
  std::optional<sim::ImpactResult> impact;  // at the end of an impact
};

// A new run's start from a state of an earlier one (its history): the state's
// world and progress, what the earlier run had shown up to it, and its
// history up to it, so scrubbing back past the branch point still works.
struct Branch {
  sim::World world;
  sim::ImpactProgress progress;
  LiveStatus status;
  RunHistory history;
};

// Where the history's memory is stated: its states, their span and bytes.
struct HistorySummary {
  std::size_t states = 0, bytes = 0, budget = 0, stride = 1;
  double t_first = 0.0, t_last = 0.0;  // time since release
};

class LiveRun {
 public:
  // Starts the worker, which waits for the first grant (an impact's bed is
  // obtained at once: from the cache, or prepared, which takes a while).
  // `log` (may be null) hears every message the run prints. With `from`,
  // the impact continues from that state instead (an impact recipe only).
  // `history_bytes`: the budget of its history (a branch keeps its parent's).
  LiveRun(const recipe::Recipe& recipe, std::filesystem::path cache_dir, MessageLog* log = nullptr,
          std::unique_ptr<Branch> from = nullptr, std::size_t history_bytes = RunHistory::kDefaultBudget);
  ~LiveRun();  // stops the run and joins the worker
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

  // Lets the worker advance about `steps` more (replaces what is left of an
  // earlier grant, so grants never pile up behind a slow physics step).
  void grant(std::uint64_t steps);
  // True when the last grant is used up (or the run is over).
  bool idle() const;
  // Blocks until the worker has shown what it shows before Play (the cached
  // bed, or nothing when the bed must be prepared): scripts' "open".
  void wait_opened() const;
  // Blocks until idle() (scripts: "run N").
  void wait_idle() const;
  // Grants without limit and waits for the end (scripts: "finish").
  void run_to_end();

  // The last published world (null before the first publication).
  std::shared_ptr<const sim::World> world() const;
  LiveStatus status() const;
  std::size_t particle_count() const;
  // Steps per second of wall time spent stepping, over about the last second
  // of stepping: time spent waiting for a grant does not count, so a paused
  // run keeps the rate it last had (0 before it first steps).
  double steps_per_second() const;
  // The impact has started (its bed is being obtained or the ball is
  // stepping): the ball's keys are locked until a Reset.
  bool released() const;

  // The history of an impact (run_history.hpp): a summary, one state (its
  // world shared, not copied), and a branch from state k (null when k is
  // out of range).
  HistorySummary history() const;
  std::optional<HistoryState> history_state(std::size_t k) const;
  std::unique_ptr<Branch> branch_from(std::size_t k) const;

  // Holds a grain by a spring to an anchor (sim::World::set_pull) from the
  // next step of an impact on, or lets it go (nullopt). The worker applies
  // it between samples, where the world is its own; a refusal (a frozen
  // grain) goes to the log.
  void pull(const std::optional<sim::World::Pull>& pull);

 private:
  void worker_main();
  void run_bed();
  void run_impact_recipe();
  // Steps an impact to its end, paced, with its samples, history and pulls.
  void strike(sim::World& world, sim::ImpactRun& run);
  void apply_pull(sim::World& world);
  void say(const std::string& line);
  // Called from the protocol's hooks: counts steps, publishes and waits.
  // Returns false when the run is to stop.
  bool pace(const sim::World& world);
  void publish(const sim::World& world);
  void measure_bed_now(const sim::World& world);

  recipe::Recipe recipe_;
  std::filesystem::path cache_dir_;
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::uint64_t budget_ = 0;       // steps the worker may still take
  std::uint64_t last_steps_ = 0;   // world.steps() at the last pace()
  bool stop_ = false;
  bool running_ = false;           // the worker is inside the protocol
  LiveStatus status_;
  std::shared_ptr<const sim::World> world_;
  std::size_t particles_ = 0;
  double last_bed_measure_ = -1.0;  // simulated time of the last measure_bed
  bool released_ = false;
  bool opened_ = false;  // the pre-Play view is published (or there is none)
  void mark_opened();
  // Stepping time: accumulated between a grant's start and its end.
  std::chrono::steady_clock::time_point stepping_mark_{};
  double stepping_seconds_ = 0.0;
  struct RatePoint {
    double seconds;
    std::uint64_t steps;
  };
  std::deque<RatePoint> rate_points_;  // the last ~2 s of stepping
  void mark_stepping_start();
  MessageLog* log_ = nullptr;
  std::unique_ptr<Branch> branch_;
  RunHistory history_;
  std::optional<std::optional<sim::World::Pull>> pending_pull_;  // set by the UI, taken by the worker
  std::thread thread_;
};

}  // namespace crater::gui
