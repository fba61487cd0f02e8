# libFuzzer targets (CRATER_FUZZ=ON, clang): one per parser, run by
# run_fuzzers.sh. The regression suite that replays their corpora in the
# normal build is test_fuzz_regressions (tests/CMakeLists.txt).
function(crater_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE crater_sim crater_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

crater_fuzz_target(fuzz_bed_file fuzz_bed_file.cpp)
crater_fuzz_target(fuzz_bed_file_checksummed fuzz_bed_file.cpp)
target_compile_definitions(fuzz_bed_file_checksummed PRIVATE CRATER_FUZZ_FIX_CHECKSUM)
crater_fuzz_target(fuzz_lammps_data fuzz_lammps_data.cpp)
crater_fuzz_target(fuzz_lammps_dump fuzz_lammps_dump.cpp)
crater_fuzz_target(fuzz_recipe fuzz_recipe.cpp)
target_link_libraries(fuzz_recipe PRIVATE crater_recipe)
target_compile_definitions(fuzz_recipe PRIVATE CRATER_FUZZ_RECIPE
                                               CRATER_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
