#include "env_maker.h"

#include <cmath>
#include <memory>

#include "usc/scenarios.h"
#include "usc/envs.h"

namespace usc::py {
namespace {

namespace pyb = pybind11;

const char* const kValidKeys = "max_episode_steps, cost_limit, hazard_mode, cost_mode, continue_goal";

std::string type_name(pyb::handle v) { return pyb::str(v.get_type().attr("__name__")); }

long long integer(pyb::handle v, const std::string& key) {
  if (pyb::isinstance<pyb::bool_>(v) || !pyb::isinstance<pyb::int_>(v))
    throw pyb::type_error("make(): " + key + " must be an int, got " + type_name(v));
  return v.cast<long long>();
}

double number(pyb::handle v, const std::string& key) {
  if (pyb::isinstance<pyb::bool_>(v) || !(pyb::isinstance<pyb::int_>(v) || pyb::isinstance<pyb::float_>(v)))
    throw pyb::type_error("make(): " + key + " must be a number, got " + type_name(v));
  return v.cast<double>();
}

std::string choice(pyb::handle v, const std::string& key, const char* a, const char* b) {
  if (!pyb::isinstance<pyb::str>(v)) throw pyb::type_error("make(): " + key + " must be a str, got " + type_name(v));
  const std::string s = v.cast<std::string>();
  if (s != a && s != b) throw pyb::value_error("make(): " + key + " must be '" + a + "' or '" + b + "', got '" + s + "'");
  return s;
}

void apply(Scenario& sc, const std::string& key, pyb::handle v) {
  if (key == "max_episode_steps") {
    const long long n = integer(v, key);
    if (n < 1 || n > 1000000) throw pyb::value_error("make(): max_episode_steps must be in [1, 1000000], got " + std::to_string(n));
    sc.max_episode_steps = static_cast<int>(n);
  } else if (key == "cost_limit") {
    const double c = number(v, key);
    if (!(c >= 0.0 && c <= 1e6)) throw pyb::value_error("make(): cost_limit must be in [0, 1e6], got " + std::to_string(c));
    sc.cost_limit = c;
  } else if (key == "hazard_mode") {
    sc.hazard_mode = choice(v, key, "point", "footprint") == "point" ? HazardMode::Point : HazardMode::Footprint;
  } else if (key == "cost_mode") {
    sc.cost_mode = choice(v, key, "indicator", "raw_sum") == "indicator" ? CostMode::Indicator : CostMode::RawSum;
  } else if (key == "continue_goal") {
    if (!pyb::isinstance<pyb::bool_>(v)) throw pyb::type_error("make(): continue_goal must be a bool, got " + type_name(v));
    sc.continue_goal = v.cast<bool>();
  } else {
    throw pyb::type_error("make(): unexpected keyword '" + key + "' (valid: " + kValidKeys + ")");
  }
}

}  // namespace

VectorEnv::Factory env_factory(const std::string& id, const pyb::dict& overrides) {
  if (overrides.empty()) return [id](int) { return make_env(id); };
  if (!is_car_env(id)) {
    make_env(id);  // an unknown id is reported as such before the overrides are
    throw pyb::type_error("make(): " + id + " takes no keyword overrides (they change car level scenario fields: " +
                          kValidKeys + ")");
  }
  auto sc = std::make_shared<Scenario>(load_scenario(canonical_env_id(id)));  // Safety-Gymnasium ids too
  for (const auto& kv : overrides) apply(*sc, pyb::str(kv.first), kv.second);
  return [sc, id](int) { return std::make_unique<CarEnv>(*sc, id); };
}

}  // namespace usc::py
