#include "render/photoelastic.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace crater::render {

namespace {
constexpr double kPi = 3.14159265358979323846;

struct Stress {
  double xx = 0, xy = 0, yy = 0;
};
}  // namespace

std::vector<double> stress_difference(const sim::Particles& p, const std::vector<Contact>& contacts) {
  std::vector<Stress> s(p.size());
  for (const Contact& c : contacts) {
    const double d = std::hypot(c.dx, c.dy);
    if (!(d > 0.0) || !(c.fn > 0.0)) continue;
    const double nx = c.dx / d, ny = c.dy / d;
    // Both disks of the pair carry the force at their own radius to the contact.
    for (const auto& [k, r] : {std::pair{c.i, p.radius[c.i]}, std::pair{c.j, p.radius[c.j]}}) {
      const double w = c.fn * r;
      s[k].xx += w * nx * nx;
      s[k].xy += w * nx * ny;
      s[k].yy += w * ny * ny;
    }
  }
  std::vector<double> out(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double area = kPi * p.radius[i] * p.radius[i];
    if (!(area > 0.0)) continue;
    const double a = (s[i].xx - s[i].yy) / area, b = s[i].xy / area;
    out[i] = std::sqrt(a * a + 4.0 * b * b);
  }
  return out;
}

double robust_stress_top(const sim::Particles& p, const std::vector<double>& dsigma) {
  std::vector<double> v;
  for (std::size_t i = 0; i < p.size() && i < dsigma.size(); ++i)
    if (p.kind[i] == sim::Kind::Grain && dsigma[i] > 0.0) v.push_back(dsigma[i]);
  return robust_top(std::move(v));
}

double photoelastic_intensity(double dsigma, double top) {
  if (!(top > 0.0) || !(dsigma > 0.0)) return 0.0;
  const double s = std::sin(0.5 * kPi * dsigma / top);
  return s * s;
}

}  // namespace crater::render
