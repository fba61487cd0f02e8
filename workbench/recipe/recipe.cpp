#include "workbench/recipe/diagnostics.hpp"
#include "workbench/recipe/recipe.hpp"
#include "workbench/recipe/sweep.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <filesystem>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>
#include <utility>

namespace crater::recipe {

using namespace detail;

namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& line : lines) out += (out.empty() ? "" : "\n") + line;
  return out;
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

// ---- Values as read, before the schema has seen them ------------------------

RawValue raw_scalar(Value v) {
  static constexpr const char* names[] = {"int", "float", "bool", "string"};
  std::string type = names[v.index()];
  std::string text = format_value(v);
  return {std::move(v), std::move(type), std::move(text)};
}

std::string node_type_name(toml::node_type type) {
  switch (type) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    default:
      return "value";
  }
}

}  // namespace

RawValue detail::raw_value(const toml::node& node) {
  if (const auto* i = node.as_integer()) return raw_scalar(i->get());
  if (const auto* f = node.as_floating_point()) return raw_scalar(f->get());
  if (const auto* b = node.as_boolean()) return raw_scalar(b->get());
  if (const auto* s = node.as_string()) return raw_scalar(s->get());
  std::string text;
  if (!node.is_table()) {  // a table prints on several lines: too much for a message
    std::ostringstream out;
    node.visit([&](const auto& n) { out << n; });
    text = out.str();
  }
  return {std::nullopt, node_type_name(node.type()), std::move(text)};
}

std::optional<Value> detail::check_raw_value(const KeySpec& key, const RawValue& raw, std::string& problem) {
  if (raw.value) return check_value(key, *raw.value, problem);
  problem = fmt::format("expected {}, got {}", expected_text(key), raw.type);
  return std::nullopt;
}

std::string detail::describe(const std::string& path, const RawValue& raw) {
  return raw.text.empty() ? path : path + " = " + raw.text;
}

namespace {

// ---- Suggestions for unknown names ------------------------------------------

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Close enough to be a typo rather than a different word.
bool is_close(std::size_t distance, std::string_view name) { return distance <= 2 + name.size() / 3; }

std::pair<std::string, std::string> split_path(std::string_view path) {
  const auto dot = path.find('.');
  if (dot == std::string_view::npos) return {"", std::string(path)};
  return {std::string(path.substr(0, dot)), std::string(path.substr(dot + 1))};
}

}  // namespace

std::string detail::unknown_key(const std::string& path) {
  const auto [section, name] = split_path(path);
  // Compare the names, with a penalty for another section: a misspelt key is
  // likelier than a key in the wrong section, but both happen.
  const KeySpec* best = nullptr;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const KeySpec& k : schema()) {
    const std::size_t d = edit_distance(name, k.name()) + (k.section() == section ? 0 : 2);
    if (d < best_distance) {
      best = &k;
      best_distance = d;
    }
  }
  if (best && is_close(best_distance, name))
    return fmt::format("{}: unknown key; did you mean '{}'?", path, best->path);
  std::string valid;
  for (const KeySpec& k : schema())
    if (k.section() == section) valid += (valid.empty() ? "" : ", ") + k.name();
  const std::string where = section.empty() ? "at the top level" : "in [" + section + "]";
  return fmt::format("{}: unknown key; the keys {} are: {}", path, where, valid);
}

namespace {

std::string unknown_section(const std::string& name) {
  const SectionSpec* best = nullptr;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  std::string valid;
  for (const SectionSpec& s : sections()) {
    const std::size_t d = edit_distance(name, s.name);
    if (d < best_distance) {
      best = &s;
      best_distance = d;
    }
    valid += (valid.empty() ? "[" : ", [") + s.name + "]";
  }
  if (best && is_close(best_distance, name))
    return fmt::format("[{}]: unknown section; did you mean [{}]?", name, best->name);
  return fmt::format("[{}]: unknown section; the sections are: {}", name, valid);
}

// ---- Gathering the assignments of the file and the command line ------------

struct Assignment {
  RawValue raw;
  Origin origin;
};

struct Collected {
  std::map<std::string, Assignment> values;  // by key path; a later one replaces an earlier
  std::map<std::string, Origin> sections;    // sections the recipe mentions, where first
  const toml::table* sweep = nullptr;        // the [sweep] section, read once the kind is known
  Origin sweep_origin;
};

void collect_section(const std::string& name, const toml::node& node, const Origin& header, Collected& c,
                     Diagnostics& diag) {
  const toml::table* table = node.as_table();
  if (!table) {
    const RawValue raw = raw_value(node);
    diag.error(origin_of(node),
               fmt::format("{}: expected a section [{}], got {}", describe(name, raw), name, raw.type));
    return;
  }
  c.sections.emplace(name, header);
  for (auto&& [k, value] : *table) {
    const std::string path = name + "." + std::string(k.str());
    if (find_key(path))
      c.values[path] = {raw_value(value), origin_of(value)};
    else
      diag.error(origin_of(k), unknown_key(path));
  }
}

void collect_file(const toml::table& doc, Collected& c, Diagnostics& diag) {
  for (auto&& [k, node] : doc) {
    const std::string name(k.str());
    if (name == "sweep" && node.is_table()) {
      c.sweep = node.as_table();
      c.sweep_origin = origin_of(k);
    } else if (find_section(name))
      collect_section(name, node, origin_of(k), c, diag);
    else if (find_key(name))
      c.values[name] = {raw_value(node), origin_of(node)};
    else if (node.is_table())
      diag.error(origin_of(k), unknown_section(name));
    else
      diag.error(origin_of(k), unknown_key(name));
  }
}

// The value is read as TOML, so numbers and booleans keep their type; a bare
// word that is not TOML (--set bed.insertion=random) is taken as a string.
RawValue parse_override_value(const std::string& text) {
  const std::string doc = "value = " + text;
  try {
    const toml::table table = toml::parse(std::string_view(doc), std::string_view("--set"));
    const toml::node* node = table.get("value");
    if (node && table.size() == 1) return raw_value(*node);
  } catch (const toml::parse_error&) {
    // not TOML: a plain string
  }
  return raw_scalar(text);
}

std::string unknown_override_target(const std::string& path) {
  if (find_section(path)) {
    const auto& keys = schema();
    const auto first =
        std::find_if(keys.begin(), keys.end(), [&](const KeySpec& k) { return k.section() == path; });
    return fmt::format("{}: is a section, not a key; set one of its keys, e.g. --set {}=...", path,
                       first->path);
  }
  const auto [section, name] = split_path(path);
  if (!section.empty() && !find_section(section)) return unknown_section(section);
  return unknown_key(path);
}

void collect_override(int index, const std::string& text, Collected& c, Diagnostics& diag) {
  const Origin origin{index, text};
  const auto eq = text.find('=');
  if (eq == std::string::npos) {
    diag.error(origin, "expected section.key=value, e.g. --set bed.n_grains=500");
    return;
  }
  const std::string path = trim(std::string_view(text).substr(0, eq));
  if (!find_key(path)) {
    diag.error(origin, unknown_override_target(path));
    return;
  }
  c.values[path] = {parse_override_value(trim(std::string_view(text).substr(eq + 1))), origin};
  if (const auto section = split_path(path).first; !section.empty()) c.sections.try_emplace(section, origin);
}

// ---- Checking ---------------------------------------------------------------

// Writes every valid value into the recipe and reports the others. Returns
// the keys that failed, so that rules reading them are skipped.
std::set<std::string> apply_values(const Collected& c, Recipe& recipe, Diagnostics& diag) {
  std::set<std::string> failed;
  for (const auto& [path, assignment] : c.values) {
    const KeySpec& key = *find_key(path);
    const RawValue& raw = assignment.raw;
    std::string problem;
    const std::optional<Value> value = check_raw_value(key, raw, problem);
    if (value) {
      key.set(recipe, *value);
    } else {
      diag.error(assignment.origin, describe(path, raw) + ": " + problem);
      failed.insert(path);
    }
  }
  return failed;
}

bool key_used_by(const std::string& path, RecipeKind kind) { return find_key(path)->used_by(kind); }

// Sections the recipe's kind needs or does not know, and required keys.
void check_structure(const Collected& c, const Recipe& recipe, Diagnostics& diag) {
  for (const SectionSpec& s : sections()) {
    const auto it = c.sections.find(s.name);
    const bool used = s.used_by(recipe.kind);
    if (it != c.sections.end() && !used)
      diag.error(it->second, fmt::format("[{}]: not part of a '{}' recipe", s.name, to_string(recipe.kind)));
    if (it == c.sections.end() && used && s.required)
      diag.error(kWholeFile,
                 fmt::format("[{}]: missing section; a '{}' recipe needs one", s.name, to_string(recipe.kind)));
  }
  // A key of a section the kind uses that the kind itself does not (output.energy in a bed recipe).
  for (const auto& [path, assignment] : c.values) {
    const KeySpec& k = *find_key(path);
    const SectionSpec* s = find_section(k.section());
    if (k.used_by(recipe.kind) || (s && !s->used_by(recipe.kind))) continue;  // the section's error says it
    std::string kinds;
    for (RecipeKind kind : k.kinds) kinds += (kinds.empty() ? "'" : ", '") + to_string(kind) + "'";
    diag.error(assignment.origin, fmt::format("{}: not part of a '{}' recipe (only of {})", path,
                                              to_string(recipe.kind), kinds));
  }
  for (const KeySpec& k : schema()) {
    if (!k.required || c.values.contains(k.path) || !key_used_by(k.path, recipe.kind)) continue;
    const auto section = c.sections.find(k.section());
    const Origin& origin = section == c.sections.end() ? kWholeFile : section->second;
    diag.error(origin,
               fmt::format("{}: missing required key ({}: {})", k.path, type_name(k.type), k.description));
  }
}

void check_rules(const Collected& c, const Recipe& recipe, const std::set<std::string>& failed,
                 Diagnostics& diag) {
  for (const CrossCheck& rule : cross_checks()) {
    const bool applicable = std::all_of(rule.keys.begin(), rule.keys.end(), [&](const std::string& k) {
      return !failed.contains(k) && key_used_by(k, recipe.kind);
    });
    if (!applicable) continue;
    const std::string problem = rule.check(recipe);
    if (problem.empty()) continue;
    // Blame the first key the user wrote; if all are defaults, the file as a whole.
    const auto set = std::find_if(rule.keys.begin(), rule.keys.end(),
                                  [&](const std::string& k) { return c.values.contains(k); });
    diag.error(set == rule.keys.end() ? kWholeFile : c.values.at(*set).origin, problem);
  }
}

toml::table parse_document(const std::string& text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw RecipeError({fmt::format("{}:{}: invalid TOML (column {}): {}", path, begin.line, begin.column,
                                   e.description())});
  }
}

toml::table read_document(const std::string& path) {
  // A folder opens as an empty stream on Linux, and would be read as an empty recipe.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw RecipeError({path + ": is a folder, not a recipe file; give a .toml file (crater list shows the recipes of a folder)"});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecipeError({path + ": cannot open the recipe file"});
  std::ostringstream content;
  content << in.rdbuf();
  return parse_document(content.str(), path);
}

// An impact recipe's bed, read once here for the checks and the runners; a
// bed that does not load is kept as its error, for check_bed_recipe or
// check_bed_file to report. Naming both or neither is check_bed_source's.
// The recipe files being loaded on this thread, outermost first: an impact
// whose bed chain comes back to a recipe already being loaded (an impact
// naming itself as its bed) is refused instead of loading for ever.
thread_local std::vector<std::string> loading_chain;

LoadedBed load_bed(const Recipe& impact) {
  if (impact.bed_recipe.empty() == impact.bed_file.empty()) return {};
  try {
    std::error_code ec;
    const std::string bed = std::filesystem::weakly_canonical(impact.bed_recipe, ec).string();
    if (std::find(loading_chain.begin(), loading_chain.end(), bed) != loading_chain.end()) {
      std::string chain;
      for (const std::string& p : loading_chain) chain += p + " -> ";
      throw RecipeError({"the bed chain comes back to a recipe it started from: " + chain + bed});
    }
    if (!impact.bed_file.empty())
      return {nullptr, std::make_shared<const sim::BedFile>(sim::read_bed_file(impact.bed_file)), nullptr};
    return {std::make_shared<const Recipe>(load_bed_recipe(impact)), nullptr, nullptr};
  } catch (...) {
    return {nullptr, nullptr, std::current_exception()};
  }
}

// Two impact recipes that load the same bed: one bed recipe and one bed_set,
// or one bed file.
bool same_bed(const Recipe& a, const Recipe& b) {
  return strikes_a_bed(a.kind) && strikes_a_bed(b.kind) && a.bed_recipe == b.bed_recipe &&
         a.bed_set == b.bed_set && a.bed_file == b.bed_file;
}

// Exactly one of impact.bed_recipe and impact.bed_file: both named is
// refused at the second, neither at [impact] (or the empty key's line).
void check_bed_source(const Collected& c, const Recipe& recipe, Diagnostics& diag) {
  if (!strikes_a_bed(recipe.kind)) return;
  const auto origin = [&](const char* key) {
    if (const auto it = c.values.find(key); it != c.values.end()) return it->second.origin;
    const auto section = c.sections.find("impact");
    return section == c.sections.end() ? kWholeFile : section->second;
  };
  if (!recipe.bed_recipe.empty() && !recipe.bed_file.empty()) {
    const Origin a = origin("impact.bed_recipe"), b = origin("impact.bed_file");
    const bool file_later = std::make_pair(b.is_override(), b.line) >= std::make_pair(a.is_override(), a.line);
    diag.error(file_later ? b : a,
               fmt::format("impact.bed_recipe = {} and impact.bed_file = {}: give exactly one (a bed recipe, "
                           "prepared once and cached, or a bed file)",
                           quote_toml(recipe.bed_recipe), quote_toml(recipe.bed_file)));
  } else if (recipe.bed_recipe.empty() && recipe.bed_file.empty()) {
    diag.error(origin(c.values.contains("impact.bed_file") ? "impact.bed_file" : "impact.bed_recipe"),
               "impact.bed_recipe, impact.bed_file: missing; an impact strikes exactly one: a bed recipe "
               "(impact.bed_recipe = \"small_bed.toml\") or a bed file (impact.bed_file = \"bed.bed\")");
  }
}

// ---- What follows from the values -------------------------------------------

// run.dt = "auto": a fraction of the lightest grain contact's t_c. A bed that
// did not load leaves dt as it is; check_bed_recipe or check_bed_file says why.
void resolve_time_step(Recipe& r) {
  if (!r.dt_auto) return;
  try {
    r.run.step.dt = sim::auto_time_step(r.material, lightest_grain_mass(r), r.dt_fraction);
  } catch (const std::exception&) {
  }
}

// Each effect the recipe leaves unset follows from the values, so nothing a
// scene does not need is computed: friction only if a μ the scene uses is
// above zero (the ball–grain contacts have no tangential spring without it),
// a dashpot only with its γ, the ledger only for an output that reads it. A
// bed's preparation adds its pour_mu; it turns the ledger off and gravity on
// whatever the effects say.
void derive_effects(const Collected& c, Recipe& r) {
  const auto unset = [&](const char* key) { return !c.values.contains(key); };
  sim::Effects& e = r.effects;
  if (unset("effects.friction"))
    e.friction = r.material.grain.mu > 0.0 || (strikes_a_bed(r.kind) && r.ball_mu > 0.0) ||
                 (r.kind == RecipeKind::Bed && r.preparation.pour_mu > 0.0);
  if (unset("effects.normal_damping")) e.normal_damping = r.material.grain.gamma_n > 0.0;
  if (unset("effects.tangential_damping")) e.tangential_damping = r.material.grain.gamma_t > 0.0;
  if (unset("effects.energy_ledger")) e.energy_ledger = strikes_a_bed(r.kind) && r.output_energy;
}

// A damping rate the recipe gives (other than its default) while it
// explicitly switches its dashpot off would be silently ignored: refused, at
// the rate's line. A rate at its default is not a choice (and a resolved
// recipe writes every rate), so switching the dashpot off leaves it alone.
void check_damping_without_effect(const Collected& c, const Recipe& r, Diagnostics& diag) {
  const struct {
    const char* rate;
    double value;
    const char* effect;
    bool on;
    const char* dashpot;
  } pairs[] = {
      {"material.gamma_n", r.material.grain.gamma_n, "effects.normal_damping", r.effects.normal_damping, "normal"},
      {"material.gamma_t", r.material.grain.gamma_t, "effects.tangential_damping", r.effects.tangential_damping,
       "tangential"},
  };
  for (const auto& p : pairs) {
    if (!c.values.contains(p.rate) || !c.values.contains(p.effect) || p.on || !(p.value > 0.0)) continue;
    if (find_key(p.rate)->default_value == Value(p.value)) continue;
    diag.error(c.values.at(p.rate).origin,
               fmt::format("{} = {}: would be ignored, {} = false switches the {} dashpot off; set {} = 0, or {} = "
                           "true (or leave it unset: it follows {})",
                           p.rate, format_double(p.value), p.effect, p.dashpot, p.rate, p.effect, p.rate));
  }
}

// ---- Printing ---------------------------------------------------------------

// The keys of one section, with their unit comments lined up; a long line
// (a description, say) is left out of the alignment rather than pushing
// every comment far to the right.
void print_section_keys(std::string& out, const Recipe& recipe, const std::string& section) {
  constexpr std::size_t kLongLine = 40;
  std::vector<std::pair<std::string, std::string>> lines;  // assignment, unit
  std::size_t width = 0;
  for (const KeySpec& k : schema()) {
    // A key that changes no result (the thread count) is no part of what a
    // run ran (KeySpec::changes_results); summary.json says what a run had.
    if (k.section() != section || !k.used_by(recipe.kind) || !k.changes_results) continue;
    lines.emplace_back(k.name() + " = " + format_value(k.get(recipe)), k.unit);
    if (lines.back().first.size() <= kLongLine) width = std::max(width, lines.back().first.size());
  }
  for (const auto& [assignment, unit] : lines) out += fmt::format("{:<{}}  # {}\n", assignment, width, unit);
}

}  // namespace

RecipeError::RecipeError(std::vector<std::string> messages)
    : std::runtime_error(join_lines(messages)), messages_(std::move(messages)) {}

void set_threads(Recipe& recipe, int threads) {
  recipe.threads = threads;
  recipe.run.step.threads = recipe.preparation.step.threads = threads;
}

namespace {

// load_recipe once its file is read: `path` names it in messages and is the
// folder its bed recipe or bed file is found beside.
Recipe load_document(const toml::table& doc, const std::string& path, const std::vector<std::string>& overrides,
                     const Recipe* known) {
  std::error_code ec;
  loading_chain.push_back(std::filesystem::weakly_canonical(path, ec).string());
  struct Pop {
    ~Pop() { loading_chain.pop_back(); }
  } pop;
  Diagnostics diag(path);
  Collected collected;
  collect_file(doc, collected, diag);
  for (std::size_t i = 0; i < overrides.size(); ++i)
    collect_override(static_cast<int>(i), overrides[i], collected, diag);

  Recipe recipe;
  recipe.path = path;
  const std::set<std::string> failed = apply_values(collected, recipe, diag);
  recipe.material.projectile = recipe.material.grain;
  if (strikes_a_bed(recipe.kind)) {
    recipe.material.projectile.mu = recipe.ball_mu;
    recipe.bed_recipe = resolve_beside(recipe, recipe.bed_recipe);
    recipe.bed_file = resolve_beside(recipe, recipe.bed_file);
    recipe.loaded_bed = known && same_bed(*known, recipe) ? known->loaded_bed : load_bed(recipe);
    resolve_time_step(recipe);
  }
  derive_effects(collected, recipe);
  // [health] is one table for every kind; the sim reads it where it runs.
  recipe.run.step.health = recipe.health;
  recipe.preparation.step.health = recipe.health;
  set_threads(recipe, recipe.threads);
  check_damping_without_effect(collected, recipe, diag);
  check_structure(collected, recipe, diag);
  check_bed_source(collected, recipe, diag);
  check_rules(collected, recipe, failed, diag);
  if (collected.sweep && recipe.kind != RecipeKind::Impact)
    diag.error(collected.sweep_origin, fmt::format("[sweep]: only an impact recipe sweeps, this is a '{}' recipe",
                                                   to_string(recipe.kind)));
  else if (collected.sweep)
    recipe.sweep = parse_sweep(*collected.sweep, recipe, diag);
  diag.throw_if_any();
  return recipe;
}

}  // namespace

Recipe load_recipe(const std::string& path, const std::vector<std::string>& overrides, const Recipe* known) {
  return load_document(read_document(path), path, overrides, known);
}

Recipe load_recipe_text(const std::string& text, const std::string& path, const std::vector<std::string>& overrides) {
  return load_document(parse_document(text, path), path, overrides, nullptr);
}

std::vector<double> parse_number_list(const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, end - start);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      throw std::invalid_argument("'" + item + "' is not a number");
    }
    if (item.find_first_not_of(" \t", used) != std::string::npos)
      throw std::invalid_argument("'" + item + "' is not a number");
    out.push_back(v);
    start = end + 1;
  }
  return out;
}

std::vector<Box2dDropSpec> parse_box2d_drops(const std::string& text) {
  std::vector<Box2dDropSpec> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    std::string item = text.substr(start, end - start);
    start = end + 1;
    if (item.find_first_not_of(" \t") == std::string::npos) continue;  // blank (a trailing ';')
    std::string commas = item;
    for (char& c : commas)
      if (c == ':') c = ',';
      else if (c == ',') c = ';';  // a comma of its own is not a separator here
    std::vector<double> v;
    try {
      v = parse_number_list(commas);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("'" + item + "' is not three numbers D_b:rho_b/rho_g:v0");
    }
    if (v.size() != 3) throw std::invalid_argument("'" + item + "' is not three numbers D_b:rho_b/rho_g:v0");
    if (!(v[0] > 0.0) || !(v[1] > 0.0) || !(v[2] >= 0.0) || !std::isfinite(v[0] + v[1] + v[2]))
      throw std::invalid_argument("'" + item + "': D_b and rho_b/rho_g must be > 0 and v0 >= 0");
    out.push_back({v[0], v[1], v[2]});
  }
  return out;
}

std::vector<std::string> split_bed_set(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    if (std::string item = trim(std::string_view(text).substr(start, end - start)); !item.empty())
      out.push_back(std::move(item));
    start = end + 1;
  }
  return out;
}

Recipe load_bed_recipe(const Recipe& impact) { return load_recipe(impact.bed_recipe, split_bed_set(impact.bed_set)); }

const Recipe& bed_of(const Recipe& impact) {
  if (impact.loaded_bed.recipe) return *impact.loaded_bed.recipe;
  if (impact.loaded_bed.error && impact.bed_file.empty()) std::rethrow_exception(impact.loaded_bed.error);
  throw std::logic_error(impact.path + ": no bed recipe was loaded with this recipe");
}

const sim::BedFile& bed_file_of(const Recipe& impact) {
  if (impact.loaded_bed.file) return *impact.loaded_bed.file;
  if (impact.loaded_bed.error && !impact.bed_file.empty()) std::rethrow_exception(impact.loaded_bed.error);
  throw std::logic_error(impact.path + ": no bed file was loaded with this recipe");
}

std::string resolve_beside(const Recipe& r, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path given(path);
  if (given.empty() || given.is_absolute()) return path;
  // Absolute, so the resolved recipe a run folder keeps reads back from
  // that folder (`crater run --resume`) as from anywhere else.
  const fs::path beside = (fs::path(r.path).parent_path() / given).lexically_normal();
  if (fs::exists(beside)) return fs::absolute(beside).lexically_normal().string();
  return fs::exists(given) ? fs::absolute(given).lexically_normal().string() : path;  // else refused as written
}

std::string resolved_toml(const Recipe& recipe) {
  std::string out = "# Resolved recipe";
  if (!recipe.path.empty()) out += " " + recipe.path;
  out += ": every key, defaults filled in; units in the comments.\n";
  print_section_keys(out, recipe, "");
  for (const SectionSpec& s : sections()) {
    if (!s.used_by(recipe.kind)) continue;
    out += "\n[" + s.name + "]\n";
    print_section_keys(out, recipe, s.name);
  }
  return out;
}

}  // namespace crater::recipe
