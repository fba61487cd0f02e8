#include "workbench/runs/recipe_list.hpp"

#include <algorithm>
#include <cstdio>

#include "workbench/recipe/recipe.hpp"
#include "workbench/runs/kind.hpp"

namespace crater::runs {

namespace {

// A sweep says how many runs it makes: the first thing one wants to know of it.
std::string kind_label(const recipe::Recipe& r) {
  const std::string kind = to_string(r.kind);
  if (r.sweep.points.empty()) return kind;
  const std::size_t ensemble = static_cast<std::size_t>(r.sweep.ensemble);
  if (ensemble > 1)
    return kind + " sweep of " + std::to_string(r.sweep.points.size() / ensemble) + " x " + std::to_string(ensemble);
  return kind + " sweep of " + std::to_string(r.sweep.points.size());
}

RecipeListing listing_of(const std::filesystem::path& file) {
  RecipeListing e;
  e.path = file.string();
  e.file = file.filename().string();
  try {
    const recipe::Recipe r = recipe::load_recipe(e.path);
    e.name = r.name;
    e.description = r.description;
    e.kind_label = kind_label(r);
    e.group = r.sweep.points.empty() ? std::string(kind_of(r.kind).browser_group) : "sweeps";
  } catch (const recipe::RecipeError& err) {
    e.group = "broken";
    e.problem = err.messages().empty() ? "does not load" : err.messages().front();
  }
  return e;
}

}  // namespace

std::optional<std::vector<RecipeListing>> list_recipes(const std::filesystem::path& dir, std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  if (ec) {
    if (error) *error = ec.message();
    return std::nullopt;
  }
  std::sort(files.begin(), files.end());
  std::vector<RecipeListing> out;
  for (const fs::path& f : files) out.push_back(listing_of(f));
  return out;
}

const std::vector<std::string>& browser_groups() {
  static const std::vector<std::string> groups = {"beds", "impacts", "sweeps", "models", "cross-checks", "broken"};
  return groups;
}

bool print_recipe_list(const std::filesystem::path& dir) {
  std::string error;
  const auto listing = list_recipes(dir, &error);
  if (!listing) {
    std::fprintf(stderr, "cannot read recipe folder %s: %s\n", dir.c_str(), error.c_str());
    return false;
  }
  for (const RecipeListing& e : *listing) {
    if (e.problem.empty())
      std::printf("%-28s %-18s %s\n", e.file.c_str(), e.kind_label.c_str(), e.description.c_str());
    else
      std::printf("%-28s ?                  (does not load: %s)\n", e.file.c_str(), e.problem.c_str());
  }
  return true;
}

}  // namespace crater::runs
