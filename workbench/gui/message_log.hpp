#pragma once
// Every message of a workbench session, in order: the lines the runs it
// played printed (runs::say, heard on their worker threads) and the UI's
// own (an edit applied or refused, a save, a branch). The Log tab shows it.
// Bounded: past kMaxLines the oldest lines go, and the count of those
// dropped is kept so the tab can say so.
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

namespace crater::gui {

class MessageLog {
 public:
  static constexpr std::size_t kMaxLines = 20000;
  void add(const std::string& line);  // any thread
  std::vector<std::string> lines() const;
  std::size_t dropped() const;
  std::size_t total() const;  // lines ever added

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> lines_;
  std::size_t dropped_ = 0;
};

}  // namespace crater::gui
