#include "seeds.h"

#include <sstream>

namespace usc::py {

namespace pyb = pybind11;

std::optional<uint64_t> parse_seed(pyb::handle seed, const std::string& what) {
  if (seed.is_none()) return std::nullopt;
  if (pyb::isinstance<pyb::bool_>(seed) || !pyb::isinstance<pyb::int_>(seed)) {
    // numpy integers are fine: they convert through __index__.
    if (!pyb::hasattr(seed, "__index__") || pyb::isinstance<pyb::bool_>(seed))
      throw pyb::type_error(what + ": seed must be an int or None, got " +
                            std::string(pyb::str(seed.get_type().attr("__name__"))));
  }
  const pyb::int_ v(pyb::reinterpret_borrow<pyb::object>(seed));
  if (v < pyb::int_(0) || v > pyb::int_(UINT64_MAX))
    throw pyb::value_error(what + ": seed must be in [0, 2**64 - 1], got " + pyb::repr(v).cast<std::string>());
  return v.cast<uint64_t>();
}

pyb::dict parse_options(pyb::handle options, const std::string& what, const std::string& allowed) {
  if (options.is_none()) return pyb::dict();
  if (!pyb::isinstance<pyb::dict>(options))
    throw pyb::type_error(what + ": options must be a dict or None, got " +
                          std::string(pyb::str(options.get_type().attr("__name__"))));
  pyb::dict d = pyb::reinterpret_borrow<pyb::dict>(options);
  for (const auto& kv : d) {
    const std::string key = pyb::str(kv.first);
    bool ok = false;
    std::stringstream ss(allowed);
    for (std::string a; std::getline(ss, a, ',');)
      if (a.erase(0, a.find_first_not_of(' ')) == key) ok = true;
    if (!ok)
      throw pyb::value_error(what + ": unknown option '" + key + "' (valid: " + (allowed.empty() ? "none" : allowed) + ")");
  }
  return d;
}

}  // namespace usc::py
