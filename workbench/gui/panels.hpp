#pragma once
// The workbench's windows, drawn with Dear ImGui in a fixed layout (so a
// script's clicks and a test's pixel checks know where things are):
//   left:   "Experiments" (the recipe browser) above "Run" (play, pause,
//           step, steps per frame, reset, the readout, snapshot)
//   centre: "Scene" (the renderer's image; wheel zooms, drag pans, click
//           selects a grain)
//   right:  "Panels", tabs "Parameters", "Bed", "Energy", "Inspect", "Log", "Sweep".
// A sweep recipe's scene is its figure filling in, a model recipe's its curves.
// draw_workbench() also returns every window's rectangle and the scene
// image's, which the headless mode writes beside its screenshots.
#include <map>
#include <string>
#include <vector>

#include "workbench/runs/recipe_list.hpp"
#include "workbench/gui/edit_confirm.hpp"
#include "workbench/gui/recorder.hpp"
#include "workbench/gui/scene_canvas.hpp"
#include "workbench/gui/workbench_model.hpp"

namespace crater::gui {

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
};

struct UiLayout {
  std::map<std::string, Rect> windows;  // by title
  Rect scene_image;                     // where the scene's picture is
  // How that picture maps the world: world x = origin_x + (px - image x) / scale,
  // world y = origin_y + (image h - (py - image y)) / scale.
  double scene_origin_x = 0, scene_origin_y = 0, scene_scale = 0;
};

struct UiState {
  std::vector<runs::RecipeListing> catalogue;
  std::string panel = "Parameters";  // the tab to show
  bool select_panel = true;          // set the tab this frame (script "panel")
  std::map<std::string, std::string> edit_text;  // the parameter fields being typed
  EditUi edit;                                   // the edit waiting for its confirmation, the rows' rules
  std::string save_path = "out/workbench_recipe.toml";
  std::string snapshot_path = "out/workbench_scene.png";
  bool snapshot_scene = false;  // write the scene image after this frame
  bool scene_dirty = true;
  std::string record_dir = "out/workbench_movie";
  Recorder recorder;  // "Record": the scene's frames and movie.mp4
  // The scene's hands (scene_hands.hpp): the grain held and where, the aim's start.
  struct Hand {
    bool active = false;
    std::uint32_t id = 0;
    double x = 0, y = 0;
  } hand;
  struct Aim {
    bool active = false;
    double x = 0, y = 0;
  } aim;
};

// The contacts of the particle at `index` (touching pairs), with their
// overlap and spring forces k_n delta, k_t |xi|: the Inspect panel's table.
struct ContactRow {
  std::uint32_t other;  // index
  double overlap, fn, ft;
};
std::vector<ContactRow> contacts_of(const sim::World& world, std::uint32_t index);

// The panel names "panel NAME" accepts (lower case): parameters, bed, energy, inspect, log, sweep.
std::string panel_title(const std::string& name);

UiLayout draw_workbench(Workbench& wb, UiState& ui, SceneCanvas& canvas, int width, int height);

}  // namespace crater::gui
