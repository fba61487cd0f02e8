#include "render/colouring.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "render/photoelastic.hpp"
#include "sim/analysis/coarse_grain.hpp"
#include "sim/core/contact_walk.hpp"
#include "sim/protocols/bed_structure.hpp"

namespace crater::render {

namespace {

struct Stop {
  double t;
  double r, g, b;
};

// Viridis sampled every 0.1 (matplotlib's table).
constexpr std::array<Stop, 11> kViridis{{{0.0, 68, 1, 84},
                                         {0.1, 72, 36, 117},
                                         {0.2, 65, 68, 135},
                                         {0.3, 53, 95, 141},
                                         {0.4, 42, 120, 142},
                                         {0.5, 33, 145, 140},
                                         {0.6, 34, 168, 132},
                                         {0.7, 68, 191, 112},
                                         {0.8, 122, 209, 81},
                                         {0.9, 189, 223, 38},
                                         {1.0, 253, 231, 37}}};

// Pale warm grey → orange → dark red → near-black.
constexpr std::array<Stop, 5> kForce{{{0.0, 222, 212, 196},
                                      {0.3, 238, 160, 70},
                                      {0.6, 196, 62, 28},
                                      {0.85, 110, 22, 12},
                                      {1.0, 30, 10, 6}}};

std::uint8_t channel(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

template <std::size_t N>
Rgba lookup(const std::array<Stop, N>& table, double t) {
  if (!(t > 0.0)) t = 0.0;  // also catches NaN
  if (t > 1.0) t = 1.0;
  std::size_t k = 1;
  while (k + 1 < N && table[k].t < t) ++k;
  const Stop& a = table[k - 1];
  const Stop& b = table[k];
  const double u = (t - a.t) / (b.t - a.t);
  return {channel(a.r + u * (b.r - a.r)), channel(a.g + u * (b.g - a.g)),
          channel(a.b + u * (b.b - a.b)), 255};
}

double ratio(double v, double max) { return max > 0.0 ? v / max : 0.0; }

// The coarse-grained pressure (or shear stress) at each particle's centre:
// the value of the cell it lies in, on a grid covering the bed.
std::vector<double> stress_at_grains(const sim::World& world, bool pressure) {
  sim::CgSpec spec = sim::covering_spec(world, sim::CgKernel::Gaussian, kFieldWidth);
  spec.threads = world.threads();
  const sim::CgFields f = sim::compute_fields(world, spec);
  const std::vector<double>& field = pressure ? f.pressure : f.shear;
  const sim::Particles& p = world.particles();
  const sim::Box& box = world.config().box;
  std::vector<double> out(p.size(), 0.0);
  if (f.nx == 0 || f.ny == 0) return out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = box.periodic_x ? box.wrap_x(p.x[i]) : p.x[i];
    const auto col = static_cast<long>(std::floor((x - f.x0) / f.hx));
    const auto row = static_cast<long>(std::floor((p.y[i] - f.y0) / f.hy));
    const auto ci = static_cast<std::size_t>(std::clamp(col, 0L, static_cast<long>(f.nx) - 1));
    const auto cj = static_cast<std::size_t>(std::clamp(row, 0L, static_cast<long>(f.ny) - 1));
    out[i] = field[f.index(ci, cj)];
  }
  return out;
}

// Crossed polarisers: black where there is no stress difference, then the
// warm white of the experiments' light.
Rgba photoelastic_colour(double intensity) {
  const double t = std::clamp(intensity, 0.0, 1.0);
  return {channel(255.0 * t), channel(250.0 * t), channel(225.0 * t), 255};
}

}  // namespace

Rgba band_colour(double x_initial, double x_min, double band_width, double period) {
  if (!(band_width > 0.0)) return kBandLight;
  double u = x_initial - x_min;
  if (period > 0.0) {
    u -= period * std::floor(u / period);
    if (u >= period) u = 0.0;
  }
  const double k = std::floor(u / band_width);
  const double odd = k - 2.0 * std::floor(0.5 * k);  // 0 or 1, also for k < 0
  return odd != 0.0 ? kBandDark : kBandLight;
}

Rgba speed_colour(double speed, double max) { return lookup(kViridis, ratio(speed, max)); }

Rgba force_colour(double f, double max) { return lookup(kForce, ratio(f, max)); }

double auto_speed_max(const sim::World& world) {
  const sim::Particles& p = world.particles();
  std::vector<double> speeds;
  speeds.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Grain) speeds.push_back(std::hypot(p.vx[i], p.vy[i]));
  if (speeds.empty()) return 1.0;
  // Nearest rank: the smallest speed with at least 99% of the grains at or below it.
  const auto n = static_cast<double>(speeds.size());
  const auto k = static_cast<std::ptrdiff_t>(std::max(0.0, std::ceil(0.99 * n) - 1.0));
  std::nth_element(speeds.begin(), speeds.begin() + k, speeds.end());
  double v = speeds[static_cast<std::size_t>(k)];
  if (!(v > 0.0)) v = *std::max_element(speeds.begin(), speeds.end());
  return v > 0.0 ? v : 1.0;
}

double auto_force_max(const sim::World& world) {
  std::vector<Contact> contacts;
  contact_forces(world, contacts);
  return robust_force_max(world.particles(), contacts);
}

bool touches_ball(const sim::Particles& p, const Contact& c) {
  return p.kind[c.i] == sim::Kind::Projectile || p.kind[c.j] == sim::Kind::Projectile;
}

double robust_force_max(const sim::Particles& p, const std::vector<Contact>& contacts) {
  std::vector<double> f;
  f.reserve(contacts.size());
  for (const Contact& c : contacts)
    if (!touches_ball(p, c)) f.push_back(c.fn);
  return robust_top(std::move(f));
}

double robust_top(std::vector<double> values) {
  if (values.empty()) return 1.0;
  double top = 0.0;
  if (values.size() < 100) {
    top = *std::max_element(values.begin(), values.end());
  } else {
    const auto k = static_cast<std::ptrdiff_t>(std::ceil(kForcePercentile * static_cast<double>(values.size())) - 1.0);
    std::nth_element(values.begin(), values.begin() + k, values.end());
    top = values[static_cast<std::size_t>(k)];
  }
  return top > 0.0 ? top : 1.0;
}

const char* mode_name(ColourMode mode) {
  switch (mode) {
    case ColourMode::InitialX: return "initial_x";
    case ColourMode::Speed: return "speed";
    case ColourMode::Force: return "force";
    case ColourMode::LocalPacking: return "packing";
    case ColourMode::Coordination: return "coordination";
    case ColourMode::Psi6: return "psi6";
    case ColourMode::Overlap: return "overlap";
    case ColourMode::Photoelastic: return "photoelastic";
    case ColourMode::Pressure: return "pressure";
    case ColourMode::Shear: return "shear";
  }
  return "initial_x";
}

std::optional<ColourMode> parse_mode(const std::string& name) {
  for (ColourMode m : {ColourMode::InitialX, ColourMode::Speed, ColourMode::Force, ColourMode::LocalPacking,
                       ColourMode::Coordination, ColourMode::Psi6, ColourMode::Overlap, ColourMode::Photoelastic,
                       ColourMode::Pressure, ColourMode::Shear})
    if (name == mode_name(m)) return m;
  return std::nullopt;
}

std::string mode_label(ColourMode mode) {
  switch (mode) {
    case ColourMode::InitialX: return "initial x";
    case ColourMode::Speed: return "speed  [(g d_g)^1/2]";
    case ColourMode::Force: return "normal force  [m_g g]";
    case ColourMode::LocalPacking: return "local packing fraction";
    case ColourMode::Coordination: return "contacts (magenta: rattler)";
    case ColourMode::Psi6: return "|psi6|  bond order";
    case ColourMode::Overlap: return "deepest overlap  [d_g]";
    case ColourMode::Photoelastic: return "photoelastic: s1 - s2 of each disk  [m_g g/d_g]";
    case ColourMode::Pressure: return "pressure P, coarse-grained (w = 2)  [m_g g/d_g]";
    case ColourMode::Shear: return "shear stress tau, coarse-grained (w = 2)  [m_g g/d_g]";
  }
  return "";
}

bool is_structure_mode(ColourMode mode) {
  return mode == ColourMode::LocalPacking || mode == ColourMode::Coordination || mode == ColourMode::Psi6 ||
         mode == ColourMode::Overlap;
}

ColourContext make_colour_context(const sim::World& world, ColourMode mode, double band_width,
                                  double speed_max, double overlap_max) {
  const sim::Box& box = world.config().box;
  ColourContext c;
  c.mode = mode;
  c.band_width = band_width;
  c.x_min = box.x_min;
  c.period = box.periodic_x && box.width > 0.0 ? box.width : 0.0;
  c.speed_max = 1.0;
  if (mode == ColourMode::Speed) c.speed_max = speed_max > 0.0 ? speed_max : auto_speed_max(world);
  if (mode == ColourMode::Pressure || mode == ColourMode::Shear) {
    c.values = stress_at_grains(world, mode == ColourMode::Pressure);
    c.value_max = robust_stress_top(world.particles(), c.values);
    return c;
  }
  if (mode == ColourMode::Photoelastic) {
    std::vector<Contact> contacts;
    contact_forces(world, contacts);
    c.values = stress_difference(world.particles(), contacts);
    c.value_max = robust_stress_top(world.particles(), c.values);
    return c;
  }
  if (!is_structure_mode(mode)) return c;
  const sim::GrainStructure g = sim::grain_structure(world.particles(), box, world.threads());
  switch (mode) {
    case ColourMode::LocalPacking:
      c.values = g.local_packing;
      c.value_max = kPackingHigh;
      break;
    case ColourMode::Coordination:
      c.values.assign(g.contacts.begin(), g.contacts.end());
      c.value_max = kCoordinationTop;
      break;
    case ColourMode::Psi6:
      c.values = g.psi6;
      c.value_max = 1.0;
      break;
    default: {  // Overlap
      c.values = g.overlap;
      double top = 0.0;
      for (std::size_t i = 0; i < c.values.size(); ++i)
        if (world.particles().kind[i] == sim::Kind::Grain) top = std::max(top, c.values[i]);
      c.value_max = overlap_max > 0.0 ? overlap_max : top > 0.0 ? top : 1.0;
    }
  }
  return c;
}

ColourRange colour_range(const ColourContext& c) {
  switch (c.mode) {
    case ColourMode::Speed: return {0.0, c.speed_max};
    case ColourMode::LocalPacking: return {kPackingLow, kPackingHigh};
    case ColourMode::Coordination: return {0.0, static_cast<double>(kCoordinationTop)};
    case ColourMode::Psi6: return {0.0, 1.0};
    case ColourMode::Overlap:
    case ColourMode::Photoelastic:
    case ColourMode::Pressure:
    case ColourMode::Shear: return {0.0, c.value_max};
    default: return {};
  }
}

namespace {
// Contacts 0..kCoordinationTop: rattlers apart, then one viridis colour per count from 2 up.
Rgba coordination_colour(double contacts) {
  if (contacts < sim::kRattlerContacts) return kRattlerColour;
  const double span = kCoordinationTop - sim::kRattlerContacts;
  return speed_colour(std::min(contacts, static_cast<double>(kCoordinationTop)) - sim::kRattlerContacts, span);
}
}  // namespace

Rgba colour_of(const sim::Particles& p, std::size_t i, const ColourContext& c) {
  switch (p.kind[i]) {
    case sim::Kind::Fixed: return kFixedColour;
    case sim::Kind::Projectile: return kProjectileColour;
    case sim::Kind::Wall: return kWallColour;
    case sim::Kind::Grain: break;
  }
  const double v = i < c.values.size() ? c.values[i] : 0.0;
  switch (c.mode) {
    case ColourMode::InitialX: return band_colour(p.x_initial[i], c.x_min, c.band_width, c.period);
    case ColourMode::Speed: return speed_colour(std::hypot(p.vx[i], p.vy[i]), c.speed_max);
    case ColourMode::Force: return kForceModeGrain;
    case ColourMode::LocalPacking: return speed_colour(v - kPackingLow, kPackingHigh - kPackingLow);
    case ColourMode::Coordination: return coordination_colour(v);
    case ColourMode::Psi6: return force_colour(v, 1.0);
    case ColourMode::Overlap: return force_colour(v, c.value_max);
    case ColourMode::Photoelastic: return photoelastic_colour(photoelastic_intensity(v, c.value_max));
    case ColourMode::Pressure:
    case ColourMode::Shear: return force_colour(v, c.value_max);
  }
  return kBandLight;
}

std::vector<Rgba> colour_bar(ColourMode mode, int steps) {
  std::vector<Rgba> out;
  if (steps <= 0) return out;
  out.reserve(static_cast<std::size_t>(steps));
  for (int s = 0; s < steps; ++s) {
    const double t = steps == 1 ? 0.0 : static_cast<double>(s) / (steps - 1);
    switch (mode) {
      case ColourMode::InitialX: out.push_back(s % 2 == 0 ? kBandLight : kBandDark); break;
      case ColourMode::Speed:
      case ColourMode::LocalPacking: out.push_back(speed_colour(t, 1.0)); break;
      case ColourMode::Force:
      case ColourMode::Psi6:
      case ColourMode::Overlap: out.push_back(force_colour(t, 1.0)); break;
      case ColourMode::Coordination: out.push_back(coordination_colour(t * kCoordinationTop)); break;
      case ColourMode::Photoelastic: out.push_back(photoelastic_colour(photoelastic_intensity(t, 1.0))); break;
      case ColourMode::Pressure:
      case ColourMode::Shear: out.push_back(force_colour(t, 1.0)); break;
    }
  }
  return out;
}

void contact_forces(const sim::World& world, std::vector<Contact>& out) {
  out.clear();
  sim::for_each_contact(world, [&](const sim::ListedPair& c) {
    out.push_back({c.i, c.j, c.dx, c.dy, c.elastic_normal_force()});
  });
}

}  // namespace crater::render
