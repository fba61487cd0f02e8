#pragma once
// A synthetic photoelastic image, as the 2D impact experiments of Clark,
// Behringer and co-workers film their disks between crossed polarisers
// (PRL 109, 238302, 2012; PRL 114, 144502, 2015): a disk lights up with the
// difference of its principal stresses, I = sin²(π Δσ / 2 Δσ_top), so an
// unstressed or isotropically pressed disk stays dark and a disk on a force
// chain is bright. Each disk is one tone, from its mean stress
//   σ = (1/(π r²)) Σ_contacts f_n r n ⊗ n
// (compression positive; n the unit vector to the contact, f_n = k_n δ the
// elastic normal force): the fringes inside a real disk are not drawn.
// Δσ_top is the 99th percentile of the grains' Δσ (kForcePercentile), so
// the ball's few hard contacts do not wash out the chains.
#include <vector>

#include "render/colouring.hpp"
#include "sim/core/particles.hpp"

namespace crater::render {

// Δσ = σ1 − σ2 of each particle's mean contact stress [m_g g / d_g]
// (0 for a particle without contacts), from the touching pairs `contacts`.
std::vector<double> stress_difference(const sim::Particles& p, const std::vector<Contact>& contacts);

// The top of the map: the kForcePercentile-th percentile of the grains' Δσ
// (the largest when fewer than 100 grains bear any), 1 when none does.
double robust_stress_top(const sim::Particles& p, const std::vector<double>& dsigma);

// The brightness in [0, 1]: sin²(π Δσ / (2 top)), rising to 1 at the top
// (the first fringe) and dimming past it, as a photoelastic disk does.
double photoelastic_intensity(double dsigma, double top);

}  // namespace crater::render
