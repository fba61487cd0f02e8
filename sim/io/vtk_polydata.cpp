#include "sim/io/vtk_polydata.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "sim/core/contact_walk.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/vtk_appended.hpp"

namespace crater::sim {

namespace {

std::string file_text(const std::string& piece, const std::string& body, const AppendedArrays& arrays) {
  std::string out;
  out.reserve(piece.size() + body.size() + arrays.size() + 256);
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<PolyData>\n";
  out += piece;
  out += body;
  out += "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  arrays.append_to(out);
  out += "\n</AppendedData>\n</VTKFile>\n";
  return out;
}

}  // namespace

void write_particles_vtp(const std::string& path, const World& world, const std::vector<ParticleField>& extra) {
  const Particles& p = world.particles();
  const std::size_t n = p.size();
  std::vector<double> points(3 * n, 0.0), velocity(3 * n, 0.0), speed(n);
  std::vector<std::uint8_t> kind(n);
  std::vector<std::int32_t> coordination(n, 0);
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    points[3 * i] = p.x[i];
    points[3 * i + 1] = p.y[i];
    velocity[3 * i] = p.vx[i];
    velocity[3 * i + 1] = p.vy[i];
    speed[i] = std::hypot(p.vx[i], p.vy[i]);
    kind[i] = static_cast<std::uint8_t>(p.kind[i]);
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  for_each_contact(world, [&](const ListedPair& c) {
    ++coordination[c.i];
    ++coordination[c.j];
  });
  AppendedArrays a;
  std::string body = "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  body += a.add("radius", 1, p.radius);
  body += a.add("velocity", 3, velocity);
  body += a.add("spin", 1, p.omega);
  body += a.add("x_initial", 1, p.x_initial);
  body += a.add("speed", 1, speed);
  body += a.add("kind", 1, kind);
  body += a.add("id", 1, p.id);
  body += a.add("coordination", 1, coordination);
  for (const ParticleField& f : extra)
    if (f.values && f.values->size() == n) body += a.add(f.name, 1, *f.values);
  body += "</PointData>\n<Points>\n" + a.add("Points", 3, points) + "</Points>\n";
  body += "<Verts>\n" + a.add("connectivity", 1, connectivity) + a.add("offsets", 1, offsets) + "</Verts>\n";
  const std::string piece = fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" "
                                        "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                                        n, n);
  write_file_atomic(path, file_text(piece, body, a));
}

void write_contacts_vtp(const std::string& path, const World& world) {
  const Particles& p = world.particles();
  std::vector<double> points, normal, tangential, overlap;
  std::vector<std::uint8_t> cls;
  // Counted first (the walk is cheap): every array is sized once.
  std::size_t touching = 0;
  for_each_contact(world, [&](const ListedPair&) { ++touching; });
  points.reserve(6 * touching);
  for (auto* v : {&normal, &tangential, &overlap}) v->reserve(touching);
  cls.reserve(touching);
  for_each_contact(world, [&](const ListedPair& c) {
    points.insert(points.end(), {p.x[c.i], p.y[c.i], 0.0, p.x[c.i] + c.dx, p.y[c.i] + c.dy, 0.0});
    const double fn = c.elastic_normal_force();
    normal.push_back(fn);
    tangential.push_back(c.capped_tangential_force());
    overlap.push_back(c.overlap);
    cls.push_back(static_cast<std::uint8_t>(c.cls));
  });
  const std::size_t lines = normal.size();
  std::vector<std::int64_t> connectivity(2 * lines), offsets(lines);
  for (std::size_t k = 0; k < lines; ++k) {
    connectivity[2 * k] = static_cast<std::int64_t>(2 * k);
    connectivity[2 * k + 1] = static_cast<std::int64_t>(2 * k + 1);
    offsets[k] = static_cast<std::int64_t>(2 * k + 2);
  }
  AppendedArrays a;
  std::string body = "<CellData Scalars=\"normal_force\">\n";
  body += a.add("normal_force", 1, normal);
  body += a.add("tangential_force", 1, tangential);
  body += a.add("overlap", 1, overlap);
  body += a.add("class", 1, cls);
  body += "</CellData>\n<Points>\n" + a.add("Points", 3, points) + "</Points>\n";
  body += "<Lines>\n" + a.add("connectivity", 1, connectivity) + a.add("offsets", 1, offsets) + "</Lines>\n";
  const std::string piece = fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
                                        "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                                        2 * lines, lines);
  write_file_atomic(path, file_text(piece, body, a));
}

void PvdCollection::add(double time, const std::string& file) {
  entries_.emplace_back(time, file);
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                    "<Collection>\n";
  for (const auto& [t, f] : entries_)
    out += fmt::format("<DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, f);
  out += "</Collection>\n</VTKFile>\n";
  write_file_atomic(path_, out);
}

}  // namespace crater::sim
