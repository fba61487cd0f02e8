#pragma once
// The checkpoints of an impact run (sim/io/checkpoint_file.hpp) in its run
// folder: one every run.checkpoint_every wall minutes and one at an
// interrupt, each replacing the last; a run folder that holds one continues
// from it (`crater run --resume` copies the stopped run's folder into the
// new run's), and a finished run removes it.
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/protocols/impact.hpp"
#include "workbench/recipe/recipe.hpp"
#include "workbench/runs/frame_capture.hpp"

namespace crater::runs {

class ImpactCheckpoints {
 public:
  ImpactCheckpoints(const recipe::Recipe& r, const std::filesystem::path& run_dir);

  // The ball released afresh in `world`, or, if the folder holds a
  // checkpoint, the run it stopped: the world resumed from it, the capture
  // restored, *wall_before set to the wall seconds the run had taken. A
  // checkpoint of another recipe, or one that does not read, is refused
  // (sim::CheckpointError) rather than started over.
  std::unique_ptr<sim::ImpactRun> start(sim::World& world, const sim::SampleHook& on_sample, FrameCapture* capture,
                                        double* wall_before);
  // After a sample: a checkpoint if run.checkpoint_every has passed since the last.
  void when_due(const sim::ImpactRun& run, const FrameCapture* capture, double wall_before);
  // At an interrupt: a checkpoint; returns the line for the log.
  std::string on_interrupt(const sim::ImpactRun& run, const FrameCapture* capture, double wall_before);
  // The run finished: its checkpoint goes.
  void finished();

 private:
  void write(const sim::ImpactRun& run, const FrameCapture* capture, double wall_before);
  const recipe::Recipe& recipe_;
  std::filesystem::path file_;
  std::string cannot_;  // why this run cannot be continued bit for bit (then no checkpoint is written)
  std::chrono::steady_clock::time_point started_, last_;
};

}  // namespace crater::runs
