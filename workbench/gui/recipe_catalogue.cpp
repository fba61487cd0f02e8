#include "workbench/gui/recipe_catalogue.hpp"

#include <algorithm>
#include <filesystem>

#include "workbench/recipe/recipe.hpp"

namespace crater::gui {

const std::vector<std::string>& catalogue_groups() {
  static const std::vector<std::string> groups = {"beds", "impacts", "sweeps", "models", "cross-checks",
                                                  "broken"};
  return groups;
}

std::vector<CatalogueEntry> read_catalogue(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<CatalogueEntry> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".toml") continue;
    CatalogueEntry e;
    e.path = entry.path().string();
    e.file = entry.path().filename().string();
    try {
      const recipe::Recipe r = recipe::load_recipe(e.path);
      e.name = r.name;
      e.description = r.description;
      if (!r.sweep.points.empty())
        e.group = "sweeps";
      else if (r.kind == recipe::RecipeKind::Bed)
        e.group = "beds";
      else if (r.kind == recipe::RecipeKind::Impact)
        e.group = "impacts";
      else if (r.kind == recipe::RecipeKind::Crosscheck || r.kind == recipe::RecipeKind::Box2dCrosscheck)
        e.group = "cross-checks";
      else
        e.group = "models";
    } catch (const recipe::RecipeError& err) {
      e.group = "broken";
      e.description = err.messages().empty() ? "does not load" : err.messages().front();
    }
    out.push_back(std::move(e));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.file < b.file; });
  return out;
}

}  // namespace crater::gui
