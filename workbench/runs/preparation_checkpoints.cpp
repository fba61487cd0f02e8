#include "workbench/runs/preparation_checkpoints.hpp"

#include <fmt/core.h>

#include <cstdio>

#include "sim/io/byte_stream.hpp"
#include "workbench/runs/run_checkpoint.hpp"
#include "workbench/runs/run_log.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {
void save_timeline(sim::ByteWriter& out, const TimelineSoFar& t) {
  out.put(t.next_row);
  out.put<std::uint64_t>(t.rows.size());
  for (const figures::TimelineRow& row : t.rows) {
    out.put(row.t);
    out.put_string(row.phase);
    for (double v : {row.packing, row.coordination, row.kinetic, row.max_overlap, row.wall_height, row.wall_force,
                     row.crystalline})
      out.put(v);
  }
}

TimelineSoFar restore_timeline(sim::ByteReader& in) {
  TimelineSoFar t;
  t.next_row = in.get<double>("next timeline row");
  const auto n = in.get<std::uint64_t>("timeline rows");
  // Each row is at least 8 doubles and a length: a count beyond what is left is corrupt.
  if (n > in.left() / (9 * sizeof(double))) throw sim::ByteStreamError("more timeline rows than bytes left");
  t.rows.resize(static_cast<std::size_t>(n));
  for (figures::TimelineRow& row : t.rows) {
    row.t = in.get<double>("timeline t");
    row.phase = in.get_string("timeline phase");
    for (double* v : {&row.packing, &row.coordination, &row.kinetic, &row.max_overlap, &row.wall_height,
                      &row.wall_force, &row.crystalline})
      *v = in.get<double>("timeline value");
  }
  return t;
}
}  // namespace

PreparationCheckpoints::PreparationCheckpoints(const recipe::Recipe& r, fs::path file, std::string cannot,
                                               StateCaptures* captures)
    : recipe_(r), file_(std::move(file)), cannot_(std::move(cannot)), captures_(captures), clock_(r.checkpoint_every) {}

std::optional<sim::PreparationResume> PreparationCheckpoints::start(TimelineSoFar& timeline) {
  std::error_code ec;
  if (file_.empty() || !fs::exists(file_, ec)) return std::nullopt;
  if (!cannot_.empty()) throw sim::CheckpointError(file_.string() + ": cannot continue: " + cannot_);
  const sim::Checkpoint c = read_run_checkpoint(file_, recipe_, sim::CheckpointStage::Preparation);
  sim::ByteReader runner(c.runner, "");
  try {
    clock_.continues(runner.get<double>("wall seconds"));
    timeline = restore_timeline(runner);
    restore_captures(runner, captures_);
    runner.expect_end("the runner state");
  } catch (const sim::ByteStreamError& e) {
    throw sim::CheckpointError(file_.string() + ": " + e.what());
  }
  runs::say("bed: continuing from %s at t = %.4f (protocol step %llu)\n", file_.c_str(),
               c.world.state.time, static_cast<unsigned long long>(c.preparation.steps_done));
  return sim::PreparationResume{c.world.state, c.preparation};
}

void PreparationCheckpoints::write(const sim::World& w, const sim::PreparationProgress& progress,
                                   const TimelineSoFar& timeline) {
  sim::Checkpoint c = run_checkpoint(recipe_, w, sim::CheckpointStage::Preparation);
  c.preparation = progress;
  sim::ByteWriter runner;
  runner.put(clock_.wall_seconds());
  save_timeline(runner, timeline);
  save_captures(runner, captures_);
  c.runner = std::move(runner.bytes());
  sim::write_checkpoint(file_.string(), c);
  clock_.written();
}

void PreparationCheckpoints::when_due(const sim::World& w, const sim::PreparationProgress& progress,
                                      const TimelineSoFar& timeline) {
  if (!file_.empty() && cannot_.empty() && clock_.due()) write(w, progress, timeline);
}

std::string PreparationCheckpoints::on_interrupt(const sim::World& w, const sim::PreparationProgress& progress,
                                                 const TimelineSoFar& timeline) {
  if (file_.empty()) return "bed: no checkpoint (a bed prepared for an impact is prepared afresh when it runs again)";
  if (!cannot_.empty()) return "bed: no checkpoint (" + cannot_ + ")";
  write(w, progress, timeline);
  return fmt::format("bed: checkpoint at t = {:.4f} (protocol step {}): `crater run --resume` continues it",
                     w.time(), progress.steps_done);
}

void PreparationCheckpoints::finished() {
  std::error_code ec;
  if (!file_.empty()) fs::remove(file_, ec);
}

}  // namespace crater::runs
