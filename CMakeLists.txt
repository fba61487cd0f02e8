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
option(CRATER_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; tests/fuzz/run_fuzzers.sh)" OFF)
set(CRATER_SANITIZE "" CACHE STRING
    "Sanitizers for every target, as a list: address;undefined or thread (tests/README.md)")
# The Python module (python/, docs/python.md): off by default in sanitizer and
# fuzz trees, where an instrumented extension would need the sanitizer's
# runtime preloaded into the interpreter.
if(CRATER_SANITIZE OR CRATER_FUZZ)
  set(crater_python_default OFF)
else()
  set(crater_python_default ON)
endif()
option(CRATER_BUILD_PYTHON "Build the Python module crater (pybind11) into build/python/crater" ${crater_python_default})
if(CRATER_BUILD_PYTHON)
  # The module is a shared object that links the same static libraries as the
  # executable, so they are compiled position-independent. Without semantic
  # interposition the compiler still inlines and optimises across a library's
  # own functions as it does for the executable alone.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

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

# Sanitizers, for every target: a finding fails the test that hit it (UB
# aborts instead of printing and going on).
if(CRATER_SANITIZE)
  foreach(sanitizer IN LISTS CRATER_SANITIZE)
    if(NOT sanitizer MATCHES "^(address|undefined|thread|leak)$")
      message(FATAL_ERROR "CRATER_SANITIZE: '${sanitizer}' is not one of address, undefined, thread, leak")
    endif()
  endforeach()
  if("thread" IN_LIST CRATER_SANITIZE AND "address" IN_LIST CRATER_SANITIZE)
    message(FATAL_ERROR "CRATER_SANITIZE: thread and address cannot be combined; build them in two trees")
  endif()
  list(JOIN CRATER_SANITIZE "," crater_sanitizers)
  add_compile_options(-fsanitize=${crater_sanitizers} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${crater_sanitizers})
  if("undefined" IN_LIST CRATER_SANITIZE)
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
# Fuzzing: every target gets the fuzzer's coverage hooks and ASan + UBSan;
# only the fuzz targets link libFuzzer's main (tests/fuzz/CMakeLists.txt).
if(CRATER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CRATER_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(workbench)
if(CRATER_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(CRATER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CRATER_BUILD_BENCH)
  add_subdirectory(tests/bench)
endif()
if(CRATER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
