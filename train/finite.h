#pragma once
// Divergence guards: a non-finite value stops the run with a message naming what and when.
#include <Eigen/Core>

#include <cmath>
#include <string>

#include "common/error.h"

namespace usc {

// Thrown when something went non-finite; the trainer adds the checkpoint that is kept.
class DivergenceError : public UscError {
 public:
  explicit DivergenceError(const std::string& msg) : UscError(msg) {}
};

template <class V>
bool all_finite(const V& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) if (!std::isfinite(static_cast<double>(v.data()[i]))) return false;
  return true;
}

// Throws DivergenceError "non-finite <what> (element i = nan) at <when>" if v has a NaN or inf.
template <class V>
void check_finite(const V& v, const std::string& what, const std::string& when) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double x = static_cast<double>(v.data()[i]);
    if (!std::isfinite(x))
      throw DivergenceError("non-finite " + what + " (element " + std::to_string(i) + " = " +
                            (std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf")) + ") at " + when);
  }
}

inline void check_finite_scalar(double x, const std::string& what, const std::string& when) {
  if (!std::isfinite(x))
    throw DivergenceError("non-finite " + what + " (" + (std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf")) +
                          ") at " + when);
}

}  // namespace usc
