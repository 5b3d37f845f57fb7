// drumroll._core: the C++ library behind the Python package (python/drumroll/__init__.py).
#include <omp.h>

#include "python/bindings.hpp"
#include "restart/build_id.hpp"

namespace drumroll::python {

ThreadCountGuard::ThreadCountGuard(int threads) : before_(omp_get_max_threads()) {
  if (threads > 0) omp_set_num_threads(threads);
}

ThreadCountGuard::~ThreadCountGuard() { omp_set_num_threads(before_); }

}  // namespace drumroll::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "drumroll's C++ library (scenarios, check, run); use the package drumroll, not this module";
  m.attr("__version__") = DRUMROLL_VERSION;
  m.attr("build") = drumroll::build_identity();
  drumroll::python::bind_errors(m);
  drumroll::python::bind_scenario(m);
  drumroll::python::bind_check(m);
  drumroll::python::bind_run(m);
}
