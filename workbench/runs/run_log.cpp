#include "workbench/runs/run_log.hpp"

#include <cstdarg>
#include <cstdio>
#include <utility>
#include <vector>

namespace crater::runs {

namespace {
thread_local LogListener::Listener listener_of_thread;
}

void say(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::vector<char> text(static_cast<std::size_t>(n > 0 ? n : 0) + 1);
  std::vsnprintf(text.data(), text.size(), format, args);
  va_end(args);
  std::fputs(text.data(), stderr);
  if (!listener_of_thread) return;
  std::string line;
  for (const char* c = text.data(); *c; ++c) {
    if (*c == '\n') {
      listener_of_thread(line);
      line.clear();
    } else if (*c != '\r') {
      line += *c;
    }
  }
  if (!line.empty()) listener_of_thread(line);
}

LogListener::LogListener(Listener listener) : previous_(std::move(listener_of_thread)) {
  listener_of_thread = std::move(listener);
}

LogListener::~LogListener() { listener_of_thread = std::move(previous_); }

}  // namespace crater::runs
