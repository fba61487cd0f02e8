#include "sim/core/particles.hpp"

#include <stdexcept>

namespace crater::sim {

std::size_t Particles::add(Kind k, double px, double py, double r, double density) {
  if (!(r > 0.0)) throw std::invalid_argument("particle radius must be positive");
  if (!(density > 0.0)) throw std::invalid_argument("particle density must be positive");
  const std::size_t index = size();
  const double m = density * std::numbers::pi * r * r;
  const double moment = 0.5 * m * r * r;  // uniform disk
  const bool immobile = is_immobile(k);
  x.push_back(px);
  y.push_back(py);
  vx.push_back(0.0);
  vy.push_back(0.0);
  theta.push_back(0.0);
  omega.push_back(0.0);
  fx.push_back(0.0);
  fy.push_back(0.0);
  torque.push_back(0.0);
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(immobile ? 0.0 : 1.0 / m);
  inertia.push_back(moment);
  inv_inertia.push_back(immobile ? 0.0 : 1.0 / moment);
  kind.push_back(k);
  x_initial.push_back(px);
  id.push_back(static_cast<std::uint32_t>(index));
  return index;
}

namespace {
template <class T>
void apply(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t n = 0; n < order.size(); ++n) out[n] = v[order[n]];
  v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  if (order.size() != size()) throw std::invalid_argument("permutation size mismatch");
  select(order);
}

void Particles::select(const std::vector<std::uint32_t>& order) {
  for (auto* v : {&x, &y, &vx, &vy, &theta, &omega, &fx, &fy, &torque, &radius, &mass, &inv_mass,
                  &inertia, &inv_inertia, &x_initial})
    apply(*v, order);
  apply(kind, order);
  apply(id, order);
}

void Particles::reserve(std::size_t n) {
  for (auto* v : {&x, &y, &vx, &vy, &theta, &omega, &fx, &fy, &torque, &radius, &mass, &inv_mass,
                  &inertia, &inv_inertia, &x_initial})
    v->reserve(n);
  kind.reserve(n);
  id.reserve(n);
}

std::size_t Particles::bytes() const {
  const auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return b(x) + b(y) + b(vx) + b(vy) + b(theta) + b(omega) + b(fx) + b(fy) + b(torque) + b(radius) + b(mass) +
         b(inv_mass) + b(inertia) + b(inv_inertia) + b(kind) + b(x_initial) + b(id);
}

}  // namespace crater::sim
