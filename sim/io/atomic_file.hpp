#pragma once
// The one way crater writes a file. Every output (bed files, CSV and JSON,
// frames, charts, movies, merged run folders) is written to a temporary name
// beside its target and renamed into place, so an interrupted or failed run
// never leaves a half file that looks whole, and a failed overwrite keeps the
// old file. It lives in sim/ because bed files are its lowest user; render/
// and workbench/ use it too, and nothing else in the tree renames.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace crater::sim {

// Every failure of an atomic write or publish. The message starts with the
// target's path and says why (the OS's reason, and a missing folder named).
struct FileWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The temporary beside `target`: "<target>.<pid>.part", in the same folder so
// the rename is atomic. The process id keeps two processes that fill the same
// target at once (shards of a sweep, parallel tests, two runs filling one bed
// cache entry) from renaming each other's temporary away. With
// `keep_extension`, "movie.mp4" becomes "movie.<pid>.part.mp4", for programs
// that choose a file format by its extension (ffmpeg).
std::filesystem::path temporary_for(const std::filesystem::path& target, bool keep_extension = false);

// Whether `path` is named as temporary_for names a temporary.
bool is_temporary(const std::filesystem::path& path);
// Removes every temporary below `dir` (a run folder copied from one that was
// killed mid-write holds what it was writing): returns how many.
std::size_t remove_temporaries(const std::filesystem::path& dir);

// Writes `bytes` to `path` atomically: the temporary is created, written in
// full, fsynced and closed, renamed over `path`, and the folder is fsynced
// so the rename itself survives a crash. On any failure the temporary is
// removed, an existing file at `path` is left as it was, and FileWriteError
// is thrown.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// Publishes a finished temporary that another program wrote (gnuplot's chart,
// ffmpeg's movie) or that was built step by step (a copied run folder): its
// contents are fsynced, it is renamed over `target` (a folder replaces the
// folder there), and the parent folder is fsynced. On failure the temporary
// is removed and FileWriteError is thrown.
void publish(const std::filesystem::path& temporary, const std::filesystem::path& target);

}  // namespace crater::sim
