find_package(benchmark REQUIRED)
add_executable(crater_bench crater_bench.cpp render_bench.cpp capture_bench.cpp fields_bench.cpp)
target_link_libraries(crater_bench PRIVATE crater_sim crater_render crater_warnings benchmark::benchmark)
target_include_directories(crater_bench PRIVATE ${PROJECT_SOURCE_DIR})
