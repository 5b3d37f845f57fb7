#pragma once
// The compiled part of the Python module `drumroll` (python/drumroll/ is the rest): scenarios,
// check, run and the progress hook, each bound in its own file. The Python package wraps these
// in its documented API; nothing here is meant to be called directly.
#include <pybind11/pybind11.h>

namespace drumroll::python {

void bind_errors(pybind11::module_& m);
void bind_scenario(pybind11::module_& m);
void bind_check(pybind11::module_& m);
void bind_run(pybind11::module_& m);

// Restores OpenMP's thread count when a call that sets it (run_scenario, check) returns or
// throws: the module leaves no process-wide setting behind.
class ThreadCountGuard {
 public:
  explicit ThreadCountGuard(int threads);
  ~ThreadCountGuard();
  ThreadCountGuard(const ThreadCountGuard&) = delete;
  ThreadCountGuard& operator=(const ThreadCountGuard&) = delete;

 private:
  int before_;
};

}  // namespace drumroll::python
