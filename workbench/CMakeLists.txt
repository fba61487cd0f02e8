# workbench: recipes and the `crater` executable (CLI, recipe runner).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(crater_recipe
  recipe/recipe_kind.cpp
  recipe/schema.cpp
  recipe/recipe.cpp
  recipe/sweep.cpp
)
target_include_directories(crater_recipe PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crater_recipe PUBLIC crater_sim PkgConfig::TOMLPP fmt::fmt PRIVATE crater_warnings)

add_library(crater_cli
  cli/atomic_file.cpp
  cli/progress.cpp
  cli/bed_runner.cpp
  cli/impact_runner.cpp
  cli/result_row.cpp
  cli/sweep_runner.cpp
  cli/sweep_folder.cpp
  cli/sweep_children.cpp
  cli/frame_capture.cpp
  cli/poncelet_runner.cpp
  cli/recipe_list.cpp
  cli/csv_table.cpp
  cli/sweep_charts.cpp
  cli/penetration_charts.cpp
  cli/zero_velocity_chart.cpp
)
target_include_directories(crater_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crater_cli PUBLIC crater_recipe crater_render fmt::fmt PRIVATE crater_warnings)

add_executable(crater main.cpp)
target_link_libraries(crater PRIVATE crater_cli CLI11::CLI11 crater_warnings)
target_compile_definitions(crater PRIVATE CRATER_VERSION="${PROJECT_VERSION}")
# The executable sits at build/crater, next to nothing else.
set_target_properties(crater PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
