// drumroll._core.Scenario: a loaded, validated scenario (src/scenario/scenario.hpp), with the
// few fields the Python package shows. Overrides arrive as TOML text, as --set gives them.
#include <pybind11/stl.h>

#include "python/bindings.hpp"
#include "scenario/scenario.hpp"

namespace py = pybind11;

namespace drumroll::python {

void bind_scenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario")
      .def_readonly("file", &Scenario::file)
      .def_readonly("name", &Scenario::name)
      .def_readonly("warnings", &Scenario::warnings)
      .def_readonly("state_keys", &Scenario::state_keys)
      .def_property_readonly("t_end", [](const Scenario& s) { return s.simulation.t_end; })
      .def_property_readonly("output_dir", [](const Scenario& s) { return s.output.dir; })
      .def_property_readonly("has_container", [](const Scenario& s) { return s.container.present; });

  m.def(
      "load_scenario",
      [](const std::string& file, const std::vector<std::pair<std::string, std::string>>& overrides) {
        std::vector<Override> o;
        for (const auto& [key, value] : overrides) o.push_back({key, value});
        return load_scenario(file, o);
      },
      py::arg("file"), py::arg("overrides"));
}

}  // namespace drumroll::python
