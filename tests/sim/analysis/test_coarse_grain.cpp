// Coarse-grained fields (sim/analysis/coarse_grain.hpp) against physical
// facts on the committed quick bed (1,000 grains, 30 wide, periodic), for
// both kernels:
//  - at rest, −⟨σ_yy⟩_x at a height is the weight above per unit width;
//  - the grid's integral of the contact stress is the virial −Σ f ⊗ r, and
//    that of the packing the grains' area, to rounding;
//  - the packing in the bulk is the bed's measured bulk packing;
//  - in a uniform shear v_x = γ̇ y, ∂V_x/∂y = γ̇;
//  - the contact vectors the stress is built from sum, with gravity, to the
//    force the step applied to each grain.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "sim/analysis/coarse_grain.hpp"
#include "sim/analysis/contact_force.hpp"
#include "sim/analysis/gauss_legendre.hpp"
#include "sim/core/contact_walk.hpp"
#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/surface.hpp"
#include "tests/support/scenes.hpp"

using namespace crater::sim;

namespace {

// The quick bed at rest under the default physics (settled_committed_bed).
const World& settled_bed() {
  static const World w = crater::test::settled_committed_bed("quick_bed");
  return w;
}

struct Case {
  CgKernel kernel;
  double width;
  std::string name;
};
const Case kCases[] = {{CgKernel::Gaussian, 1.0, "gaussian w=1"}, {CgKernel::Lucy, 2.0, "lucy c=2"}};

double row_mean(const CgFields& f, const std::vector<double>& v, std::size_t j) {
  double s = 0.0;
  for (std::size_t i = 0; i < f.nx; ++i) s += v[f.index(i, j)];
  return s / static_cast<double>(f.nx);
}

// The area of the disks between heights lo and hi (each disk's exact share).
double slab_area(const Particles& p, double lo, double hi) {
  const auto below = [](double r, double t) {  // of a disk of radius r, the part below t from its centre
    if (t <= -r) return 0.0;
    if (t >= r) return std::numbers::pi * r * r;
    return r * r * std::acos(-t / r) + t * std::sqrt(r * r - t * t);
  };
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += below(p.radius[i], hi - p.y[i]) - below(p.radius[i], lo - p.y[i]);
  return a;
}

std::size_t row_at(const CgFields& f, double y) { return static_cast<std::size_t>(std::floor((y - f.y0) / f.hy)); }

}  // namespace

TEST(CoarseGrain, VerticalStressCarriesTheWeightAbove) {
  const World& w = settled_bed();
  const Particles& p = w.particles();
  const double width = w.config().box.width, g = w.config().gravity;
  const double floor = floor_top(p), surface = measure_bed(w).surface_height;
  ASSERT_GT(surface - floor, 25.0) << "the quick bed is about 30 deep";
  for (const Case& c : kCases) {
    const CgFields f = compute_fields(w, covering_spec(w, c.kernel, c.width));
    // Heights a few kernel widths (6 d_g) from the floor and from the surface.
    for (double y : {floor + 6.0, floor + 10.0, 0.5 * (floor + surface), surface - 8.0, surface - 6.0}) {
      const std::size_t j = row_at(f, y);
      const double yj = f.y(j);
      double weight = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::Grain && p.y[i] > yj) weight += p.mass[i] * g;
      const double load = -row_mean(f, f.stress_yy, j);
      EXPECT_NEAR(load, weight / width, 0.02 * weight / width) << c.name << " at y = " << yj;
      // Compressed: a positive pressure, and the kinetic part negligible at rest.
      EXPECT_GT(row_mean(f, f.pressure, j), 0.0) << c.name;
      EXPECT_LT(std::abs(row_mean(f, f.kinetic_yy, j)), 1e-3 * load) << c.name;
    }
  }
}

TEST(CoarseGrain, ContactStressIntegratesToTheVirial) {
  const World& w = settled_bed();
  double vxx = 0.0, vxy = 0.0, vyy = 0.0;
  int contacts = 0;
  for_each_contact(w, [&](const ListedPair& c) {
    const ContactVector v = contact_vector(c, w.particles(), w.config().effects);
    vxx -= v.fx * v.rx;
    vxy -= 0.5 * (v.fx * v.ry + v.fy * v.rx);
    vyy -= v.fy * v.ry;
    ++contacts;
  });
  ASSERT_GT(contacts, 1000);
  const double scale = std::abs(vxx) + std::abs(vyy);
  for (const Case& c : kCases) {
    const CgFields f = compute_fields(w, covering_spec(w, c.kernel, c.width));
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (std::size_t k = 0; k < f.size(); ++k) sxx += f.contact_xx[k], sxy += f.contact_xy[k], syy += f.contact_yy[k];
    const double a = f.cell_area();
    EXPECT_NEAR(sxx * a, vxx, 1e-9 * scale) << c.name;
    EXPECT_NEAR(sxy * a, vxy, 1e-9 * scale) << c.name;
    EXPECT_NEAR(syy * a, vyy, 1e-9 * scale) << c.name;
    EXPECT_LT(vxx + vyy, 0.0) << "compressed: the trace of the contact stress is negative";
  }
}

TEST(CoarseGrain, PackingIntegratesToTheGrainsAreaAndMatchesTheBulk) {
  const World& w = settled_bed();
  const Particles& p = w.particles();
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) area += std::numbers::pi * p.radius[i] * p.radius[i];
  const BedDiagnostics d = measure_bed(w);
  const double floor = floor_top(p);
  for (const Case& c : kCases) {
    const CgFields f = compute_fields(w, covering_spec(w, c.kernel, c.width));
    double sum = 0.0;
    for (double v : f.packing) sum += v;
    EXPECT_NEAR(sum * f.cell_area(), area, 1e-9 * area) << c.name;
    // The bulk slab of measure_bed: 10 d_g from the floor and from the surface.
    double bulk = 0.0;
    int rows = 0;
    for (std::size_t j = 0; j < f.ny; ++j)
      if (f.y(j) >= floor + 10.0 && f.y(j) < d.surface_height - 10.0) bulk += row_mean(f, f.packing, j), ++rows;
    ASSERT_GT(rows, 10);
    // measure_bed counts each disk whole in the slab of its centre, which on
    // a slab 11 d_g tall is 1.9 % below the true area fraction (its edges cut
    // through layers); the slab's exact share of every disk is the sharper
    // reference, and the fields meet it to 0.03 % (Gaussian w = 1).
    EXPECT_NEAR(bulk / rows, d.packing_bulk, 0.02 * d.packing_bulk) << c.name;
    const double exact = slab_area(p, floor + 10.0, d.surface_height - 10.0) /
                         (w.config().box.width * (d.surface_height - 10.0 - floor - 10.0));
    EXPECT_NEAR(bulk / rows, exact, 0.002 * exact) << c.name;
  }
}

TEST(CoarseGrain, UniformShearGivesItsVelocityGradient) {
  // The quick bed's positions, every particle moving at v_x = γ̇ (y − 15):
  // no step, so no contacts, only the kinematics.
  World w = crater::test::committed_bed("quick_bed");
  Particles& p = w.particles();
  const double rate = 0.3;
  for (std::size_t i = 0; i < p.size(); ++i) p.vx[i] = rate * (p.y[i] - 15.0), p.vy[i] = 0.0;
  const double floor = floor_top(p), surface = measure_bed(w).surface_height;
  // Kernels a little wider than the stress tests': at a standard deviation
  // of one grain the local arrangement moves the x-averaged gradient of one
  // row by up to 1.5 %, at 1.2 grains (Lucy c = 4) or 2 (Gaussian w = 2) by under 1 %.
  const Case wider[] = {{CgKernel::Gaussian, 2.0, "gaussian w=2"}, {CgKernel::Lucy, 4.0, "lucy c=4"}};
  for (const Case& c : wider) {
    const CgFields f = compute_fields(w, covering_spec(w, c.kernel, c.width));
    const double reach = kernel_cut(covering_spec(w, c.kernel, c.width));
    int rows = 0;
    for (std::size_t j = 1; j + 1 < f.ny; ++j) {
      if (f.y(j) < floor + reach + 2.0 || f.y(j) > surface - reach - 2.0) continue;
      // Central differences, averaged along x.
      const double up = row_mean(f, f.velocity_x, j + 1), down = row_mean(f, f.velocity_x, j - 1);
      const double gradient = (up - down) / (2.0 * f.hy);
      EXPECT_NEAR(gradient, rate, 0.01 * rate) << c.name << " at y = " << f.y(j);
      ++rows;
    }
    EXPECT_GE(rows, 15) << c.name;
  }
}

TEST(CoarseGrain, ContactVectorsAndGravitySumToTheStepsForce) {
  const World& w = settled_bed();
  const Particles& p = w.particles();
  std::vector<double> fx(p.size(), 0.0), fy(p.size(), 0.0);
  for_each_contact(w, [&](const ListedPair& c) {
    const ContactVector v = contact_vector(c, p, w.config().effects);
    fx[c.i] += v.fx, fy[c.i] += v.fy;
    fx[c.j] -= v.fx, fy[c.j] -= v.fy;
  });
  // The step's dashpots saw half-step velocities, these the full-step ones:
  // at rest the two differ by far less than a thousandth of a grain's weight.
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Grain) continue;
    const double gy = -p.mass[i] * w.config().gravity;
    worst = std::max(worst, std::hypot(fx[i] - p.fx[i], fy[i] + gy - p.fy[i]) / (p.mass[i] * w.config().gravity));
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(CoarseGrain, RefusesBadSpecs) {
  const World& w = settled_bed();
  CgSpec s = covering_spec(w, CgKernel::Gaussian, 1.0);
  CgSpec bad = s;
  bad.width = 0.0;
  EXPECT_THROW(compute_fields(w, bad), std::invalid_argument);
  bad = s;
  bad.spacing = 2.0;  // beyond half the reach (1.5)
  EXPECT_THROW(compute_fields(w, bad), std::invalid_argument);
  bad = s;
  bad.x_max = bad.x_min + 2.0 * w.config().box.width;
  EXPECT_THROW(compute_fields(w, bad), std::invalid_argument);
  bad = s;
  bad.y_max = bad.y_min;
  EXPECT_THROW(compute_fields(w, bad), std::invalid_argument);
}

TEST(CoarseGrain, AnyThreadCountGivesTheSameBits) {
  const World& w = settled_bed();
  for (const Case& c : kCases) {
    CgSpec spec = covering_spec(w, c.kernel, c.width);
    const CgFields one = compute_fields(w, spec);
    for (int threads : {2, 3}) {
      spec.threads = threads;
      const CgFields more = compute_fields(w, spec);
      const auto a = one.named(), b = more.named();
      for (std::size_t k = 0; k < a.size(); ++k)
        EXPECT_TRUE(*a[k].values == *b[k].values) << c.name << ", " << a[k].name << " on " << threads << " threads";
    }
  }
}

TEST(CoarseGrain, OpenBoxHoldsItsAreaAndVirialToo) {
  // Three grains pressed together in a box open in x, without gravity: the
  // window is the particles' extent plus the kernel's reach, nothing wraps.
  WorldConfig cfg;
  cfg.box.periodic_x = false;
  cfg.gravity = 0.0;
  World w(cfg);
  w.add(Kind::Grain, 10.0, 10.0, 0.5);
  w.add(Kind::Grain, 10.99, 10.0, 0.5);
  w.add(Kind::Grain, 10.5, 10.85, 0.5);
  w.step();
  double vxx = 0.0, vyy = 0.0;
  int contacts = 0;
  for_each_contact(w, [&](const ListedPair& c) {
    const ContactVector v = contact_vector(c, w.particles(), w.config().effects);
    vxx -= v.fx * v.rx, vyy -= v.fy * v.ry, ++contacts;
  });
  ASSERT_EQ(contacts, 3);
  for (const Case& c : kCases) {
    const CgFields f = compute_fields(w, covering_spec(w, c.kernel, c.width));
    double packing = 0.0, sxx = 0.0, syy = 0.0;
    for (std::size_t k = 0; k < f.size(); ++k) packing += f.packing[k], sxx += f.contact_xx[k], syy += f.contact_yy[k];
    EXPECT_NEAR(packing * f.cell_area(), 3 * std::numbers::pi * 0.25, 1e-12) << c.name;
    EXPECT_NEAR(sxx * f.cell_area(), vxx, 1e-9 * std::abs(vxx)) << c.name;
    EXPECT_NEAR(syy * f.cell_area(), vyy, 1e-9 * std::abs(vyy)) << c.name;
  }
}

TEST(CoarseGrain, GaussLegendreIntegratesPolynomialsExactly) {
  // n nodes integrate s^k over [0, 1] to 1/(k + 1) for every k ≤ 2n − 1.
  for (int n : {1, 2, 3, 4, 9, 17, 64}) {
    const Quadrature q = gauss_legendre(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double sum = 0.0;
      for (int m = 0; m < n; ++m) sum += q.weight[m] * std::pow(q.s[m], k);
      EXPECT_NEAR(sum, 1.0 / (k + 1), 1e-13) << n << " nodes, s^" << k;
    }
  }
}
