// crater.Recipe and the loader under crater.load_recipe: the command line's
// loader (recipe::load_recipe), so a recipe is checked and refused exactly
// as `crater run` and `crater check` check and refuse it.
#include <string>

#include "python/bindings.hpp"

namespace crater::python {

namespace py = pybind11;

LoadedRecipe recipe_from(const py::object& recipe_or_path, const py::object& set) {
  if (py::isinstance<LoadedRecipe>(recipe_or_path) && set.is_none()) return recipe_or_path.cast<LoadedRecipe>();
  // A path, or a recipe to load again with more overrides: crater.load_recipe
  // turns `set` (a dict or a list) into the command line's key=value strings.
  return py::module_::import("crater").attr("load_recipe")(recipe_or_path, py::arg("set") = set).cast<LoadedRecipe>();
}

void bind_recipe(py::module_& m) {
  py::class_<LoadedRecipe>(m, "Recipe",
                           "A recipe as `crater run` reads it: checked against the schema, defaults filled in.\n"
                           "Made by crater.load_recipe.")
      .def_property_readonly("name", [](const LoadedRecipe& l) { return l.recipe->name; })
      .def_property_readonly("kind", [](const LoadedRecipe& l) { return recipe::to_string(l.recipe->kind); },
                             "\"bed\", \"impact\", \"poncelet\", \"crosscheck\" or \"box2d_crosscheck\"")
      .def_property_readonly("path", [](const LoadedRecipe& l) { return l.recipe->path; })
      .def_property_readonly("description", [](const LoadedRecipe& l) { return l.recipe->description; })
      .def_property_readonly("overrides", [](const LoadedRecipe& l) { return l.overrides; },
                             "the key=value overrides it was loaded with, as --set takes them")
      .def_property_readonly("sweep_points", [](const LoadedRecipe& l) { return l.recipe->sweep.points.size(); },
                             "runs of its [sweep] (0: a single run)")
      .def_property_readonly(
          "resolved", [](const LoadedRecipe& l) { return recipe::resolved_toml(*l.recipe); },
          "every key with its value, defaults filled in: the text of the run folder's recipe.resolved.toml")
      .def("__repr__", [](const LoadedRecipe& l) {
        return "Recipe(name='" + l.recipe->name + "', kind='" + recipe::to_string(l.recipe->kind) + "', path='" +
               l.recipe->path + "')";
      });
  m.def(
      "load_recipe",
      [](const std::string& path, const std::vector<std::string>& overrides, bool force) {
        recipe::allow_long_runs(force);
        return LoadedRecipe{std::make_shared<const recipe::Recipe>(recipe::load_recipe(path, overrides)), overrides};
      },
      py::arg("path"), py::arg("overrides"), py::arg("force") = false,
      "recipe::load_recipe: overrides as --set strings; raises crater.RecipeError");
}

}  // namespace crater::python
