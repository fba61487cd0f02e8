#include "sim/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace crater::sim {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& target, const std::string& what) {
  throw FileWriteError(target.string() + ": " + what);
}

std::string os_reason(int error) { return std::strerror(error); }

fs::path folder_of(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

// Writes all of `bytes` to a new file and fsyncs it; returns 0 or an errno.
// `created` tells the caller whether there is a partial file to remove.
int write_durably(const fs::path& file, std::string_view bytes, bool& created) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  created = true;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      return error;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    return error;
  }
  return ::close(fd) == 0 ? 0 : errno;
}

// fsync of one file or folder; returns 0 or an errno.
int sync_path(const fs::path& path, bool folder) {
  const int fd = ::open(path.c_str(), (folder ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) return errno;
  const int error = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  return error;
}

// A file, or a folder with everything in it.
int sync_tree(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return sync_path(path, false);
  for (const auto& entry : fs::recursive_directory_iterator(path, ec)) {
    const bool folder = entry.is_directory(ec);
    if (!folder && !entry.is_regular_file(ec)) continue;
    if (const int error = sync_path(entry.path(), folder); error != 0) return error;
  }
  if (ec) return ec.value();
  return sync_path(path, true);
}

// Makes the rename itself durable. Best effort: the file is already complete
// and in place, so a failure here is not worth failing the write for.
void sync_folder(const fs::path& folder) { sync_path(folder, true); }

void remove_temporary(const fs::path& temporary) {
  std::error_code ec;
  fs::remove_all(temporary, ec);
}

void rename_over(const fs::path& temporary, const fs::path& target) {
  std::error_code ec;
  // rename(2) replaces a file or an empty folder. A folder in the way is
  // first renamed aside and removed only once the new one is in place, so
  // at every instant one whole folder answers to the target's name (or, if
  // the machine stops between the two renames, the old one under ".old").
  fs::path aside;
  if (fs::is_directory(temporary, ec) && fs::is_directory(target, ec) && !fs::is_empty(target, ec)) {
    aside = fs::path(target.string() + "." + std::to_string(::getpid()) + ".old");
    fs::remove_all(aside, ec);
    if (std::rename(target.c_str(), aside.c_str()) != 0) {
      const int error = errno;
      remove_temporary(temporary);
      fail(target, "cannot move the old folder aside to '" + aside.string() + "': " + os_reason(error));
    }
  }
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    if (!aside.empty()) std::rename(aside.c_str(), target.c_str());  // the old folder back in place
    remove_temporary(temporary);
    fail(target, "cannot replace with '" + temporary.string() + "': " + os_reason(error));
  }
  sync_folder(folder_of(target));
  if (!aside.empty()) fs::remove_all(aside, ec);
}

}  // namespace

bool is_temporary(const fs::path& path) {
  // NAME.<pid>.part or STEM.<pid>.part.EXT (EXT without a dot), read by hand:
  // std::regex draws false -Wmaybe-uninitialized warnings from GCC 12.
  const std::string n = path.filename().string();
  const std::string tag = ".part";
  for (std::size_t at = n.rfind(tag); at != std::string::npos;
       at = at == 0 ? std::string::npos : n.rfind(tag, at - 1)) {
    const std::size_t after = at + tag.size();
    const bool extension = after < n.size() && n[after] == '.' && after + 1 < n.size() &&
                           n.find_first_of("./", after + 1) == std::string::npos;
    const bool ends = after == n.size() || extension;
    if (!ends) continue;
    std::size_t digits = at;
    while (digits > 0 && n[digits - 1] >= '0' && n[digits - 1] <= '9') --digits;
    if (digits < at && digits > 0 && n[digits - 1] == '.') return true;
  }
  return false;
}

std::size_t remove_temporaries(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && is_temporary(e.path())) found.push_back(e.path());
  for (const fs::path& f : found) fs::remove(f);
  return found.size();
}

fs::path temporary_for(const fs::path& target, bool keep_extension) {
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
  std::string tag = ".";
  tag += std::to_string(::getpid());
  tag += ".part";
  if (!keep_extension || !target.has_extension()) return fs::path(target.string() + tag);
  return folder_of(target) / (target.stem().string() + tag + target.extension().string());
}

void write_file_atomic(const fs::path& path, std::string_view bytes) {
  const fs::path part = temporary_for(path);
  bool created = false;
  if (const int error = write_durably(part, bytes, created); error != 0) {
    if (created) ::unlink(part.c_str());
    std::string what = "cannot write '" + part.string() + "': " + os_reason(error);
    if (error == ENOENT || error == ENOTDIR)
      what += " (the folder '" + folder_of(path).string() + "' does not exist or is not a folder)";
    fail(path, what);
  }
  rename_over(part, path);
}

void publish(const fs::path& temporary, const fs::path& target) {
  if (const int error = sync_tree(temporary); error != 0) {
    remove_temporary(temporary);
    fail(target, "cannot finish '" + temporary.string() + "': " + os_reason(error));
  }
  rename_over(temporary, target);
}

}  // namespace crater::sim
