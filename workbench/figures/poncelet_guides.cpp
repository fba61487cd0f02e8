#include "workbench/figures/poncelet_guides.hpp"

namespace crater::figures {

double shallow_depth_exponent(sim::ResistanceShape shape) {
  const double k = shape == sim::ResistanceShape::TwoD ? 1.5 : 2.0;  // f = x^k below the match point
  return 1.0 / (k + 1.0);
}

std::vector<render::FitLine> poncelet_guides(sim::ResistanceShape shape) {
  const bool two_d = shape == sim::ResistanceShape::TwoD;
  // Prefactors put the guides beside the curves of A = 100, B = 1 without
  // covering them.
  std::vector<render::FitLine> guides;
  guides.push_back({"guide d ∝ H (deep: the resistance on its plateau)", 0.05, 1.0});
  guides.push_back({two_d ? "guide d ∝ H^{2/5} (shallow, 2D shape: Eq. 9)" : "guide d ∝ H^{1/3} (shallow, 3D shape: Eq. 8)",
                    two_d ? 0.25 : 0.3, shallow_depth_exponent(shape)});
  return guides;
}

}  // namespace crater::figures
