#pragma once
// A process-wide request to stop stepping, which a signal handler may set
// (lock-free, async-signal-safe). World::run looks at it every few dozen
// steps and ends early at a whole step, so SIGINT or SIGTERM stops a run
// within a fraction of a second whatever its dt: a sample of an impact
// stepped at a tiny dt can hold 10^9 steps, and a check between samples
// alone left Ctrl-C waiting for it. Whoever drives the run (the runners'
// progress hooks) then sees the request and stops cleanly.
#include <atomic>

namespace crater::sim {

inline std::atomic<bool>& stop_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}
inline void request_stop() noexcept { stop_flag().store(true, std::memory_order_relaxed); }
inline bool stop_requested() noexcept { return stop_flag().load(std::memory_order_relaxed); }
inline void clear_stop_request() noexcept { stop_flag().store(false, std::memory_order_relaxed); }

}  // namespace crater::sim
