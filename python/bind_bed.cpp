// crater.read_bed: a .bed file through the C++ loader (sim::read_bed_file,
// every check of sim/io/bed_file.hpp), its arrays ordered by particle id.
#include <filesystem>

#include "python/bindings.hpp"
#include "python/id_order.hpp"
#include "sim/io/bed_file.hpp"

namespace crater::python {

namespace py = pybind11;

void bind_bed(py::module_& m) {
  m.def(
      "read_bed",
      [](const std::filesystem::path& path) {
        const sim::BedFile bed = sim::read_bed_file(path.string());
        py::dict d = particle_arrays(bed.state.particles);
        const auto m_springs = static_cast<py::ssize_t>(bed.state.springs.size());
        py::array_t<std::uint32_t> pairs({m_springs, py::ssize_t{2}});
        py::array_t<double> xi(m_springs);
        for (std::size_t k = 0; k < bed.state.springs.size(); ++k) {
          pairs.mutable_data()[2 * k] = bed.state.springs[k].id_a;
          pairs.mutable_data()[2 * k + 1] = bed.state.springs[k].id_b;
          xi.mutable_data()[k] = bed.state.springs[k].xi;
        }
        py::dict springs;
        springs["ids"] = pairs;
        springs["xi"] = xi;
        d["springs"] = springs;
        py::dict box;
        box["periodic_x"] = bed.box.periodic_x;
        box["x_min"] = bed.box.x_min;
        box["width"] = bed.box.width;
        d["box"] = box;
        d["time"] = bed.state.time;
        d["steps"] = bed.state.steps;
        d["preparation"] = bed.preparation;
        d["summary"] = bed.summary;
        return d;
      },
      py::arg("path"),
      "sim::read_bed_file: a dict of the file's arrays ordered by particle id, its springs, box,\n"
      "clock and texts; a corrupt file raises crater.BedFileError with the loader's message.");
}

}  // namespace crater::python
