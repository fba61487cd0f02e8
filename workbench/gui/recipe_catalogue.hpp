#pragma once
// The experiment browser's list: the recipes of a folder, grouped by kind as
// the browser shows them (beds, impacts, sweeps, models, cross-checks).
#include <string>
#include <vector>

namespace crater::gui {

struct CatalogueEntry {
  std::string path, file, name, description;
  std::string group;  // "beds", "impacts", "sweeps", "models", "cross-checks", "broken"
};

std::vector<CatalogueEntry> read_catalogue(const std::string& dir);
// The groups in the order the browser lists them.
const std::vector<std::string>& catalogue_groups();

}  // namespace crater::gui
