#pragma once
// The checkpoints of a bed recipe's preparation (sim/io/checkpoint_file.hpp)
// in its run folder: one every checkpoint_every wall minutes (at the
// preparation's observer calls, every 500 steps) and one at an interrupt,
// each replacing the last; a run folder that holds one continues from it
// (`crater run --resume`), and a finished preparation removes it; the state
// captures continue with it. A filmed preparation writes none yet (its
// frames' state is not stored), and says so.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/protocols/bed_preparation.hpp"
#include "workbench/figures/preparation_timeline.hpp"
#include "workbench/recipe/recipe.hpp"
#include "workbench/runs/checkpoint_clock.hpp"
#include "workbench/runs/state_captures.hpp"

namespace crater::runs {

// The preparation's timeline so far: its rows and when the next is due.
struct TimelineSoFar {
  std::vector<figures::TimelineRow> rows;
  double next_row = 0.0;
};

class PreparationCheckpoints {
 public:
  // `file` empty: no checkpoints (a bed prepared for an impact); `cannot`
  // non-empty: none either, and the interrupt says why. `captures` (if
  // any) are saved with every checkpoint and restored from the one continued.
  PreparationCheckpoints(const recipe::Recipe& r, std::filesystem::path file, std::string cannot = {},
                         StateCaptures* captures = nullptr);

  // The stopped preparation the file holds, if any, with its timeline so
  // far restored into `timeline`; sim::CheckpointError for one of another
  // recipe or stage, or one that does not read.
  std::optional<sim::PreparationResume> start(TimelineSoFar& timeline);
  // At an observer call: a checkpoint if checkpoint_every has passed.
  void when_due(const sim::World& w, const sim::PreparationProgress& progress, const TimelineSoFar& timeline);
  // At an interrupt: a checkpoint (if it may write one); the line for the log.
  std::string on_interrupt(const sim::World& w, const sim::PreparationProgress& progress,
                           const TimelineSoFar& timeline);
  void finished();
  double wall_seconds() const { return clock_.wall_seconds(); }

 private:
  void write(const sim::World& w, const sim::PreparationProgress& progress, const TimelineSoFar& timeline);
  const recipe::Recipe& recipe_;
  std::filesystem::path file_;
  std::string cannot_;
  StateCaptures* captures_;
  CheckpointClock clock_;
};

}  // namespace crater::runs
