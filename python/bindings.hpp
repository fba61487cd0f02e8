#pragma once
// The parts of the extension crater._core, one a file (bind_*.cpp), which
// module.cpp puts together; and the recipe as the module hands it around.
#include <memory>
#include <string>
#include <vector>

#include "python/pybind.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::python {

// A recipe loaded for Python, with the overrides it was loaded with, so that
// crater.run(recipe, set=...) can load it again with more.
struct LoadedRecipe {
  std::shared_ptr<const recipe::Recipe> recipe;
  std::vector<std::string> overrides;
};

// crater.load_recipe(path, set) when given a path, else the Recipe itself.
LoadedRecipe recipe_from(const pybind11::object& recipe_or_path, const pybind11::object& set);

void bind_errors(pybind11::module_& m);  // C++ exceptions as crater.errors' classes
void bind_recipe(pybind11::module_& m);  // Recipe, load_recipe
void bind_run(pybind11::module_& m);     // run_recipe (crater.run's C++ half)
void bind_world(pybind11::module_& m);   // World
void bind_bed(pybind11::module_& m);     // read_bed

}  // namespace crater::python
