#pragma once
// How many threads a run steps on. 0 asks for every core of the machine; a
// sweep of -j J runs gives each run its share (cores / J, at least one).
namespace crater::sim {

// The cores this process may use (its scheduler affinity).
int machine_cores();
// requested > 0 as it is, 0 (or less) every core.
int resolve_threads(int requested);
// Each of `jobs` concurrent runs' share of the cores, at least 1.
int threads_per_job(int jobs);

}  // namespace crater::sim
