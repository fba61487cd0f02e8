#pragma once
// The recipe schema: one entry per key a recipe may set, with its type, unit,
// default, valid range and description. The parser, the resolved-recipe
// printer and the key reference in recipes/README.md all read this one table,
// so they cannot disagree. Units are the grain units of the simulation:
// grain diameter d_g, grain mass m_g, gravity g.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "workbench/recipe/recipe_kind.hpp"

namespace crater::recipe {

struct Recipe;

enum class ValueType { Integer, Float, Boolean, String, Enum };

// A checked recipe value. An enum is held as its string.
using Value = std::variant<std::int64_t, double, bool, std::string>;

struct Bound {
  double value = 0.0;
  bool inclusive = true;
};

// Valid interval of a numeric key; an absent bound is unbounded.
struct Range {
  std::optional<Bound> min;
  std::optional<Bound> max;

  bool contains(double x) const;  // false for NaN
};

struct KeySpec {
  std::string path;  // "bed.n_grains"; a top-level key has no dot
  ValueType type = ValueType::Float;
  std::vector<std::string> choices;  // the allowed strings of an Enum
  std::string unit;                  // "d_g", "m_g g/d_g", ...; "-" if dimensionless
  Value default_value;               // read from a default-constructed Recipe
  Range range;                       // numeric keys only
  bool required = false;
  std::string description;
  // Words a numeric key takes in place of a number (run.dt = "auto").
  std::vector<std::string> words;
  // The recipe kinds that use the key; empty: every kind that uses its section.
  std::vector<RecipeKind> kinds;
  // false for a key that says how a run runs, not what it computes (the
  // thread count: any gives the same bits). It is left out of
  // recipe.resolved.toml, so it is no part of what a run ran: a sweep
  // resumed with another -j reuses its runs.
  bool changes_results = true;
  // Read and write the Recipe field the key stands for. `set` expects a value
  // that has passed check_value.
  Value (*get)(const Recipe&) = nullptr;
  void (*set)(Recipe&, const Value&) = nullptr;

  std::string section() const;  // "bed"; "" for a top-level key
  std::string name() const;     // "n_grains"
  bool used_by(RecipeKind kind) const;  // its section is, and `kinds` allows it
};

struct SectionSpec {
  std::string name;                // "bed" for [bed]
  std::vector<RecipeKind> kinds;   // recipe kinds that use the section
  bool required = false;           // a recipe of those kinds must have it

  bool used_by(RecipeKind kind) const;
};

// A rule spanning several keys. An error is reported at the first of `keys`
// the recipe sets explicitly; the rule is skipped if any of them is invalid
// on its own.
struct CrossCheck {
  std::vector<std::string> keys;
  // Returns "" if the recipe passes, else "key = value: what is wrong".
  std::string (*check)(const Recipe&) = nullptr;
};

// In the order they are documented and printed: top-level keys first.
const std::vector<KeySpec>& schema();
const std::vector<SectionSpec>& sections();
const std::vector<CrossCheck>& cross_checks();

const KeySpec* find_key(std::string_view path);          // nullptr if unknown
const SectionSpec* find_section(std::string_view name);  // nullptr if unknown

// Sets the key at `path` (which must exist) back to its default, so code that
// needs a key's default takes it from here instead of typing it again.
void reset_to_default(Recipe& recipe, std::string_view path);

std::string type_name(ValueType type);  // "int", "float", "bool", "string", "enum"
// The key's type as the reference names it: type_name, and its words ("float or \"auto\"").
std::string type_text(const KeySpec& key);
// What a value of the key must be, for a wrong type: "float", "enum (one of
// \"lattice\", \"random\")", "a positive number or \"auto\"".
std::string expected_text(const KeySpec& key);
// What values are accepted: "> 0", "(0, 1]", "\"lattice\", \"random\"", "any", "> 0 or \"auto\"".
std::string valid_text(const KeySpec& key);
// "[d_g]", or "" for a dimensionless key; appended to range errors.
std::string unit_suffix(const KeySpec& key);

// A value as a TOML literal: 40.0, 2.5e-04 as 0.00025, "lattice", true.
// Doubles are printed with the fewest digits that read back exactly.
std::string format_value(const Value& value);
std::string format_double(double x);
std::string quote_toml(std::string_view text);

// Converts a raw value to the key's type and checks its range. Returns the
// value, or sets `problem` to what is wrong ("must be > 0 [d_g]").
std::optional<Value> check_value(const KeySpec& key, const Value& raw, std::string& problem);

// The whole schema as a Markdown table: key | type | unit | default | valid | description.
std::string key_reference_markdown();
// The keys of [sweep] itself (chart, ensemble; the swept keys are the
// schema's) as a table of the same columns (recipe/sweep.cpp, from the
// constants its parser checks against).
std::string sweep_key_reference_markdown();

}  // namespace crater::recipe
