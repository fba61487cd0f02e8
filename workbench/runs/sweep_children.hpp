#pragma once
// The child processes of a sweep: each point still to run is one
// `crater run RECIPE --point K --out RUN` of this executable, o.jobs at a
// time. Each child has a process group of its own, so a Ctrl-C reaches the
// sweep alone, which passes it on once and starts no more (each run then
// stops cleanly instead of being killed). Every run that ends is reported on
// stderr: its result, or that it stopped, or the last lines of its log.
#include <cstddef>
#include <deque>
#include <filesystem>
#include <vector>

#include "workbench/runs/sweep_clock.hpp"
#include "workbench/runs/sweep_runner.hpp"

namespace crater::runs {

// Runs the points of `queue` (indices into `points`, each into
// dir/runs/<label>; a point marked in `resumable` continues from the
// checkpoint in dir/runs/<label>.interrupted) and counts them into out.ran,
// out.failed and out.interrupted; out.reused and out.in_shard number the
// report lines, and `start` (the sweep's) times them.
void run_children(std::deque<std::size_t> queue, const std::vector<char>& resumable,
                  const std::vector<recipe::SweepPoint>& points,
                  const std::filesystem::path& dir, const SweepOptions& o, SweepClock::time_point start,
                  SweepOutcome& out);

}  // namespace crater::runs
