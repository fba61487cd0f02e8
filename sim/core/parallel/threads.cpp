#include "sim/core/parallel/threads.hpp"

#include <sched.h>

#include <algorithm>
#include <thread>

namespace crater::sim {

int machine_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

int resolve_threads(int requested) { return requested > 0 ? requested : machine_cores(); }

int threads_per_job(int jobs) { return std::max(1, machine_cores() / std::max(1, jobs)); }

}  // namespace crater::sim
