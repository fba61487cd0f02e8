#pragma once
// Progress of a long run: on a terminal a live line (phase, simulated time,
// steps per second, ETA) redrawn in place; in a log a plain line every few
// seconds. Also owns the Ctrl-C flag: the first SIGINT (or SIGTERM) asks the
// run to stop cleanly at the next observation.
#include <chrono>
#include <cstdint>
#include <string>

namespace crater::runs {

void install_interrupt_handler();
bool interrupt_requested();

class Progress {
 public:
  // `planned_time`: simulated time the run expects to take (for the ETA).
  Progress(double planned_time, double log_interval_seconds);
  // Returns false if the user asked to stop.
  bool update(const std::string& phase, double sim_time, std::uint64_t steps);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  double planned_;
  double log_interval_;
  bool tty_;
  Clock::time_point start_, last_print_;
  std::uint64_t steps0_ = 0;
  bool started_ = false;
  bool drawn_ = false;
};

}  // namespace crater::runs
