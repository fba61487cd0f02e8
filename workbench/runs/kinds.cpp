#include "workbench/runs/kind.hpp"

#include <stdexcept>

#include "workbench/runs/kinds/kinds.hpp"

namespace crater::runs {

const std::vector<const Kind*>& registered_kinds() {
  static const std::vector<const Kind*> all = {&kinds::bed, &kinds::impact, &kinds::poncelet, &kinds::crosscheck,
                                               &kinds::box2d_crosscheck};
  return all;
}

const Kind& kind_of(recipe::RecipeKind kind) {
  for (const Kind* k : registered_kinds())
    if (k->kind == kind) return *k;
  throw std::logic_error("recipe kind '" + recipe::to_string(kind) + "' has no entry in workbench/runs/kinds.cpp");
}

}  // namespace crater::runs
