# The Python module usc_testbed (docs/python.md): a pybind11 extension usc_testbed._core over the
# libraries, and a thin pure-Python package around it. The package is assembled in
# <build>/python/usc_testbed/ (PYTHONPATH=build/python) and installed by `cmake --install`.
#
# Debian's /usr/bin/python3 is the interpreter: the python3 first on PATH may be another one
# without numpy, and a module built for one interpreter does not import in another.
if(USC_SANITIZE OR USC_FUZZ)
  message(STATUS "usc_testbed Python module: off in sanitizer and fuzz builds (the interpreter is not instrumented)")
  return()
endif()
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter the Python module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "usc_testbed Python module: skipped (needs pybind11-dev, python3-dev, python3-numpy: "
                 "scripts/install_deps.sh)")
  return()
endif()
message(STATUS "usc_testbed Python module: on, for ${Python3_EXECUTABLE} (Python ${Python3_VERSION})")

set(USC_PY_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/usc_testbed)
file(GLOB py_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(usc_py_core MODULE ${py_srcs})
target_link_libraries(usc_py_core PRIVATE usc_train)
target_compile_definitions(usc_py_core PRIVATE USC_VERSION="${PROJECT_VERSION}")
set_target_properties(usc_py_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${USC_PY_PACKAGE_DIR})

# The pure-Python files are copied next to the extension at build time, so an edit shows up after
# the next build without a re-configure.
file(GLOB py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/usc_testbed/*.py)
set(py_copies)
foreach(f ${py_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${USC_PY_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${USC_PY_PACKAGE_DIR}/${name}
                     DEPENDS ${f} COMMENT "usc_testbed/${name}")
  list(APPEND py_copies ${USC_PY_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(usc_py_package ALL DEPENDS ${py_copies})
add_dependencies(usc_py_core usc_py_package)

# site-packages of the interpreter under the install prefix (Debian names it dist-packages).
if(Python3_SITEARCH MATCHES "dist-packages")
  set(_py_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
else()
  set(_py_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(USC_PYTHON_INSTALL_DIR ${_py_site} CACHE STRING "Where cmake --install puts usc_testbed (relative to the prefix, or absolute)")
install(TARGETS usc_py_core LIBRARY DESTINATION ${USC_PYTHON_INSTALL_DIR}/usc_testbed COMPONENT python)
install(FILES ${py_files} DESTINATION ${USC_PYTHON_INSTALL_DIR}/usc_testbed COMPONENT python)

# pytest over python/tests with the build's package first on the path; ctest counts it as one test.
if(USC_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(_no_pytest)
    message(STATUS "usc_testbed Python tests: skipped (needs python3-pytest)")
  else()
    add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python PROPERTIES LABELS python
        ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;USC_BINARY_DIR=${CMAKE_BINARY_DIR};USC_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()
