#pragma once
// Wall time as a sweep reports it: seconds since the sweep started, shown as
// h:mm:ss (a sweep runs for hours; a single run's progress line uses mm:ss).
#include <fmt/format.h>

#include <chrono>
#include <string>

namespace crater::runs {

using SweepClock = std::chrono::steady_clock;

inline double elapsed_since(SweepClock::time_point start) {
  return std::chrono::duration<double>(SweepClock::now() - start).count();
}

inline std::string clock_text(double seconds) {
  const auto s = static_cast<long>(seconds);
  return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
}

}  // namespace crater::runs
