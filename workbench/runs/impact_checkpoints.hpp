#pragma once
// The checkpoints of an impact run (sim/io/checkpoint_file.hpp) in its run
// folder: one every checkpoint_every wall minutes and one at an
// interrupt, each replacing the last; a run folder that holds one continues
// from it (`crater run --resume` copies the stopped run's folder into the
// new run's), and a finished run removes it.
#include <filesystem>
#include <memory>
#include <string>

#include "sim/protocols/impact.hpp"
#include "workbench/recipe/recipe.hpp"
#include "workbench/runs/checkpoint_clock.hpp"
#include "workbench/runs/frame_capture.hpp"
#include "workbench/runs/state_captures.hpp"

namespace crater::runs {

// The probes of an impact whose state a checkpoint carries (null: not attached).
struct ImpactProbes {
  FrameCapture* frames = nullptr;
  StateCaptures* captures = nullptr;
};

class ImpactCheckpoints {
 public:
  ImpactCheckpoints(const recipe::Recipe& r, const std::filesystem::path& run_dir);

  // The ball released afresh in `world`, or, if the folder holds a
  // checkpoint, the run it stopped: the world resumed from it, the probes
  // restored. A checkpoint of another recipe, or one that does not read, is
  // refused (sim::CheckpointError) rather than started over.
  std::unique_ptr<sim::ImpactRun> start(sim::World& world, const sim::SampleHook& on_sample, const ImpactProbes& probes);
  // After a sample: a checkpoint if checkpoint_every has passed since the last.
  void when_due(const sim::ImpactRun& run, const ImpactProbes& probes);
  // At an interrupt: a checkpoint; returns the line for the log.
  std::string on_interrupt(const sim::ImpactRun& run, const ImpactProbes& probes);
  // The run's wall seconds so far, those of the runs it continues included.
  double wall_seconds() const { return clock_.wall_seconds(); }
  // The run finished: its checkpoint goes.
  void finished();

 private:
  void write(const sim::ImpactRun& run, const ImpactProbes& probes);
  const recipe::Recipe& recipe_;
  std::filesystem::path file_;
  std::string cannot_;  // why this run cannot be continued bit for bit (then no checkpoint is written)
  CheckpointClock clock_;
};

}  // namespace crater::runs
