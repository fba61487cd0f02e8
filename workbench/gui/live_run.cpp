#include "workbench/gui/live_run.hpp"

#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <utility>

#include "sim/core/contact_walk.hpp"
#include "workbench/gui/bed_preview.hpp"
#include "workbench/runs/impact_bed.hpp"
#include "workbench/runs/kind.hpp"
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

LiveRun::LiveRun(const recipe::Recipe& recipe, std::filesystem::path cache_dir)
    : recipe_(recipe), cache_dir_(std::move(cache_dir)) {
  status_.overlap_bin = kOverlapBin;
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

void LiveRun::worker_main() {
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
    std::lock_guard lock(mutex_);
    status_.error = e.what();
  }
  mark_opened();
  {
    std::lock_guard lock(mutex_);
    status_.finished = true;
    if (status_.error.empty()) status_.stage = "finished";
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
  const double max_time = recipe_.run.max_time;
  // The ball's depth and speed at every sample, as run_impact measures them
  // (s from the release level, speed -v_y); its observer only comes every few
  // samples, which drew the plots as staircases. The first sample is the
  // release itself (s = 0), which fixes the release level.
  std::uint32_t ball_id = 0;
  double release_y = 0.0;
  bool have_ball = false;
  double elastic0 = 0.0;  // stored elastic energy at release
  bool have_elastic0 = false;
  mark_stepping_start();
  sim::ImpactResult result = sim::run_impact(
      *world, recipe_.impact, recipe_.run,
      [this](const sim::World&, double, double, double) {
        std::lock_guard lock(mutex_);
        return !stop_;
      },
      [&, this, max_time](const sim::World& w, double t) {
        const sim::Particles& p = w.particles();
        if (!have_ball)
          for (std::size_t i = 0; i < p.size(); ++i)
            if (p.kind[i] == sim::Kind::Projectile) {
              ball_id = p.id[i];
              release_y = p.y[i];
              have_ball = true;
              std::lock_guard lock(mutex_);
              status_.ball_mass = p.mass[i];
              status_.release_time = w.time() - t;
              break;
            }
        const sim::EnergyReport e = w.energy();
        if (!have_elastic0) elastic0 = e.elastic_total(), have_elastic0 = true;  // the first sample is the release
        ImpactSample s;
        s.energy = sim::energy_sample(t, e, elastic0, w.config().effects.energy_ledger);
        if (have_ball) {
          const std::uint32_t b = w.index_of(ball_id);
          s.depth = release_y - p.y[b];
          s.speed = -p.vy[b];
        }
        {
          std::lock_guard lock(mutex_);
          status_.impact_samples.push_back(s);
          status_.progress = max_time > 0.0 ? std::min(1.0, t / max_time) : 0.0;
        }
        pace(w);
      });
  publish(*world);
  std::lock_guard lock(mutex_);
  status_.impact = std::move(result);
}

}  // namespace crater::gui
