#pragma once
// The step's loops on several threads: one pool of workers for the process,
// woken for each loop and waiting between loops by spinning briefly, then
// sleeping (C++20 atomic wait), so a step's three or four loops cost a few
// microseconds to share out, and a pool that has nothing to do, or a
// machine with more runs than cores, is not kept busy by spinning threads
// (OpenMP's default spinning made a test suite run two at a time 3x slower).
//
// parallel_for cuts [0, n) into `threads` contiguous ranges, one per thread,
// the caller's included. Callers make their results independent of the cut
// (each item writes only its own outputs), so any thread count gives the
// same bits. A loop started while the pool is busy (from another thread)
// runs on its caller alone: the same result, only slower.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <utility>
#include <vector>

namespace crater::sim {

namespace detail {
// Runs task(context, t) for t in [0, tasks) on the pool (t = 0 on the caller).
void run_on_pool(int tasks, void (*task)(void*, int), void* context);
}  // namespace detail

// Below this many particles (or rows) per thread a loop is not shared out:
// waking a thread costs more than the work (a 1,000-grain bed ran its CLI
// tests 2-3x slower on 2 threads than on one). 2,048 by default; tests
// lower it to share out small scenes (the results do not depend on it).
std::size_t items_per_thread();
void set_items_per_thread(std::size_t items);

// How many ranges parallel_for cuts [0, n) into: at most `threads`, each at
// least `min_items` long (but one range at least).
inline int parallel_tasks(int threads, std::size_t n, std::size_t min_items) {
  const std::size_t by_size = min_items > 0 ? n / min_items : n;
  const std::size_t t_max = static_cast<std::size_t>(threads < 1 ? 1 : threads);
  return static_cast<int>(std::max<std::size_t>(1, std::min(t_max, by_size)));
}

// body(begin, end, t) for the t-th of parallel_tasks(threads, n, min_items)
// contiguous ranges of [0, n).
template <class Body>
void parallel_for(int threads, std::size_t n, std::size_t min_items, Body&& body) {
  const int tasks = parallel_tasks(threads, n, min_items);
  if (tasks == 1) {
    body(std::size_t{0}, n, 0);
    return;
  }
  struct Context {
    Body* body;
    std::size_t n;
    int tasks;
  } context{&body, n, tasks};
  detail::run_on_pool(
      tasks,
      [](void* c, int t) {
        const Context& k = *static_cast<Context*>(c);
        const std::size_t begin = k.n * static_cast<std::size_t>(t) / static_cast<std::size_t>(k.tasks);
        const std::size_t end = k.n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(k.tasks);
        (*k.body)(begin, end, t);
      },
      &context);
}

// body(t, v, k) for item k of each list v in [0, tasks), list v holding
// size_of(v) items, on `tasks` threads (t: the one running the item).
// Thread t goes through its own list v = t in order, then takes the next
// items left in lists t+1, t+2, ... (wrapping round), so a thread held up,
// by the host taking its core for a while or by dearer items, no longer
// holds the others up at the end of the loop: they finish its list. Each
// item runs once. Which thread runs an item changes from run to run, so
// items must not depend on it (each writes only its own outputs; t is for
// per-thread partial results such as a maximum).
template <class SizeOf, class Body>
void parallel_steal(int tasks, SizeOf&& size_of, Body&& body) {
  struct alignas(64) Next {  // a cache line each: the owner's counter is not shared with a neighbour's
    std::atomic<std::size_t> item{0};
  };
  const auto T = static_cast<std::size_t>(std::max(tasks, 1));
  std::vector<Next> next(T);
  // One range per thread (parallel_for's end of the loop orders every
  // item's writes before the caller goes on).
  parallel_for(static_cast<int>(T), T, 1, [&](std::size_t t, std::size_t, int) {
    for (std::size_t d = 0; d < T; ++d) {
      const std::size_t v = (t + d) % T;
      const std::size_t n = size_of(v);
      for (std::size_t k = next[v].item.fetch_add(1, std::memory_order_relaxed); k < n;
           k = next[v].item.fetch_add(1, std::memory_order_relaxed))
        body(static_cast<int>(t), v, k);
    }
  });
}

}  // namespace crater::sim
