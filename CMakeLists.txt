cmake_minimum_required(VERSION 3.18)
project(usc_testbed LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(USC_NATIVE "Compile with -march=native" ON)
option(USC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(USC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(USC_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(USC_PYTHON "Build the Python module usc_testbed (python/) when pybind11, python3-dev and numpy are found" ON)
if(USC_PYTHON AND NOT USC_SANITIZE AND NOT USC_FUZZ)
  # The libraries are linked into the Python extension, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(USC_NATIVE)
  add_compile_options(-march=native)
  # An outside project that links the installed libraries compiles their headers (Eigen's alignment) alike.
  set(USC_EXPORTED_OPTIONS -march=native)
  # The CPU that -march=native resolves to (GCC's name): float code differs between CPUs of one instruction set
  # (tuning picks other vector code), so the golden hashes and the float fixtures are kept per CPU name.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target
                  OUTPUT_VARIABLE usc_target_help ERROR_QUIET RESULT_VARIABLE usc_target_rc)
  string(REGEX MATCH "-march=[ \t]+([a-z0-9_-]+)" usc_march_line "${usc_target_help}")
  set(USC_NATIVE_ARCH "${CMAKE_MATCH_1}")
endif()
if(USC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
option(USC_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz.sh)" OFF)
if(USC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "USC_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(fcl REQUIRED)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# usc_library(<name> <dir> DEPS ...): one library per folder, sources globbed so that adding
# a file needs no CMake edit. A folder without sources yet becomes an INTERFACE library.
function(usc_library name dir)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  # Headers: the source tree while building; after `cmake --install`, <prefix>/include/usc (the folders as in
  # the tree, so "common/error.h" resolves) and <prefix>/include (for the public "usc/usc.h").
  set(incs $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:include/usc> $<INSTALL_INTERFACE:include>)
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${incs})
    target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${incs})
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
  file(GLOB hdrs ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.h)
  install(FILES ${hdrs} DESTINATION include/usc/${dir} COMPONENT dev)
  install(TARGETS ${name} EXPORT usc-targets ARCHIVE DESTINATION lib/usc COMPONENT dev)
  set_property(GLOBAL APPEND PROPERTY USC_LIBRARIES ${name})
endfunction()

# Folders are layers (docs/architecture.md): each library links only the ones below it.
usc_library(usc_common    common         DEPS nlohmann_json::nlohmann_json)
usc_library(usc_yaml      common/yaml    DEPS usc_common yaml-cpp)  # the located-YAML reader of every YAML input
usc_library(usc_scenarios scenarios      DEPS usc_yaml)
include(scenarios/embed.cmake)  # built-in scenario files compiled into usc_scenarios
usc_library(usc_hazard    testbed/hazard DEPS usc_scenarios fcl Eigen3::Eigen)
usc_library(usc_env       testbed/core   DEPS usc_common Eigen3::Eigen Threads::Threads)
usc_library(usc_car       testbed/car    DEPS usc_env usc_hazard box2d::box2d)
usc_library(usc_mujoco    testbed/mujoco DEPS usc_env usc_hazard mujoco::mujoco)
usc_library(usc_testbed   testbed        DEPS usc_car usc_mujoco)
usc_library(usc_planning  testbed/planning DEPS usc_car)  # clearance field, planner, oracle (issue 33)
usc_library(usc_nn        agents/nn      DEPS usc_common Eigen3::Eigen)
# Eigen's GEMM/solve blocking buffers go on the stack instead of the heap: agent updates allocate nothing.
target_compile_definitions(usc_nn PUBLIC EIGEN_STACK_ALLOCATION_LIMIT=4194304)
usc_library(usc_agents    agents         DEPS usc_nn)
usc_library(usc_metrics   metrics        DEPS usc_car usc_planning PkgConfig::CAIRO)
usc_library(usc_config    train/config   DEPS usc_agents usc_yaml)
usc_library(usc_train     train          DEPS usc_testbed usc_config usc_metrics)
usc_library(usc_sweep     sweep          DEPS usc_train)    # grids and their runs: local pool, Slurm
usc_library(usc_report    report         DEPS usc_sweep)    # tables, plots, the paper's and the field's figures
usc_library(usc_video     video          DEPS usc_train)    # episode videos

# The public API (include/usc/, docs/architecture.md): one umbrella target, installed with a package config so
# that an outside project can find_package(usc) and link usc::usc.
add_library(usc_api INTERFACE)
target_link_libraries(usc_api INTERFACE usc_report usc_video)
target_compile_options(usc_api INTERFACE ${USC_EXPORTED_OPTIONS})
set_target_properties(usc_api PROPERTIES EXPORT_NAME usc)
install(TARGETS usc_api EXPORT usc-targets COMPONENT dev)
install(DIRECTORY include/usc DESTINATION include COMPONENT dev)
install(DIRECTORY models DESTINATION share/usc COMPONENT dev)
install(EXPORT usc-targets NAMESPACE usc:: DESTINATION lib/cmake/usc COMPONENT dev)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/usc-config.cmake.in ${CMAKE_BINARY_DIR}/usc-config.cmake
                              INSTALL_DESTINATION lib/cmake/usc)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/usc-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/usc-config.cmake ${CMAKE_BINARY_DIR}/usc-config-version.cmake
        DESTINATION lib/cmake/usc COMPONENT dev)

# The MuJoCo models are read from the source tree (testbed/mujoco/mujoco_model.cpp). Private to that
# library, so no other object file depends on where the checkout lives (ccache shares them).
target_compile_definitions(usc_mujoco PRIVATE USC_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(usc ${cli_srcs})
target_link_libraries(usc PRIVATE usc_report usc_video CLI11::CLI11)
set_target_properties(usc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(USC_FUZZ)
  add_subdirectory(fuzz)
endif()

if(USC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One test program per subfolder of tests/ (tests/car -> usc_tests_car).
  file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/tests/*)
  foreach(d ${test_dirs})
    if(IS_DIRECTORY ${d})
      get_filename_component(suite ${d} NAME)
      file(GLOB tsrcs CONFIGURE_DEPENDS ${d}/*.cpp)
      if(tsrcs)
        add_executable(usc_tests_${suite} ${tsrcs})
        # A suite links only the library it tests, so a half-built neighbour cannot break it.
        if(TARGET usc_${suite})
          set(suite_lib usc_${suite})
        else()
          set(suite_lib usc_report usc_video)
        endif()
        target_link_libraries(usc_tests_${suite} PRIVATE ${suite_lib} GTest::gtest GTest::gtest_main Threads::Threads)
        target_compile_definitions(usc_tests_${suite} PRIVATE USC_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                   USC_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
        # Only the two files that key float results by CPU see its name (others need not rebuild per CPU).
        set_source_files_properties(tests/reliability/test_golden.cpp tests/train/test_trainer.cpp
                                    PROPERTIES COMPILE_DEFINITIONS "USC_NATIVE_ARCH=\"${USC_NATIVE_ARCH}\"")
        if(NOT TARGET usc_${suite} OR suite MATCHES "^(train|sweep|report|video)$")
          add_dependencies(usc_tests_${suite} usc)  # suites that drive the command line
        endif()
        gtest_discover_tests(usc_tests_${suite} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${suite})
      endif()
    endif()
  endforeach()
  # The folder layout is the architecture: an include that runs up a layer fails the suite.
  find_program(USC_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(USC_PYTHON3 python3 REQUIRED)
  add_test(NAME layers COMMAND ${USC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers.py
           ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(layers PROPERTIES LABELS layers)
  add_test(NAME layers_cases COMMAND ${USC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tests/layers/check_layers_cases.py
           ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers.py)
  set_tests_properties(layers_cases PROPERTIES LABELS layers)
  # Every relative link and picture in README.md and docs/ resolves, headings included.
  add_test(NAME doc_links COMMAND ${USC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_links.py --anchors
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(doc_links PROPERTIES LABELS docs)
  # The installed package: an outside project find_packages it, makes CarGoal1 and checks a trajectory hash
  # against `usc rollout` (tests/package/). Not for sanitizer or fuzz builds: their objects need their flags.
  if(NOT USC_SANITIZE AND NOT USC_FUZZ)
    add_test(NAME package COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
             -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/package/run.cmake)
    set_tests_properties(package PROPERTIES LABELS package TIMEOUT 600)
  endif()
endif()

if(USC_PYTHON)
  add_subdirectory(python)
endif()

if(USC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(b ${bench_srcs})
    get_filename_component(bname ${b} NAME_WE)
    add_executable(${bname} ${b})
    target_link_libraries(${bname} PRIVATE usc_api benchmark::benchmark)  # public headers only
  endforeach()
endif()
