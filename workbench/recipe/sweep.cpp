#include "workbench/recipe/sweep.hpp"

#include <cmath>
#include <map>
#include <set>

namespace crater::recipe::detail {

namespace {

constexpr std::size_t kMaxPoints = 100000;  // a typo in a range should not start a million runs
constexpr std::int64_t kMaxEnsemble = 1000;
const std::vector<std::string> kCharts = {"none", "depth_scaling", "deceleration", "zero_velocity", "accuracy",
                                          "xi_material"};
constexpr const char* kLandingKey = "impact.x_fraction";  // what an ensemble varies

std::string charts_text() {
  std::string s;
  for (std::size_t i = 0; i < kCharts.size(); ++i) s += (i ? ", \"" : "\"") + kCharts[i] + "\"";
  return s;
}

// One swept assignment as written, with its line.
struct Entry {
  std::string path;
  const toml::node* node;
  Origin origin;
};

// A key an impact recipe may sweep: its own, or one of its bed recipe's
// (bed.*, preparation.*), which then reaches the bed through impact.bed_set.
struct Target {
  const KeySpec* key = nullptr;
  bool of_bed = false;
};

std::optional<Target> target_of(const std::string& path, const Origin& origin, Diagnostics& diag) {
  const KeySpec* key = find_key(path);
  if (!key) {
    diag.error(origin, "sweep." + unknown_key(path));
    return std::nullopt;
  }
  const SectionSpec* section = find_section(key->section());
  if (!section || path == "impact.bed_recipe" || path == "impact.bed_set" || path == "impact.bed_file") {
    diag.error(origin, fmt::format("sweep.{}: cannot be swept; sweep the keys of [impact], [material], [run], "
                                   "[effects], [frames] or of the bed ([bed], [preparation])",
                                   path));
    return std::nullopt;
  }
  if (section->used_by(RecipeKind::Impact)) return Target{key, false};
  if (section->used_by(RecipeKind::Bed)) return Target{key, true};
  diag.error(origin, fmt::format("sweep.{}: [{}] is not part of an impact recipe or of its bed", path,
                                 section->name));
  return std::nullopt;
}

// Flattens `section.key = value` (TOML dotted keys make nested tables).
void flatten(const toml::table& table, const std::string& prefix, std::vector<Entry>& out, Diagnostics& diag) {
  for (auto&& [k, node] : table) {
    const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table(); sub && prefix.empty())
      flatten(*sub, path, out, diag);
    else
      out.push_back({path, &node, origin_of(node)});
  }
}

std::optional<Value> checked(const KeySpec& key, const std::string& path, const toml::node& node,
                             const Origin& origin, Diagnostics& diag) {
  const RawValue raw = raw_value(node);
  std::string problem;
  const std::optional<Value> value = check_raw_value(key, raw, problem);
  if (!value) diag.error(origin, fmt::format("sweep.{}: {}", describe(path, raw), problem));
  return value;
}

double number_of(const toml::node* node) {
  if (const auto* i = node->as_integer()) return static_cast<double>(i->get());
  if (const auto* f = node->as_floating_point()) return f->get();
  return NAN;
}

// { from = a, to = b, count = n, spacing = "linear" | "log" } -> n values from a to b.
std::vector<Value> range_values(const KeySpec& key, const std::string& path, const toml::table& t,
                                const Origin& origin, Diagnostics& diag) {
  const auto fail = [&](const std::string& why) {
    diag.error(origin, fmt::format("sweep.{}: {}; a range is {{ from = 1.0, to = 8.0, count = 4, spacing = "
                                   "\"linear\" or \"log\" }}",
                                   path, why));
    return std::vector<Value>{};
  };
  for (auto&& [k, node] : t)
    if (k != "from" && k != "to" && k != "count" && k != "spacing")
      return fail(fmt::format("unknown range key '{}'", k.str()));
  if (key.type != ValueType::Float && key.type != ValueType::Integer)
    return fail(fmt::format("a range needs a numeric key, this one is {}", type_name(key.type)));
  const double from = t.contains("from") ? number_of(t.get("from")) : NAN;
  const double to = t.contains("to") ? number_of(t.get("to")) : NAN;
  if (!std::isfinite(from) || !std::isfinite(to)) return fail("'from' and 'to' must be numbers");
  const auto* count_node = t.get("count") ? t.get("count")->as_integer() : nullptr;
  if (!count_node || count_node->get() < 2 || count_node->get() > static_cast<std::int64_t>(kMaxPoints))
    return fail(fmt::format("'count' must be an integer in [2, {}]", kMaxPoints));
  const auto* spacing_node = t.get("spacing") ? t.get("spacing")->as_string() : nullptr;
  if (t.contains("spacing") && !spacing_node) return fail("'spacing' must be \"linear\" or \"log\"");
  const std::string spacing = spacing_node ? spacing_node->get() : "linear";
  if (spacing != "linear" && spacing != "log") return fail("'spacing' must be \"linear\" or \"log\"");
  if (spacing == "log" && !(from > 0.0 && to > 0.0)) return fail("a log range needs from > 0 and to > 0");

  const auto n = static_cast<int>(count_node->get());
  std::vector<Value> out;
  for (int k = 0; k < n; ++k) {
    const double f = static_cast<double>(k) / (n - 1);
    double x = spacing == "log" ? from * std::pow(to / from, f) : from + (to - from) * f;
    if (k == n - 1) x = to;  // the end is exact, whatever the rounding on the way
    Value raw = x;
    if (key.type == ValueType::Integer) {
      if (std::fabs(x - std::round(x)) > 1e-9) return fail(fmt::format("{} is not an integer", x));
      raw = static_cast<std::int64_t>(std::llround(x));
    }
    std::string problem;
    auto value = check_value(key, raw, problem);
    if (!value) return fail(fmt::format("{} = {}: {}", path, format_value(raw), problem));
    out.push_back(*value);
  }
  return out;
}

std::string label_value(const Value& v) {
  std::string text = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : format_value(v);
  for (char& c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+')) c = '_';
  return text;
}

}  // namespace

}  // namespace crater::recipe::detail

namespace crater::recipe {

std::string sweep_key_reference_markdown() {
  using detail::charts_text;
  return fmt::format(
      "| key | type | unit | default | valid | description |\n"
      "|-----|------|------|---------|-------|-------------|\n"
      "| `sweep.chart` | enum | - | `\"none\"` | {} | the chart drawn when every run of the sweep is done |\n"
      "| `sweep.ensemble` | int | - | `1` | [1, {}] | runs of each point, differing only in where the ball lands: "
      "member k = 0..N-1 at impact.x_fraction = (k + 0.5)/N; ensemble.csv and the charts take their mean and "
      "standard error; with N > 1 impact.x_fraction cannot be swept |\n",
      charts_text(), detail::kMaxEnsemble);
}

}  // namespace crater::recipe

namespace crater::recipe::detail {

Sweep parse_sweep(const toml::table& table, const Recipe& recipe, Diagnostics& diag) {
  Sweep sweep;
  std::optional<Origin> ensemble_origin;
  std::vector<Entry> list_entries;
  std::vector<std::vector<Entry>> row_entries;
  for (auto&& [k, node] : table) {
    const std::string name(k.str());
    if (name == "chart") {
      const auto* s = node.as_string();
      if (!s || std::find(kCharts.begin(), kCharts.end(), s->get()) == kCharts.end())
        diag.error(origin_of(node), fmt::format("sweep.chart = {}: must be one of {}", raw_value(node).text,
                                                charts_text()));
      else
        sweep.chart = s->get();
    } else if (name == "ensemble") {
      const auto* n = node.as_integer();
      if (!n || n->get() < 1 || n->get() > kMaxEnsemble)
        diag.error(origin_of(node), fmt::format("sweep.ensemble = {}: must be an integer in [1, {}], the runs of "
                                                "each point (member k lands at impact.x_fraction = (k + 0.5)/N)",
                                                raw_value(node).text, kMaxEnsemble));
      else
        sweep.ensemble = static_cast<int>(n->get()), ensemble_origin = origin_of(node);
    } else if (name == "rows") {
      const auto* rows = node.as_array();
      if (!rows || !rows->is_array_of_tables()) {
        diag.error(origin_of(node), "sweep.rows: expected rows as [[sweep.rows]] tables");
        continue;
      }
      for (const toml::node& row : *rows) {
        row_entries.emplace_back();
        flatten(*row.as_table(), "", row_entries.back(), diag);
      }
    } else if (const auto* section = node.as_table()) {
      flatten(*section, name, list_entries, diag);
    } else {
      diag.error(origin_of(k), fmt::format("sweep.{}: expected a swept key such as impact.v0 = [1.0, 2.0], "
                                           "[[sweep.rows]], chart = \"...\" or ensemble = N",
                                           name));
    }
  }
  // toml++ iterates by key name; the user's order is the line order.
  const auto by_line = [](const Entry& a, const Entry& b) { return a.origin.line < b.origin.line; };
  std::stable_sort(list_entries.begin(), list_entries.end(), by_line);
  for (auto& row : row_entries) std::stable_sort(row.begin(), row.end(), by_line);

  // Keys in order: those of the rows, then the lists.
  std::map<std::string, Target> targets;
  const auto note_key = [&](const Entry& e) -> const Target* {
    if (!targets.contains(e.path)) {
      const auto t = target_of(e.path, e.origin, diag);
      if (!t) return nullptr;
      if (t->of_bed && recipe.bed_recipe.empty() && !recipe.bed_file.empty()) {
        diag.error(e.origin, fmt::format("sweep.{}: the recipe strikes impact.bed_file, which has no bed recipe "
                                         "whose keys a sweep could vary",
                                         e.path));
        return nullptr;
      }
      targets[e.path] = *t;
      sweep.keys.push_back(e.path);
    }
    return &targets[e.path];
  };

  std::vector<std::vector<std::pair<std::string, Value>>> rows;
  for (const auto& row : row_entries) {
    rows.emplace_back();
    for (const Entry& e : row) {
      const Target* t = note_key(e);
      if (!t) continue;
      if (e.node->is_array() || e.node->is_table()) {
        diag.error(e.origin, fmt::format("sweep.rows: {} takes one value in a row; lists belong in [sweep]",
                                         e.path));
        continue;
      }
      if (auto v = checked(*t->key, e.path, *e.node, e.origin, diag)) rows.back().emplace_back(e.path, *v);
    }
  }
  const std::set<std::string> row_keys(sweep.keys.begin(), sweep.keys.end());
  std::vector<std::pair<std::string, std::vector<Value>>> lists;
  for (const Entry& e : list_entries) {
    if (row_keys.contains(e.path)) {
      diag.error(e.origin, fmt::format("sweep.{}: also set by [[sweep.rows]]; sweep a key one way", e.path));
      continue;
    }
    const Target* t = note_key(e);
    if (!t) continue;
    std::vector<Value> values;
    if (const auto* array = e.node->as_array()) {
      if (array->empty()) diag.error(e.origin, fmt::format("sweep.{}: the list is empty", e.path));
      for (const toml::node& item : *array)
        if (auto v = checked(*t->key, e.path, item, origin_of(item), diag)) values.push_back(*v);
    } else if (const auto* range = e.node->as_table()) {
      values = range_values(*t->key, e.path, *range, e.origin, diag);
    } else {
      diag.error(e.origin, fmt::format("sweep.{}: expected a list [a, b, ...] or a range {{ from, to, count }}, "
                                       "got one value; a fixed value belongs in its own section",
                                       e.path));
    }
    if (!values.empty()) lists.emplace_back(e.path, std::move(values));
  }
  if (rows.empty()) rows.emplace_back();
  if (sweep.ensemble > 1 && targets.contains(kLandingKey)) {
    int line = 0;  // where the sweep sets it
    for (const Entry& e : list_entries)
      if (e.path == kLandingKey) line = e.origin.line;
    for (const auto& row : row_entries)
      for (const Entry& e : row)
        if (e.path == kLandingKey && line == 0) line = e.origin.line;
    diag.error(*ensemble_origin,
               fmt::format("sweep.ensemble = {}: the sweep also sweeps {} (line {}), which an ensemble spreads "
                           "itself, member k at (k + 0.5)/{}; sweep one or the other",
                           sweep.ensemble, kLandingKey, line, sweep.ensemble));
    return sweep;
  }

  // Counted in a double: four lists of 65,536 values make 2^64 runs, which a
  // product of std::size_t wraps to 0 (a sweep of nothing that passed this check).
  double runs = static_cast<double>(rows.size());
  for (const auto& [path, values] : lists) runs *= static_cast<double>(values.size());
  runs *= sweep.ensemble;
  if (sweep.keys.empty()) {
    diag.error(origin_of(table), "[sweep]: no swept keys; list values, e.g. impact.v0 = [1.0, 2.0]");
    return sweep;
  }
  if (runs > static_cast<double>(kMaxPoints)) {
    diag.error(origin_of(table), fmt::format("[sweep]: {:.0f} runs; at most {} per sweep", runs, kMaxPoints));
    return sweep;
  }
  const auto total = static_cast<std::size_t>(runs);

  // A key's name alone labels a run, unless two swept keys share it.
  std::map<std::string, int> name_count;
  for (const auto& path : sweep.keys) ++name_count[find_key(path)->name()];
  std::set<std::string> labels;
  std::size_t combination = 0;
  const std::size_t per_row = total / rows.size() / static_cast<std::size_t>(sweep.ensemble);
  for (const auto& row : rows) {
    std::vector<std::size_t> at(lists.size(), 0);
    for (std::size_t n = 0; n < per_row; ++n, ++combination) {
      SweepPoint p;
      p.values = row;
      for (std::size_t l = 0; l < lists.size(); ++l) p.values.emplace_back(lists[l].first, lists[l].second[at[l]]);
      std::string bed_set = recipe.bed_set;
      for (const auto& [path, value] : p.values) {
        const KeySpec& key = *find_key(path);
        p.label += (p.label.empty() ? "" : "_") + (name_count[key.name()] > 1 ? path : key.name()) + "=" +
                   label_value(value);
        if (targets[path].of_bed)
          bed_set += (bed_set.empty() ? "" : "; ") + path + "=" + format_value(value);
        else
          p.overrides.push_back(path + "=" + format_value(value));
      }
      if (bed_set != recipe.bed_set) p.overrides.push_back("impact.bed_set=" + quote_toml(bed_set));
      if (!labels.insert(p.label).second)
        diag.error(origin_of(table), fmt::format("[sweep]: the run {} is listed twice", p.label));
      p.ensemble_point = combination;
      for (int k = 0; k < sweep.ensemble; ++k) {
        SweepPoint member = p;
        if (sweep.ensemble > 1) {
          const double x = (k + 0.5) / sweep.ensemble;
          member.member = k;
          member.overrides.push_back(std::string(kLandingKey) + "=" + format_value(x));
          member.label += fmt::format("_x_fraction={:.4g}", x);
        }
        sweep.points.push_back(std::move(member));
      }
      for (std::size_t l = lists.size(); l-- > 0;) {  // odometer: the last list fastest
        if (++at[l] < lists[l].second.size()) break;
        at[l] = 0;
      }
    }
  }
  return sweep;
}

}  // namespace crater::recipe::detail
