// The C++ exceptions a user's input can cause, raised in Python as the
// classes of crater/errors.py (which carry the message exactly as the
// command line prints it, and what else the C++ exception knows).
#include <exception>
#include <string>

#include "python/bindings.hpp"
#include "python/stop_on_sigint.hpp"
#include "sim/core/health_check.hpp"
#include "sim/io/bed_file.hpp"
#include "workbench/files/output_folder.hpp"

namespace crater::python {

namespace py = pybind11;

namespace {
void raise_as(const char* name, const std::string& message, const py::dict& attributes = {}) {
  const py::object cls = py::module_::import("crater.errors").attr(name);
  const py::object error = cls(message);
  for (const auto& [key, value] : attributes) py::setattr(error, key, value);
  PyErr_SetObject(cls.ptr(), error.ptr());
}
}  // namespace

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const recipe::RecipeError& e) {
      py::dict a;
      a["messages"] = e.messages();
      raise_as("RecipeError", e.what(), a);
    } catch (const sim::BedFileError& e) {
      raise_as("BedFileError", e.what());
    } catch (const files::OutputError& e) {
      raise_as("OutputError", e.what());
    } catch (const sim::HealthError& e) {
      py::dict a;
      a["report"] = e.report;
      raise_as("HealthError", e.what(), a);
    } catch (const StopRequested& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
}

}  // namespace crater::python
