#include "sim/model/poncelet.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crater::sim {

namespace {
double exponent(const PonceletParams& p) { return p.shape == ResistanceShape::ThreeD ? 2.0 : 1.5; }

double acceleration(const PonceletParams& p, double x, double v) {
  return 1.0 - (p.A * resistance(p, x) + p.B * v * v) / p.density_ratio;
}
}  // namespace

double resistance(const PonceletParams& p, double x) {
  const double xc = std::clamp(x, 0.0, p.match_point);
  return std::pow(xc, exponent(p));
}

double resistance_integral(const PonceletParams& p, double x) {
  const double n = exponent(p);
  if (x <= p.match_point) return std::pow(std::max(x, 0.0), n + 1.0) / (n + 1.0);
  return std::pow(p.match_point, n + 1.0) / (n + 1.0) + std::pow(p.match_point, n) * (x - p.match_point);
}

PonceletStop integrate_poncelet(const PonceletParams& p, double v0, double h) {
  if (!(p.density_ratio > 0.0) || !(h > 0.0)) throw std::invalid_argument("Poncelet: bad parameters");
  PonceletStop out;
  // The plateau must outweigh gravity, or the ball never stops (with B > 0 it
  // only reaches a terminal speed).
  if (p.A * std::pow(p.match_point, exponent(p)) / p.density_ratio <= 1.0) return out;
  double x = 0.0, v = v0, t = 0.0;
  bool moving = v0 > 0.0;  // a ball released at rest first speeds up
  const auto max_steps = static_cast<long>(1.0e3 / h);  // 1000 time units: far beyond any stop
  for (long step = 0; step < max_steps; ++step) {
    const double k1x = v, k1v = acceleration(p, x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(p, x + 0.5 * h * k1x, k2x);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(p, x + 0.5 * h * k2x, k3x);
    const double k4x = v + h * k3v, k4v = acceleration(p, x + h * k3x, k4x);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (vn > 0.0) moving = true;
    if (moving && vn <= 0.0) {
      // ẋ crossed zero in this step: interpolate (x is smooth there, ẋ linear).
      const double w = v / (v - vn);
      out.depth = x + w * (xn - x);
      out.time = t + w * h;
      out.stopped = true;
      return out;
    }
    x = xn;
    v = vn;
    t += h;
  }
  return out;
}

double static_depth(const PonceletParams& p, double v0) {
  // Solve g(x) = (A/ρ) ∫f − x − v0²/2 = 0 on x > 0 by bisection: g < 0 near 0
  // (for v0 > 0; for v0 = 0, g ~ −x), and g grows without bound if the plateau
  // outweighs gravity.
  const double r = p.A / p.density_ratio;
  auto g = [&](double x) { return r * resistance_integral(p, x) - x - 0.5 * v0 * v0; };
  double lo = 1e-12, hi = 1.0;
  while (g(hi) < 0.0) {
    hi *= 2.0;
    if (hi > 1e12) throw std::runtime_error("Poncelet: the resistance never stops the ball");
  }
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double poncelet_depth(const PonceletParams& p, double diameter, double v0) {
  return diameter * integrate_poncelet(p, v0 / std::sqrt(diameter)).depth;
}

double depth_log_residual(const PonceletParams& p, const PonceletSample& s) {
  // A ball the resistance never stops (ρ_g/ρ_b A f below 1 on the plateau)
  // counts as going a thousand diameters deep: far off, but finite, so the
  // fit can still step away from it.
  constexpr double kNeverStops = 1e3, kShallowest = 1e-9;
  const PonceletStop stop = integrate_poncelet(p, s.v0_scaled, 1e-3);
  const double model = stop.stopped ? std::max(stop.depth, kShallowest) : kNeverStops;
  return std::log(model / std::max(s.depth_scaled, kShallowest));
}

PonceletFit fit_poncelet(const std::vector<PonceletSample>& data, ResistanceShape shape,
                         PonceletParams guess) {
  PonceletFit fit;
  if (data.size() < 2) throw std::invalid_argument("Poncelet fit needs at least two runs");
  guess.shape = shape;
  Eigen::Vector2d q(std::log(guess.A), std::log(std::max(guess.B, 1e-6)));
  auto residuals = [&](const Eigen::Vector2d& par) {
    Eigen::VectorXd r(static_cast<Eigen::Index>(data.size()));
    PonceletParams p = guess;
    p.A = std::exp(par[0]);
    p.B = std::exp(par[1]);
    for (std::size_t i = 0; i < data.size(); ++i) {
      p.density_ratio = data[i].density_ratio;
      r[static_cast<Eigen::Index>(i)] = depth_log_residual(p, data[i]);
    }
    return r;
  };
  double lambda = 1e-3;
  Eigen::VectorXd r = residuals(q);
  for (fit.iterations = 0; fit.iterations < 100; ++fit.iterations) {
    Eigen::MatrixXd J(r.size(), 2);
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d dq = q;
      dq[k] += 1e-6;
      J.col(k) = (residuals(dq) - r) / 1e-6;
    }
    const Eigen::Matrix2d JtJ = J.transpose() * J;
    const Eigen::Vector2d step =
        -(JtJ + lambda * Eigen::Matrix2d(JtJ.diagonal().asDiagonal())).ldlt().solve(J.transpose() * r);
    const Eigen::VectorXd r_new = residuals(q + step);
    if (r_new.squaredNorm() < r.squaredNorm()) {
      q += step;
      const bool tiny = step.norm() < 1e-10;
      r = r_new;
      lambda *= 0.3;
      if (tiny) {
        fit.converged = true;
        break;
      }
    } else {
      lambda *= 10.0;
      if (lambda > 1e12) {
        fit.converged = true;  // no step improves: at the minimum to working precision
        break;
      }
    }
  }
  fit.A = std::exp(q[0]);
  fit.B = std::exp(q[1]);
  fit.rms = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
  return fit;
}

}  // namespace crater::sim
