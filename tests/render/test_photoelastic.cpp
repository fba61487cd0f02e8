// The synthetic photoelastic image: each disk's brightness from the
// difference of its principal stresses, checked against the closed forms of
// a disk's mean stress.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/photoelastic.hpp"

namespace {

using crater::render::Contact;
using crater::render::photoelastic_intensity;
using crater::render::stress_difference;

constexpr double kPi = 3.14159265358979323846;

// Particles of the given radii at the origin (only radius and kind are read).
crater::sim::Particles disks(const std::vector<double>& radii) {
  crater::sim::Particles p;
  for (double r : radii) p.add(crater::sim::Kind::Grain, 0.0, 0.0, r);
  return p;
}

}  // namespace

// A disk pressed across a diameter by two forces F (the Brazilian test) has
// the mean stress (2F/πr) n⊗n: Δσ = 2F/(π r), whatever the direction.
TEST(Photoelastic, ADiskPressedAcrossADiameterHasTheBrazilianStressDifference) {
  const double r = 0.6, F = 3.5;
  crater::sim::Particles p = disks({r, r, r});  // 0 is pressed by 1 and 2, on opposite sides
  for (double angle : {0.0, 0.4, 1.1, kPi / 2}) {
    const double c = std::cos(angle), s = std::sin(angle);
    const std::vector<Contact> contacts = {{0, 1, 2 * r * c, 2 * r * s, F}, {0, 2, -2 * r * c, -2 * r * s, F}};
    const std::vector<double> ds = stress_difference(p, contacts);
    EXPECT_NEAR(ds[0], 2.0 * F / (kPi * r), 1e-12) << angle;
    EXPECT_NEAR(ds[1], F / (kPi * r), 1e-12) << angle;  // one contact: (F/πr) n⊗n
  }
}

// Pressed equally from four sides the disk's stress is isotropic: no
// difference of principal stresses, so it stays dark however hard it is
// pressed (the photoelastic image shows shear, not pressure).
TEST(Photoelastic, AnIsotropicallyPressedDiskStaysDark) {
  const double r = 0.5, F = 40.0;
  crater::sim::Particles p = disks({r, r, r, r, r});
  const std::vector<Contact> contacts = {
      {0, 1, 1.0, 0.0, F}, {0, 2, -1.0, 0.0, F}, {0, 3, 0.0, 1.0, F}, {0, 4, 0.0, -1.0, F}};
  const std::vector<double> ds = stress_difference(p, contacts);
  EXPECT_LT(ds[0], 1e-12 * F);
  EXPECT_EQ(photoelastic_intensity(ds[0], 1.0), 0.0);
  EXPECT_GT(photoelastic_intensity(ds[1], ds[1]), 0.999);  // one contact: at the top of the map
}

// The brightness rises from black to white at the top of the map (the
// first fringe) and dims past it, as a photoelastic disk does.
TEST(Photoelastic, BrightnessRisesToTheFirstFringeAndDimsPastIt) {
  double last = -1.0;
  for (double x = 0.0; x <= 1.0; x += 0.05) {
    const double i = photoelastic_intensity(x, 1.0);
    EXPECT_GT(i, last - 1e-15);
    last = i;
  }
  EXPECT_NEAR(photoelastic_intensity(1.0, 1.0), 1.0, 1e-15);
  EXPECT_LT(photoelastic_intensity(1.5, 1.0), 0.6);  // past the fringe
  EXPECT_NEAR(photoelastic_intensity(2.0, 1.0), 0.0, 1e-15);
}
