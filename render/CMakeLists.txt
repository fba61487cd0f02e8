# render: offscreen drawing (OSMesa), PNG, charts, montages, movies. Never
# includes workbench/.
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
add_library(crater_render
  image.cpp
  png_io.cpp
  gl_context.cpp
  disk_renderer.cpp
  gl_program.cpp
  colouring.cpp
  photoelastic.cpp
  text.cpp
  montage.cpp
  chart.cpp
  movie.cpp
  process.cpp
  output_file.cpp
)
target_include_directories(crater_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crater_render PUBLIC crater_sim PNG::PNG PkgConfig::OSMESA PkgConfig::FREETYPE
                      PRIVATE crater_warnings)
