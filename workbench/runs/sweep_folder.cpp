#include "workbench/runs/sweep_folder.hpp"

#include <fstream>
#include <sstream>

#include "workbench/files/csv_table.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/runs/result_row.hpp"
#include "workbench/files/output_folder.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

bool run_finished(const fs::path& run) {
  return fs::exists(files::run_folder::result_row(run)) && fs::exists(files::run_folder::summary(run));
}

std::string result_line(const fs::path& run) {
  const auto lines = files::csv_lines(read_text(files::run_folder::result_row(run)));
  if (lines.size() != 2 || lines[0] != result_header())
    throw files::OutputError((files::run_folder::result_row(run)).string() +
                      ": not a result of this version of crater (other columns); delete the run folder to rerun it");
  return lines[1];
}

}  // namespace crater::runs
