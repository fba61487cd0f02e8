#include "workbench/cli/recipe_list.hpp"

#include <string>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "workbench/recipe/recipe.hpp"

namespace crater::cli {

bool print_recipe_list(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  if (ec) {
    std::fprintf(stderr, "cannot read recipe folder %s: %s\n", dir.c_str(), ec.message().c_str());
    return false;
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    try {
      const recipe::Recipe r = recipe::load_recipe(f.string());
      // A sweep says how many runs it makes: the first thing one wants to know of it.
      // With an ensemble: its points, times the runs of each ("sweep of 42 x 3").
      const std::size_t ensemble = static_cast<std::size_t>(r.sweep.ensemble);
      const std::string kind =
          r.sweep.points.empty() ? to_string(r.kind)
          : ensemble > 1 ? to_string(r.kind) + " sweep of " + std::to_string(r.sweep.points.size() / ensemble) +
                               " x " + std::to_string(ensemble)
                         : to_string(r.kind) + " sweep of " + std::to_string(r.sweep.points.size());
      std::printf("%-28s %-18s %s\n", f.filename().c_str(), kind.c_str(), r.description.c_str());
    } catch (const recipe::RecipeError& e) {
      std::printf("%-28s ?                  (does not load: %s)\n", f.filename().c_str(),
                  e.messages().empty() ? "?" : e.messages().front().c_str());
    }
  }
  return true;
}

}  // namespace crater::cli
