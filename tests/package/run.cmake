# ctest `package`: installs the build into a fresh prefix (component dev), builds tests/package/consumer
# against it with find_package(usc), runs it, and compares its CarGoal1 trajectory hash with `usc rollout`'s.
set(work ${BUILD_DIR}/package-test)
file(REMOVE_RECURSE ${work})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${work}/prefix --component dev
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "package: cmake --install failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/consumer -B ${work}/build
                -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${work}/prefix
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "package: configuring the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${work}/build RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "package: building the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${work}/build/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE got OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND ${BUILD_DIR}/usc rollout --env CarGoal1 --seed 3 --steps 700 --json OUTPUT_VARIABLE json)
string(REGEX MATCH "\"hash\":\"([0-9a-f]+)\"" _ "${json}")
set(want ${CMAKE_MATCH_1})
if(NOT rc EQUAL 0 OR NOT got STREQUAL want OR want STREQUAL "")
  message(FATAL_ERROR "package: the consumer printed '${got}' (exit ${rc}), usc rollout's hash is '${want}'")
endif()
message(STATUS "package: an outside project built against the installed tree reproduces hash ${got}")
file(REMOVE_RECURSE ${work})
