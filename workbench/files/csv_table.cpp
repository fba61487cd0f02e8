#include "workbench/files/csv_table.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

namespace crater::files {

namespace {
// Splits on every comma, so "a,,b," gives four fields (getline would drop the last).
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
    fields.push_back(line.substr(start, comma - start));
  fields.push_back(line.substr(start));
  return fields;
}
}  // namespace

bool is_csv_comment(std::string_view line) { return !line.empty() && line.front() == '#'; }

std::vector<std::string> csv_lines(std::string_view text) {
  std::vector<std::string> out;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || (out.empty() && is_csv_comment(line))) continue;
    out.emplace_back(line);
  }
  return out;
}

bool CsvTable::has_column(std::string_view name) const {
  for (const std::string& h : header)
    if (h == name) return true;
  return false;
}

int CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  throw CsvError(path + ": no column '" + std::string(name) + "' in the header");
}

const std::string& CsvTable::text(std::size_t row, std::string_view col) const {
  const auto c = static_cast<std::size_t>(column(col));
  if (row >= rows.size()) throw CsvError(path + ": no row " + std::to_string(row + 1));
  return rows[row][c];
}

double CsvTable::number(std::size_t row, std::string_view col) const {
  const std::string& field = text(row, col);
  double v = 0.0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, v);
  if (field.empty() || ec != std::errc() || ptr != end)
    throw CsvError(path + " line " + std::to_string(lines[row]) + ", column " + std::string(col) +
                   ": not a number: '" + field + "'");
  return v;
}

namespace {
// The table from a stream, `name` in its messages (a file's path, or what a text stands for).
CsvTable read_csv_stream(std::istream& in, const std::string& name) {
  CsvTable t;
  t.path = name;
  std::string line;
  for (std::size_t line_no = 1; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || (t.header.empty() && is_csv_comment(line))) continue;
    std::vector<std::string> fields = split_fields(line);
    if (t.header.empty()) {
      t.header = std::move(fields);
      continue;
    }
    if (fields.size() != t.header.size())
      throw CsvError(t.path + " line " + std::to_string(line_no) + ": " + std::to_string(fields.size()) +
                     " fields, the header has " + std::to_string(t.header.size()));
    t.rows.push_back(std::move(fields));
    t.lines.push_back(line_no);
  }
  if (in.bad()) throw CsvError("cannot read " + t.path + ": " + std::strerror(errno));
  if (t.header.empty()) throw CsvError(t.path + ": empty file (no header)");
  return t;
}
}  // namespace

CsvTable read_csv_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw CsvError("cannot read " + file.string() + ": " + std::strerror(errno));
  return read_csv_stream(in, file.string());
}

CsvTable parse_csv_table(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return read_csv_stream(in, name);
}

}  // namespace crater::files
