// The library's exceptions as the Python package's (python/drumroll/errors.py): InputError is a
// ValueError, CheckpointError a RuntimeError, WriteError an OSError, all drumroll.Error. The
// classes are defined in Python (a class with two bases is one line there) and looked up when an
// exception is translated, so this module keeps no reference to them.
#include <string>

#include "io/durable_file.hpp"
#include "python/bindings.hpp"
#include "restart/state_archive.hpp"
#include "scenario/input_error.hpp"

namespace py = pybind11;

namespace drumroll::python {

namespace {

void raise_as(const char* name, const std::exception& e) {
  py::object cls = py::module_::import("drumroll.errors").attr(name);
  PyErr_SetObject(cls.ptr(), py::str(e.what()).ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  (void)m;
  py::register_local_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_as("InputError", e);
    } catch (const restart::CheckpointError& e) {
      raise_as("CheckpointError", e);
    } catch (const io::WriteError& e) {
      raise_as("WriteError", e);
    }
  });
}

}  // namespace drumroll::python
