find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per suite keeps failures easy to read and lets ctest run
# suites in parallel. The suites sit in folders that mirror the layer they
# test (sim/core, sim/io, sim/protocols, sim/model, render, workbench/...),
# plus end_to_end/ for those that run the `crater` executable as a user
# would; shared helpers are in support/. Every binary lands in build/tests/.
# CRATER_ITEMS_PER_THREAD read as crater reads it (support/items_per_thread_from_env.cpp):
# an object library, so its initializer is linked in though nothing calls it.
add_library(crater_test_env OBJECT support/items_per_thread_from_env.cpp)
target_link_libraries(crater_test_env PRIVATE crater_sim crater_warnings)

function(crater_test dir name)
  add_executable(${name} ${dir}/${name}.cpp)
  target_link_libraries(${name} PRIVATE crater_sim crater_test_env crater_warnings GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # Committed beds and other small inputs (tests/data/README.md).
  target_compile_definitions(${name} PRIVATE CRATER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  # Labelled with the suite's name, so `ctest -L` picks whole suites (the sanitizer builds do).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${name})
endfunction()

# A suite that runs the `crater` executable as a user would
# (tests/support/cli_helpers.hpp): built after it, told where it and the sources are.
function(crater_end_to_end_test name)
  crater_test(end_to_end ${name})
  add_dependencies(${name} crater)
  target_compile_definitions(${name} PRIVATE CRATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CRATER_EXE="$<TARGET_FILE:crater>")
endfunction()

# sim/core: the contact law, integrator, lists, ledger, threads, the active region, health checks.
crater_test(sim/core test_collision)
crater_test(sim/core test_rolling)
crater_test(sim/core test_contact_physics)
crater_test(sim/core test_energy_conservation)
crater_test(sim/core test_ledger_closure)
crater_test(sim/core test_release)
crater_test(sim/core test_neighbours)
crater_test(sim/core test_determinism)
crater_test(sim/core test_parallel)
find_package(hwy REQUIRED)
target_link_libraries(test_parallel PRIVATE hwy::hwy)  # to force each vector unit in turn
crater_test(sim/core test_time_step)
crater_test(sim/core test_freezing)
crater_test(sim/core test_health)

# sim/io, sim/protocols, sim/model
crater_test(sim/io test_bed_file)
crater_test(sim/io test_checkpoint)
crater_test(sim/io test_lammps_dump)
# Read back by VTK's own reader: Debian's python3-vtk9 under Debian's python3
# (setup.sh installs both; a python3 earlier on PATH may lack the module).
find_program(CRATER_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
crater_test(sim/io test_vtk_polydata)
target_compile_definitions(test_vtk_polydata PRIVATE CRATER_PYTHON3="${CRATER_PYTHON3}"
                                                     CRATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
crater_test(sim/io test_vtk_image)
target_compile_definitions(test_vtk_image PRIVATE CRATER_PYTHON3="${CRATER_PYTHON3}"
                                                  CRATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
crater_test(sim/protocols test_settling)
crater_test(sim/protocols test_bed_structure)
crater_test(sim/protocols test_bed_preparation)
crater_test(sim/protocols test_preparation_resume)
crater_test(sim/protocols test_impact)
crater_test(sim/protocols test_hard_cases)
crater_test(sim/model test_poncelet)
# sim/analysis: the coarse-grained continuum fields
crater_test(sim/analysis test_coarse_grain)

# render
crater_test(render test_render)
target_link_libraries(test_render PRIVATE crater_render)
target_compile_definitions(test_render PRIVATE CRATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
crater_test(render test_montage_scale)
target_link_libraries(test_montage_scale PRIVATE crater_render)
crater_test(render test_photoelastic)
target_link_libraries(test_photoelastic PRIVATE crater_render)
crater_test(render test_field_colours)
target_link_libraries(test_field_colours PRIVATE crater_render)
crater_test(render test_charts)
target_link_libraries(test_charts PRIVATE crater_render crater_figures)
target_compile_definitions(test_charts PRIVATE CRATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# workbench: recipes, figures, the runs' registry
crater_test(workbench/recipe test_recipe)
target_link_libraries(test_recipe PRIVATE crater_recipe)
target_compile_definitions(test_recipe PRIVATE CRATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
crater_test(workbench/recipe test_sweep_recipe)
target_link_libraries(test_sweep_recipe PRIVATE crater_runs)
target_compile_definitions(test_sweep_recipe PRIVATE CRATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
crater_test(workbench/figures test_sweep_charts)
target_link_libraries(test_sweep_charts PRIVATE crater_runs)
crater_test(workbench/figures test_force_law)
target_link_libraries(test_force_law PRIVATE crater_figures)
crater_test(workbench/figures test_figure_layout)
target_link_libraries(test_figure_layout PRIVATE crater_figures)
crater_test(workbench/runs test_kinds)
target_link_libraries(test_kinds PRIVATE crater_runs)
target_compile_definitions(test_kinds PRIVATE CRATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# end_to_end: the `crater` executable as a user runs it
crater_end_to_end_test(test_cli)
target_link_libraries(test_cli PRIVATE crater_files)
crater_end_to_end_test(test_run_folders)
crater_end_to_end_test(test_resume)
crater_end_to_end_test(test_state_captures)
# ParaView's own Python (Debian's python3-paraview, which setup.sh installs)
# opens a run's series as ParaView does, and draws it offscreen under xvfb-run.
find_program(CRATER_PVPYTHON pvpython)
find_program(CRATER_XVFB_RUN xvfb-run)
target_compile_definitions(test_state_captures PRIVATE CRATER_PYTHON3="${CRATER_PYTHON3}"
                           CRATER_PVPYTHON="$<$<BOOL:${CRATER_PVPYTHON}>:${CRATER_PVPYTHON}>"
                           CRATER_XVFB_RUN="$<$<BOOL:${CRATER_XVFB_RUN}>:${CRATER_XVFB_RUN}>")
crater_end_to_end_test(test_settle_cli)
crater_end_to_end_test(test_lammps)
target_link_libraries(test_lammps PRIVATE crater_files)
crater_end_to_end_test(test_sweep_cli)
target_link_libraries(test_sweep_cli PRIVATE crater_files)
crater_end_to_end_test(test_effects)
target_link_libraries(test_effects PRIVATE crater_runs)
crater_end_to_end_test(test_accuracy)
target_link_libraries(test_accuracy PRIVATE crater_runs)
target_compile_definitions(test_accuracy PRIVATE CRATER_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_output")
crater_end_to_end_test(test_workbench)
target_link_libraries(test_workbench PRIVATE crater_render crater_files)
# The scene's hands: scrubbing and branching, a grain pulled by the mouse, a launch aimed by drag, the log.
crater_end_to_end_test(test_workbench_hands)
target_link_libraries(test_workbench_hands PRIVATE crater_files)
crater_end_to_end_test(test_workbench_edits)
target_link_libraries(test_workbench_edits PRIVATE crater_gui crater_files)
crater_end_to_end_test(test_workbench_sweep)
target_link_libraries(test_workbench_sweep PRIVATE crater_files)
crater_end_to_end_test(test_box2d)
target_link_libraries(test_box2d PRIVATE crater_box2d crater_files)
# Every JSON file and CSV of a run folder against docs/output_schema.md.
crater_end_to_end_test(test_output_schema)
target_link_libraries(test_output_schema PRIVATE crater_files)

# python: the module crater (python/, docs/python.md), by pytest
if(CRATER_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# fuzz: every seed and every input a fuzzer crashed on, replayed through the
# fuzz targets' entries (tests/README.md, "Fuzzing")
crater_test(fuzz test_fuzz_regressions)
target_link_libraries(test_fuzz_regressions PRIVATE crater_recipe)
target_compile_definitions(test_fuzz_regressions PRIVATE CRATER_FUZZ_RECIPE
                                                         CRATER_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")
