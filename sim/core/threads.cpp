#include "sim/core/threads.hpp"

#include <omp.h>

#include <algorithm>

namespace crater::sim {

int machine_cores() { return std::max(1, omp_get_num_procs()); }

int resolve_threads(int requested) { return requested > 0 ? requested : machine_cores(); }

int threads_per_job(int jobs) { return std::max(1, machine_cores() / std::max(1, jobs)); }

}  // namespace crater::sim
