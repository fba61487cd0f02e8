#include "workbench/gui/message_log.hpp"

namespace crater::gui {

void MessageLog::add(const std::string& line) {
  std::lock_guard lock(mutex_);
  lines_.push_back(line);
  if (lines_.size() > kMaxLines) {
    // Drop a tenth at once, so adding stays cheap when the log is full.
    const std::size_t drop = kMaxLines / 10;
    lines_.erase(lines_.begin(), lines_.begin() + static_cast<std::ptrdiff_t>(drop));
    dropped_ += drop;
  }
}

std::vector<std::string> MessageLog::lines() const {
  std::lock_guard lock(mutex_);
  return lines_;
}

std::size_t MessageLog::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

std::size_t MessageLog::total() const {
  std::lock_guard lock(mutex_);
  return dropped_ + lines_.size();
}

}  // namespace crater::gui
