#pragma once
// Seeds and reset options from Python: None or an int in [0, 2^64 - 1]; options None or a dict.
#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>

namespace usc::py {

// TypeError for a non-int (bool included), ValueError for a negative or too large int.
std::optional<uint64_t> parse_seed(pybind11::handle seed, const std::string& what);

// `options` as a dict (empty for None); TypeError for anything else, ValueError for a key other
// than those in `allowed` (comma separated, may be empty).
pybind11::dict parse_options(pybind11::handle options, const std::string& what, const std::string& allowed);

}  // namespace usc::py
