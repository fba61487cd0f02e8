#pragma once
// The recipes of a folder as `crater list` prints them and the workbench's
// experiment browser groups them: one lister for both.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace crater::runs {

struct RecipeListing {
  std::string path;         // as found in the folder
  std::string file;         // its file name
  std::string name, description;
  // "impact", or for a sweep its runs: "impact sweep of 14" or, with an
  // ensemble, its points times the runs of each, "impact sweep of 14 x 3".
  std::string kind_label;
  // The browser's group: the kind's (kind.hpp), "sweeps" for any sweep,
  // "broken" for a recipe that does not load.
  std::string group;
  std::string problem;  // a recipe that does not load: its first problem
};

// The .toml files of `dir`, sorted by name; nullopt (and the reason in
// `error`) when the folder cannot be read.
std::optional<std::vector<RecipeListing>> list_recipes(const std::filesystem::path& dir, std::string* error);

// The groups in the order the browser lists them.
const std::vector<std::string>& browser_groups();

// Prints one line per recipe of `dir`: file, kind, description (or why it
// does not load). False, with a message on stderr, if the folder cannot be read.
bool print_recipe_list(const std::filesystem::path& dir);

}  // namespace crater::runs
