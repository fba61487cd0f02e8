#pragma once
// The one-row result of an impact run (result.csv in its run folder): the
// unit a sweep gathers into results.csv. The run's parameters, its depth and
// energy, its deceleration, its energy shares and its cost, in fixed columns.
#include <string>

#include "sim/protocols/impact.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

// "diameter,density_ratio,v0,...,wall_seconds"; wall_seconds is last, the one
// column that differs between two runs of the same recipe. Without `energy`
// (output.energy = false) the energy columns, D_gg_t to residual, are empty;
// the sweep figures read none of them. gamma_n is the grains' normal damping
// rate and restitution the restitution it gives their lightest pair (with
// k_n), so a material sweep can be grouped.
std::string result_header();
std::string result_row(const recipe::Recipe& r, const sim::ImpactResult& res, double wall_seconds,
                       bool energy = true);

}  // namespace crater::runs
