#include "workbench/files/output_schema.hpp"

#include <fmt/format.h>

#include "sim/io/atomic_file.hpp"
#include "workbench/files/csv_table.hpp"

namespace crater::files {

std::string csv_schema_line() {
  return fmt::format("# crater output schema {} (docs/output_schema.md)", kOutputSchemaVersion);
}

JsonObject versioned_json() {
  JsonObject o;
  o.add("schema_version", kOutputSchemaVersion);
  return o;
}

void write_csv_file(const std::filesystem::path& file, std::string_view csv) {
  // Past the leading comment lines (a blank line among them is dropped too).
  while (!csv.empty() && (csv.front() == '\n' || is_csv_comment(csv))) {
    const std::size_t end = csv.find('\n');
    csv = end == std::string_view::npos ? std::string_view() : csv.substr(end + 1);
  }
  sim::write_file_atomic(file, csv_schema_line() + "\n" + std::string(csv));
}

}  // namespace crater::files
