#pragma once
// The CSV a chart is drawn from, read whole, and its columns as numbers: every
// failure (no file, no data rows, a missing column, a field that is not a
// number) a render::RenderError naming the file, line and column, as the
// charts report what they cannot draw.
#include <string>
#include <string_view>
#include <vector>

#include "workbench/files/csv_table.hpp"

namespace crater::figures {

files::CsvTable read_chart_table(const std::string& csv);
std::vector<double> chart_column(const files::CsvTable& table, std::string_view name);

}  // namespace crater::figures
