# workbench: recipes, the runs of every kind, figures, the GUI and the `crater` executable (main.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(crater_recipe
  recipe/recipe_kind.cpp
  recipe/schema.cpp
  recipe/recipe.cpp
  recipe/sweep.cpp
  recipe/sweep_record.cpp
)
target_include_directories(crater_recipe PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crater_recipe PUBLIC crater_sim PkgConfig::TOMLPP fmt::fmt PRIVATE crater_warnings)

# files: the CSV table, the JSON writer and output folders, shared by the
# runners and the figures (the atomic write itself is sim/io/atomic_file.hpp).
add_library(crater_files
  files/csv_table.cpp
  files/output_schema.cpp
  files/json_reader.cpp
  files/output_folder.cpp
  files/staged_folder.cpp
)
target_include_directories(crater_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crater_files PUBLIC crater_sim fmt::fmt PRIVATE crater_warnings)

# figures: the paper's analyses and charts (Figs. 2 and 4, zero-velocity
# drops, penetration dynamics), usable by the command line and the GUI alike.
add_library(crater_figures
  figures/figure_style.cpp
  figures/ensemble.cpp
  figures/energy_partition.cpp
  figures/bed_control.cpp
  figures/chart_table.cpp
  figures/preparation_timeline.cpp
  figures/poncelet_guides.cpp
  figures/zero_velocity.cpp
  figures/depth_scaling.cpp
  figures/penetration.cpp
  figures/force_law.cpp
  figures/crosscheck.cpp
  figures/box2d_crosscheck.cpp
  figures/accuracy.cpp
  figures/xi_material.cpp
)
target_include_directories(crater_figures PUBLIC ${PROJECT_SOURCE_DIR})
# The force law's least squares (force_law.cpp).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(crater_figures PUBLIC crater_files crater_render crater_sim fmt::fmt PRIVATE crater_warnings Eigen3::Eigen)

add_library(crater_runs
  runs/progress.cpp
  runs/run_log.cpp
  runs/redraw_chart.cpp
  runs/bed_runner.cpp
  runs/impact_bed.cpp
  runs/settled_bed.cpp
  runs/control_runner.cpp
  runs/impact_runner.cpp
  runs/impact_checkpoints.cpp
  runs/state_captures.cpp
  runs/preparation_checkpoints.cpp
  runs/run_checkpoint.cpp
  runs/run_recipe.cpp
  runs/lammps_import.cpp
  runs/lammps_export.cpp
  runs/crosscheck_runner.cpp
  runs/box2d_crosscheck_runner.cpp
  runs/result_row.cpp
  runs/sweep_runner.cpp
  runs/sweep_folder.cpp
  runs/sweep_children.cpp
  runs/frame_capture.cpp
  runs/frame_painter.cpp
  runs/preparation_film.cpp
  runs/poncelet_runner.cpp
  runs/recipe_list.cpp
  runs/kinds.cpp
  runs/kinds/bed.cpp
  runs/kinds/impact.cpp
  runs/kinds/poncelet.cpp
  runs/kinds/crosscheck.cpp
  runs/kinds/box2d_crosscheck.cpp
)
target_include_directories(crater_runs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crater_runs PUBLIC crater_recipe crater_figures crater_files crater_render crater_box2d fmt::fmt
                      PRIVATE crater_warnings)

add_executable(crater main.cpp)
target_link_libraries(crater PRIVATE crater_runs CLI11::CLI11 crater_warnings)
target_compile_definitions(crater PRIVATE CRATER_VERSION="${PROJECT_VERSION}"
                                          CRATER_RECIPE_DIR="${PROJECT_SOURCE_DIR}/recipes")
# The executable sits at build/crater, next to nothing else.
set_target_properties(crater PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# gui: the interactive workbench (Dear ImGui over the offscreen renderer).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)
add_library(crater_gui
  gui/imgui_osmesa_renderer.cpp
  gui/live_run.cpp
  gui/run_history.cpp
  gui/message_log.cpp
  gui/scene_hands.cpp
  gui/history_panel.cpp
  gui/log_panel.cpp
  gui/live_sweep.cpp
  gui/sweep_figure.cpp
  gui/sweep_panel.cpp
  gui/model_panel.cpp
  gui/chart_view.cpp
  gui/bed_preview.cpp
  gui/run_clock.cpp
  gui/axis_plot.cpp
  gui/energy_chart.cpp
  gui/edit_policy.cpp
  gui/edit_confirm.cpp
  gui/recorder.cpp
  gui/readout_dump.cpp
  gui/workbench_model.cpp
  gui/panels.cpp
  gui/scene_legend.cpp
  gui/script.cpp
  gui/headless_app.cpp
  gui/window_app.cpp
)
target_include_directories(crater_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crater_gui PUBLIC crater_runs crater_render PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS}
                      PRIVATE crater_warnings)
target_link_libraries(crater PRIVATE crater_gui)
