#pragma once
// The folders a run writes into. Files themselves are written by the one
// atomic write, sim/io/atomic_file.hpp (its FileWriteError names the file).
#include <filesystem>
#include <stdexcept>

namespace crater::files {

// A folder that cannot be made or written, or folders that do not form what
// a command needs (crater merge). The message names the folder.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Creates `dir` (and parents) and checks it can be written; throws OutputError.
void ensure_writable_dir(const std::filesystem::path& dir);

}  // namespace crater::files
