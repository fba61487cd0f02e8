# workbench: recipes and the `crater` executable (CLI, recipe runner).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(crater_recipe
  recipe/schema.cpp
  recipe/recipe.cpp
)
target_include_directories(crater_recipe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crater_recipe PUBLIC crater_sim PkgConfig::TOMLPP fmt::fmt PRIVATE crater_warnings)
