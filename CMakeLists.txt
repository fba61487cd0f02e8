cmake_minimum_required(VERSION 3.25)
project(crater VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CRATER_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(CRATER_NATIVE "Tune for the build machine's CPU (-march=native)" OFF)
option(CRATER_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CRATER_BUILD_BENCH "Build the Google Benchmark executable crater_bench" ON)

# Warnings for our own targets only (not for third-party headers).
add_library(crater_warnings INTERFACE)
target_compile_options(crater_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${CRATER_WERROR}>:-Werror>)
if(CRATER_NATIVE)
  add_compile_options(-march=native)
endif()
# The step loop relies on the compiler keeping IEEE semantics (determinism is
# a tested property), so no -ffast-math anywhere.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(workbench)

if(CRATER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CRATER_BUILD_BENCH)
  add_subdirectory(tests/bench)
endif()
