#pragma once
// Colours of particles, as pure functions (no GL), so they can be tested and
// reused by legends.
//
//  - InitialX: the paper's Fig. 1 — vertical bands of two alternating grey
//    shades by each grain's INITIAL horizontal position, so the deformation
//    of the bed shows as bent bands.
//  - Speed: |v| on a viridis-like sequential map over [0, speed_max].
//  - Force: grains in one pale tone; the contact force network is drawn on
//    top as lines (see disk_renderer.hpp), coloured by force_colour over
//    [0, force_max], the ball's contacts apart in the ball's colour (they
//    carry the impact and would set the range; robust_force_max).
//  - The debugging modes of a preparation (sim/protocols/bed_structure.hpp),
//    each with a fixed range so frames of a movie compare:
//      LocalPacking: the coarse-grained packing on viridis over
//        [kPackingLow, kPackingHigh] (a loose pocket is dark);
//      Coordination: contacts per grain, one colour per count 2..6+ on
//        viridis, rattlers (fewer than 2 contacts) in kRattlerColour;
//      Psi6: |ψ6| on the force map over [0, 1] (crystalline patches dark);
//      Overlap: the deepest contact of each grain on the force map over
//        [0, overlap_max] (auto: the largest).
//  - Photoelastic: each grain's brightness from the difference of its
//    principal stresses, as between crossed polarisers (photoelastic.hpp).
//  - Pressure, Shear: the coarse-grained stress field (sim/analysis,
//    docs/fields.md; Gaussian, w = kFieldWidth) at each grain's centre, on
//    the force map over [0, the grains' 99th percentile].
// In every mode the floor (Fixed), the projectile and wall grains keep their
// own distinct colours.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/image.hpp"
#include "sim/core/world.hpp"

namespace crater::render {

enum class ColourMode { InitialX, Speed, Force, LocalPacking, Coordination, Psi6, Overlap, Photoelastic, Pressure, Shear };

// The recipe's name of a mode ("initial_x", "speed", "force", "packing",
// "coordination", "psi6", "overlap", "photoelastic", "pressure", "shear") and
// back (nullopt if unknown).
const char* mode_name(ColourMode mode);
std::optional<ColourMode> parse_mode(const std::string& name);
// The legend of a mode: what its colour bar says, with units.
std::string mode_label(ColourMode mode);
// A mode that colours by the bed's structure (needs grain_structure).
bool is_structure_mode(ColourMode mode);

inline constexpr double kPackingLow = 0.70, kPackingHigh = 0.90;
// The coarse-graining width of the Pressure and Shear modes [d_g]: two
// grains, wide enough to smooth the chains into a field, narrow enough to
// resolve the crater's flanks.
inline constexpr double kFieldWidth = 2.0;
inline constexpr int kCoordinationTop = 6;  // 6 and more share the top colour

// Shades and fixed colours.
inline constexpr Rgba kBandLight{200, 200, 200, 255};
inline constexpr Rgba kBandDark{110, 110, 110, 255};
inline constexpr Rgba kFixedColour{40, 40, 40, 255};        // the floor
inline constexpr Rgba kProjectileColour{225, 70, 25, 255};  // the ball
inline constexpr Rgba kWallColour{55, 95, 165, 255};        // grains glued to a driven wall
inline constexpr Rgba kForceModeGrain{232, 232, 232, 255};  // grains under a force network
inline constexpr Rgba kRattlerColour{236, 0, 140, 255};     // magenta: no colour of viridis

// Band k = floor((x_initial − x_min) / band_width) is light for even k, dark
// for odd k (bands are half-open: [x_min + k w, x_min + (k+1) w)). Positions
// left of x_min continue the alternation (k = −1 is dark). With period > 0,
// x_initial is first wrapped into [x_min, x_min + period), so a periodic
// image of a position has that position's shade even when the period is not
// a multiple of 2·band_width. band_width <= 0 gives kBandLight.
Rgba band_colour(double x_initial, double x_min, double band_width, double period = 0.0);

// Viridis-like sequential map of speed / max (clamped to [0, 1]); max <= 0
// maps everything to the low end.
Rgba speed_colour(double speed, double max);

// Sequential map for contact forces: pale warm grey at 0 through orange and
// dark red to near-black at f >= max (darker = stronger).
Rgba force_colour(double f, double max);

// The value range a mode colours over ([0, 0] for InitialX, which has none).
struct ColourRange {
  double min = 0.0, max = 0.0;
};

// Automatic ranges (RenderOptions::speed_max / force_max = 0):
//  - speed: the 99th percentile of the speeds of the free grains (Kind::Grain),
//    so a few fast ejecta do not wash out the bed; falls back to the maximum,
//    then to 1 when nothing moves;
//  - force: robust_force_max of every touching pair in the world's
//    neighbour lists (sim::for_each_contact: every list, the frozen grains'
//    dormant pairs too).
double auto_speed_max(const sim::World& world);
double auto_force_max(const sim::World& world);

// A touching pair of the world's neighbour lists: j sits at (x_i + dx, y_i + dy)
// (minimum image across the periodic seam) and presses with fn = k_n δ.
struct Contact {
  std::uint32_t i, j;
  double dx, dy;
  double fn;
};
// Fills `out` (cleared first) with every touching pair. The lists are those of
// the last build, so a World that has never stepped (or rebuilt) has none.
void contact_forces(const sim::World& world, std::vector<Contact>& out);

// The top of the force map: the kForcePercentile-th percentile of the normal
// forces k_n δ of the contacts the ball has no part in (grain–grain, and with
// the floor and walls), so the few hard contacts that drive an impact do not
// wash out the chains they feed; the largest of them below 100 such
// contacts; 1 when there are none. The ball's contacts are drawn apart
// (kBallContactColour), at the darkest width when above the top.
inline constexpr double kForcePercentile = 0.99;
double robust_force_max(const sim::Particles& p, const std::vector<Contact>& contacts);
// The top of a map that a few extreme values must not set: the
// kForcePercentile-th percentile (nearest rank) of `values`, their largest
// when there are fewer than 100; 1 when there are none or it is not positive.
double robust_top(std::vector<double> values);
bool touches_ball(const sim::Particles& p, const Contact& c);
inline constexpr Rgba kBallContactColour = kProjectileColour;

// What colour_of needs besides the particle.
struct ColourContext {
  ColourMode mode = ColourMode::InitialX;
  double band_width = 10.0;
  double x_min = 0.0;
  double period = 0.0;     // box width when periodic in x, else 0
  double speed_max = 1.0;  // resolved (not 0)
  // The structure modes and Photoelastic: one value per particle (packing,
  // contacts, |ψ6|, overlap or Δσ) and the top of the map (overlap_max and
  // Δσ's resolved, the others fixed).
  std::vector<double> values;
  double value_max = 1.0;
};

// The context for `world`: x_min and period from its box; for Speed, speed_max
// (0: auto_speed_max); for a structure mode, the grains' values
// (grain_structure) and, for Overlap, overlap_max (0: the largest).
ColourContext make_colour_context(const sim::World& world, ColourMode mode, double band_width = 10.0,
                                  double speed_max = 0.0, double overlap_max = 0.0);
// The range a context colours over, for the legend ([0, 0] for InitialX and Force).
ColourRange colour_range(const ColourContext& c);

// Colour of particle i of `p`.
Rgba colour_of(const sim::Particles& p, std::size_t i, const ColourContext& c);

// `steps` colours from the low to the high end of the mode's map, for legends
// (the montage draws them). InitialX gives the two band shades, alternating.
std::vector<Rgba> colour_bar(ColourMode mode, int steps);

}  // namespace crater::render
