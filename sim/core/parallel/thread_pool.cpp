#include "sim/core/parallel/thread_pool.hpp"

#include <immintrin.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace crater::sim::detail {

namespace {

// How long a waiting thread spins before it sleeps: about 0.1 ms of pause
// instructions (11 ns each here), longer than a step's imbalance between
// threads and the gap between two of its loops (at 2,000 spins, 23 us, the
// threads slept and woke within steps and 2 threads ran 1.5x one; at
// 10,000, 1.9x), far shorter than a time slice.
constexpr int kSpins = 10000;

template <class T>
void spin_then_wait(const std::atomic<T>& value, T old) {
  for (int s = 0; s < kSpins; ++s) {
    if (value.load(std::memory_order_acquire) != old) return;
    _mm_pause();
  }
  while (value.load(std::memory_order_acquire) == old) value.wait(old, std::memory_order_acquire);
}

class Pool {
 public:
  ~Pool() {
    stop_.store(true);
    announcement_.fetch_add(kOneRun, std::memory_order_release);
    announcement_.notify_all();
    for (auto& w : workers_) w.join();
  }

  void run(int tasks, void (*task)(void*, int), void* context) {
    bool expected = false;
    // In use elsewhere, or more workers than an announcement counts (16 M): alone, same result.
    if (static_cast<std::uint64_t>(tasks - 1) > kActiveMask ||
        !busy_.compare_exchange_strong(expected, true, std::memory_order_acquire)) {
      for (int t = 0; t < tasks; ++t) task(context, t);
      return;
    }
    grow(tasks - 1);
    task_ = task;
    context_ = context;
    remaining_.store(tasks - 1, std::memory_order_relaxed);
    const std::uint64_t next = (announcement_.load(std::memory_order_relaxed) & ~kActiveMask) + kOneRun;
    announcement_.store(next | static_cast<std::uint64_t>(tasks - 1), std::memory_order_release);
    announcement_.notify_all();
    task(context, 0);
    for (int left = remaining_.load(std::memory_order_acquire); left != 0;
         left = remaining_.load(std::memory_order_acquire))
      spin_then_wait(remaining_, left);
    busy_.store(false, std::memory_order_release);
  }

 private:
  void grow(int workers) {
    while (static_cast<int>(workers_.size()) < workers) {
      const int index = static_cast<int>(workers_.size());
      // The announcement it has seen is the one before this run's: read
      // here, not in the new thread, which may start after the run is announced.
      const std::uint64_t seen = announcement_.load(std::memory_order_acquire);
      workers_.emplace_back([this, index, seen] { work(index, seen); });
    }
  }

  void work(int index, std::uint64_t seen) {
    for (;;) {
      spin_then_wait(announcement_, seen);
      seen = announcement_.load(std::memory_order_acquire);
      if (stop_.load()) return;
      if (index < static_cast<int>(seen & kActiveMask)) {
        task_(context_, index + 1);
        if (remaining_.fetch_sub(1, std::memory_order_acq_rel) == 1) remaining_.notify_one();
      }
    }
  }

  // One word announces a run: its number (the high bits) and how many
  // workers take part (the low bits). A worker acts on the run it read, whole:
  // one left out of a run may wake only after the caller began writing the
  // next run's task, and must not read a half-written count from a field of
  // its own (it used to: a data race ThreadSanitizer reported, and a worker
  // taking part in a run it was not counted in).
  static constexpr std::uint64_t kActiveMask = (std::uint64_t{1} << 24) - 1;
  static constexpr std::uint64_t kOneRun = kActiveMask + 1;

  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> announcement_{0};
  std::atomic<int> remaining_{0};
  std::atomic<bool> busy_{false}, stop_{false};
  // Written before a run's announcement, read after it only by the workers
  // taking part, which the caller waits for before it writes them again.
  void (*task_)(void*, int) = nullptr;
  void* context_ = nullptr;
};

Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace

void run_on_pool(int tasks, void (*task)(void*, int), void* context) { pool().run(tasks, task, context); }

}  // namespace crater::sim::detail

namespace crater::sim {
namespace {
std::atomic<std::size_t> g_items_per_thread{2048};
}
std::size_t items_per_thread() { return g_items_per_thread.load(std::memory_order_relaxed); }
void set_items_per_thread(std::size_t items) { g_items_per_thread.store(items > 0 ? items : 1); }
}  // namespace crater::sim
