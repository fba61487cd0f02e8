#include "workbench/gui/run_history.hpp"

#include <malloc.h>

#include <algorithm>

namespace crater::gui {

namespace {
// Where the allocator cannot be asked (a sanitizer's): a generous figure per
// particle for its arrays, its neighbour pairs and their springs.
constexpr std::size_t kEstimatedBytesPerParticle = 1024;
}  // namespace

std::shared_ptr<const sim::World> copy_world(const sim::World& world, std::size_t& bytes) {
  const std::size_t before = mallinfo2().uordblks;
  auto copy = std::make_shared<const sim::World>(world);
  const std::size_t after = mallinfo2().uordblks;
  // Another thread may free meanwhile; never trust a figure below the estimate's tenth.
  const std::size_t estimate = kEstimatedBytesPerParticle * world.particles().size();
  bytes = after > before && after - before > estimate / 10 ? after - before : estimate;
  return copy;
}

void RunHistory::offer(std::size_t sample, const sim::World& world, const sim::ImpactProgress& progress,
                       std::size_t samples) {
  if (sample % stride_ != 0) return;
  HistoryState s;
  s.world = copy_world(world, s.bytes);
  s.progress = progress;
  s.sample = sample;
  s.samples = samples;
  s.t = progress.result.track.empty() ? 0.0 : progress.result.track.back().t;
  s.bytes += sizeof(double) * (progress.ball_y.size() + progress.ball_speed.size()) +
             sizeof(sim::TrackSample) * progress.result.track.size() +
             sizeof(sim::EnergySample) * progress.result.energy.size();
  bytes_ += s.bytes;
  states_.push_back(std::move(s));
  thin();
}

void RunHistory::thin() {
  while (bytes_ > budget_ && states_.size() > 2) {
    stride_ *= 2;
    std::vector<HistoryState> kept;
    bytes_ = 0;
    for (HistoryState& s : states_)
      if (s.sample % stride_ == 0) {
        bytes_ += s.bytes;
        kept.push_back(std::move(s));
      }
    states_ = std::move(kept);
  }
}

void RunHistory::truncate_after(std::size_t k) {
  while (states_.size() > k + 1) {
    bytes_ -= states_.back().bytes;
    states_.pop_back();
  }
}

}  // namespace crater::gui
