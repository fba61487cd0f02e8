// The C++ half of crater.run: runs::run_recipe, the function `crater run`
// calls, with Ctrl-C asking the run to stop (StopOnSigint) and the GIL
// released while it runs. crater/running.py turns its outcome into a
// Result or an exception.
#include <filesystem>
#include <string>

#include "python/bindings.hpp"
#include "python/stop_on_sigint.hpp"
#include "workbench/runs/run_recipe.hpp"

namespace crater::python {

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {
const char* end_name(runs::RunEnd end) {
  switch (end) {
    case runs::RunEnd::Finished: return "finished";
    case runs::RunEnd::Interrupted: return "interrupted";
    case runs::RunEnd::Failed: return "failed";
  }
  return "unknown";
}
}  // namespace

void bind_run(py::module_& m) {
  m.def(
      "run_recipe",
      [](const LoadedRecipe& loaded, const py::object& out, bool overwrite, const py::object& cache) {
        const recipe::Recipe& r = *loaded.recipe;
        if (!r.sweep.points.empty())
          throw recipe::RecipeError({r.path + ": a recipe with a [sweep] (" + std::to_string(r.sweep.points.size()) +
                                     " runs) runs with `crater run`, which runs them in parallel and resumes them; "
                                     "crater.run runs one recipe"});
        runs::RecipeRunRequest request;
        request.out = out.is_none() ? runs::default_run_folder(r) : out.cast<fs::path>();
        request.overwrite = overwrite;
        request.cache_dir = cache.is_none() ? runs::default_cache_dir() : cache.cast<fs::path>();
        runs::RecipeRunOutcome outcome;
        {
          py::gil_scoped_release unlocked;
          const StopOnSigint ctrl_c;
          outcome = runs::run_recipe(r, request);
        }
        return py::make_tuple(end_name(outcome.end), outcome.folder, outcome.message);
      },
      py::arg("recipe"), py::arg("out"), py::arg("overwrite"), py::arg("cache"),
      "runs::run_recipe: returns (end, folder, message), end one of 'finished', 'interrupted', 'failed'");
}

}  // namespace crater::python
