#pragma once
// numpy <-> Eigen for the bindings. Every check that turns bad user input into a Python exception
// (TypeError for what is not a real-number array, ValueError for a wrong shape or a NaN) lives here,
// so the env, vector env, cost field and agent bindings reject input in the same words.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <initializer_list>
#include <string>

namespace usc::py {

namespace pyb = pybind11;
using F64Array = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>;

// `obj` as a C-contiguous float64 array (converted from bool, int or float32; no copy when it is
// one already). TypeError naming `what` when numpy cannot make a real-number array of it.
F64Array real_array(pyb::handle obj, const std::string& what);

// "(2,)" / "(8, 2)".
std::string shape_text(const pyb::array& a);

// ValueError unless every value is finite: names `what` and the first offending index.
void require_finite(const double* v, pyb::ssize_t n, const std::string& what);

// A new 1-D float64 array holding `n` values.
pyb::array_t<double> copy_vector(const double* v, pyb::ssize_t n);
// A new rows x cols C-order float64 array from column-major memory with `rows` values per column
// laid out contiguously, i.e. an Eigen (cols x rows) matrix: one sample per Eigen column becomes one
// numpy row without any reordering.
pyb::array_t<double> copy_rows(const double* v, pyb::ssize_t rows, pyb::ssize_t cols);

}  // namespace usc::py
