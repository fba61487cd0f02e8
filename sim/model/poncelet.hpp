#pragma once
// The generalized Poncelet model of the paper, Eq. (10):
//   ẍ = 1 − (ρ_g/ρ_b) (A f(x) + B ẋ²),
// with x = s/D_b (depth of the ball's lowest point in ball diameters), time in
// units of sqrt(D_b/g), and the static resistance f(x) = F_s(D_b x)/(m_b g)
// piecewise, matching the two asymptotes of Eqs. (6)–(7) at x = 1/2:
//   3D: f = x²      below 1/2, 1/4        above (Eq. 6);
//   2D: f = x^{3/2} below 1/2, (1/2)^{3/2} above (Eq. 7).
// Integrated from x = 0, ẋ = v0/sqrt(g D_b) until ẋ returns to zero.
#include <vector>

namespace crater::sim {

enum class ResistanceShape { ThreeD, TwoD };

struct PonceletParams {
  double A = 100.0;
  double B = 1.0;
  double density_ratio = 1.0;  // ρ_b/ρ_g
  ResistanceShape shape = ResistanceShape::ThreeD;
  double match_point = 0.5;    // where f switches to its plateau
};

double resistance(const PonceletParams& p, double x);          // f(x)
double resistance_integral(const PonceletParams& p, double x); // ∫₀ˣ f

struct PonceletStop {
  double depth = 0.0;          // x at rest: d/D_b
  double time = 0.0;           // stopping time [sqrt(D_b/g)]
  bool stopped = false;        // false: the resistance never stops the ball
};

// Integrates Eq. (10) with RK4 (step `h` in scaled time), locating ẋ = 0 by
// interpolation within the last step.
PonceletStop integrate_poncelet(const PonceletParams& p, double v0_scaled, double h = 1e-4);

// The model's closed form for B = 0 (Eqs. 8–9 in scaled units): the depth at
// which the work of the resistance equals the released energy,
//   (ρ_g/ρ_b) A ∫₀ˣ f = x + v0²/2  (i.e. H/D_b),
// solved exactly for either branch of f.
double static_depth(const PonceletParams& p, double v0_scaled);

// Dimensional wrapper: depth d [d_g] of a ball of diameter D_b [d_g]
// released at v0 [sqrt(g d_g)] (g = 1).
double poncelet_depth(const PonceletParams& p, double diameter, double v0);

struct PonceletSample {
  double density_ratio;  // ρ_b/ρ_g of the run
  double v0_scaled;      // v0/sqrt(g D_b)
  double depth_scaled;   // d/D_b measured
};

struct PonceletFit {
  double A = 0.0, B = 0.0;
  double rms = 0.0;      // of the log-depth residuals (a relative error: 0.1 is about 10 %)
  int iterations = 0;
  bool converged = false;
};

// log(d_model/d_measured) for one run: the residual the fit minimises. Depths
// span more than a decade across a Fig. 4 sweep, so relative errors weigh a
// shallow drop of a light ball as much as a deep plunge of a heavy one
// (absolute residuals let the deepest few runs decide A and B alone).
double depth_log_residual(const PonceletParams& p, const PonceletSample& s);

// Least-squares fit of A and B (shape and match point fixed) to measured
// depths (depth_log_residual), by Gauss–Newton with a Levenberg damping on
// log A, log B (both stay positive). `guess` seeds it.
PonceletFit fit_poncelet(const std::vector<PonceletSample>& data, ResistanceShape shape,
                         PonceletParams guess = {});

}  // namespace crater::sim
