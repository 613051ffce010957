// guideway._core: the C++ library for Python (the pure-Python package
// guideway, python/guideway/, is its interface; docs/python.md).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "guideway/analysis/static_analysis.hpp"
#include "guideway/base/input_error.hpp"
#include "guideway/solvers/blas_threads.hpp"

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  guideway::run_blas_on_one_thread_unless_asked();  // as the program (solvers/blas_threads.hpp)
  m.doc() = "The guideway C++ library (use the package guideway, not this module).";
  m.attr("__version__") = GUIDEWAY_VERSION;
  // Errors in the input: file:line: key: problem (hint), as the program prints them.
  py::register_exception<guideway::InputError>(m, "InputError", PyExc_ValueError);
  // A singular or indefinite stiffness: the structure is a mechanism.
  py::register_exception<guideway::MechanismError>(m, "MechanismError", PyExc_RuntimeError);
  guideway::python::bind_case(m);
}
