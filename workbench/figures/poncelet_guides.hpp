#pragma once
// The guide lines of the Fig. 3 charts: the two asymptotes of Eq. (10)'s
// d(H) for the shape of the static resistance drawn, so a chart of the 2D
// shape is not read against the 3D slope.
#include <vector>

#include "render/chart.hpp"
#include "sim/model/poncelet.hpp"

namespace crater::figures {

// The slope of d(H) on a log–log chart while the depth is shallow (below the
// match point): the static resistance f ∝ x^k does work ∝ x^{k+1}, so
// d ∝ H^{1/(k+1)}: 1/3 for the 3D shape (Eq. 8), 2/5 for the 2D one (Eq. 9).
double shallow_depth_exponent(sim::ResistanceShape shape);

// d ∝ H (deep: f on its plateau) and d ∝ H^{shallow_depth_exponent}, each
// labelled with its slope and where it comes from.
std::vector<render::FitLine> poncelet_guides(sim::ResistanceShape shape);

}  // namespace crater::figures
