// NumPy views of the C++ columns: no copy, the owning Python object as the array's base, read-only
// (the plan's and the log's columns are results; writing into them would silently change the owner).
#pragma once

#include <vector>

#include <pybind11/numpy.h>

namespace tiltwing::python {

/// A read-only 1-D float64 array over `column`, kept alive by `owner`.
pybind11::array columnView(const std::vector<double>& column, pybind11::handle owner);

}  // namespace tiltwing::python
