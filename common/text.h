#pragma once
// Small text utilities shared by the loaders' "did you mean" hints.
#include <cstddef>
#include <string>

namespace usc {

// Levenshtein distance between a and b (insert, delete, substitute: cost 1 each).
size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace usc
