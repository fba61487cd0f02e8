#include "workbench/runs/redraw_chart.hpp"

#include <cstdio>

#include "workbench/figures/depth_scaling.hpp"
#include "workbench/figures/preparation_timeline.hpp"
#include "workbench/figures/zero_velocity.hpp"
#include "workbench/files/csv_table.hpp"
#include "workbench/files/output_folder.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

void redraw_chart(const std::string& chart, const fs::path& table, const fs::path& out_dir, const std::string& title) {
  files::ensure_writable_dir(out_dir);
  if (chart == "depth_scaling") {
    const std::string summary = figures::depth_scaling_figure(files::read_csv_table(table), out_dir);
    std::printf("%s\n", summary.c_str());
    return;
  }
  if (chart == "zero_velocity") {
    const std::string summary = figures::zero_velocity_figure(files::read_csv_table(table), out_dir);
    std::printf("%s\n", summary.c_str());
    return;
  }
  if (chart == "preparation") {
    const render::ChartFiles f =
        figures::preparation_chart(table.string(), (out_dir / "preparation").string(), title.empty() ? "bed preparation" : title);
    std::printf("chart: %s\n", f.png.c_str());
    return;
  }
  throw files::OutputError("redraw: unknown chart '" + chart + "' (" + kRedrawCharts + ")");
}

}  // namespace crater::runs
