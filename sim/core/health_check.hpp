#pragma once
// Health checks during a run: a run that goes wrong must stop loudly, at the
// step it is found, never write a silent garbage result. A non-finite
// position is the usual first sign of an unstable step, and it hides itself:
// the displacement test that triggers a list rebuild compares false with
// NaN, so the grain stays in stale lists and spreads NaN through its contacts.
// An overlap deeper than a good fraction of a grain means the spring law is
// far outside its range (two grains nearly passing through each other), and
// a grain below the floor or far above anything the impact can throw is lost.
//
// World::step runs the check every HealthLimits::every steps and throws
// HealthError, whose report (health_report) the runners write to the run
// folder. The scan is O(particles + listed pairs), one pass like a force
// evaluation without the arithmetic; every 100 steps it costs well under 1 %
// of a run (docs/dem_core.md, "Health checks during a run").
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/core/box.hpp"
#include "sim/core/contact_law.hpp"
#include "sim/core/neighbour_list.hpp"
#include "sim/core/particles.hpp"

namespace crater::sim {

struct HealthLimits {
  std::uint64_t every = 100;  // steps between checks; 0: never
  // Deepest overlap allowed, as a fraction of the smaller diameter of the
  // pair. The impact refusal keeps the head-on estimate v0 sqrt(m/k_n) below
  // a quarter of the smallest diameter (schema: check_impact_overlap); a
  // contact at 0.4 is well past anything a stable run reaches.
  double max_overlap = 0.4;
  // Highest a free particle may be above the floor (the lowest top of a
  // fixed particle) [d_g]. A free centre below the lowest fixed centre has
  // tunnelled through the floor and always stops the run. A grain splashed at v0 = 40 rises ~1600 d_g at
  // most (v²/2g for twice the ball's speed); only a blown-up run goes higher.
  double ceiling = 1.0e4;
  bool operator==(const HealthLimits&) const = default;
};

enum class HealthFault { NonFinite, Overlap, BelowFloor, AboveCeiling };
const char* to_string(HealthFault fault);

inline constexpr std::uint32_t kNoParticle = std::numeric_limits<std::uint32_t>::max();

struct HealthProblem {
  HealthFault fault = HealthFault::NonFinite;
  std::uint32_t index = kNoParticle;  // the particle (for an overlap, the first of the pair)
  std::uint32_t other = kNoParticle;  // an overlap's partner
  double value = 0.0;  // the overlap fraction, or the height above the floor
  std::string what;    // one line a user reads: what is wrong and the limit it broke
};

// The first problem found (non-finite values first: they make every other
// number meaningless), or nothing. A scene without fixed particles has no
// floor and no vertical bounds.
std::optional<HealthProblem> find_health_problem(const Particles& p, const NeighbourList& lists, const Box& box,
                                                 const Material& material,
                                                 const HealthLimits& limits);

// The diagnostic of a problem, as the run folder's health_failure.txt holds
// it: the step, the time, what is wrong, the particle (kind, id, radius,
// position, velocity, spin, force), and each listed neighbour (its distance,
// overlap and tangential spring).
std::string health_report(const HealthProblem& problem, const Particles& p, const NeighbourList& lists,
                          const Box& box, const Material& material, std::uint64_t step, double time);

struct HealthError : std::runtime_error {
  HealthError(HealthProblem problem_, std::string report_, const std::string& message)
      : std::runtime_error(message), problem(std::move(problem_)), report(std::move(report_)) {}
  HealthProblem problem;
  std::string report;
};

}  // namespace crater::sim
