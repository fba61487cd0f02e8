#pragma once
// What a test of recipe checking asks: the message a recipe is refused
// with, and whether it says a given thing.
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "workbench/recipe/recipe.hpp"

namespace crater::test {

// The message load_recipe throws, or "" (and a failure) if it loads.
inline std::string error_of(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    recipe::load_recipe(path, overrides);
  } catch (const recipe::RecipeError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " loaded without error";
  return {};
}

inline ::testing::AssertionResult Contains(const std::string& text, std::string_view part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not in:\n" << text;
}

}  // namespace crater::test
