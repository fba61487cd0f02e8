#pragma once
// `crater redraw`: a chart drawn again from the table a finished run left,
// without running anything (a restyled figure, a committed media copy).
#include <filesystem>
#include <string>

namespace crater::runs {

// The charts that redraw from one table, and the table each reads.
inline constexpr const char* kRedrawCharts =
    "depth_scaling or zero_velocity (a sweep's results.csv), preparation (a bed's preparation.csv)";

// Draws `chart` from `table` into `out_dir` (created if missing) and prints
// what it wrote. Throws files::OutputError for an unknown chart, as the
// chart's own code for a bad table.
void redraw_chart(const std::string& chart, const std::filesystem::path& table, const std::filesystem::path& out_dir,
                  const std::string& title);

}  // namespace crater::runs
