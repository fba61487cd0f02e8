#pragma once
// A CSV file read whole into strings, its columns found by header name, so
// readers survive new or reordered columns (results.csv gains a column for
// every swept key). Plain comma-separated values: crater writes no quotes;
// lines starting with '#' before the header are comments (the schema version
// line every CSV crater writes starts with: files/output_schema.hpp).
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace crater::files {

struct CsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> lines;  // line in the file of each row (comments counted), for messages

  bool has_column(std::string_view name) const;
  // Index of the named column; throws CsvError naming the file and the column.
  int column(std::string_view name) const;
  // The field as a number ("nan" and "inf" included); throws CsvError naming
  // the file, line and column if it is missing or not a number.
  double number(std::size_t row, std::string_view col) const;
  const std::string& text(std::size_t row, std::string_view col) const;
};

// A comment line: what read_csv_table skips before the header.
bool is_csv_comment(std::string_view line);

// The header and rows of a CSV text, one string a line: blank lines and the
// leading comment lines left out, a trailing '\r' dropped. For readers that
// copy whole lines (a sweep gathering its runs' result rows).
std::vector<std::string> csv_lines(std::string_view text);

// Reads `file`; blank lines and comment lines before the header are skipped
// and a trailing '\r' is dropped.
// Throws CsvError naming the file (and line) when it cannot be read, has no
// header, or a row's field count differs from the header's.
CsvTable read_csv_table(const std::filesystem::path& file);
// The same from a text held in memory (a results table gathered so far);
// `name` stands for the file in messages.
CsvTable parse_csv_table(const std::string& text, const std::string& name);

}  // namespace crater::files
