# The gwsweep Python module: `_gwsweep` (pybind11, bindings/*.cpp) and the pure-Python package
# around it (gwsweep/), assembled in <build>/python/gwsweep/ so that PYTHONPATH=<build>/python
# imports it straight from the build tree. docs/python.md is the user guide.
# The Debian interpreter by default: python3-numpy, python3-pytest and python3-pybind11 install
# into it, while a python3 found first on PATH (pyenv, a virtualenv) may lack them. Override with
# -DPython3_EXECUTABLE=...
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND)
  message(FATAL_ERROR
    "GWSWEEP_BUILD_PYTHON is ON but Python 3 with its headers and numpy was not found: install "
    "python3-dev and python3-numpy (scripts/install-deps.sh), or configure with "
    "-DGWSWEEP_BUILD_PYTHON=OFF")
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR
    "GWSWEEP_BUILD_PYTHON is ON but pybind11 was not found: install pybind11-dev "
    "(scripts/install-deps.sh), or configure with -DGWSWEEP_BUILD_PYTHON=OFF")
endif()

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/gwsweep)
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
# NO_EXTRAS: no link-time optimisation or stripping, so the module links the static modules as
# the program does (the engine code is the same machine code either way).
pybind11_add_module(gwsweep_python NO_EXTRAS ${binding_sources})
set_target_properties(gwsweep_python PROPERTIES
  OUTPUT_NAME _gwsweep
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(gwsweep_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gwsweep_python PRIVATE gwsweep_engine gwsweep_parquet gwsweep_table
  gwsweep_jobs gwsweep_parallel OpenMP::OpenMP_CXX)
target_compile_definitions(gwsweep_python PRIVATE GWSWEEP_VERSION="${PROJECT_VERSION}")

# The pure-Python files beside the compiled module: copied at build time, so an edit to them
# reaches the build tree with the next build.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gwsweep/*)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  list(APPEND copied ${package_dir}/${name})
  add_custom_command(OUTPUT ${package_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${package_dir}/${name}
    DEPENDS ${file} COMMENT "gwsweep Python package: ${name}")
endforeach()
add_custom_target(gwsweep_python_package ALL DEPENDS ${copied})
add_dependencies(gwsweep_python gwsweep_python_package)

if(GWSWEEP_BUILD_TESTS)
  # This folder is configured before the top level enables testing (after the layers), and
  # add_test is ignored where testing is not enabled yet.
  enable_testing()
  # pytest on python/tests/, against the module in the build tree and the gwsweep program (the
  # tests compare the module's numbers and messages with the program's).
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};GWSWEEP_CLI=$<TARGET_FILE:gwsweep>;GWSWEEP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
