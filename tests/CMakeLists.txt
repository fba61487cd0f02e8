find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per suite keeps failures easy to read and lets ctest run
# suites in parallel.
function(crater_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE crater_sim crater_warnings GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

crater_test(test_collision)
crater_test(test_rolling)
crater_test(test_energy_conservation)
crater_test(test_ledger_closure)
crater_test(test_neighbours)
crater_test(test_determinism)
crater_test(test_time_step)
crater_test(test_bed_file)
crater_test(test_recipe)
target_link_libraries(test_recipe PRIVATE crater_recipe)
target_compile_definitions(test_recipe PRIVATE CRATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
crater_test(test_bed_preparation)
crater_test(test_cli)
add_dependencies(test_cli crater)
target_compile_definitions(test_cli PRIVATE CRATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            CRATER_EXE="$<TARGET_FILE:crater>")
crater_test(test_impact)
