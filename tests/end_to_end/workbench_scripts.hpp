#pragma once
// What the workbench's end-to-end tests share: scripts written to a scratch
// folder, tiny recipes that prepare in a second or two, and readers of the
// headless dumps (the layout, the readout's numbers, the world's CSV).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include "workbench/files/json_reader.hpp"

namespace crater::test::workbench {

namespace fs = std::filesystem;

// A tiny bed (300 grains) so a test prepares it in a second or two.
inline const std::string kTinyBed = "bed.n_grains=300; bed.width=20; preparation.pour_time=3; preparation.compaction=false";

inline fs::path write_script(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  const fs::path p = dir / "actions.txt";
  std::ofstream(p) << text;
  return p;
}

struct R {
  float x, y, w, h;
};
// A rectangle of the layout dump: "scene_image", or a window by its title.
inline R rect_of(const std::string& json, const std::string& name) {
  const crater::files::JsonValue layout = crater::files::parse_json(json, "layout");
  const crater::files::JsonValue* windows = layout.find("windows");
  const crater::files::JsonValue* r = name == "scene_image" ? layout.find("scene_image")
                                      : windows                ? windows->find(name)
                                                               : nullptr;
  if (!r) return {-1, -1, -1, -1};
  const auto at = [&](const char* k) { return static_cast<float>(r->number_or(k, -1.0)); };
  return {at("x"), at("y"), at("w"), at("h")};
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Small beds and impacts come as recipe files of their own, opened as a user opens them.
inline fs::path tiny_bed_recipe(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path p = dir / "tiny_bed.toml";
  std::ofstream(p) << "kind = \"bed\"\nname = \"tiny_bed\"\n[bed]\nn_grains = 200\nwidth = 20.0\n";
  return p;
}
inline fs::path tiny_impact_recipe(const fs::path& dir, double max_time) {
  fs::create_directories(dir);
  const fs::path p = dir / "tiny_impact.toml";
  std::ofstream(p) << "kind = \"impact\"\nname = \"tiny_impact\"\n[impact]\nbed_recipe = \""
                   << (fs::path(CRATER_SOURCE_DIR) / "recipes" / "small_bed.toml").string() << "\"\nbed_set = \"" << kTinyBed
                   << "\"\ndiameter = 10.0\ndensity_ratio = 2.0\nv0 = 5.0\n[run]\nmax_time = " << max_time << "\n";
  return p;
}

inline double number(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([-0-9.e+]+)"))) return -1e300;
  return std::stod(m[1]);
}


struct Disk {
  long id;
  double x, y, r;
};
inline std::vector<Disk> read_world_csv(const fs::path& p) {
  std::vector<Disk> out;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // id,x,y,radius
  while (std::getline(in, line)) {
    Disk d{};
    if (std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf", &d.id, &d.x, &d.y, &d.r) == 4) out.push_back(d);
  }
  return out;
}

inline const Disk* largest(const std::vector<Disk>& disks) {
  const Disk* b = nullptr;
  for (const Disk& d : disks)
    if (!b || d.r > b->r) b = &d;
  return b;
}


}  // namespace crater::test::workbench
