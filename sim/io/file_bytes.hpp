#pragma once
// A whole file read into memory, for the readers that parse text or bytes
// already in memory (their parse_* functions, which the fuzzers call too).
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace crater::sim {

// The file's bytes, or nothing if it cannot be opened.
inline std::optional<std::string> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return std::move(bytes).str();
}

}  // namespace crater::sim
