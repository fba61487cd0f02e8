#include "sim/io/lammps_bed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>

#include "sim/core/world.hpp"
#include "sim/core/fixed_row.hpp"

namespace crater::sim {

namespace {

constexpr const char* kTitleStart = "crater scene";
constexpr const char* kTypesLegend = "atom types 1 grain, 2 fixed, 3 projectile";

std::string format(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

// What each atom type becomes, checked against the file's types.
std::vector<Kind> kinds_of_types(const LammpsData& d, const LammpsImportOptions& o, const std::string& source) {
  std::vector<Kind> kind(static_cast<std::size_t>(d.atom_types) + 1, Kind::Grain);
  std::set<int> named;
  const auto mark = [&](const std::vector<int>& types, Kind k, const char* option) {
    for (int t : types) {
      if (t < 1 || t > d.atom_types)
        throw LammpsDataError(source + ": " + option + " " + std::to_string(t) + ": the file has atom types 1.." +
                              std::to_string(d.atom_types));
      if (!named.insert(t).second)
        throw LammpsDataError(source + ": atom type " + std::to_string(t) + " is named twice (fixed and projectile)");
      kind[static_cast<std::size_t>(t)] = k;
    }
  };
  mark(o.fixed_types, Kind::Fixed, "fixed type");
  mark(o.projectile_types, Kind::Projectile, "projectile type");
  return kind;
}

// The x flag of a "p m p" boundary: periodic or refused.
void require_periodic_x(const std::string& boundary, const std::string& source, std::vector<std::string>& report,
                        double width) {
  if (boundary.empty()) {
    report.push_back("boundary: the data file does not record it; x is taken as periodic with period xhi - xlo = " +
                     format("%.17g", width));
    return;
  }
  if (boundary.rfind("p ", 0) != 0)
    throw LammpsDataError(source + ": boundary " + boundary +
                          ": x is not periodic; a crater bed is periodic in x (LAMMPS boundary p m p)");
  report.push_back("boundary " + boundary + ": x periodic with period " + format("%.17g", width));
}

}  // namespace

int lammps_type(Kind k) {
  switch (k) {
    case Kind::Grain:
      return kLammpsGrainType;
    case Kind::Fixed:
      return kLammpsFixedType;
    case Kind::Projectile:
      return kLammpsProjectileType;
    case Kind::Wall:
      break;
  }
  throw std::invalid_argument(
      "a wall grain (a driven rigid wall of the bed preparation) has no LAMMPS counterpart in the exported deck");
}

std::string crater_lammps_title(const Box& box) {
  return std::string(kTitleStart) + ": boundary " + (box.periodic_x ? "p" : "m") + " m p; " + kTypesLegend +
         "; 2d, units d_g m_g g, density = mass/area";
}

bool crater_types_in(const LammpsData& data) {
  return data.title.rfind(kTitleStart, 0) == 0 && data.title.find(kTypesLegend) != std::string::npos;
}

LammpsBounds lammps_bounds(const Particles& p, const Box& box) {
  double ylo = HUGE_VAL, yhi = -HUGE_VAL, xlo = HUGE_VAL, xhi = -HUGE_VAL;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ylo = std::min(ylo, p.y[i] - p.radius[i]);
    yhi = std::max(yhi, p.y[i] + p.radius[i]);
    xlo = std::min(xlo, p.x[i] - p.radius[i]);
    xhi = std::max(xhi, p.x[i] + p.radius[i]);
  }
  if (p.size() == 0) ylo = xlo = 0.0, yhi = xhi = 1.0;
  // A periodic box is the period itself; an open one encloses the particles.
  return {box.periodic_x ? box.x_min : xlo - 1.0, box.periodic_x ? box.x_min + box.width : xhi + 1.0, ylo - 1.0,
          yhi + 1.0};
}

LammpsData lammps_data_of(const Particles& p, const Box& box) {
  LammpsData d;
  d.title = crater_lammps_title(box);
  d.boundary = box.periodic_x ? "p m p" : "m m p";
  d.atom_types = kLammpsTypes;
  const LammpsBounds b = lammps_bounds(p, box);
  d.xlo = b.xlo, d.xhi = b.xhi, d.ylo = b.ylo, d.yhi = b.yhi;
  d.has_velocities = true;
  d.atoms.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    LammpsAtom a;
    a.id = static_cast<std::int64_t>(p.id[i]) + 1;
    a.type = lammps_type(p.kind[i]);
    a.diameter = 2.0 * p.radius[i];
    a.density = p.mass[i] / (std::numbers::pi * p.radius[i] * p.radius[i]);
    a.x = p.x[i];
    a.y = p.y[i];
    a.vx = p.vx[i];
    a.vy = p.vy[i];
    a.omega = p.omega[i];
    d.atoms.push_back(a);
  }
  return d;
}

LammpsImport bed_from_lammps(const LammpsData& d, const LammpsImportOptions& o, const std::string& source) {
  LammpsImport out;
  std::vector<std::string>& report = out.report;
  const double width = d.xhi - d.xlo;
  require_periodic_x(o.boundary.empty() ? d.boundary : o.boundary, source, report, width);
  const std::vector<Kind> kind_of = kinds_of_types(d, o, source);
  if (o.floor_y && !(o.floor_diameter > 0.0 && std::isfinite(o.floor_diameter)))
    throw LammpsDataError(source + ": floor diameter " + format("%g", o.floor_diameter) + ": must be > 0");

  WorldConfig cfg;
  cfg.box = Box{true, d.xlo, width};
  World world(cfg);
  // crater's ids are the ranks of the atom ids, so a file crater wrote (ids
  // = particle id + 1) comes back with the very same ids and order.
  std::vector<std::int64_t> sorted_ids;
  for (const LammpsAtom& a : d.atoms) sorted_ids.push_back(a.id);
  std::sort(sorted_ids.begin(), sorted_ids.end());
  std::map<int, std::size_t> per_type;
  std::set<double> grain_densities;
  for (const LammpsAtom& a : d.atoms) {
    const Kind k = kind_of[static_cast<std::size_t>(a.type)];
    if (o.floor_y && k != Kind::Fixed && a.y < *o.floor_y)
      throw LammpsDataError(source + ": atom " + std::to_string(a.id) + " (y = " + format("%.17g", a.y) +
                            ") has its centre below the floor wall at y = " + format("%.17g", *o.floor_y));
    // (ids: the row of a floor wall, added after, takes the next ones)
    const std::size_t i = world.add(k, a.x + a.image_x * width, a.y, 0.5 * a.diameter, a.density);
    Particles& p = world.particles();
    p.id[i] = static_cast<std::uint32_t>(std::lower_bound(sorted_ids.begin(), sorted_ids.end(), a.id) -
                                         sorted_ids.begin());
    if (o.keep_velocities && d.has_velocities && !is_immobile(k)) {
      p.vx[i] = a.vx;
      p.vy[i] = a.vy;
      p.omega[i] = a.omega;
    }
    ++per_type[a.type];
    if (k == Kind::Grain) grain_densities.insert(a.density);
  }
  for (const auto& [type, count] : per_type) {
    const Kind k = kind_of[static_cast<std::size_t>(type)];
    report.push_back("atom type " + std::to_string(type) + ": " + std::to_string(count) + " atoms -> " +
                     (k == Kind::Fixed ? "fixed grains" : k == Kind::Projectile ? "the projectile" : "free grains"));
  }
  if (!grain_densities.empty()) {
    const double lo = *grain_densities.begin(), hi = *grain_densities.rbegin();
    const bool crater_unit = std::fabs(lo / kGrainDensity - 1.0) < 1e-12 && std::fabs(hi / kGrainDensity - 1.0) < 1e-12;
    report.push_back(crater_unit
                         ? "density: mass/area 4/pi for every grain, crater's unit (a grain of diameter 1 has mass 1)"
                         : "density (mass/area) of the grains in [" + format("%.17g", lo) + ", " +
                               format("%.17g", hi) +
                               "], not crater's 4/pi: masses kept as given (m = density pi r^2); crater's unit of "
                               "mass is then not the mass of a d = 1 grain, and an impact's rho_g is the bed's "
                               "packing times this density");
  }
  if (o.floor_y) {
    const std::size_t before = world.particles().size();
    add_fixed_row(world, *o.floor_y - 0.5 * o.floor_diameter, o.floor_diameter);
    report.push_back("floor: the wall at y = " + format("%.17g", *o.floor_y) + " became " +
                     std::to_string(world.particles().size() - before) + " fixed grains of diameter " +
                     format("%g", o.floor_diameter) + ", tops at the wall");
  }
  report.push_back(o.keep_velocities && d.has_velocities ? "velocities: from the Velocities section"
                   : d.has_velocities                     ? "velocities: zero (the Velocities section was ignored)"
                                                          : "velocities: zero (no Velocities section)");
  report.push_back("tangential springs: none (a data file carries no contact history)");

  out.bed.state = world.state();
  out.bed.box = cfg.box;
  out.bed.preparation = "# Imported from the LAMMPS data file " + source + " by crater import lammps\n";
  for (const std::string& line : report) out.bed.preparation += "# " + line + "\n";
  return out;
}

}  // namespace crater::sim
