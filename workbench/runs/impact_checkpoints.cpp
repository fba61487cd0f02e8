#include "workbench/runs/impact_checkpoints.hpp"

#include <fmt/core.h>

#include <cstdio>

#include "sim/io/byte_stream.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/runs/run_checkpoint.hpp"
#include "workbench/runs/run_log.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

ImpactCheckpoints::ImpactCheckpoints(const recipe::Recipe& r, const fs::path& run_dir)
    : recipe_(r), file_(files::run_folder::checkpoint(run_dir)), clock_(r.checkpoint_every) {
  // The grains frozen by the active region are no part of a world's state,
  // so a continued run would thaw them all: not the same run.
  if (r.effects.freeze_at_rest) cannot_ = "effects.freeze_at_rest: the frozen grains are not part of a checkpoint";
}

std::unique_ptr<sim::ImpactRun> ImpactCheckpoints::start(sim::World& world, const sim::SampleHook& on_sample,
                                                         const ImpactProbes& probes) {
  std::error_code ec;
  if (!fs::exists(file_, ec)) return std::make_unique<sim::ImpactRun>(world, recipe_.impact, recipe_.run, on_sample);
  if (!cannot_.empty()) throw sim::CheckpointError(file_.string() + ": cannot continue: " + cannot_);
  const sim::Checkpoint c = read_run_checkpoint(file_, recipe_, sim::CheckpointStage::Impact);
  const sim::Box& box = world.config().box;
  if (c.world.box.periodic_x != box.periodic_x || c.world.box.x_min != box.x_min || c.world.box.width != box.width)
    throw sim::CheckpointError(file_.string() + ": its box is not the bed's: not continued");
  sim::ByteReader runner(c.runner, file_.string() + " (runner state)");
  try {
    clock_.continues(runner.get<double>("wall seconds"));
    const bool filmed = runner.get<std::uint8_t>("frame capture") != 0;
    if (filmed != (probes.frames != nullptr))
      throw sim::ByteStreamError(filmed ? "the run it stopped filmed frames, this one does not"
                                        : "this run films frames, the one it stopped did not");
    if (probes.frames) probes.frames->restore(runner);
    restore_captures(runner, probes.captures);
    runner.expect_end("the runner state");
  } catch (const sim::ByteStreamError& e) {
    throw sim::CheckpointError(file_.string() + ": " + e.what());
  }
  world.resume(c.world.state);
  world.resume_ledger(c.ledger);
  runs::say("impact: continuing from %s at t = %.4f after release (step %llu)\n", file_.c_str(),
               c.world.state.time - c.impact.t_release, static_cast<unsigned long long>(c.world.state.steps));
  return std::make_unique<sim::ImpactRun>(world, recipe_.impact, recipe_.run, c.impact);
}

void ImpactCheckpoints::write(const sim::ImpactRun& run, const ImpactProbes& probes) {
  sim::Checkpoint c = run_checkpoint(recipe_, run.world(), sim::CheckpointStage::Impact);
  c.impact = run.progress();
  sim::ByteWriter runner;
  runner.put(clock_.wall_seconds());
  runner.put(static_cast<std::uint8_t>(probes.frames != nullptr));
  if (probes.frames) probes.frames->save(runner);
  save_captures(runner, probes.captures);
  c.runner = std::move(runner.bytes());
  sim::write_checkpoint(file_.string(), c);
  clock_.written();
}

void ImpactCheckpoints::when_due(const sim::ImpactRun& run, const ImpactProbes& probes) {
  if (cannot_.empty() && clock_.due()) write(run, probes);
}

std::string ImpactCheckpoints::on_interrupt(const sim::ImpactRun& run, const ImpactProbes& probes) {
  if (!cannot_.empty()) return "impact: no checkpoint (" + cannot_ + ")";
  write(run, probes);
  const sim::World& w = run.world();
  return fmt::format("impact: checkpoint at t = {:.4f} after release (step {}): `crater run --resume` continues it",
                     w.time() - run.progress().t_release, w.steps());
}

void ImpactCheckpoints::finished() {
  std::error_code ec;
  fs::remove(file_, ec);
}

}  // namespace crater::runs
