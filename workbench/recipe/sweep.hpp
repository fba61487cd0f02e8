#pragma once
// The [sweep] section of an impact recipe: which keys vary and how the
// values combine into runs.
//
//   [sweep]
//   chart = "depth_scaling"                          # drawn when all runs are done
//   impact.v0 = [0.0, 2.0, 4.0]                      # a list
//   material.mu = { from = 0.1, to = 0.5, count = 5 }  # a range (spacing = "log" for geometric)
//   bed.seed = [1, 2, 3]                             # a key of the bed recipe: the bed varies
//
//   ensemble = 3                                     # each point 3 times, landing at x_fraction 1/6, 1/2, 5/6
//
//   [[sweep.rows]]                                   # explicit rows, each setting several keys
//   impact.diameter = 30.0
//   impact.density_ratio = 1.0
//
// The runs are every row combined with every combination of the lists
// (the last list varying fastest); without rows, the product of the lists;
// without lists, the rows. With ensemble = N each of those runs N times, the
// members landing at impact.x_fraction = (k + 0.5)/N, k = 0..N-1, next to
// each other in run order.
#include <toml++/toml.h>

#include "workbench/recipe/diagnostics.hpp"

namespace crater::recipe::detail {

// Expands a [sweep] table for `recipe` (which already holds the file's and
// the command line's values). Every problem goes to `diag` with its line.
Sweep parse_sweep(const toml::table& table, const Recipe& recipe, Diagnostics& diag);


}  // namespace crater::recipe::detail
