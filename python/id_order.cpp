#include "python/id_order.hpp"

#include <cstddef>
#include <stdexcept>

namespace crater::python {

namespace py = pybind11;

std::vector<std::uint32_t> index_of_ids(const sim::Particles& p) {
  std::vector<std::uint32_t> index(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.id[i] >= p.size()) throw std::logic_error("particle ids are not 0..n-1");
    index[p.id[i]] = static_cast<std::uint32_t>(i);
  }
  return index;
}

namespace {
template <class T>
py::array_t<T> column(const std::vector<T>& v, const std::vector<std::uint32_t>& index) {
  py::array_t<T> out(static_cast<py::ssize_t>(index.size()));
  T* o = out.mutable_data();
  for (std::size_t k = 0; k < index.size(); ++k) o[k] = v[index[k]];
  return out;
}

py::array_t<double> two_columns(const std::vector<double>& a, const std::vector<double>& b,
                                const std::vector<std::uint32_t>& index) {
  py::array_t<double> out({static_cast<py::ssize_t>(index.size()), py::ssize_t{2}});
  double* o = out.mutable_data();
  for (std::size_t k = 0; k < index.size(); ++k) {
    o[2 * k] = a[index[k]];
    o[2 * k + 1] = b[index[k]];
  }
  return out;
}
}  // namespace

py::dict particle_arrays(const sim::Particles& p) {
  const std::vector<std::uint32_t> index = index_of_ids(p);
  py::dict d;
  d["positions"] = two_columns(p.x, p.y, index);
  d["velocities"] = two_columns(p.vx, p.vy, index);
  d["radii"] = column(p.radius, index);
  d["angles"] = column(p.theta, index);
  d["spins"] = column(p.omega, index);
  d["forces"] = two_columns(p.fx, p.fy, index);
  d["torques"] = column(p.torque, index);
  d["masses"] = column(p.mass, index);
  d["x_initial"] = column(p.x_initial, index);
  py::array_t<std::uint8_t> kinds(static_cast<py::ssize_t>(index.size()));
  for (std::size_t k = 0; k < index.size(); ++k) kinds.mutable_data()[k] = static_cast<std::uint8_t>(p.kind[index[k]]);
  d["kinds"] = kinds;
  d["ids"] = column(p.id, index);
  return d;
}

}  // namespace crater::python
