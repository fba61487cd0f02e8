#include "workbench/runs/progress.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>

#include "sim/core/stop_request.hpp"

namespace crater::runs {

namespace {
extern "C" void on_interrupt(int signal) {
  sim::request_stop();  // the stepping loops end at their next check
  std::signal(signal, SIG_DFL);  // a second Ctrl-C kills at once
}

std::string clock_text(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e7) return "--:--";
  const auto s = static_cast<long>(seconds);
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{:02}:{:02}", s / 60, s % 60);
}
}  // namespace

// SIGTERM too: a scheduler (Slurm at the end of a job's time, `kill`) asks
// for a clean stop that way.
void install_interrupt_handler() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}
bool interrupt_requested() { return sim::stop_requested(); }

Progress::Progress(double planned_time, double log_interval_seconds)
    : planned_(planned_time),
      log_interval_(log_interval_seconds),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      last_print_(start_) {}

bool Progress::update(const std::string& phase, double sim_time, std::uint64_t steps) {
  const auto now = Clock::now();
  if (!started_) {
    steps0_ = steps;
    started_ = true;
  }
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since >= (tty_ ? 0.2 : log_interval_)) {
    const double rate = wall > 0 ? static_cast<double>(steps - steps0_) / wall : 0.0;
    const double fraction = planned_ > 0 ? std::min(1.0, sim_time / planned_) : 0.0;
    const double eta = fraction > 0 ? wall * (1.0 - fraction) / fraction : -1.0;
    const std::string line = fmt::format("{:<14} t = {:7.2f} / {:.0f}   {:6.0f} steps/s   elapsed {}   ETA {}",
                                         phase, sim_time, planned_, rate, clock_text(wall), clock_text(eta));
    if (tty_)
      std::fprintf(stderr, "\r%s\033[K", line.c_str());
    else
      std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
    drawn_ = tty_;
    last_print_ = now;
  }
  return !interrupt_requested();
}

void Progress::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace crater::runs
