#pragma once
// The states an impact has passed through, kept so the workbench can scrub
// back and forth through them and branch a new run from any of them.
//
// A state is a whole copy of the world (particles, contact springs, the
// ledger, the neighbour lists) with the impact's progress (its track, the
// rest test's history), taken after a sample: ImpactRun continues from it
// bit for bit as from a checkpoint, without the file.
//
// Memory is bounded: the states are kept at every stride-th sample, the
// stride starting at one; when their bytes pass the budget, every other
// state goes and the stride doubles. So the history always spans the whole
// impact, at a resolution the budget allows (512 MB: on the paper's
// 20,000-grain bed a state is ~10 MB, so at least 25 states).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/protocols/impact.hpp"

namespace crater::gui {

struct HistoryState {
  std::shared_ptr<const sim::World> world;
  sim::ImpactProgress progress;
  std::size_t sample = 0;   // the impact's sample index (0: the release)
  std::size_t samples = 0;  // live samples recorded up to here (the plots' length)
  double t = 0.0;           // time since release
  std::size_t bytes = 0;    // what the copy holds
};

class RunHistory {
 public:
  static constexpr std::size_t kDefaultBudget = std::size_t{512} << 20;
  explicit RunHistory(std::size_t budget_bytes = kDefaultBudget) : budget_(budget_bytes) {}

  // After sample `sample`: keeps a copy of `world` and `progress` if the
  // sample falls on the stride, then thins to the budget.
  void offer(std::size_t sample, const sim::World& world, const sim::ImpactProgress& progress, std::size_t samples);

  // Drops the states after index k (a branch from k continues from there).
  void truncate_after(std::size_t k);

  const std::vector<HistoryState>& states() const { return states_; }
  std::size_t bytes() const { return bytes_; }
  std::size_t budget() const { return budget_; }
  std::size_t stride() const { return stride_; }

 private:
  void thin();
  std::size_t budget_;
  std::size_t stride_ = 1;
  std::size_t bytes_ = 0;
  std::vector<HistoryState> states_;
};

// The heap bytes a copy of `world` takes: measured around the copy where
// the allocator can say (glibc), else estimated from its particle count.
std::shared_ptr<const sim::World> copy_world(const sim::World& world, std::size_t& bytes);

}  // namespace crater::gui
