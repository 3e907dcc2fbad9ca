#include "python/arrays.h"

namespace tiltwing::python {

namespace py = pybind11;

pybind11::array columnView(const std::vector<double>& column, py::handle owner) {
  static const double kEmpty = 0;  // an empty column has no data pointer; NumPy still wants one
  const double* data = column.empty() ? &kEmpty : column.data();
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(column.size())},
              {static_cast<py::ssize_t>(sizeof(double))}, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

}  // namespace tiltwing::python
