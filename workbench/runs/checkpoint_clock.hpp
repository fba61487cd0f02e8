#pragma once
// When a run's next periodic checkpoint is due (checkpoint_every wall
// minutes after the last), and the wall seconds the run has taken, counting
// those of the runs it continues.
#include <chrono>

namespace crater::runs {

class CheckpointClock {
 public:
  explicit CheckpointClock(double every_minutes) : every_seconds_(60.0 * every_minutes) {}
  bool due() const { return every_seconds_ > 0.0 && since(last_) >= every_seconds_; }
  void written() { last_ = std::chrono::steady_clock::now(); }
  // The wall seconds of the runs this one continues (read from a checkpoint).
  void continues(double wall_before) { wall_before_ = wall_before; }
  double wall_seconds() const { return wall_before_ + since(started_); }

 private:
  static double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }
  double every_seconds_;
  double wall_before_ = 0.0;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now(), last_ = started_;
};

}  // namespace crater::runs
