#include "workbench/files/staged_folder.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <vector>

#include "sim/io/atomic_file.hpp"
#include "workbench/files/output_folder.hpp"

namespace crater::files {

namespace fs = std::filesystem;

namespace {
bool holds_something(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) return false;
  return !fs::is_directory(p, ec) || !fs::is_empty(p, ec);
}
}  // namespace

StagedFolder::StagedFolder(fs::path target, bool overwrite) : target_(std::move(target)) {
  std::error_code ec;
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw OutputError(fmt::format("{} is a file, not a run folder: give another --out", target_.string()));
  target_existed_ = holds_something(target_);
  if (target_existed_ && !overwrite)
    throw OutputError(fmt::format(
        "{} already holds a run: give another --out, or --overwrite to replace it once the new run has "
        "finished (until then, and if the new run stops early, the folder stays as it is)",
        target_.string()));
  stage_ = sim::temporary_for(target_);
  fs::remove_all(stage_, ec);
  ensure_writable_dir(stage_);
}

StagedFolder::~StagedFolder() {
  if (done_) return;
  std::error_code ec;
  fs::remove_all(stage_, ec);
}

void StagedFolder::publish() {
  sim::publish(stage_, target_);
  done_ = true;
}

fs::path StagedFolder::keep_as(const std::string& suffix) {
  const fs::path kept = target_.string() + "." + suffix;
  sim::publish(stage_, kept);
  done_ = true;
  return kept;
}

std::string folder_listing(const fs::path& dir) {
  std::vector<std::string> entries;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    std::string name = e.path().filename().string();
    if (e.is_directory(ec)) {
      const auto n = std::distance(fs::directory_iterator(e.path(), ec), fs::directory_iterator());
      name += fmt::format("/ ({} file{})", n, n == 1 ? "" : "s");
    }
    entries.push_back(std::move(name));
  }
  if (entries.empty()) return "nothing";
  std::sort(entries.begin(), entries.end());
  std::string out;
  for (const std::string& s : entries) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace crater::files
