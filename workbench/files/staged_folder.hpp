#pragma once
// A run folder that appears whole or not at all. A run writes into a fresh
// staging folder beside its target ("<target>.<pid>.part") and, when it has
// finished, the staging folder replaces the target in one rename; so a
// second run into the same --out never leaves its files beside the first
// one's, and a reader never sees a half-made folder under the target's name.
// A run that stops early keeps what it made under a name that says so
// ("<target>.interrupted", "<target>.failed"), and the target is untouched.
#include <filesystem>
#include <string>

namespace crater::files {

class StagedFolder {
 public:
  // Refuses (OutputError, naming --overwrite) a target that exists and is
  // not an empty folder unless `overwrite`; the target is replaced only by
  // publish(), so an overwrite that fails keeps the old folder. Creates the
  // staging folder, emptied of any leftover of a crashed run of this process id.
  StagedFolder(std::filesystem::path target, bool overwrite);
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  // A staging folder that was neither published nor kept (an exception left
  // the run) is removed: nothing half-made stays behind.
  ~StagedFolder();

  const std::filesystem::path& dir() const { return stage_; }        // where the run writes
  const std::filesystem::path& target() const { return target_; }
  bool target_existed() const { return target_existed_; }

  // The finished run becomes the target (replacing the old one, if any).
  void publish();
  // The unfinished run is kept as "<target>.<suffix>" (replacing an older
  // one of that name) and that path returned; the target is left as it was.
  std::filesystem::path keep_as(const std::string& suffix);

 private:
  std::filesystem::path target_, stage_;
  bool target_existed_ = false, done_ = false;
};

// What a kept folder holds, for the message that names it:
// "recipe.resolved.toml, checkpoint.bin, frames/ (12 files)". "nothing" if empty.
std::string folder_listing(const std::filesystem::path& dir);

}  // namespace crater::files
