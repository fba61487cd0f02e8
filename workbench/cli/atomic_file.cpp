#include "workbench/cli/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace crater::cli {

namespace fs = std::filesystem;

void write_text_atomic(const fs::path& path, const std::string& text) {
  // The temporary name carries the process id: shards of one sweep sharing a
  // folder write its points.csv at the same moment, and must not rename each
  // other's temporary file away.
  const fs::path part = path.string() + "." + std::to_string(::getpid()) + ".part";
  const int fd = ::open(part.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0)
    throw OutputError("cannot write " + path.string() + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(part.c_str());
      throw OutputError("cannot write " + path.string() + ": " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(part.c_str());
    throw OutputError("cannot finish " + path.string() + ": " + std::strerror(err));
  }
  if (std::rename(part.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(part.c_str());
    throw OutputError("cannot move " + part.string() + " to " + path.string() + ": " +
                      std::strerror(err));
  }
}

void ensure_writable_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create output folder " + dir.string() + ": " + ec.message());
  if (!fs::is_directory(dir)) throw OutputError("output path " + dir.string() + " is not a folder");
  if (::access(dir.c_str(), W_OK) != 0)
    throw OutputError("output folder " + dir.string() + " is not writable: " + std::strerror(errno));
}

}  // namespace crater::cli
