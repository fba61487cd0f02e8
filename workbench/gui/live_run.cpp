#include "workbench/gui/live_run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <utility>

#include "sim/core/contact_walk.hpp"
#include "workbench/gui/bed_preview.hpp"
#include "workbench/runs/impact_bed.hpp"
#include "workbench/runs/kind.hpp"
#include "workbench/runs/run_log.hpp"
#include "workbench/figures/preparation_timeline.hpp"

namespace crater::gui {

namespace {
// A bed's structure is measured at most this often in simulated time: it
// costs a neighbour search of its own.
constexpr double kBedMeasureEvery = 0.25;
constexpr int kOverlapBins = 20;
constexpr double kOverlapBin = 0.0005;  // [d_g]
constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max() / 2;
// The throughput readout's window of stepping time [s].
constexpr double kRateWindow = 1.0;
}  // namespace

LiveRun::LiveRun(const recipe::Recipe& recipe, std::filesystem::path cache_dir, MessageLog* log,
                 std::unique_ptr<Branch> from, std::size_t history_bytes)
    : recipe_(recipe), cache_dir_(std::move(cache_dir)), log_(log), branch_(std::move(from)), history_(history_bytes) {
  status_.overlap_bin = kOverlapBin;
  if (branch_) {
    status_ = branch_->status;
    history_ = std::move(branch_->history);
  }
  thread_ = std::thread([this] { worker_main(); });
}

LiveRun::~LiveRun() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void LiveRun::grant(std::uint64_t steps) {
  {
    std::lock_guard lock(mutex_);
    budget_ = steps;
  }
  cv_.notify_all();
}

bool LiveRun::idle() const {
  std::lock_guard lock(mutex_);
  return budget_ == 0 || status_.finished;
}

void LiveRun::wait_idle() const {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [this] { return budget_ == 0 || status_.finished; });
}

void LiveRun::wait_opened() const {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [this] { return opened_ || status_.finished; });
}

void LiveRun::mark_opened() {
  {
    std::lock_guard lock(mutex_);
    opened_ = true;
  }
  cv_.notify_all();
}

void LiveRun::run_to_end() {
  grant(kUnlimited);
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [this] { return status_.finished; });
}

std::shared_ptr<const sim::World> LiveRun::world() const {
  std::lock_guard lock(mutex_);
  return world_;
}

LiveStatus LiveRun::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

std::size_t LiveRun::particle_count() const {
  std::lock_guard lock(mutex_);
  return particles_;
}

double LiveRun::steps_per_second() const {
  std::lock_guard lock(mutex_);
  if (rate_points_.size() < 2) return 0.0;
  const RatePoint& last = rate_points_.back();
  // The newest point at least a window before the last (or the oldest kept).
  auto first = rate_points_.begin();
  for (auto it = rate_points_.begin(); it != rate_points_.end(); ++it)
    if (last.seconds - it->seconds >= kRateWindow) first = it;
  const double dt = last.seconds - first->seconds;
  return dt > 0.0 ? static_cast<double>(last.steps - first->steps) / dt : 0.0;
}

bool LiveRun::released() const {
  std::lock_guard lock(mutex_);
  return released_;
}

void LiveRun::mark_stepping_start() {
  std::lock_guard lock(mutex_);
  stepping_mark_ = std::chrono::steady_clock::now();
}

// On the worker thread, where the log listens: stderr and the Log tab alike.
void LiveRun::say(const std::string& line) { runs::say("%s\n", line.c_str()); }

void LiveRun::worker_main() {
  // Every line the run prints on this thread reaches the log as well.
  std::optional<runs::LogListener> listening;
  if (log_) listening.emplace([this](const std::string& line) { log_->add(line); });
  try {
    switch (runs::kind_of(recipe_.kind).live) {
      case runs::LivePlay::PrepareBed:
        run_bed();
        break;
      case runs::LivePlay::StrikeBed:
        run_impact_recipe();
        break;
      case runs::LivePlay::ModelCurves:  // drawn by the model panel, never run here
      case runs::LivePlay::NotLive:
        throw std::invalid_argument("the workbench plays bed and impact recipes; this one is a " +
                                    to_string(recipe_.kind) + " recipe (use crater run)");
    }
  } catch (const std::exception& e) {
    say(std::string("run: failed: ") + e.what());
    std::lock_guard lock(mutex_);
    status_.error = e.what();
  }
  mark_opened();
  {
    std::lock_guard lock(mutex_);
    status_.finished = true;
    if (status_.error.empty() && !stop_) {
      status_.stage = "finished";
      // The run has ended by its own test (at rest, relaxed), which may come
      // before the planned duration the bar measured against.
      status_.progress = 1.0;
    }
  }
  cv_.notify_all();
}

bool LiveRun::pace(const sim::World& world) {
  std::unique_lock lock(mutex_);
  if (stop_) return false;
  const std::uint64_t now = world.steps();
  const std::uint64_t taken = now >= last_steps_ ? now - last_steps_ : 0;
  last_steps_ = now;
  budget_ = taken >= budget_ ? 0 : budget_ - taken;
  status_.sim_time = world.time();
  status_.steps = now;
  const auto wall = std::chrono::steady_clock::now();
  stepping_seconds_ += std::chrono::duration<double>(wall - stepping_mark_).count();
  stepping_mark_ = wall;
  rate_points_.push_back({stepping_seconds_, now});
  while (rate_points_.size() > 2 && stepping_seconds_ - rate_points_[1].seconds > 2.0 * kRateWindow)
    rate_points_.pop_front();
  if (budget_ > 0) return true;
  // The grant is used up: show this state, then wait for the next one.
  lock.unlock();
  publish(world);
  lock.lock();
  cv_.notify_all();
  cv_.wait(lock, [this] { return stop_ || budget_ > 0; });
  stepping_mark_ = std::chrono::steady_clock::now();  // the wait is not stepping
  return !stop_;
}

void LiveRun::publish(const sim::World& world) {
  auto copy = std::make_shared<const sim::World>(world);
  if (runs::kind_of(recipe_.kind).live == runs::LivePlay::PrepareBed && world.time() - last_bed_measure_ >= kBedMeasureEvery)
    measure_bed_now(world);
  std::lock_guard lock(mutex_);
  world_ = std::move(copy);
  particles_ = world.particles().size();
}

void LiveRun::measure_bed_now(const sim::World& world) {
  last_bed_measure_ = world.time();
  sim::BedDiagnostics d = sim::measure_bed(world);
  const sim::Particles& p = world.particles();
  BedSample s;
  s.t = world.time();
  s.packing_bulk = d.packing_bulk;
  s.coordination = d.coordination;
  s.kinetic_per_grain = d.kinetic_per_grain;
  s.max_overlap = d.max_overlap;
  const figures::WallReading wall = figures::rough_wall_reading(p);
  s.wall_height = wall.height;
  s.wall_force = wall.force;
  // Overlaps of touching pairs, the deepest in the last bin.
  std::vector<double> histogram(kOverlapBins, 0.0);
  sim::for_each_contact(world, [&](const sim::ListedPair& c) {
    const int bin = std::min(kOverlapBins - 1, static_cast<int>(c.overlap / kOverlapBin));
    histogram[static_cast<std::size_t>(bin)] += 1.0;
  });
  std::lock_guard lock(mutex_);
  status_.bed = std::move(d);
  status_.bed_samples.push_back(s);
  status_.overlap_histogram = std::move(histogram);
}

void LiveRun::run_bed() {
  // The cached bed, shown until Play; Play then prepares it anew to be watched.
  if (std::optional<sim::World> cached = cached_bed_world(recipe_, cache_dir_)) {
    publish(*cached);
    std::unique_lock lock(mutex_);
    status_.sim_time = cached->time();
    status_.stage = "waiting for Play";
    status_.bed_note = "the cached bed; Play prepares it anew from the pour, to watch";
    opened_ = true;
    cv_.notify_all();
    cv_.wait(lock, [this] { return stop_ || budget_ > 0; });
    if (stop_) return;
  }
  mark_opened();
  {
    // The preparation's own measurements replace the cached bed's.
    std::lock_guard lock(mutex_);
    status_.stage = "bed preparation";
    status_.bed_note.clear();
    status_.bed.reset();
    status_.bed_samples.clear();
    status_.overlap_histogram.clear();
    last_bed_measure_ = -std::numeric_limits<double>::infinity();
  }
  const double planned = sim::planned_duration(recipe_.preparation);
  mark_stepping_start();
  sim::PreparedBed prepared = sim::prepare_bed(
      recipe_.bed, recipe_.preparation, recipe_.material, recipe_.effects,
      [this](const std::string&, const sim::World&) {
        std::lock_guard lock(mutex_);
        return !stop_;
      },
      [this, planned](const std::string& phase, bool, const sim::World& w) {
        {
          std::lock_guard lock(mutex_);
          status_.phase = phase;
          status_.progress = planned > 0.0 ? std::min(1.0, w.time() / planned) : 0.0;
        }
        pace(w);
      });
  last_bed_measure_ = -std::numeric_limits<double>::infinity();  // the finished bed is always measured
  publish(prepared.world);
}

void LiveRun::run_impact_recipe() {
  if (branch_) {
    // A branch: the state is shown at once and continues at Play.
    publish(branch_->world);
    {
      std::unique_lock lock(mutex_);
      status_.stage = "impact";
      status_.finished = false;
      status_.impact.reset();
      status_.bed_note.clear();
      released_ = true;
      opened_ = true;
      last_steps_ = branch_->world.steps();
      cv_.notify_all();
      cv_.wait(lock, [this] { return stop_ || budget_ > 0; });
      if (stop_) return;
    }
    say(fmt::format("impact: branched at t = {:.4f} after release (step {})", branch_->progress.result.track.back().t,
                    branch_->world.steps()));
    mark_stepping_start();
    sim::ImpactRun run(branch_->world, recipe_.impact, recipe_.run, branch_->progress);
    strike(branch_->world, run);
    return;
  }
  // Before Play: the bed from the cache with the ball where it will be
  // released, or a note of what Play must compute first.
  const BedCacheState cached = impact_cache_state(recipe_, cache_dir_);
  std::optional<runs::ImpactBed> bed = cached_impact_bed(recipe_, cache_dir_);
  std::optional<sim::World> world;
  if (bed) {
    world = runs::impact_world_on(*bed, recipe_);
    publish(with_ball_at_release(*world, recipe_.impact));
  }
  {
    std::unique_lock lock(mutex_);
    if (world) status_.sim_time = world->time();  // the run's clock where the bed left it
    status_.stage = "waiting for Play";
    status_.bed_note = bed ? "the cached bed, settled under the strike's law; the ball drawn where it will be released"
                           : bed_work_note(recipe_, cached);
    opened_ = true;
    cv_.notify_all();
    // Nothing is computed until asked: an edit right after opening restarts the run anyway.
    cv_.wait(lock, [this] { return stop_ || budget_ > 0; });
    if (stop_) return;
    status_.stage = cached.bed ? "settling" : "bed preparation";
    released_ = true;
  }
  if (!bed) {
    bed = runs::impact_bed(recipe_, cache_dir_);
    world = runs::impact_world_on(*bed, recipe_);
  }
  {
    std::lock_guard lock(mutex_);
    status_.stage = "impact";
    status_.bed_note.clear();
    status_.v0 = recipe_.impact.v0;
    status_.gravity = world->config().gravity;
    last_steps_ = world->steps();
  }
  say(fmt::format("impact: D_b = {:g}, rho_b/rho_g = {:g}, v0 = {:g}, released at x_fraction {:g}",
                  recipe_.impact.diameter, recipe_.impact.density_ratio, recipe_.impact.v0, recipe_.impact.x_fraction));
  mark_stepping_start();
  sim::ImpactRun run(*world, recipe_.impact, recipe_.run);
  strike(*world, run);
}

void LiveRun::strike(sim::World& world, sim::ImpactRun& run) {
  const double max_time = recipe_.run.max_time;
  // The live samples are the run's own (its track and energy.csv rows), so
  // the plots show what `crater run` writes; the first is the release.
  const auto take_samples = [this, max_time, &world](const sim::ImpactProgress& p) {
    const sim::ImpactResult& r = p.result;
    status_.ball_mass = r.ball_mass;
    status_.release_time = p.t_release;
    for (std::size_t i = status_.impact_samples.size(); i < r.track.size() && i < r.energy.size(); ++i) {
      ImpactSample s;
      s.depth = r.track[i].s;
      s.speed = r.track[i].s_dot;
      s.energy = r.energy[i];
      // A hand's work changes only while it holds a grain: the ledger is read then.
      s.hand_work = world.pull()                      ? world.energy().external_work
                    : status_.impact_samples.empty() ? 0.0
                                                      : status_.impact_samples.back().hand_work;
      status_.impact_samples.push_back(s);
    }
    status_.progress = max_time > 0.0 ? std::min(1.0, r.track.back().t / max_time) : 0.0;
  };
  {
    std::lock_guard lock(mutex_);
    take_samples(run.progress());
    const std::size_t sample = run.progress().result.track.size() - 1;
    if (history_.states().empty() || history_.states().back().sample != sample)
      history_.offer(sample, world, run.progress(), status_.impact_samples.size());
  }
  apply_pull(world);
  sim::ImpactResult result = run.run(
      [this](const sim::World&, double, double, double) {
        std::lock_guard lock(mutex_);
        return !stop_;
      },
      {},
      [&, this](const sim::ImpactRun& r) {
        {
          std::lock_guard lock(mutex_);
          take_samples(r.progress());
          history_.offer(r.progress().result.track.size() - 1, world, r.progress(), status_.impact_samples.size());
        }
        apply_pull(world);
        pace(world);
        apply_pull(world);  // a hand that moved while the run waited for its grant
      });
  publish(world);
  if (!result.interrupted)
    say(fmt::format("impact: d = {:.3f}, H = {:.3f}, stopped at t = {:.2f}, {} at t = {:.2f}", result.depth, result.H,
                    result.stopping_time, result.at_rest ? "at rest" : "max_time reached", result.duration));
  std::lock_guard lock(mutex_);
  status_.impact = std::move(result);
}

void LiveRun::apply_pull(sim::World& world) {
  std::optional<std::optional<sim::World::Pull>> pending;
  {
    std::lock_guard lock(mutex_);
    pending.swap(pending_pull_);
  }
  if (!pending) return;
  try {
    world.set_pull(*pending);
  } catch (const std::exception& e) {
    say(std::string("pull: refused: ") + e.what());
  }
}

void LiveRun::pull(const std::optional<sim::World::Pull>& pull) {
  std::lock_guard lock(mutex_);
  pending_pull_ = pull;
}

HistorySummary LiveRun::history() const {
  std::lock_guard lock(mutex_);
  HistorySummary h;
  h.states = history_.states().size();
  h.bytes = history_.bytes();
  h.budget = history_.budget();
  h.stride = history_.stride();
  if (h.states > 0) {
    h.t_first = history_.states().front().t;
    h.t_last = history_.states().back().t;
  }
  return h;
}

std::optional<HistoryState> LiveRun::history_state(std::size_t k) const {
  std::lock_guard lock(mutex_);
  if (k >= history_.states().size()) return std::nullopt;
  return history_.states()[k];
}

std::unique_ptr<Branch> LiveRun::branch_from(std::size_t k) const {
  std::lock_guard lock(mutex_);
  if (k >= history_.states().size()) return nullptr;
  const HistoryState& state = history_.states()[k];
  auto b = std::unique_ptr<Branch>(new Branch{sim::World(*state.world), state.progress, status_, history_});
  b->history.truncate_after(k);
  b->status.impact_samples.resize(std::min(b->status.impact_samples.size(), state.samples));
  b->status.sim_time = state.world->time();
  b->status.steps = state.world->steps();
  b->status.stage = "waiting for Play";
  b->status.error.clear();
  b->status.finished = false;
  b->status.impact.reset();
  return b;
}

}  // namespace crater::gui
