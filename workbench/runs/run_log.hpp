#pragma once
// The lines a run prints for its user ("bed: reusing ...", "impact: d = ..."):
// on stderr, as `crater run` shows them, and to whoever listens on the
// calling thread. The workbench plays a run on a worker thread and listens
// there, so its Log tab holds every message of the run it plays, in order,
// and messages of another thread (the UI's, a second run's) never mix in.
#include <functional>
#include <string>

namespace crater::runs {

// printf-style; the text may hold several lines.
void say(const char* format, ...) __attribute__((format(printf, 1, 2)));

// While alive, every say() on this thread also reaches `listener`, one call
// per line (without its newline). Listeners nest: the previous one is
// restored at destruction.
class LogListener {
 public:
  using Listener = std::function<void(const std::string& line)>;
  explicit LogListener(Listener listener);
  ~LogListener();
  LogListener(const LogListener&) = delete;
  LogListener& operator=(const LogListener&) = delete;

 private:
  Listener previous_;
};

}  // namespace crater::runs
