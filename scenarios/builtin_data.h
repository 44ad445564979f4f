#pragma once
// The scenario files embedded at build time (generated from scenarios/*.yaml by
// scenarios/embed_files.cmake into <build>/generated/builtin_scenarios_data.cpp).
#include <cstddef>

namespace usc::builtin_data {

struct EmbeddedFile {
  const char* label;  // "scenarios/car_goal1.yaml"
  const char* data;
  size_t size;
};

extern const EmbeddedFile kFiles[];
extern const size_t kFileCount;

}  // namespace usc::builtin_data
