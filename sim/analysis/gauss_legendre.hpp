#pragma once
// Gauss–Legendre quadrature on [0, 1]: n nodes and weights (summing to 1)
// that integrate polynomials of degree 2n − 1 exactly. The contact stress
// integrates its kernel along each branch vector with them.
#include <vector>

namespace crater::sim {

struct Quadrature {
  std::vector<double> s, weight;
};

// The nodes by Newton's iteration on P_n (to rounding), for 1 ≤ n ≤ 256.
Quadrature gauss_legendre(int n);

}  // namespace crater::sim
