# Embeds scenarios/*.yaml into usc_scenarios, so the built-in levels work from any directory.
# Included from the top-level CMakeLists.txt after usc_scenarios is defined. The generated file
# depends on every yaml file, so editing one rebuilds; adding one re-globs (CONFIGURE_DEPENDS).
file(GLOB USC_BUILTIN_YAML CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.yaml)
set(USC_BUILTIN_GEN ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_scenarios_data.cpp)
add_custom_command(
  OUTPUT ${USC_BUILTIN_GEN}
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${USC_BUILTIN_GEN}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/embed_files.cmake
  DEPENDS ${USC_BUILTIN_YAML} ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/embed_files.cmake
  COMMENT "Embedding built-in scenario files"
  VERBATIM)
target_sources(usc_scenarios PRIVATE ${USC_BUILTIN_GEN})
