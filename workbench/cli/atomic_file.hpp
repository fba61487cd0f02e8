#pragma once
// Outputs are written to a temporary name beside the target and renamed into
// place, so an interrupted or failed run never leaves a half file that looks
// whole.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace crater::cli {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes `text` to `path` atomically; throws OutputError naming the path and the reason.
void write_text_atomic(const std::filesystem::path& path, const std::string& text);

// Creates `dir` (and parents) and checks it can be written; throws OutputError.
void ensure_writable_dir(const std::filesystem::path& dir);

}  // namespace crater::cli
