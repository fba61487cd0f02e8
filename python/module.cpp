// crater._core: the compiled half of the Python package `crater`
// (python/crater/__init__.py is the other; docs/python.md the reference).
#include "python/bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "crater's C++ core for Python: recipes, runs, worlds to step, bed files (docs/python.md)";
  crater::python::bind_errors(m);
  crater::python::bind_recipe(m);
  crater::python::bind_run(m);
  crater::python::bind_world(m);
  crater::python::bind_bed(m);
}
