# libFuzzer targets (opt-in: -DUSC_FUZZ=ON with clang; scripts/fuzz.sh does everything).
# The whole tree is compiled with -fsanitize=fuzzer-no-link,address,undefined by the top-level
# CMakeLists.txt; only these programs link libFuzzer's main. `ctest --test-dir <build>/fuzz -L fuzz` runs
# each for USC_FUZZ_SECONDS.
set(USC_FUZZ_SECONDS 60 CACHE STRING "Seconds per fuzz target for ctest -L fuzz")

add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE usc_scenarios)

add_executable(fuzz_config fuzz_config.cpp)
target_link_libraries(fuzz_config PRIVATE usc_config)

# Seed corpora: the shipped files, copied at configure time (libFuzzer reads a folder).
file(GLOB seeds_scenario ${PROJECT_SOURCE_DIR}/scenarios/*.yaml ${PROJECT_SOURCE_DIR}/scenarios/examples/*.yaml)
file(GLOB seeds_config ${PROJECT_SOURCE_DIR}/configs/*.yaml)

enable_testing()
foreach(t scenario config)
  set(exe fuzz_${t})
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  set(seed_dir ${CMAKE_BINARY_DIR}/fuzz/seed/${exe})
  file(REMOVE_RECURSE ${seed_dir})
  file(COPY ${seeds_${t}} DESTINATION ${seed_dir})
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz/corpus/${exe} ${CMAKE_BINARY_DIR}/fuzz/artifacts/${exe})
  add_test(NAME ${exe}
           COMMAND ${exe} ${CMAKE_BINARY_DIR}/fuzz/corpus/${exe} ${seed_dir} -dict=${CMAKE_CURRENT_SOURCE_DIR}/${t}.dict
                   -max_total_time=${USC_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=8192
                   -print_final_stats=1 -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz/artifacts/${exe}/)
  set_tests_properties(${exe} PROPERTIES LABELS fuzz TIMEOUT 0)
endforeach()
