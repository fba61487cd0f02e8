#pragma once
// `crater workbench`: the window (GLFW + OpenGL 3 + Dear ImGui) or, with
// headless, the same UI rendered offscreen through OSMesa and driven by a
// script (workbench/gui/script.hpp).
#include <filesystem>
#include <string>

namespace crater::gui {

struct AppOptions {
  std::string recipe;           // opened at start ("" : none)
  bool headless = false;
  std::string script;           // headless: the actions to replay
  std::string screenshot;       // headless: written at the end (and a .layout.json beside it)
  int frames = 0;               // window: exit after this many frames (0: when closed)
  int width = 1600, height = 900;
  std::string recipes_dir = "recipes";
  std::filesystem::path cache_dir = "out/cache";
  std::size_t history_mb = 512;
  int steps_per_frame = 50;      // the Run panel's steps/frame at start
  // window: frames per second at most (0: as many as the machine draws). The
  // UI's drawing shares the cores with the physics (docs/workbench.md).
  double max_fps = 30;  // the impact history's memory budget (run_history.hpp)
};

int run_headless(const AppOptions& options);
int run_window(const AppOptions& options);

}  // namespace crater::gui
