#pragma once
// Where a recipe value came from (file line or --set argument) and the
// collected problems of one recipe, shared by the key parser (recipe.cpp) and
// the sweep parser (sweep.cpp) so both report "file:line: key = value: why".
#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "workbench/recipe/recipe.hpp"

namespace crater::recipe::detail {

// ---- Where things came from, and the collected errors -------------------------

struct Origin {
  int line = 0;  // line in the file, from 1; for an override, its place on the command line
  std::optional<std::string> override_text;  // the --set argument, if from the command line

  bool is_override() const { return override_text.has_value(); }
};

template <class Node>
inline Origin origin_of(const Node& node) {
  return Origin{static_cast<int>(node.source().begin.line), {}};
}

// A problem at line 1 is one of the whole file (a missing key or section).
inline const Origin kWholeFile{1, {}};

// Gathers every problem of a recipe, so the user can fix them all at once.
class Diagnostics {
 public:
  explicit Diagnostics(std::string path) : path_(std::move(path)) {}

  void error(const Origin& origin, const std::string& text) {
    entries_.push_back({origin.is_override(), origin.line, where(origin) + ": " + text});
  }

  // File errors in line order (toml++ iterates a table by key name, not by
  // line), then override errors in command-line order.
  void throw_if_any() {
    if (entries_.empty()) return;
    std::stable_sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
      return std::tie(a.is_override, a.line) < std::tie(b.is_override, b.line);
    });
    std::vector<std::string> messages;
    for (auto& e : entries_) messages.push_back(std::move(e.text));
    throw RecipeError(std::move(messages));
  }

 private:
  struct Entry {
    bool is_override;
    int line;
    std::string text;
  };

  std::string where(const Origin& origin) const {
    if (origin.is_override()) return fmt::format("{} (--set {})", path_, *origin.override_text);
    return fmt::format("{}:{}", path_, origin.line);
  }

  std::string path_;
  std::vector<Entry> entries_;
};

// ---- Values as read, shared helpers (recipe.cpp) -------------------------------

struct RawValue {
  std::optional<Value> value;  // absent for tables, arrays and dates: no key takes them
  std::string type;            // as named in messages: "int", "float", ..., "table"
  std::string text;            // as TOML, for messages; "" for a table
};

RawValue raw_value(const toml::node& node);
// check_value for a value as read; a table or array is a wrong type.
std::optional<Value> check_raw_value(const KeySpec& key, const RawValue& raw, std::string& problem);
// "bed.width = \"wide\"", or just the key when the value is a table.
std::string describe(const std::string& path, const RawValue& raw);
// "bed.widht: unknown key; did you mean 'bed.width'?"
std::string unknown_key(const std::string& path);

}  // namespace crater::recipe::detail
