#include "workbench/figures/chart_table.hpp"

#include "render/render_error.hpp"

namespace crater::figures {

files::CsvTable read_chart_table(const std::string& csv) {
  try {
    files::CsvTable table = files::read_csv_table(csv);
    if (table.rows.empty()) throw files::CsvError(csv + ": no data rows");
    return table;
  } catch (const files::CsvError& e) {
    throw render::RenderError(e.what());
  }
}

std::vector<double> chart_column(const files::CsvTable& table, std::string_view name) {
  std::vector<double> out(table.rows.size());
  try {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = table.number(i, name);
  } catch (const files::CsvError& e) {
    throw render::RenderError(e.what());
  }
  return out;
}

}  // namespace crater::figures
