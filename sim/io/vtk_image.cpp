#include "sim/io/vtk_image.hpp"

#include <fmt/format.h>

#include "sim/io/atomic_file.hpp"
#include "sim/io/vtk_appended.hpp"

namespace crater::sim {

void write_fields_vti(const std::string& path, const CgFields& f) {
  AppendedArrays a;
  std::string body = "<PointData Scalars=\"packing\">\n";
  for (const CgFields::Named& field : f.named()) body += a.add(field.name, 1, *field.values);
  body += "</PointData>\n<CellData>\n</CellData>\n";
  // An empty grid has no extent VTK accepts: "0 -1" is its way to say none.
  const long last_x = static_cast<long>(f.nx) - 1, last_y = static_cast<long>(f.ny) - 1;
  const std::string extent = fmt::format("0 {} 0 {} 0 0", last_x, last_y);
  std::string out;
  out.reserve(body.size() + a.size() + 512);
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  out += fmt::format("<ImageData WholeExtent=\"{}\" Origin=\"{:.17g} {:.17g} 0\" Spacing=\"{:.17g} {:.17g} 1\">\n", extent,
                     f.x(0), f.y(0), f.hx, f.hy);
  out += fmt::format("<Piece Extent=\"{}\">\n", extent);
  out += body;
  out += "</Piece>\n</ImageData>\n<AppendedData encoding=\"raw\">\n_";
  a.append_to(out);
  out += "\n</AppendedData>\n</VTKFile>\n";
  write_file_atomic(path, out);
}

}  // namespace crater::sim
