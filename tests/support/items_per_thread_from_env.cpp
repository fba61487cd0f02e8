// Linked into every test suite: CRATER_ITEMS_PER_THREAD=N in the environment
// lowers the loops' share-out threshold as it does for `crater`
// (workbench/main.cpp), so the small scenes of any suite run on several
// threads; ThreadSanitizer sees nothing of loops that one thread runs alone
// (tests/README.md, "Sanitizers"). A suite that sets it itself (test_parallel)
// still wins: it sets it later, in its own code.
#include <algorithm>
#include <cstdlib>

#include "sim/core/parallel/thread_pool.hpp"

namespace {

const bool kItemsFromEnv = [] {
  if (const char* items = std::getenv("CRATER_ITEMS_PER_THREAD"))
    crater::sim::set_items_per_thread(static_cast<std::size_t>(std::max(1L, std::strtol(items, nullptr, 10))));
  return true;
}();

}  // namespace
