#include "workbench/recipe/recipe_kind.hpp"

namespace crater::recipe {

const std::vector<RecipeKind>& recipe_kinds() {
  static const std::vector<RecipeKind> all = {RecipeKind::Bed, RecipeKind::Impact, RecipeKind::Poncelet,
                                              RecipeKind::Crosscheck, RecipeKind::Box2dCrosscheck};
  return all;
}

std::string to_string(RecipeKind kind) {
  switch (kind) {
    case RecipeKind::Bed:
      return "bed";
    case RecipeKind::Impact:
      return "impact";
    case RecipeKind::Poncelet:
      return "poncelet";
    case RecipeKind::Crosscheck:
      return "crosscheck";
    case RecipeKind::Box2dCrosscheck:
      return "box2d_crosscheck";
  }
  return "?";
}

std::optional<RecipeKind> parse_recipe_kind(std::string_view name) {
  for (RecipeKind kind : recipe_kinds())
    if (to_string(kind) == name) return kind;
  return std::nullopt;
}

}  // namespace crater::recipe
