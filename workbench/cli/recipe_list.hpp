#pragma once
#include <string>

namespace crater::cli {
// Prints one line per recipe in `dir`: file, name, kind and description.
// Recipes that do not load are listed with their first problem. Returns false
// if the folder cannot be read.
bool print_recipe_list(const std::string& dir);
}  // namespace crater::cli
