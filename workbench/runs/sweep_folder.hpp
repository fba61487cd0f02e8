#pragma once
// Reading back a sweep folder's run folders: whether a run finished and what
// it found. The sweep runner (reuse, results.csv) and its child-process
// manager (the report line of each run) read them the same way.
#include <filesystem>
#include <string>
#include <vector>

namespace crater::runs {

// The whole file; "" if it cannot be read (a run not yet written).
std::string read_text(const std::filesystem::path& file);
// The non-empty lines of `text` (a log: a CSV is read with files::csv_lines).
std::vector<std::string> lines_of(const std::string& text);

// A run folder with its result written (result.csv and summary.json come last).
bool run_finished(const std::filesystem::path& run);

// The result row of a finished run; throws files::OutputError if it was written by
// another version of crater (other columns).
std::string result_line(const std::filesystem::path& run);

}  // namespace crater::runs
