# python: the module `crater` (docs/python.md), built into the build tree as
# a package, build/python/crater/ (__init__.py and the other .py files copied
# from python/crater/, beside the compiled _core extension), so
# PYTHONPATH=build/python makes `import crater` work without installing.
# Debian's interpreter and numpy (the tests' CRATER_PYTHON3): a python3
# earlier on PATH (pyenv's) may lack numpy, and an extension only loads into
# the interpreter it was built for.
find_program(CRATER_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(Python_EXECUTABLE "${CRATER_PYTHON3}")
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(CRATER_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/crater)

# NO_EXTRAS: no link-time optimisation or stripping (the libraries it links
# are ordinary static ones, and a slow LTO link buys nothing here).
pybind11_add_module(_core MODULE NO_EXTRAS
  module.cpp
  bind_errors.cpp
  bind_recipe.cpp
  bind_run.cpp
  bind_world.cpp
  bind_bed.cpp
  stepped_world.cpp
  stop_on_sigint.cpp
  id_order.cpp
)
target_include_directories(_core PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_core PRIVATE crater_runs crater_warnings)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CRATER_PYTHON_PACKAGE_DIR})

# The pure-Python part of the package, copied beside the extension (CMake
# re-runs when one of them changes, so the copy is never stale).
file(GLOB crater_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crater/*.py)
foreach(source IN LISTS crater_python_sources)
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${CRATER_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()
