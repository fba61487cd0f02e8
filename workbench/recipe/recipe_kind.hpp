#pragma once
// What a recipe makes. A closed set rather than a string, so a misspelt kind
// is a compile error instead of a comparison that is silently false, and a
// switch over the kinds is checked for completeness. Recipes, outputs and
// messages spell a kind as its name ("bed", "impact", "poncelet", "crosscheck", "box2d_crosscheck").
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crater::recipe {

enum class RecipeKind { Bed, Impact, Poncelet, Crosscheck, Box2dCrosscheck };

// Every kind, in the order the schema offers them as choices.
const std::vector<RecipeKind>& recipe_kinds();

// Whether recipes of the kind drop a ball on a bed (an impact, and the
// cross-check that runs one impact in crater and in LAMMPS): they name a bed
// and read [impact], [material], [run].
// The Box2D cross-check drops several balls on one bed, in crater and Box2D.
constexpr bool strikes_a_bed(RecipeKind kind) {
  return kind == RecipeKind::Impact || kind == RecipeKind::Crosscheck || kind == RecipeKind::Box2dCrosscheck;
}

// The kind's name: "bed", "impact", "poncelet", "crosscheck".
std::string to_string(RecipeKind kind);
// The kind of that name; nullopt for any other text.
std::optional<RecipeKind> parse_recipe_kind(std::string_view name);

}  // namespace crater::recipe
