#include "workbench/recipe/schema.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "sim/core/particles.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::recipe {

namespace {

// ---- Binding keys to Recipe fields -----------------------------------------
// A key names its field by a chain of member pointers, e.g.
// field<&Recipe::bed, &sim::BedSpec::width>(r) is r.bed.width. The getter and
// setter are then plain functions, and the default is read from a
// default-constructed Recipe, so no default is typed twice.

template <auto... Members, class R>
auto& field(R& recipe) {
  return (recipe.*....*Members);
}

template <auto... Members>
using FieldType = std::remove_cvref_t<decltype(field<Members...>(std::declval<Recipe&>()))>;

template <class F>
Value to_value(const F& x) {
  if constexpr (std::is_same_v<F, bool> || std::is_same_v<F, double> || std::is_same_v<F, std::string>)
    return x;
  else if constexpr (std::is_same_v<F, RecipeKind>)
    return to_string(x);  // an enum key's value is its name
  else
    return static_cast<std::int64_t>(x);  // int, std::uint64_t: checked ranges keep them in int64
}

template <class F>
void assign(F& target, const Value& v) {
  if constexpr (std::is_same_v<F, bool> || std::is_same_v<F, double> || std::is_same_v<F, std::string>)
    target = std::get<F>(v);
  else if constexpr (std::is_same_v<F, RecipeKind>)
    target = *parse_recipe_kind(std::get<std::string>(v));  // check_value allowed only the choices
  else
    target = static_cast<F>(std::get<std::int64_t>(v));
}

template <auto... Members>
Value get_field(const Recipe& r) {
  return to_value(field<Members...>(r));
}

template <auto... Members>
void set_field(Recipe& r, const Value& v) {
  assign(field<Members...>(r), v);
}

template <class F>
constexpr ValueType value_type_of() {
  if constexpr (std::is_same_v<F, bool>)
    return ValueType::Boolean;
  else if constexpr (std::is_integral_v<F>)
    return ValueType::Integer;
  else if constexpr (std::is_floating_point_v<F>)
    return ValueType::Float;
  else
    return ValueType::String;
}

// Units of the grain system (constexpr, so usable before static initialisation).
constexpr std::string_view kDimensionless = "-";
constexpr std::string_view kLength = "d_g";
constexpr std::string_view kTime = "sqrt(d_g/g)";
constexpr std::string_view kRate = "sqrt(g/d_g)";
constexpr std::string_view kSpeed = "sqrt(g d_g)";
constexpr std::string_view kStiffness = "m_g g/d_g";  // also force per unit width
constexpr std::string_view kMass = "m_g";
constexpr std::string_view kEnergy = "m_g g d_g";
constexpr std::string_view kDegrees = "degrees";

// Builds one schema entry: key<members...>(path, description), then the
// optional .unit(...), .range(...), .choices(...) (an enum), .required().
class KeyBuilder {
 public:
  KeyBuilder(KeySpec spec, bool int_field) : spec_(std::move(spec)), int_field_(int_field) {}

  KeyBuilder& unit(std::string_view unit) {
    spec_.unit = std::string(unit);
    return *this;
  }
  KeyBuilder& range(Range range) {
    spec_.range = range;
    return *this;
  }
  KeyBuilder& choices(std::vector<std::string> choices) {
    spec_.type = ValueType::Enum;
    spec_.choices = std::move(choices);
    return *this;
  }
  KeyBuilder& required() {
    spec_.required = true;
    return *this;
  }
  KeyBuilder& words(std::vector<std::string> words) {
    spec_.words = std::move(words);
    return *this;
  }
  KeyBuilder& kinds(std::vector<RecipeKind> kinds) {
    spec_.kinds = std::move(kinds);
    return *this;
  }
  KeyBuilder& changes_no_result() {
    spec_.changes_results = false;
    return *this;
  }

  operator KeySpec() const {  // NOLINT(google-explicit-constructor): reads as a table
    KeySpec spec = spec_;
    // TOML integers are int64; an int field needs its narrower bound spelled out.
    if (int_field_ && !spec.range.max)
      spec.range.max = Bound{static_cast<double>(std::numeric_limits<int>::max()), true};
    return spec;
  }

 private:
  KeySpec spec_;
  bool int_field_;
};

// One default-constructed recipe for every key's default. A temporary per
// key, or `defaults{}`, trips GCC 12's -Wmaybe-uninitialized on the
// std::string members; a static is zero-initialised anyway, so `{}` adds nothing.
const Recipe& default_recipe() {
  static const Recipe defaults;
  return defaults;
}

template <auto... Members>
KeyBuilder key(std::string path, std::string description) {
  using F = FieldType<Members...>;
  KeySpec k;
  k.path = std::move(path);
  k.type = value_type_of<F>();
  k.unit = std::string(kDimensionless);
  k.default_value = get_field<Members...>(default_recipe());
  k.description = std::move(description);
  k.get = &get_field<Members...>;
  k.set = &set_field<Members...>;
  return KeyBuilder(std::move(k), std::is_same_v<F, int>);
}

Range greater_than(double x) { return {Bound{x, false}, {}}; }
Range at_least(double x) { return {Bound{x, true}, {}}; }
Range positive() { return greater_than(0.0); }
Range non_negative() { return at_least(0.0); }

using sim::BedSpec;
using sim::ContactLaw;
using sim::Effects;
using sim::Material;
using sim::PreparationProtocol;

// The choices of `kind`: the names of every RecipeKind.
std::vector<std::string> kind_names() {
  std::vector<std::string> names;
  for (RecipeKind kind : recipe_kinds()) names.push_back(to_string(kind));
  return names;
}

std::vector<KeySpec> top_level_keys() {
  return {
      key<&Recipe::kind>("kind",
                         "what the recipe makes: \"bed\" prepares a granular bed, \"impact\" drops a ball on one, "
                         "\"poncelet\" draws the model's curves, \"crosscheck\" runs one impact in crater and LAMMPS, "
                         "\"box2d_crosscheck\" drops several balls on one bed in crater and Box2D")
          .choices(kind_names()),
      key<&Recipe::name>("name", "short name of the recipe, used to name its outputs").required(),
      key<&Recipe::description>("description", "one line saying what the recipe is for"),
      key<&Recipe::threads>("threads",
                            "threads a run (or a bed's preparation) steps on; 0: every core, and each run of a sweep "
                            "with -j J gets cores / J; any count gives the same results bit for bit; crater run "
                            "--threads overrides it")
          .range({Bound{0.0, true}, Bound{4096.0, true}})
          .changes_no_result(),
      key<&Recipe::checkpoint_every>(
          "checkpoint_every",
          "impacts and bed preparations: wall minutes between checkpoints in the run folder, which `crater run "
          "--resume` continues bit for bit (an interrupt always writes one); 0: only at an interrupt")
          .unit("min")
          .range(non_negative())
          .kinds({RecipeKind::Impact, RecipeKind::Bed})
          .changes_no_result(),
  };
}

std::vector<KeySpec> bed_keys() {
  return {
      key<&Recipe::bed, &BedSpec::n_grains>("bed.n_grains", "number of free grains poured into the container")
          .range(at_least(1)),
      key<&Recipe::bed, &BedSpec::width>("bed.width", "container width, periodic in x")
          .unit(kLength)
          .range(positive()),
      key<&Recipe::bed, &BedSpec::diameter_min>(
          "bed.diameter_min", "smallest grain diameter (diameters are uniform in [min, max])")
          .unit(kLength)
          .range(positive()),
      key<&Recipe::bed, &BedSpec::diameter_max>("bed.diameter_max", "largest grain diameter")
          .unit(kLength)
          .range(positive()),
      key<&Recipe::bed, &BedSpec::floor_diameter>("bed.floor_diameter",
                                                  "diameter of the fixed grains forming the floor")
          .unit(kLength)
          .range(positive()),
      key<&Recipe::bed, &BedSpec::insertion>(
          "bed.insertion", "initial placement: jittered triangular lattice or random non-overlapping")
          .choices({"lattice", "random"}),
      key<&Recipe::bed, &BedSpec::insertion_packing>("bed.insertion_packing",
                                                     "target packing fraction of the random insertion region")
          .range({Bound{0.0, false}, Bound{1.0, true}}),
      key<&Recipe::bed, &BedSpec::seed>("bed.seed", "seed of the random number generator")
          .range(non_negative()),
  };
}

std::vector<KeySpec> material_keys() {
  return {
      key<&Recipe::material, &Material::grain, &ContactLaw::kn>("material.kn", "normal contact stiffness k_n")
          .unit(kStiffness)
          .range(positive()),
      key<&Recipe::material, &Material::grain, &ContactLaw::kt>("material.kt",
                                                                "tangential contact stiffness k_t")
          .unit(kStiffness)
          .range(non_negative()),
      key<&Recipe::material, &Material::grain, &ContactLaw::gamma_n>("material.gamma_n",
                                                                     "normal damping rate gamma_n")
          .unit(kRate)
          .range(non_negative()),
      key<&Recipe::material, &Material::grain, &ContactLaw::gamma_t>("material.gamma_t",
                                                                     "tangential damping rate gamma_t")
          .unit(kRate)
          .range(non_negative()),
      key<&Recipe::material, &Material::grain, &ContactLaw::mu>("material.mu", "Coulomb friction coefficient")
          .range(non_negative()),
  };
}

std::vector<KeySpec> preparation_keys() {
  using P = PreparationProtocol;
  const std::string dt_text = fmt::format(
      "integration time step; at most {} t_c of the lightest grain contact", sim::kMaxTimeStepFraction);
  return {
      key<&Recipe::preparation, &P::step, &sim::StepSettings::dt>("preparation.dt", dt_text).unit(kTime).range(positive()),
      key<&Recipe::preparation, &P::pour_time>("preparation.pour_time",
                                               "duration of the free pour under gravity")
          .unit(kTime)
          .range(non_negative()),
      key<&Recipe::preparation, &P::pour_mu>(
          "preparation.pour_mu",
          "grain friction while the grains are dropped and settle (higher: a looser pour); compaction and "
          "relaxation use material.mu")
          .range(non_negative()),
      key<&Recipe::preparation, &P::target_packing>(
          "preparation.target_packing",
          "bulk packing fraction at which the compaction stops (checked after the press, every 0.5 of the "
          "shear and after each tap); 0: no target, the whole protocol runs")
          .range({Bound{0.0, true}, Bound{0.9069, true}}),
      key<&Recipe::preparation, &P::compaction>(
          "preparation.compaction", "compact the poured bed with a rough wall: press, shear, tap"),
      key<&Recipe::preparation, &P::wall_pressure>("preparation.wall_pressure",
                                                   "load on the rough wall per unit width")
          .unit(kStiffness)
          .range(non_negative()),
      key<&Recipe::preparation, &P::wall_mass>("preparation.wall_mass",
                                               "inertia of the wall's vertical motion")
          .unit(kMass)
          .range(positive()),
      key<&Recipe::preparation, &P::press_time>("preparation.press_time", "pressing before shearing")
          .unit(kTime)
          .range(non_negative()),
      key<&Recipe::preparation, &P::shear_velocity>(
          "preparation.shear_velocity", "horizontal wall speed while shearing (sign gives direction)")
          .unit(kSpeed),
      key<&Recipe::preparation, &P::shear_time>("preparation.shear_time", "duration of the shearing")
          .unit(kTime)
          .range(non_negative()),
      key<&Recipe::preparation, &P::taps>("preparation.taps", "number of taps of the wall")
          .range(non_negative()),
      key<&Recipe::preparation, &P::tap_amplitude>("preparation.tap_amplitude", "lift of each tap")
          .unit(kLength)
          .range(non_negative()),
      key<&Recipe::preparation, &P::tap_period>("preparation.tap_period",
                                                "duration of one tap: lift, drop and settle")
          .unit(kTime)
          .range(positive()),
      key<&Recipe::preparation, &P::relax_drag>(
          "preparation.relax_drag", "background drag rate while the bed settles after the wall is removed")
          .unit(kRate)
          .range(non_negative()),
      key<&Recipe::preparation, &P::relax_drag_time>("preparation.relax_drag_time", "how long the drag acts")
          .unit(kTime)
          .range(non_negative()),
      key<&Recipe::preparation, &P::ke_threshold>(
          "preparation.ke_threshold", "the bed is at rest once the kinetic energy per grain is below this")
          .unit(kEnergy)
          .range(positive()),
      key<&Recipe::preparation, &P::max_relax_time>("preparation.max_relax_time",
                                                    "give up waiting for rest (and say so) after this long")
          .unit(kTime)
          .range(non_negative()),
  };
}

// Each effect a recipe leaves unset follows from the values (load_recipe's
// derive_effects); the descriptions say from what.
std::vector<KeySpec> effects_keys() {
  return {
      key<&Recipe::effects, &Effects::gravity>(
          "effects.gravity", "gravity on the free grains (bed preparation always turns it on)"),
      key<&Recipe::effects, &Effects::normal_damping>(
          "effects.normal_damping", "normal dashpot -gamma_n m_eff v_n; unset: on if material.gamma_n > 0"),
      key<&Recipe::effects, &Effects::friction>(
          "effects.friction",
          "Cundall-Strack tangential spring with Coulomb cap mu |F_n|, in every contact (the ball's too); unset: on "
          "if a mu the scene uses is > 0 (material.mu, impact.ball_mu, a bed's preparation.pour_mu)"),
      key<&Recipe::effects, &Effects::tangential_damping>(
          "effects.tangential_damping",
          "tangential dashpot -gamma_t m_eff v_t (only with friction); unset: on if material.gamma_t > 0"),
      key<&Recipe::effects, &Effects::energy_ledger>(
          "effects.energy_ledger",
          "track dissipation and stored energy per channel; unset: as output.energy in an impact or cross-check, "
          "off in a bed recipe (bed preparation turns it off); false with output.energy = true is refused"),
      key<&Recipe::effects, &Effects::freeze_at_rest>(
          "effects.freeze_at_rest",
          "take grains at rest, far from any motion, out of the step loop until something reaches them "
          "(impacts; bed preparation turns it off)"),
      key<&Recipe::effects, &Effects::freeze_speed>(
          "effects.freeze_speed",
          "a grain freezes when it and every neighbour move slower than this at two successive checks; 0: "
          "none ever freezes")
          .unit(kSpeed)
          .range(non_negative()),
      key<&Recipe::effects, &Effects::thaw_speed>("effects.thaw_speed",
                                                  "a frozen grain thaws when a neighbour moves faster than this")
          .unit(kSpeed)
          .range(non_negative()),
      key<&Recipe::effects, &Effects::thaw_force_fraction>(
          "effects.thaw_force_fraction",
          "... or when its contact force has changed since it froze by more than this fraction of the contact forces it carried then (at least its weight)")
          .range(non_negative()),
      key<&Recipe::effects, &Effects::freeze_check_interval>("effects.freeze_check_interval",
                                                             "time between checks for grains to freeze")
          .unit(kTime)
          .range(positive()),
  };
}

// Health checks during a run (sim/core/health_check.hpp): bed, impact and
// cross-check recipes alike, copied into run and preparation by the loader.
std::vector<KeySpec> health_keys() {
  using H = sim::HealthLimits;
  return {
      key<&Recipe::health, &H::every>("health.every",
                                      "steps between health checks (non-finite values, the deepest overlap, "
                                      "particles out of the domain); 0: never")
          .unit("steps")
          .range(non_negative()),
      key<&Recipe::health, &H::max_overlap>("health.max_overlap",
                                            "stop the run when two particles overlap by more than this fraction of "
                                            "the smaller one's diameter")
          .range({Bound{0.0, false}, Bound{1.0, true}}),
      key<&Recipe::health, &H::ceiling>("health.ceiling",
                                        "stop the run when a free particle is higher than this above the floor "
                                        "(below the floor always stops it)")
          .unit(kLength)
          .range(positive()),
  };
}

std::vector<KeySpec> output_keys() {
  return {
      key<&Recipe::progress_interval>("output.progress_interval",
                                      "wall-clock seconds between progress lines in a non-interactive log")
          .unit("s")
          .range(positive()),
      key<&Recipe::output_energy>(
          "output.energy",
          "impact and cross-check: write energy.csv (crater_energy.csv), the Fig. 2 chart energy_partition and the "
          "energy shares of summary.json and result.csv, for which the energy ledger runs; false: none of them")
          .kinds({RecipeKind::Impact, RecipeKind::Crosscheck, RecipeKind::Box2dCrosscheck}),
      key<&Recipe::timeline_every>(
          "output.timeline_every",
          "bed: preparation time between rows of preparation.csv (and its chart preparation.png); each phase's "
          "end is a row too; 0: no timeline")
          .unit(kTime)
          .range(non_negative())
          .kinds({RecipeKind::Bed}),
      key<&Recipe::vtk_every>(
          "output.vtk_every",
          "impact and bed: time between captures of the particles and contacts as VTK files for ParaView "
          "(vtk/*.vtp, particles.pvd and contacts.pvd, the time series), since release or over the preparation, "
          "and one of the end state; 0: none")
          .unit(kTime)
          .range(non_negative())
          .kinds({RecipeKind::Impact, RecipeKind::Bed}),
      key<&Recipe::dump_every>(
          "output.dump_every",
          "impact and bed: time between captures of the particles as LAMMPS text dumps for OVITO "
          "(dump/particles_*.lammpstrj, the columns of the exported LAMMPS deck's trajectory), and one of the end "
          "state; 0: none")
          .unit(kTime)
          .range(non_negative())
          .kinds({RecipeKind::Impact, RecipeKind::Bed}),
  };
}

std::vector<KeySpec> impact_keys() {
  using I = sim::ImpactSpec;
  return {
      key<&Recipe::bed_recipe>("impact.bed_recipe",
                               "the bed recipe to strike (prepared once, then taken from the cache); this or "
                               "impact.bed_file"),
      key<&Recipe::bed_file>("impact.bed_file",
                             "a bed file to strike instead (crater import lammps makes one, a run's final.bed is "
                             "one); this or impact.bed_recipe"),
      key<&Recipe::bed_set>("impact.bed_set",
                            "overrides of the bed recipe's keys, 'bed.seed=3; bed.n_grains=500' (a sweep over "
                            "bed keys sets it)"),
      key<&Recipe::impact, &I::diameter>("impact.diameter", "ball diameter D_b").unit(kLength).range(positive()),
      key<&Recipe::impact, &I::density_ratio>(
          "impact.density_ratio", "rho_b/rho_g, with rho_g the bed's bulk density (packing x grain density)")
          .range(positive()),
      key<&Recipe::impact, &I::x_fraction>("impact.x_fraction",
                                           "horizontal position of the ball as a fraction of the width")
          .range({Bound{0.0, true}, Bound{1.0, false}}),
      key<&Recipe::impact, &I::v0>("impact.v0", "speed at release, the ball touching the surface")
          .unit(kSpeed)
          .range(non_negative()),
      // Bounded short of horizontal: a ball thrown nearly sideways skims the
      // surface for most of the box before it bites, which is no crater.
      key<&Recipe::impact, &I::angle>("impact.angle",
                                      "direction of the release velocity, degrees from straight down, positive "
                                      "toward +x")
          .unit(kDegrees)
          .range({Bound{-80.0, true}, Bound{80.0, true}}),
      key<&Recipe::ball_mu>("impact.ball_mu", "ball-grain Coulomb friction coefficient").range(non_negative()),
      key<&Recipe::impact_control>(
          "impact.control",
          "the ball-free control: the strike's settled bed and law, no ball, for run.max_time; writes control.csv "
          "(Delta U_g, dissipation, K_g, fastest grain over time) and says whether the bed creeps")
          .kinds({RecipeKind::Impact}),
  };
}

std::vector<KeySpec> settle_keys() {
  using S = sim::SettleProtocol;
  const std::vector<RecipeKind> striking{RecipeKind::Impact, RecipeKind::Crosscheck, RecipeKind::Box2dCrosscheck};
  return {
      key<&Recipe::settle_enabled>(
          "settle.enabled",
          "before the release, let the bed come to rest under the strike's [material] (no ball, a drag, then free; "
          "cached per bed and law); false strikes the bed as stored, which creeps if it was made with more friction")
          .kinds(striking),
      key<&Recipe::settle, &S::drag>(
          "settle.drag", "background drag rate of the first settle.drag_time (takes out the ringing of a bed that "
                         "gives way; no static balance depends on it); 0: none")
          .unit(kRate)
          .range(non_negative())
          .kinds(striking),
      key<&Recipe::settle, &S::drag_time>("settle.drag_time", "how long the drag acts before the free settling")
          .unit(kTime)
          .range(non_negative())
          .kinds(striking),
      key<&Recipe::settle, &S::min_time>(
          "settle.min_time", "settle free at least this long after the drag (a bed at rest at once may still give way)")
          .unit(kTime)
          .range(non_negative())
          .kinds(striking),
      key<&Recipe::settle, &S::rest_speed>(
          "settle.rest_speed", "at rest: no free grain moved faster than this (|v| + |omega| r) for settle.rest_time")
          .unit(kSpeed)
          .range(positive())
          .kinds(striking),
      key<&Recipe::settle, &S::rest_time>("settle.rest_time", "how long every grain must stay that slow")
          .unit(kTime)
          .range(positive())
          .kinds(striking),
      key<&Recipe::settle, &S::max_time>("settle.max_time", "give up settling (and say so) after this much free time")
          .unit(kTime)
          .range(positive())
          .kinds(striking),
      key<&Recipe::settle, &S::probe_time>(
          "settle.probe_time",
          "after rest, the free run that measures the bed's own creep (its Delta U_g, scaled to run.max_time, is "
          "compared with settle.creep_limit)")
          .unit(kTime)
          .range(positive())
          .kinds(striking),
      key<&Recipe::creep_limit>(
          "settle.creep_limit",
          "the bed's own |Delta U_g| over a strike above which check and run warn that it creeps; 0: 1 % of the "
          "strike's E0 (before the run its lower bound m_b v0^2/2 + m_b g D_b/10)")
          .unit("m_g g d_g")
          .range(non_negative())
          .kinds(striking),
  };
}

// run.dt is a number or "auto" (Recipe::dt_auto); "auto" becomes a number
// when the recipe loads.
constexpr std::string_view kAuto = "auto";

Value get_run_dt(const Recipe& r) { return r.dt_auto ? Value(std::string(kAuto)) : Value(r.run.step.dt); }

void set_run_dt(Recipe& r, const Value& v) {
  r.dt_auto = std::holds_alternative<std::string>(v);  // check_value lets only "auto" through
  if (!r.dt_auto) r.run.step.dt = std::get<double>(v);
}

KeyBuilder run_dt_key(std::string description) {
  KeySpec k;
  k.path = "run.dt";
  k.type = ValueType::Float;
  k.unit = std::string(kTime);
  k.default_value = get_run_dt(default_recipe());
  k.description = std::move(description);
  k.get = &get_run_dt;
  k.set = &set_run_dt;
  return KeyBuilder(std::move(k), false).range(positive()).words({std::string(kAuto)});
}

std::vector<KeySpec> run_keys() {
  using C = sim::ImpactControl;
  const std::string dt_text = fmt::format(
      "integration time step, or \"auto\": run.dt_fraction x t_c of the lightest grain-grain contact of the bed "
      "struck (t_c with [material]'s k_n and gamma_n), lowered if need be to keep gamma dt <= {} for every "
      "dashpot; at most {} t_c",
      sim::kAutoDampingStep, sim::kMaxTimeStepFraction);
  return {
      run_dt_key(dt_text),
      key<&Recipe::dt_fraction>("run.dt_fraction",
                                "the fraction of t_c that run.dt = \"auto\" steps by; ignored with a number for run.dt")
          .range({Bound{0.0, false}, Bound{sim::kMaxTimeStepFraction, true}}),
      key<&Recipe::run, &C::rest_speed>("run.rest_speed",
                                        "at rest: the ball's speed stayed below this for rest_time")
          .unit(kSpeed)
          .range(positive()),
      key<&Recipe::run, &C::rest_time>("run.rest_time", "how long the ball must stay slow and still")
          .unit(kTime)
          .range(positive()),
      key<&Recipe::run, &C::creep_distance>(
          "run.creep_distance", "at rest: the ball moved less than this over rest_time (no creeping)")
          .unit(kLength)
          .range(positive()),
      key<&Recipe::run, &C::max_time>("run.max_time", "stop (and say so) if not at rest by then")
          .unit(kTime)
          .range(positive()),
      key<&Recipe::run, &C::sample_interval>("run.sample_interval",
                                             "time between rows of track.csv and energy.csv")
          .unit(kTime)
          .range(positive()),
      key<&Recipe::run, &C::step, &sim::StepSettings::skin>("run.skin",
                                  "Verlet neighbour skin: pairs closer than this are listed, the lists rebuilt "
                                  "when a particle has moved half of it (changes the cost, not the forces)")
          .unit(kLength)
          .range(positive()),
  };
}

std::vector<KeySpec> frames_keys() {
  using F = FrameSettings;
  return {
      key<&Recipe::frames, &F::every>("frames.every",
                                      "time between captured frames (of the impact, or of the whole preparation "
                                      "in a bed recipe); 0 captures none")
          .unit(kTime)
          .range(non_negative()),
      key<&Recipe::frames, &F::width>("frames.width", "frame width").unit("px").range({Bound{16, true}, Bound{4096, true}}),
      key<&Recipe::frames, &F::height>("frames.height", "frame height").unit("px").range({Bound{16, true}, Bound{4096, true}}),
      key<&Recipe::frames, &F::colour>(
          "frames.colour",
          "grain colours: initial-x bands (the paper's Fig. 1), speed, contact force, a synthetic photoelastic "
          "image, the coarse-grained pressure or shear stress, or for debugging a bed: local packing, coordination (rattlers apart), psi6 bond order, deepest "
          "overlap")
          .choices({"initial_x", "speed", "force", "packing", "coordination", "psi6", "overlap", "photoelastic",
                    "pressure", "shear"}),
      key<&Recipe::frames, &F::band_width>("frames.band_width", "width of the initial-x bands")
          .unit(kLength)
          .range(positive()),
      key<&Recipe::frames, &F::view>("frames.view", "what a frame shows: the whole bed or the crater around the ball")
          .choices({"bed", "crater"})
          .kinds({RecipeKind::Impact}),
      key<&Recipe::frames, &F::movie>("frames.movie", "assemble the frames into movie.mp4 (needs ffmpeg)"),
      key<&Recipe::frames, &F::fps>("frames.fps", "movie frame rate").unit("1/s").range(positive()),
      key<&Recipe::frames, &F::snapshot_early>(
          "frames.snapshot_early", "time of montage panel a (early penetration); negative: no montage")
          .unit(kTime)
          .kinds({RecipeKind::Impact}),
      key<&Recipe::frames, &F::snapshot_late>("frames.snapshot_late",
                                              "time of montage panel b (late penetration); negative: none")
          .unit(kTime)
          .kinds({RecipeKind::Impact}),
  };
}

std::vector<KeySpec> model_keys() {
  using M = PonceletRecipe;
  return {
      key<&Recipe::model, &M::A>("model.A", "static resistance constant A of Eq. (10)").range(positive()),
      key<&Recipe::model, &M::B>("model.B", "dynamic friction constant B of Eq. (10)").range(non_negative()),
      key<&Recipe::model, &M::shape>("model.shape", "static force shape f(x): 3D (Eq. 6), 2D (Eq. 7) or both")
          .choices({"3d", "2d", "both"}),
      key<&Recipe::model, &M::rho_g_over_rho_b>("model.rho_g_over_rho_b",
                                                "density ratios rho_g/rho_b, one curve each, comma-separated"),
      key<&Recipe::model, &M::v0_max>("model.v0_max", "largest release speed v0/sqrt(g D_b)").range(positive()),
      key<&Recipe::model, &M::points>("model.points", "release speeds per curve (log-spaced, plus v0 = 0)")
          .range({Bound{2, true}, Bound{10000, true}}),
  };
}

std::vector<KeySpec> lammps_keys() {
  return {
      key<&Recipe::lammps, &LammpsSettings::executable>(
          "lammps.executable", "the LAMMPS program the cross-check runs (a name on PATH, or a path)"),
      key<&Recipe::lammps, &LammpsSettings::zero_springs>(
          "lammps.zero_springs",
          "start crater's run with every tangential spring at zero, as LAMMPS starts (a data file carries none)"),
  };
}

std::vector<KeySpec> box2d_keys() {
  using B = Box2dSettings;
  return {
      key<&Recipe::box2d, &B::drops>(
          "box2d.drops",
          "the drops, each run in crater and in Box2D: 'D_b:rho_b/rho_g:v0' triples (d_g, -, sqrt(g d_g)) separated "
          "by ';', e.g. '20:2:0; 20:2:2'; [impact]'s diameter, density_ratio and v0 are not used"),
      key<&Recipe::box2d, &B::steps_per_time>(
          "box2d.steps_per_time",
          "Box2D steps per time unit (512: h = 2^-9, ~8.5 sub-steps of a 60 Hz frame; a power of two keeps the free "
          "fall exact in float32)")
          .unit("1/sqrt(d_g/g)")
          .range({Bound{1.0, true}, Bound{100000.0, true}}),
      key<&Recipe::box2d, &B::velocity_iterations>("box2d.velocity_iterations",
                                                   "velocity (impulse) iterations per Box2D step (Box2D's default 8)")
          .range({Bound{1, true}, Bound{1000, true}}),
      key<&Recipe::box2d, &B::position_iterations>(
          "box2d.position_iterations", "position-correction iterations per Box2D step (Box2D's default 3)")
          .range({Bound{0, true}, Bound{1000, true}}),
      key<&Recipe::box2d, &B::allow_sleep>("box2d.allow_sleep",
                                           "let Box2D put islands at rest to sleep (off: every grain is integrated)"),
      key<&Recipe::box2d, &B::edge_copy_width>(
          "box2d.edge_copy_width",
          "Box2D has no periodic sides: the grains within this of either side are copied, static, beyond the other")
          .unit(kLength)
          .range(non_negative()),
  };
}

std::vector<KeySpec> build_schema() {
  std::vector<KeySpec> all;
  for (auto part : {top_level_keys(), bed_keys(), impact_keys(), material_keys(), preparation_keys(),
                    run_keys(), settle_keys(), frames_keys(), model_keys(), lammps_keys(), box2d_keys(), effects_keys(), health_keys(),
                    output_keys()})
    all.insert(all.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
  return all;
}

// ---- Cross-key rules ---------------------------------------------------------

std::string check_diameter_order(const Recipe& r) {
  if (r.bed.diameter_min <= r.bed.diameter_max) return {};
  return fmt::format("bed.diameter_min = {}: must be <= bed.diameter_max = {} [d_g]",
                     format_double(r.bed.diameter_min), format_double(r.bed.diameter_max));
}

// Mass of a bed grain of diameter d (a grain of diameter 1 has mass 1).
double grain_mass(double d) { return sim::kGrainDensity * std::numbers::pi * 0.25 * d * d; }

// The lightest grain sets the shortest collision time; a bed recipe's only
// law is the grain law, so it stands in for the projectile too.
std::string check_stable_time_step(const Recipe& r) {
  const double lightest_mass = grain_mass(r.bed.diameter_min);
  try {
    sim::check_time_step(Material{r.material.grain, r.material.grain}, lightest_mass, r.preparation.step.dt);
  } catch (const sim::TimeStepError& e) {
    return fmt::format("preparation.dt = {}: {}", format_double(r.preparation.step.dt), e.what());
  }
  return {};
}

std::string check_box2d_drops(const Recipe& r) {
  if (r.kind != RecipeKind::Box2dCrosscheck) return {};
  try {
    if (parse_box2d_drops(r.box2d.drops).empty()) throw std::invalid_argument("no drops");
  } catch (const std::invalid_argument& e) {
    return fmt::format("box2d.drops = {}: {}; write 'D_b:rho_b/rho_g:v0' triples separated by ';', D_b and "
                       "rho_b/rho_g > 0, v0 >= 0, e.g. \"20:2:0; 20:2:2\"",
                       quote_toml(r.box2d.drops), e.what());
  }
  return {};
}

std::string check_density_list(const Recipe& r) {
  if (r.kind != RecipeKind::Poncelet) return {};
  const std::string bad = fmt::format("model.rho_g_over_rho_b = {}: ", quote_toml(r.model.rho_g_over_rho_b));
  try {
    for (double v : parse_number_list(r.model.rho_g_over_rho_b))
      if (!(v > 0.0)) return bad + fmt::format("every ratio must be > 0, got {}", v);
  } catch (const std::invalid_argument& e) {
    return bad + e.what() + "; write numbers separated by commas, e.g. \"1, 0.3, 0.1\"";
  }
  return {};
}

// The bed an impact strikes must itself be a valid bed recipe.
std::string check_bed_recipe(const Recipe& r) {
  if (!strikes_a_bed(r.kind) || r.bed_recipe.empty() || !r.bed_file.empty())
    return {};  // a missing key, or two, is check_bed_source's
  try {
    const Recipe& bed = bed_of(r);
    if (bed.kind != RecipeKind::Bed)
      return fmt::format("impact.bed_recipe = {}: is a '{}' recipe, not a bed recipe", quote_toml(r.bed_recipe),
                         to_string(bed.kind));
  } catch (const RecipeError& e) {
    return fmt::format("impact.bed_recipe = {}{}: does not load: {}", quote_toml(r.bed_recipe),
                       r.bed_set.empty() ? "" : " with bed_set " + quote_toml(r.bed_set),
                       e.messages().empty() ? std::string("?") : e.messages().front());
  } catch (const std::exception& e) {
    return fmt::format("impact.bed_recipe = {}: {}", quote_toml(r.bed_recipe), e.what());
  }
  return {};
}

// A bed file must read whole (its checksum and values verified) and hold
// grains to strike.
std::string check_bed_file(const Recipe& r) {
  if (!strikes_a_bed(r.kind) || r.bed_file.empty() || !r.bed_recipe.empty()) return {};
  try {
    const sim::Particles& p = bed_file_of(r).state.particles;
    if (std::find(p.kind.begin(), p.kind.end(), sim::Kind::Grain) == p.kind.end())
      return fmt::format("impact.bed_file = {}: holds no free grains to strike", quote_toml(r.bed_file));
  } catch (const std::exception& e) {
    return fmt::format("impact.bed_file = {}: cannot be used: {}", quote_toml(r.bed_file), e.what());
  }
  return {};
}

// The impact's step must resolve the lightest grain of its bed against the
// impact's own material (its ball–grain law included).
std::string check_impact_time_step(const Recipe& r) {
  if (!strikes_a_bed(r.kind)) return {};
  double lightest_mass = 0.0;
  try {
    lightest_mass = lightest_grain_mass(r);
  } catch (const std::exception&) {
    return {};  // reported by check_bed_recipe, check_bed_file or check_bed_source
  }
  try {
    sim::check_time_step(r.material, lightest_mass, r.run.step.dt);
  } catch (const sim::TimeStepError& e) {
    return fmt::format("run.dt = {}: {}", format_double(r.run.step.dt), e.what());
  }
  return {};
}

// The height of the bed an impact strikes: its highest free grain (a bed
// file), or its grains' area over the width at packing 0.8 (a bed recipe).
double bed_height(const Recipe& r) {
  if (!r.bed_file.empty()) {
    const sim::Particles& p = bed_file_of(r).state.particles;
    double top = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == sim::Kind::Grain) top = std::max(top, p.y[i]);
    return top;
  }
  const sim::BedSpec& b = bed_of(r).bed;
  const double mean_d2 = (b.diameter_min * b.diameter_min + b.diameter_min * b.diameter_max +
                          b.diameter_max * b.diameter_max) / 3.0;  // <d²> of diameters uniform in [min, max]
  return b.n_grains * 0.25 * std::numbers::pi * mean_d2 / (0.8 * b.width);
}

// The radius of the lightest grain (grain mass = density π r²).
double lightest_grain_radius(const Recipe& r) {
  return std::sqrt(lightest_grain_mass(r) / (sim::kGrainDensity * std::numbers::pi));
}

// What the impact checks read of the bed struck: its lightest grain, its
// height, its particles, its width and its largest grain; nothing if the bed
// did not load (the bed checks report that).
struct StruckBed {
  double grain_mass, grain_radius, height, particles, width, largest_grain_radius;
};
std::optional<StruckBed> struck_bed(const Recipe& r) {
  if (!strikes_a_bed(r.kind)) return std::nullopt;
  try {
    StruckBed b{lightest_grain_mass(r), lightest_grain_radius(r), bed_height(r), 0.0, 0.0, 0.0};
    if (!r.bed_file.empty()) {
      const sim::BedFile& file = bed_file_of(r);
      const sim::Particles& p = file.state.particles;
      b.particles = static_cast<double>(p.size());
      b.width = file.box.width;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == sim::Kind::Grain) b.largest_grain_radius = std::max(b.largest_grain_radius, p.radius[i]);
    } else {
      const sim::BedSpec& spec = bed_of(r).bed;
      b.particles = spec.n_grains + std::floor(spec.width / spec.floor_diameter);
      b.width = spec.width;
      b.largest_grain_radius = 0.5 * spec.diameter_max;
    }
    return b;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The fastest body of an impact is the ball: at most its v0 plus what it
// gains falling through the whole bed unresisted. Per step it must move less
// than kMaxStepTravel of the smallest grain radius, or a contact could be
// stepped over in a few steps.
constexpr double kMaxStepTravel = 0.1;
std::string check_ball_step(const Recipe& r) {
  const std::optional<StruckBed> bed = struck_bed(r);
  if (!bed) return {};
  const double r_min = bed->grain_radius, height = bed->height;
  const double g = 1.0;  // the unit of acceleration
  const double v_max = std::sqrt(r.impact.v0 * r.impact.v0 + 2.0 * g * height);
  const double travel = v_max * r.run.step.dt;
  if (travel <= kMaxStepTravel * r_min) return {};
  const double dt_max = kMaxStepTravel * r_min / v_max;
  const std::string fraction =
      r.dt_auto ? fmt::format(" (run.dt_fraction to at most {:.3g})", dt_max / r.run.step.dt * r.dt_fraction) : "";
  return fmt::format(
      "run.dt = {}: the ball can reach {:.4g} sqrt(g d_g) (v0 = {:g}, then falling through the {:.4g} d_g bed) and "
      "would move {:.3g} d_g per step, more than {} of the smallest grain radius {:.3g}; lower run.dt to at most "
      "{:.3g}{} or impact.v0",
      format_double(r.run.step.dt), v_max, r.impact.v0, height, travel, kMaxStepTravel, r_min, dt_max, fraction);
}

// A head-on hit at v0 presses a struck grain of mass m into the ball by about
// δ = v0 sqrt(m / k_n) (the spring's amplitude, damping aside). Above
// kMaxImpactOverlap of the grain's radius the soft-contact model no longer
// describes two grains touching.
constexpr double kMaxImpactOverlap = 0.5;
std::string check_impact_overlap(const Recipe& r) {
  const std::optional<StruckBed> bed = struck_bed(r);
  if (!bed) return {};
  const double m = bed->grain_mass, r_min = bed->grain_radius;
  const double kn = std::min(r.material.grain.kn, r.material.projectile.kn);
  const double overlap = r.impact.v0 * std::sqrt(m / kn);
  if (overlap <= kMaxImpactOverlap * r_min) return {};
  const double v0_max = kMaxImpactOverlap * r_min / std::sqrt(m / kn);
  const double kn_min = m * std::pow(r.impact.v0 / (kMaxImpactOverlap * r_min), 2);
  return fmt::format(
      "impact.v0 = {}: a grain struck head-on at this speed would overlap the ball by about v0 sqrt(m/k_n) = "
      "{:.3g} d_g, {:.0f} % of its radius {:.3g} (at most {:.0f} %); lower impact.v0 to at most {:.3g} or raise "
      "material.kn to at least {:.3g}",
      format_double(r.impact.v0), overlap, 100.0 * overlap / r_min, r_min, 100.0 * kMaxImpactOverlap, v0_max, kn_min);
}

// The ledger is what energy.csv, the chart and the shares are read from.
// ---- What a run would cost, estimated before it starts ----------------------
// A run that cannot end in reason is refused with the estimate and the key to
// change, by `crater check` as by `crater run`, instead of starting and
// running for years, or growing until the allocator gives up.

// One thread's cost of a particle-step: DenseBed/20000 runs 4.1·10⁷
// particle-steps/s here (docs/performance.md), an impact somewhat fewer.
constexpr double kSecondsPerParticleStep = 3.0e-8;
constexpr double kMaxWallSeconds = 7.0 * 86400.0;  // a week of one core
// What a particle holds in a run: bytes_per_particle is 292 on one thread
// and 416 on two (the benchmark's counter); the lists and samples on top.
constexpr double kBytesPerParticle = 600.0;
constexpr double kMaxGridCells = 5.0e7;  // NeighbourList's own limit

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 8.0e9;
}

std::string duration_text(double seconds) {
  if (!(seconds < 1e300)) return "forever";
  if (seconds < 3600) return fmt::format("{:.3g} min", seconds / 60);
  if (seconds < 86400 * 3) return fmt::format("{:.3g} h", seconds / 3600);
  if (seconds < 86400.0 * 365 * 3) return fmt::format("{:.3g} days", seconds / 86400);
  return fmt::format("{:.3g} years", seconds / (86400.0 * 365.25));
}

// "" if `steps` of `particles` fit in memory and in a week of one core, else
// what they would cost, ending with `remedy`.
std::atomic<bool>& long_runs_allowed() {
  static std::atomic<bool> allowed{false};
  return allowed;
}

std::string cost_refusal(double particles, double steps, const std::string& remedy) {
  const double bytes = particles * kBytesPerParticle, memory = physical_memory_bytes();
  if (!(bytes <= 0.8 * memory))
    return fmt::format("{:.3g} particles would need about {:.3g} GiB, more than 80 % of this machine's {:.3g} GiB "
                       "(--force does not lift this); {}",
                       particles, bytes / (1 << 30), memory / (1 << 30), remedy);
  const double wall = steps * particles * kSecondsPerParticleStep;
  if (!(wall <= kMaxWallSeconds) && !long_runs_allowed().load())
    return fmt::format("{:.3g} steps of {:.3g} particles: about {} of stepping on one core at {:.0f} ns a "
                       "particle-step (the limit is a week); {}, or give --force to run it anyway",
                       steps, particles, duration_text(wall), kSecondsPerParticleStep * 1e9, remedy);
  return {};
}

std::string check_impact_cost(const Recipe& r) {
  const std::optional<StruckBed> bed = struck_bed(r);
  if (!bed) return {};
  const double steps = r.run.max_time / r.run.step.dt;
  const std::string why = cost_refusal(bed->particles + 1.0, steps,
                                       "lower run.max_time, or raise run.dt (run.dt_fraction; material.kn sets t_c)");
  if (why.empty()) return {};
  return fmt::format("run.max_time = {} at run.dt = {}: {}", format_double(r.run.max_time),
                     format_double(r.run.step.dt), why);
}

// A periodic box narrower than the ball and its neighbours would let the
// ball touch its own image: the neighbour list refuses it at the first step,
// so the check refuses it first.
std::string check_ball_fits_the_box(const Recipe& r) {
  const std::optional<StruckBed> bed = struck_bed(r);
  if (!bed) return {};
  const double width = bed->width, r_max = bed->largest_grain_radius;
  const double needed = 2.0 * (0.5 * r.impact.diameter + r_max + r.run.step.skin);
  if (width >= needed) return {};
  return fmt::format("impact.diameter = {}: the bed is {} wide, and a ball of that diameter would touch its own "
                     "periodic image (the width must be at least 2 (D_b/2 + largest grain radius {} + run.skin {}) "
                     "= {}); lower impact.diameter to at most {} or strike a wider bed",
                     format_double(r.impact.diameter), format_double(width), format_double(r_max),
                     format_double(r.run.step.skin), format_double(needed),
                     format_double(2.0 * (0.5 * width - r_max - r.run.step.skin)));
}

// A bed recipe's preparation: its grains in memory and its planned steps in a
// week, and a neighbour grid NeighbourList can hold (at least one row of cells
// across the width).
std::string check_bed_cost(const Recipe& r) {
  if (r.kind != RecipeKind::Bed) return {};
  const sim::BedSpec& b = r.bed;
  const double cell = b.diameter_max + sim::StepSettings{}.skin;
  const double columns = b.width / cell;
  if (!(columns <= kMaxGridCells))
    return fmt::format("bed.width = {}: the neighbour grid would need at least {:.3g} cells across it (at most {:.3g}); "
                       "lower bed.width",
                       format_double(b.width), columns, kMaxGridCells);
  const double particles = b.n_grains + std::floor(b.width / b.floor_diameter);
  const double steps = (sim::planned_duration(r.preparation) + r.preparation.max_relax_time) / r.preparation.step.dt;
  const std::string why = cost_refusal(particles, steps, "lower bed.n_grains (or the preparation's times, or raise preparation.dt)");
  if (why.empty()) return {};
  return fmt::format("bed.n_grains = {}: {}", b.n_grains, why);
}

// What the state captures would write (runs/state_captures.hpp): on the
// paper's 20,000-grain bed a VTK capture is 2.4 MB of particles and 3.4 MB
// of contacts, a dump 2.2 MB (docs/commands.md). Refused when the estimate
// is more than half the space free where the command runs.
constexpr double kVtkBytesPerParticle = 290.0;
constexpr double kDumpBytesPerParticle = 110.0;

std::string check_capture_size(const Recipe& r) {
  if (!(r.vtk_every > 0.0 || r.dump_every > 0.0)) return {};
  double particles = 0.0, duration = 0.0;
  if (r.kind == RecipeKind::Bed) {
    particles = r.bed.n_grains + std::floor(r.bed.width / r.bed.floor_diameter);
    duration = sim::planned_duration(r.preparation) + r.preparation.max_relax_time;
  } else if (r.kind == RecipeKind::Impact) {
    const std::optional<StruckBed> bed = struck_bed(r);
    if (!bed) return {};
    particles = bed->particles + 1.0;
    duration = r.run.max_time;
  } else {
    return {};
  }
  // One at every interval, the first at 0, and one of the end.
  const auto captures = [&](double every) { return every > 0.0 ? std::floor(duration / every) + 2.0 : 0.0; };
  const double bytes =
      particles * (captures(r.vtk_every) * kVtkBytesPerParticle + captures(r.dump_every) * kDumpBytesPerParticle);
  std::error_code ec;
  const std::filesystem::space_info space = std::filesystem::space(std::filesystem::current_path(ec), ec);
  const double free = ec ? HUGE_VAL : static_cast<double>(space.available);
  if (bytes <= 0.5 * free) return {};
  return fmt::format("output.vtk_every = {}, output.dump_every = {}: {:.3g} VTK captures and {:.3g} dumps of {:.3g} "
                     "particles over {} time units would write about {:.3g} GB, more than half of the {:.3g} GB free "
                     "here (--force does not lift this); raise output.vtk_every or output.dump_every",
                     format_double(r.vtk_every), format_double(r.dump_every), captures(r.vtk_every),
                     captures(r.dump_every), particles, format_double(duration), bytes / 1e9, free / 1e9);
}

std::string check_energy_output(const Recipe& r) {
  if (!strikes_a_bed(r.kind) || !r.output_energy || r.effects.energy_ledger) return {};
  return "effects.energy_ledger = false: output.energy = true needs the ledger (energy.csv, the Fig. 2 chart, the "
         "energy shares); leave effects.energy_ledger unset or set it true, or set output.energy = false";
}

// ---- Text --------------------------------------------------------------------

std::string format_bound(double x, ValueType type) {
  if (type == ValueType::Integer) return fmt::format("{}", static_cast<std::int64_t>(x));
  return fmt::format("{}", x);
}

std::string quoted_list(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + quote_toml(item);
  return out;
}

const char* raw_type_name(const Value& v) {
  static constexpr const char* names[] = {"int", "float", "bool", "string"};
  return names[v.index()];
}

// The accepted numbers alone: "> 0", "(0, 1]", "any".
std::string valid_numbers(const KeySpec& key) {
  const auto& [min, max] = key.range;
  if (min && max)
    return fmt::format("{}{}, {}{}", min->inclusive ? "[" : "(", format_bound(min->value, key.type),
                       format_bound(max->value, key.type), max->inclusive ? "]" : ")");
  if (min) return fmt::format("{} {}", min->inclusive ? ">=" : ">", format_bound(min->value, key.type));
  if (max) return fmt::format("{} {}", max->inclusive ? "<=" : "<", format_bound(max->value, key.type));
  return "any";
}

std::string or_words(const KeySpec& key) { return key.words.empty() ? "" : " or " + quoted_list(key.words); }

std::string range_problem(const KeySpec& key) {
  const bool interval = key.range.min && key.range.max;
  return fmt::format("must be {}{}{}{}", interval ? "in " : "", valid_numbers(key), unit_suffix(key),
                     or_words(key));
}

std::string markdown_cell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

bool Range::contains(double x) const {
  if (min && !(min->inclusive ? x >= min->value : x > min->value)) return false;
  if (max && !(max->inclusive ? x <= max->value : x < max->value)) return false;
  return !std::isnan(x);
}

std::string KeySpec::section() const {
  const auto dot = path.find('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

std::string KeySpec::name() const {
  const auto dot = path.find('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

bool SectionSpec::used_by(RecipeKind kind) const {
  return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

bool KeySpec::used_by(RecipeKind kind) const {
  const SectionSpec* s = find_section(section());
  if (s && !s->used_by(kind)) return false;
  return kinds.empty() || std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

double lightest_grain_mass(const Recipe& r) {
  // From the bed recipe's smallest diameter, or from the bed file's particles
  // themselves (masses are per particle there, whatever their density).
  if (!r.bed_file.empty()) {
    const sim::Particles& p = bed_file_of(r).state.particles;
    double m = HUGE_VAL;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == sim::Kind::Grain) m = std::min(m, p.mass[i]);
    if (!std::isfinite(m)) throw std::invalid_argument("no grains");  // reported by check_bed_file
    return m;
  }
  return grain_mass(bed_of(r).bed.diameter_min);
}

double lightest_contact_time(const Recipe& r) {
  return sim::collision_time(r.material.grain, 0.5 * lightest_grain_mass(r));
}

const std::vector<KeySpec>& schema() {
  static const std::vector<KeySpec> keys = build_schema();
  return keys;
}

const std::vector<SectionSpec>& sections() {
  using enum RecipeKind;
  static const std::vector<SectionSpec> all = {
      // name, kinds that use it, required
      {"bed", {Bed}, true},
      {"impact", {Impact, Crosscheck, Box2dCrosscheck}, true},
      {"material", {Bed, Impact, Crosscheck, Box2dCrosscheck}, false},
      {"preparation", {Bed}, false},
      {"run", {Impact, Crosscheck, Box2dCrosscheck}, false},
      {"settle", {Impact, Crosscheck, Box2dCrosscheck}, false},
      {"frames", {Impact, Bed}, false},
      {"model", {Poncelet}, false},
      {"lammps", {Crosscheck}, false},
      {"box2d", {Box2dCrosscheck}, false},
      {"effects", {Bed, Impact, Crosscheck, Box2dCrosscheck}, false},
      {"health", {Bed, Impact, Crosscheck, Box2dCrosscheck}, false},
      {"output", {Bed, Impact, Poncelet, Crosscheck, Box2dCrosscheck}, false},
  };
  return all;
}

const std::vector<CrossCheck>& cross_checks() {
  static const std::vector<CrossCheck> all = {
      {{"bed.diameter_min", "bed.diameter_max"}, &check_diameter_order},
      {{"preparation.dt", "bed.diameter_min", "material.kn", "material.gamma_n"}, &check_stable_time_step},
      {{"impact.bed_recipe", "impact.bed_set"}, &check_bed_recipe},
      {{"model.rho_g_over_rho_b"}, &check_density_list},
      {{"box2d.drops"}, &check_box2d_drops},
      {{"impact.bed_file"}, &check_bed_file},
      {{"run.dt", "impact.bed_recipe", "impact.bed_file", "material.kn", "material.gamma_n"},
       &check_impact_time_step},
      {{"effects.energy_ledger", "output.energy"}, &check_energy_output},
      {{"run.dt", "impact.v0", "impact.bed_recipe", "impact.bed_file"}, &check_ball_step},
      {{"impact.v0", "material.kn", "impact.bed_recipe", "impact.bed_file"}, &check_impact_overlap},
      {{"run.max_time", "run.dt", "run.dt_fraction", "material.kn", "impact.bed_recipe", "impact.bed_file"},
       &check_impact_cost},
      {{"impact.diameter", "impact.bed_recipe", "impact.bed_file", "run.skin"}, &check_ball_fits_the_box},
      {{"bed.n_grains", "bed.width", "preparation.dt", "preparation.pour_time", "preparation.max_relax_time"},
       &check_bed_cost},
      {{"output.vtk_every", "output.dump_every", "run.max_time", "impact.bed_recipe", "impact.bed_file"},
       &check_capture_size},
      {{"output.vtk_every", "output.dump_every", "bed.n_grains", "preparation.max_relax_time"}, &check_capture_size},
  };
  return all;
}

void allow_long_runs(bool allowed) { long_runs_allowed().store(allowed); }

const KeySpec* find_key(std::string_view path) {
  const auto& keys = schema();
  const auto it = std::find_if(keys.begin(), keys.end(), [&](const KeySpec& k) { return k.path == path; });
  return it == keys.end() ? nullptr : &*it;
}

const SectionSpec* find_section(std::string_view name) {
  const auto& all = sections();
  const auto it = std::find_if(all.begin(), all.end(), [&](const SectionSpec& s) { return s.name == name; });
  return it == all.end() ? nullptr : &*it;
}

void reset_to_default(Recipe& recipe, std::string_view path) {
  const KeySpec* key = find_key(path);
  if (!key) throw std::logic_error("reset_to_default: no key " + std::string(path));
  key->set(recipe, key->default_value);
}

std::string type_name(ValueType type) {
  switch (type) {
    case ValueType::Integer:
      return "int";
    case ValueType::Float:
      return "float";
    case ValueType::Boolean:
      return "bool";
    case ValueType::String:
      return "string";
    case ValueType::Enum:
      return "enum";
  }
  return "?";
}

std::string type_text(const KeySpec& key) { return type_name(key.type) + or_words(key); }

std::string expected_text(const KeySpec& key) {
  if (!key.words.empty()) {
    const bool positive_only = key.range.min && !key.range.min->inclusive && key.range.min->value == 0.0 &&
                               !key.range.max;
    return (positive_only ? std::string("a positive number") : "a number " + valid_numbers(key)) + or_words(key);
  }
  const std::string choices = key.type == ValueType::Enum ? " (one of " + valid_text(key) + ")" : "";
  return type_name(key.type) + choices;
}

std::string valid_text(const KeySpec& key) {
  switch (key.type) {
    case ValueType::Boolean:
      return "true, false";
    case ValueType::String:
      return "any";
    case ValueType::Enum:
      return quoted_list(key.choices);
    case ValueType::Integer:
    case ValueType::Float:
      break;
  }
  return valid_numbers(key) + or_words(key);
}

std::string unit_suffix(const KeySpec& key) {
  return key.unit.empty() || key.unit == "-" ? std::string() : " [" + key.unit + "]";
}

std::string format_double(double x) {
  // fmt's "{}" is the shortest text that reads back to the same double; TOML
  // needs a '.' or an exponent to read it as a float rather than an integer.
  std::string s = fmt::format("{}", x);
  if (std::isfinite(x) && s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string quote_toml(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(static_cast<unsigned char>(c)));
        else
          out += c;
    }
  }
  return out + "\"";
}

std::string format_value(const Value& value) {
  struct Formatter {
    std::string operator()(std::int64_t x) const { return fmt::format("{}", x); }
    std::string operator()(double x) const { return format_double(x); }
    std::string operator()(bool x) const { return x ? "true" : "false"; }
    std::string operator()(const std::string& x) const { return quote_toml(x); }
  };
  return std::visit(Formatter{}, value);
}

std::optional<Value> check_value(const KeySpec& key, const Value& raw, std::string& problem) {
  const auto mismatch = [&]() -> std::optional<Value> {
    problem = fmt::format("expected {}, got {}", expected_text(key), raw_type_name(raw));
    return std::nullopt;
  };
  if (const auto* word = std::get_if<std::string>(&raw); word && !key.words.empty()) {
    if (std::find(key.words.begin(), key.words.end(), *word) != key.words.end()) return raw;
    problem = fmt::format("expected {}, got {}", expected_text(key), quote_toml(*word));
    return std::nullopt;
  }
  Value value = raw;
  switch (key.type) {
    case ValueType::Integer:
      if (!std::holds_alternative<std::int64_t>(raw)) return mismatch();
      break;
    case ValueType::Float:
      // An integer literal is a fine float (width = 40); not the other way round.
      if (const auto* i = std::get_if<std::int64_t>(&raw))
        value = static_cast<double>(*i);
      else if (!std::holds_alternative<double>(raw))
        return mismatch();
      if (!std::isfinite(std::get<double>(value))) {
        problem = "must be a finite number" + unit_suffix(key);
        return std::nullopt;
      }
      break;
    case ValueType::Boolean:
      if (!std::holds_alternative<bool>(raw)) return mismatch();
      return value;
    case ValueType::String:
      if (!std::holds_alternative<std::string>(raw)) return mismatch();
      return value;
    case ValueType::Enum: {
      const auto* s = std::get_if<std::string>(&raw);
      if (!s) return mismatch();
      if (std::find(key.choices.begin(), key.choices.end(), *s) == key.choices.end()) {
        problem = "must be one of " + valid_text(key);
        return std::nullopt;
      }
      return value;
    }
  }
  const double x = std::holds_alternative<double>(value) ? std::get<double>(value)
                                                         : static_cast<double>(std::get<std::int64_t>(value));
  if (!key.range.contains(x)) {
    problem = range_problem(key);
    return std::nullopt;
  }
  return value;
}

std::string key_reference_markdown() {
  std::string out =
      "| key | type | unit | default | valid | description |\n"
      "|-----|------|------|---------|-------|-------------|\n";
  for (const KeySpec& k : schema()) {
    const std::string def = k.required ? "required" : fmt::format("`{}`", format_value(k.default_value));
    out +=
        fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.path, markdown_cell(type_text(k)), markdown_cell(k.unit),
                    markdown_cell(def), markdown_cell(valid_text(k)), markdown_cell(k.description));
  }
  return out;
}

}  // namespace crater::recipe
