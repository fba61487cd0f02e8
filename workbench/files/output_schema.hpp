#pragma once
// The version of what a run writes, docs/output_schema.md's: every JSON file
// a run writes starts with "schema_version", every CSV with one comment
// line naming the version and the page. The version is set here only; the
// page documents it and tests/end_to_end/test_output_schema.cpp holds every
// file a run writes to the page.
#include <filesystem>
#include <string>
#include <string_view>

#include "workbench/files/json_writer.hpp"

namespace crater::files {

// Bumped when a key or a column is renamed or removed or its unit changes
// (an added one keeps it): docs/output_schema.md, "How the version changes".
inline constexpr int kOutputSchemaVersion = 1;

// "# crater output schema 1 (docs/output_schema.md)", without the newline.
std::string csv_schema_line();

// A JSON object whose first key is "schema_version": the top level of every
// JSON file a run writes.
JsonObject versioned_json();

// Writes a CSV file (sim::write_file_atomic): the schema line, then `csv`'s
// header and rows. Comment lines `csv` starts with are dropped, so a copied
// file (the cache's preparation timeline, made by an older build without the
// line or by this one with it) carries exactly one line, this version's.
void write_csv_file(const std::filesystem::path& file, std::string_view csv);

}  // namespace crater::files
