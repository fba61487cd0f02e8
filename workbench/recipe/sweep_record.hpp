#pragma once
// A sweep folder's record of what made it (sweep.toml): the recipe file, its
// name, the chart to draw and the number of points. The sweep writes it
// before any run; `crater merge` and the charts read it back.
#include <filesystem>
#include <optional>
#include <string>

#include "workbench/recipe/recipe.hpp"

namespace crater::recipe {

struct SweepRecord {
  std::string recipe;  // the sweep recipe's path, as it was given
  std::string name;
  std::string chart = "none";
  long long points = 0;
};

// The record of a sweep recipe, as TOML.
std::string sweep_record_toml(const Recipe& r);

// The record in `file`; nullopt, with the reason (file, line, what is wrong)
// in `problem`, when it is missing, not TOML, or lacks a key.
std::optional<SweepRecord> read_sweep_record(const std::filesystem::path& file, std::string* problem);

}  // namespace crater::recipe
