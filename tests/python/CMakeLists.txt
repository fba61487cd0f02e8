# The Python module's suites (pytest under Debian's python3), one ctest test
# a file so that ctest -j runs them side by side: each imports `crater` from
# the build tree and compares with the `crater` executable of the same build.
set(crater_python_suites test_recipes test_run test_world test_bed test_examples)
foreach(suite IN LISTS crater_python_suites)
  add_test(NAME python_${suite}
           COMMAND ${CRATER_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${suite}.py)
  set_tests_properties(python_${suite} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CRATER_EXE=$<TARGET_FILE:crater>;CRATER_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
    LABELS "python;python_${suite}" TIMEOUT 300)
endforeach()
