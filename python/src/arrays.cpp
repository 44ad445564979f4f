#include "arrays.h"

#include <cmath>
#include <cstring>

namespace usc::py {

F64Array real_array(pyb::handle obj, const std::string& what) {
  // Let numpy discover the dtype first, so strings and objects are refused instead of parsed.
  pyb::array a = pyb::array::ensure(obj);
  if (!a)
    throw pyb::type_error(what + ": cannot convert a " + std::string(pyb::str(obj.get_type().attr("__name__"))) +
                          " to a numeric array");
  const char kind = a.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f')
    throw pyb::type_error(what + ": dtype " + std::string(pyb::str(a.dtype())) +
                          " is not a real number type (use float64, float32, int or bool)");
  F64Array f = F64Array::ensure(a);
  if (!f) throw pyb::type_error(what + ": cannot convert dtype " + std::string(pyb::str(a.dtype())) + " to float64");
  return f;
}

std::string shape_text(const pyb::array& a) {
  std::string s = "(";
  for (pyb::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

void require_finite(const double* v, pyb::ssize_t n, const std::string& what) {
  for (pyb::ssize_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw pyb::value_error(what + ": value " + std::to_string(i) + " is " + (std::isnan(v[i]) ? "nan" : "infinite") +
                             " (every value must be finite)");
}

pyb::array_t<double> copy_vector(const double* v, pyb::ssize_t n) {
  pyb::array_t<double> out(n);
  if (n) std::memcpy(out.mutable_data(), v, sizeof(double) * static_cast<size_t>(n));
  return out;
}

pyb::array_t<double> copy_rows(const double* v, pyb::ssize_t rows, pyb::ssize_t cols) {
  pyb::array_t<double> out({rows, cols});
  if (rows > 0 && cols > 0) std::memcpy(out.mutable_data(), v, sizeof(double) * static_cast<size_t>(rows * cols));
  return out;
}

}  // namespace usc::py
