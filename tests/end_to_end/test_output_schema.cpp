// The run folders' files against docs/output_schema.md, the page that IS the
// schema: one small recipe of each kind runs through the `crater`
// executable, the page's tables are parsed, and every JSON file and CSV a run
// wrote is held to its table (version, keys and their types, columns in
// order). A file the page does not name fails, so a new output cannot slip
// in undocumented.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/support/cli_helpers.hpp"
#include "workbench/files/csv_table.hpp"
#include "workbench/files/json_reader.hpp"
#include "workbench/files/output_schema.hpp"

namespace fs = std::filesystem;
using crater::files::JsonValue;
using crater::test::run_crater;

namespace {

// ---- The page, parsed ----------------------------------------------------------

struct KeyRow {
  std::string key, type, when;
  std::size_t line = 0;  // in the page, for messages
};
struct ColumnRow {
  std::string name;       // a pattern if it holds <...>: one or more columns
  bool optional = false;  // written only when its condition holds
};
// One table of the page: the files its heading names in backticks, and for
// summary.json the kinds (summary.json's own "kind") it is for. A file's
// schema is every table that names it (the head of every summary, the
// struck bed of every kind that strikes one, each kind's own keys).
struct FileSchema {
  std::vector<std::string> names;
  std::vector<std::string> kinds;
  std::vector<KeyRow> keys;
  std::vector<ColumnRow> columns;
  std::size_t line = 0;
};
struct Schema {
  int version = 0;
  std::string csv_line;  // the CSV's first line, as the page writes it
  std::vector<FileSchema> files;
};

// What a key's type may be; "T or null" where the writer writes null for "none".
const std::set<std::string> kTypes = {"string",           "number",           "integer",         "boolean", "object",
                                      "array of numbers", "array of strings", "array of objects", "string or null",
                                      "boolean or null",  "object or null"};

// The cells of a table row, split on '|' not escaped as "\|".
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return cells;
}

std::vector<std::string> code_spans(const std::string& text) {
  std::vector<std::string> spans;
  for (std::size_t a = text.find('`'); a != std::string::npos; a = text.find('`', a)) {
    const std::size_t b = text.find('`', a + 1);
    if (b == std::string::npos) break;
    spans.push_back(text.substr(a + 1, b - a - 1));
    a = b + 1;
  }
  return spans;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

Schema parse_schema(const fs::path& page) {
  Schema s;
  const std::string text = crater::test::file_text(page);
  std::istringstream in(text);
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t current = kNone;  // the table being read: an index, as s.files grows
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    std::smatch m;
    if (std::regex_search(line, m, std::regex(R"(^Schema version: \*\*(\d+)\*\*)"))) s.version = std::stoi(m[1]);
    if (line.rfind("    # crater output schema", 0) == 0) s.csv_line = line.substr(4);
    if (line.rfind("### ", 0) == 0) {
      FileSchema f;
      f.line = n;
      // "### `summary.json`, kinds `impact`, `crosscheck`: ...": the spans after "kind" are kinds.
      const std::size_t kind_at = line.find(" kind");
      for (const std::string& span : code_spans(line)) {
        if (ends_with(span, ".json") || ends_with(span, ".csv"))
          f.names.push_back(span);
        else if (kind_at != std::string::npos && line.find("`" + span + "`") > kind_at)
          f.kinds.push_back(span);
      }
      current = kNone;
      if (!f.names.empty()) {
        s.files.push_back(f);
        current = s.files.size() - 1;
      }
      continue;
    }
    if (line.rfind("## ", 0) == 0) current = kNone;
    if (current == kNone || line.rfind("|", 0) != 0) continue;
    const std::vector<std::string> c = cells_of(line);
    if (c.empty() || c[0] == "key" || c[0] == "column" || c[0].rfind("---", 0) == 0) continue;
    const std::vector<std::string> spans = code_spans(c[0]);
    EXPECT_FALSE(spans.empty()) << page << ":" << n << ": a row names its key or column in backticks";
    if (spans.empty()) continue;
    if (c.size() == 5) {
      EXPECT_TRUE(kTypes.count(c[1])) << page << ":" << n << ": unknown type '" << c[1] << "'";
      EXPECT_FALSE(c[3].empty()) << page << ":" << n << ": no 'when'";
      EXPECT_FALSE(c[2].empty()) << page << ":" << n << ": no unit (– for none)";
      s.files[current].keys.push_back({spans[0], c[1], c[3], n});
    } else if (c.size() == 3) {
      EXPECT_FALSE(c[1].empty()) << page << ":" << n << ": no unit (– for none)";
      s.files[current].columns.push_back({spans[0], c[0].find("(when") != std::string::npos});
    } else {
      ADD_FAILURE() << page << ":" << n << ": a row of " << c.size() << " cells (3 for a CSV, 5 for a JSON file)";
    }
  }
  return s;
}

const Schema& schema() {
  static const Schema s = parse_schema(fs::path(CRATER_SOURCE_DIR) / "docs" / "output_schema.md");
  return s;
}

// A documented name with <...> placeholders as a regex: "<swept key>" is a
// recipe key's dotted path, any other placeholder one or more characters.
std::regex pattern_of(const std::string& name) {
  std::string re;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '<') {
      const std::size_t close = name.find('>', i);
      re += name.substr(i, close - i + 1) == "<swept key>" ? "[a-z_0-9]+\\.[a-z_0-9.]+" : ".+";
      i = close;
    } else if (std::string("\\^$.|?*+()[]{}").find(name[i]) != std::string::npos) {
      re += std::string("\\") + name[i];
    } else {
      re += name[i];
    }
  }
  return std::regex(re);
}
bool is_pattern(const std::string& name) { return name.find('<') != std::string::npos; }
bool matches(const std::string& documented, const std::string& actual) {
  return is_pattern(documented) ? std::regex_match(actual, pattern_of(documented)) : documented == actual;
}

// ---- A run folder against the page ------------------------------------------

// The tables a file falls under (by its name, and for summary.json by its
// kind), joined; empty if none does. `label` names it for the coverage checks.
FileSchema schema_of(const fs::path& file, const std::string& kind, std::string& label) {
  FileSchema joined;
  for (const FileSchema& f : schema().files) {
    const bool kind_fits = f.kinds.empty() || std::find(f.kinds.begin(), f.kinds.end(), kind) != f.kinds.end();
    for (const std::string& name : f.names)
      if (kind_fits && matches(name, file.filename().string())) {
        if (joined.names.empty()) joined.line = f.line, label = name + (kind.empty() ? "" : " (kind " + kind + ")");
        joined.names.push_back(name);
        joined.keys.insert(joined.keys.end(), f.keys.begin(), f.keys.end());
        joined.columns.insert(joined.columns.end(), f.columns.begin(), f.columns.end());
        break;
      }
  }
  return joined;
}

std::string json_type(const JsonValue& v, const std::string& documented) {
  using T = JsonValue::Type;
  const auto all = [&](T t, bool or_null) {
    for (const JsonValue& e : v.items)
      if (!(e.type == t || (or_null && e.type == T::Null))) return false;
    return true;
  };
  switch (v.type) {
    case T::Null: return documented == "number" || ends_with(documented, " or null") ? documented : "null";
    case T::Boolean: return documented == "boolean or null" ? documented : "boolean";
    case T::String: return documented == "string or null" ? documented : "string";
    case T::Object: return documented == "object or null" ? documented : "object";
    case T::Number:
      return documented == "integer" && std::floor(v.number) == v.number && std::isfinite(v.number) ? "integer"
                                                                                                  : "number";
    case T::Array:
      if (v.items.empty()) return documented.rfind("array", 0) == 0 ? documented : "array";
      if (all(T::Number, true)) return "array of numbers";
      if (all(T::String, false)) return "array of strings";
      if (all(T::Object, false)) return "array of objects";
      return "array of mixed values";
  }
  return "?";
}

// Every key of `v` (an object at `prefix`), and every key below, against the
// table; every key the table has `always` at this level present.
void check_object(const JsonValue& v, const std::string& prefix, const FileSchema& f, const fs::path& file) {
  std::set<std::string> seen;  // the documented keys met, by name
  for (std::size_t k = 0; k < v.keys.size(); ++k) {
    const std::string path = prefix + v.keys[k];
    const KeyRow* row = nullptr;
    for (const KeyRow& r : f.keys)  // an exact row first, then a pattern
      if (r.key == path) row = &r;
    for (const KeyRow& r : f.keys)
      if (!row && is_pattern(r.key) && std::regex_match(path, pattern_of(r.key)) &&
          std::count(r.key.begin(), r.key.end(), '.') == std::count(path.begin(), path.end(), '.'))
        row = &r;
    if (!row) {
      ADD_FAILURE() << file << ": key '" << path << "' is not documented in docs/output_schema.md (table at line "
                    << f.line << ")";
      continue;
    }
    seen.insert(row->key);
    const JsonValue& value = v.items[k];
    const std::string type = json_type(value, row->type);
    EXPECT_EQ(type, row->type) << file << ": key '" << path << "' (docs/output_schema.md:" << row->line << ")";
    if (type != row->type) continue;
    if (value.is_object()) check_object(value, row->key + ".", f, file);
    if (row->type == "array of objects")
      for (const JsonValue& e : value.items) check_object(e, row->key + "[].", f, file);
  }
  // The rows `always` directly under this level (a key inside a conditional
  // object is always there when the object is).
  for (const KeyRow& r : f.keys) {
    if (r.when != "always" || r.key.rfind(prefix, 0) != 0 || seen.count(r.key)) continue;
    const std::string rest = r.key.substr(prefix.size());
    if (rest.find('.') != std::string::npos || is_pattern(rest)) continue;
    ADD_FAILURE() << file << ": key '" << r.key << "', documented always (docs/output_schema.md:" << r.line
                  << "), is missing";
  }
}

void check_json(const fs::path& file, std::set<std::string>& checked) {
  const JsonValue v = crater::files::read_json_file(file);
  ASSERT_TRUE(v.is_object()) << file;
  ASSERT_FALSE(v.keys.empty()) << file;
  EXPECT_EQ(v.keys.front(), "schema_version") << file << ": schema_version is the first key";
  EXPECT_EQ(v.number_or("schema_version", -1), schema().version) << file;
  std::string label;
  const FileSchema f = schema_of(file, v.string_or("kind", ""), label);
  if (f.names.empty()) {
    ADD_FAILURE() << file << " (kind '" << v.string_or("kind", "") << "') is not documented in docs/output_schema.md";
    return;
  }
  checked.insert(label);
  check_object(v, "", f, file);
}

// Does `header` from column `h` on match the documented columns from `d` on?
// A pattern takes one or more columns; an optional column may be absent.
bool columns_match(const std::vector<ColumnRow>& doc, std::size_t d, const std::vector<std::string>& header,
                   std::size_t h) {
  if (d == doc.size()) return h == header.size();
  const ColumnRow& c = doc[d];
  if (c.optional && columns_match(doc, d + 1, header, h)) return true;
  if (h == header.size() || !matches(c.name, header[h])) return false;
  if (is_pattern(c.name) && columns_match(doc, d, header, h + 1)) return true;
  return columns_match(doc, d + 1, header, h + 1);
}

void check_csv(const fs::path& file, std::set<std::string>& checked) {
  const std::string text = crater::test::file_text(file);
  const std::string first = text.substr(0, text.find('\n'));
  EXPECT_EQ(first, crater::files::csv_schema_line()) << file << ": the first line is the schema line";
  EXPECT_EQ(first, schema().csv_line) << file << ": the page writes the line as the file does";
  std::string label;
  const FileSchema f = schema_of(file, "", label);
  if (f.names.empty()) {
    ADD_FAILURE() << file << " is not documented in docs/output_schema.md";
    return;
  }
  checked.insert(label);
  const crater::files::CsvTable t = crater::files::read_csv_table(file);
  std::string documented;
  for (const ColumnRow& c : f.columns) documented += (documented.empty() ? "" : ",") + c.name + (c.optional ? "?" : "");
  std::string header;
  for (const std::string& h : t.header) header += (header.empty() ? "" : ",") + h;
  EXPECT_TRUE(columns_match(f.columns, 0, t.header, 0))
      << file << ": header\n  " << header << "\nis not the documented (docs/output_schema.md:" << f.line << ")\n  "
      << documented;
}

// Every .json and .csv under `dir`, checked; the tables used are added to `checked`.
void check_folder(const fs::path& dir, std::set<std::string>& checked) {
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".json") check_json(e.path(), checked), ++files;
    if (ext == ".csv") check_csv(e.path(), checked), ++files;
  }
  EXPECT_GT(files, 0u) << dir << " holds no JSON or CSV file";
}

class OutputSchema : public ::testing::Test {
 protected:
  static fs::path dir() {
    static const fs::path d = [] {
      const fs::path made = crater::test::scratch("output_schema");
      fs::create_directories(made);
      return made;
    }();
    return d;
  }
  // The folder's own cache: the tests that prepare a bed make it here.
  static std::string cache() { return "CRATER_CACHE=" + (dir() / "cache").string(); }
  // The quick bed the sweeps strike, prepared once and kept between runs of the suite.
  static std::string shared_cache() {
    return "CRATER_CACHE=" + (fs::temp_directory_path() / "crater_output_schema_cache").string();
  }
  // `crater run ARGS --out dir()/name`, expected to succeed; the folder checked.
  static void run_and_check(const std::string& name, const std::string& args, std::set<std::string>& checked,
                            const std::string& env = cache()) {
    const fs::path out = dir() / name;
    const auto r = run_crater("run " + args + " --out " + out.string(), env);
    ASSERT_EQ(r.code, 0) << r.output;
    check_folder(out, checked);
  }
};

}  // namespace

// The page itself: a version, the CSV line, and a table for every file a
// run folder names (a parse that found nothing would pass every file).
TEST_F(OutputSchema, ThePageParsesIntoTablesOfEveryFile) {
  EXPECT_EQ(schema().version, crater::files::kOutputSchemaVersion);
  EXPECT_EQ(schema().csv_line, crater::files::csv_schema_line());
  std::set<std::string> named;
  for (const FileSchema& f : schema().files) {
    EXPECT_FALSE(f.keys.empty() && f.columns.empty()) << "docs/output_schema.md:" << f.line << ": an empty table";
    for (const std::string& n : f.names)
      if (f.kinds.empty()) named.insert(n);
      else
        for (const std::string& k : f.kinds) named.insert(n + " " + k);
  }
  for (const char* n : {"summary.json bed", "summary.json impact", "summary.json impact control",
                        "summary.json crosscheck", "summary.json box2d_crosscheck", "summary.json poncelet",
                        "track.csv", "energy.csv", "result.csv", "control.csv", "preparation.csv",
                        "packing_profile.csv", "frames.csv", "points.csv", "results.csv", "ensemble.csv",
                        "poncelet_curves.csv", "accuracy.csv", "accuracy.json", "xi_material.csv",
                        "depth_scaling_fit.json", "zero_velocity_fit.json", "penetration_dynamics.json"})
    EXPECT_TRUE(named.count(n)) << "docs/output_schema.md has no table of " << n;
}

// A bed (filmed, so frames.csv too), an impact, its ball-free control and the model.
TEST_F(OutputSchema, BedImpactControlAndModelRunsWriteTheDocumentedFiles) {
  std::set<std::string> checked;
  run_and_check("bed",
                "recipes/quick_bed.toml --set bed.n_grains=300 --set bed.width=15 --set preparation.taps=1"
                " --set frames.every=2 --set frames.width=80 --set frames.height=100",
                checked);
  const fs::path recipe = crater::test::quick_impact_recipe(dir(), "impact", 0.5, "");
  run_and_check("impact", recipe.string(), checked);
  run_and_check("control", recipe.string() + " --set impact.control=true", checked);
  run_and_check("model", "recipes/fig3_poncelet.toml --set model.points=6", checked);
  for (const char* t : {"summary.json (kind bed)", "packing_profile.csv", "preparation.csv", "frames.csv",
                        "summary.json (kind impact)", "track.csv", "energy.csv", "result.csv",
                        "summary.json (kind impact control)", "control.csv", "summary.json (kind poncelet)",
                        "poncelet_curves.csv"})
    EXPECT_TRUE(checked.count(t)) << t << " was not written, so not checked";
}

// A sweep with an ensemble (points, results, ensemble, the Fig. 4 fit, each
// run's files, its bed prepared and settled) and the accuracy chart of a
// four-point sweep.
TEST_F(OutputSchema, SweepFoldersWriteTheDocumentedFiles) {
  std::set<std::string> checked;
  run_and_check("sweep", "tests/recipes/small_ensemble.toml --set run.max_time=0.3 -j 2", checked, shared_cache());
  run_and_check("accuracy", "tests/recipes/small_accuracy.toml --set run.max_time=0.3 -j 2", checked,
                shared_cache());
  for (const char* t : {"points.csv", "results.csv", "ensemble.csv", "depth_scaling_fit.json", "accuracy.csv",
                        "accuracy.json", "summary.json (kind impact)", "result.csv"})
    EXPECT_TRUE(checked.count(t)) << t << " was not written, so not checked";
}

// The other charts' files, from a sweep of 2 speeds x 2 landing spots on the
// committed quick bed, struck as stored.
TEST_F(OutputSchema, TheOtherChartsWriteTheDocumentedFiles) {
  std::set<std::string> checked;
  for (const std::string chart : {"zero_velocity", "deceleration", "xi_material"}) {
    const fs::path recipe = dir() / (chart + ".toml");
    std::ofstream(recipe) << "kind = \"impact\"\nname = \"" << chart << "\"\n[impact]\nbed_file = \""
                          << CRATER_SOURCE_DIR << "/tests/data/quick_bed.bed\"\ndiameter = 6.0\n"
                          << "density_ratio = 2.0\n[run]\nmax_time = 0.3\n[settle]\nenabled = false\n[sweep]\n"
                          << "chart = \"" << chart << "\"\nensemble = 2\nimpact.v0 = [0.0, 3.0]\n";
    run_and_check(chart, recipe.string() + " -j 2", checked);
  }
  for (const char* t : {"zero_velocity_fit.json", "penetration_dynamics.json", "xi_material.csv"})
    EXPECT_TRUE(checked.count(t)) << t << " was not written, so not checked";
}

TEST_F(OutputSchema, CrossChecksWriteTheDocumentedFiles) {
  std::set<std::string> checked;
  run_and_check("box2d", "tests/recipes/small_box2d_crosscheck.toml --set run.max_time=1 --set box2d.drops=6:2:0",
                checked);
  EXPECT_TRUE(checked.count("summary.json (kind box2d_crosscheck)"));
  EXPECT_TRUE(checked.count("box2d_crosscheck.csv"));
  if (std::system("command -v lmp > /dev/null 2>&1") != 0) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH; setup.sh installs it";
  run_and_check("lammps", "tests/recipes/small_crosscheck.toml --set run.max_time=0.2", checked);
  for (const char* t : {"summary.json (kind crosscheck)", "comparison.csv", "crater_track.csv"})
    EXPECT_TRUE(checked.count(t)) << t << " was not written, so not checked";
}

// A preparation timeline cached by a build older than the schema line has
// none; the run folder's copy carries it all the same.
TEST_F(OutputSchema, AnOldCachedTimelineGetsTheSchemaLineInTheRunFolder) {
  const std::string args = "recipes/quick_bed.toml --set bed.n_grains=200 --set bed.width=12 --set preparation.taps=1";
  const fs::path first = dir() / "old_timeline_1", second = dir() / "old_timeline_2";
  ASSERT_EQ(run_crater("run " + args + " --out " + first.string(), cache()).code, 0);
  std::size_t stripped = 0;
  for (const auto& e : fs::directory_iterator(dir() / "cache" / "beds")) {
    if (!ends_with(e.path().string(), ".preparation.csv")) continue;
    const std::string text = crater::test::file_text(e.path());
    ASSERT_EQ(text.rfind("# ", 0), 0u) << e.path() << ": the cache's timeline is versioned too";
    std::ofstream(e.path(), std::ios::binary) << text.substr(text.find('\n') + 1);  // as an older build wrote it
    ++stripped;
  }
  ASSERT_GT(stripped, 0u);
  const auto r = run_crater("run " + args + " --out " + second.string(), cache());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(crater::test::contains(r.output, "bed: reusing")) << r.output;
  const std::string copy = crater::test::file_text(second / "preparation.csv");
  EXPECT_EQ(copy.substr(0, copy.find('\n')), crater::files::csv_schema_line());
  // One line, not one per copy: the first run copied a cached timeline that had it.
  EXPECT_EQ(copy.find("# crater", 1), std::string::npos) << copy.substr(0, 200);
  EXPECT_EQ(copy, crater::test::file_text(first / "preparation.csv"));
}
