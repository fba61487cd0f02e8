#include "workbench/recipe/sweep_record.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include "workbench/recipe/schema.hpp"

namespace crater::recipe {

std::string sweep_record_toml(const Recipe& r) {
  return fmt::format("# A crater sweep folder; `crater merge` reads this.\nrecipe = {}\nname = {}\nchart = {}\npoints = {}\n",
                     quote_toml(r.path), quote_toml(r.name), quote_toml(r.sweep.chart), r.sweep.points.size());
}

std::optional<SweepRecord> read_sweep_record(const std::filesystem::path& file, std::string* problem) {
  const auto fail = [&](const std::string& why) -> std::optional<SweepRecord> {
    if (problem) *problem = why;
    return std::nullopt;
  };
  toml::table t;
  try {
    t = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    return fail(fmt::format("{}:{}: {}", file.string(), e.source().begin.line, e.description()));
  }
  SweepRecord r;
  const auto recipe = t["recipe"].value<std::string>();
  if (!recipe) return fail(file.string() + ": no 'recipe' (a string: the sweep recipe's path)");
  r.recipe = *recipe;
  r.name = t["name"].value_or(std::string());
  r.chart = t["chart"].value_or(std::string("none"));
  r.points = t["points"].value_or(0LL);
  return r;
}

}  // namespace crater::recipe
