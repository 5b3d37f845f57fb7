// drumroll._core.check: check_scenario() (src/run/check.cpp) with the GIL released during the
// timed burst, returning its CheckReport and the lines the scene logged while it was assembled.
#include <pybind11/stl.h>

#include <sstream>

#include "python/bindings.hpp"
#include "run/check.hpp"

namespace py = pybind11;

namespace drumroll::python {

namespace {

// A CheckReport with the scene's own log lines: str() of it is what `drumroll check` prints.
struct LoggedCheckReport : CheckReport {
  std::string log;
  std::string text() const {
    std::ostringstream o;
    print_check_report(o, *this);
    return log + o.str();
  }
};

}  // namespace

void bind_check(py::module_& m) {
  using R = LoggedCheckReport;
  py::class_<CheckForecast>(m, "CheckForecast", "The timed burst of steps behind the wall-time forecast.")
      .def_readonly("steps", &CheckForecast::steps, "steps timed (after two that build the neighbour list)")
      .def_readonly("seconds", &CheckForecast::seconds, "their wall time [s]")
      .def_readonly("threads", &CheckForecast::threads, "OpenMP threads they ran on")
      .def_readonly("steps_per_second", &CheckForecast::steps_per_second, "[1/s]")
      .def_readonly("particle_steps_per_second", &CheckForecast::particle_steps_per_second, "[1/s]")
      .def_readonly("packed_steps_per_second", &CheckForecast::packed_steps_per_second,
                    "the rate once the bed has settled: the burst's, with what contacts add (a sample of its "
                    "grains settled in a box, tiled to the scene's count and timed held and spinning in place, against the "
                    "grains held apart); 0 for a bed that needs no settling [1/s]")
      .def_readonly("fall_time", &CheckForecast::fall_time,
                    "the loose bed's highest grain falling to its lowest one's height: counted at the burst's "
                    "rate, the rest at the settled rate [s]")
      .def_readonly("sample_grains", &CheckForecast::sample_grains, "grains in the settled sample (0: none)")
      .def_readonly("sample_settle_time", &CheckForecast::sample_settle_time, "simulated time it settled for [s]")
      .def_readonly("sample_seconds", &CheckForecast::sample_seconds, "wall time its settling took [s]")
      .def_readonly("pairs_per_grain", &CheckForecast::pairs_per_grain,
                    "pairs within bounding reach per grain in the settled sample, its walls counted as grains")
      .def_readonly("run_seconds", &CheckForecast::run_seconds,
                    "forecast wall time of the whole run, settling included at most [s]")
      .def("__repr__", [](const CheckForecast& f) {
        return "<drumroll.CheckForecast " + std::to_string(f.steps_per_second) + " steps/s on " +
               std::to_string(f.threads) + " threads, run about " + duration_text(f.run_seconds) + ">";
      });

  py::class_<R>(m, "CheckReport",
                "What `drumroll check` finds before a run (Scenario.check()); str() is the command line's text.")
      .def_readonly("file", &R::file, "the scenario file")
      .def_readonly("grains", &R::grains, "grains as assembled")
      .def_readonly("spheres", &R::spheres)
      .def_readonly("superquadrics", &R::superquadrics)
      .def_readonly("fill_mass", &R::fill_mass, "mass of the grains [kg]")
      .def_readonly("stepped_grains", &R::stepped_grains, "grains the DEM steps (0 when a frozen fill joins the container)")
      .def_readonly("container", &R::container, "a container rolls on a track")
      .def_readonly("motion", &R::motion, "'free' or 'prescribed'; '' without a container")
      .def_readonly("container_mass", &R::container_mass, "the empty container's mass [kg]")
      .def_readonly("container_inertia", &R::container_inertia, "the empty container's inertia about its axis [kg m^2]")
      .def_readonly("dt", &R::dt, "time step [s]")
      .def_readonly("critical_dt", &R::critical_dt, "critical step of the stiffest contact on the lightest grain [s]")
      .def_readonly("contact_duration", &R::contact_duration, "duration of a binary contact [s]")
      .def_readonly("t_end", &R::t_end, "simulated time of the run [s]")
      .def_readonly("steps", &R::steps, "time-loop steps, round(t_end / dt)")
      .def_readonly("settle_steps", &R::settle_steps, "settling steps at most (0: no settling)")
      .def_readonly("settle_time", &R::settle_time, "settling time at most [s]")
      .def_readonly("particle_steps", &R::particle_steps, "grains x (steps + settle_steps): the run's cost, at most")
      .def_readonly("may_end_early", &R::may_end_early, "stop.end_run: the run ends when the container stops")
      .def_readonly("notes", &R::notes, "output intervals rounded to whole steps")
      .def_readonly("forecast", &R::forecast, "CheckForecast, or None (forecast=False, or no grains)")
      .def_readonly("unstable", &R::unstable, "the timed burst went unstable")
      .def_readonly("unstable_why", &R::unstable_why)
      .def_readonly("log", &R::log, "the lines the scene logged while it was assembled")
      .def_property_readonly("fraction_of_critical", [](const R& r) { return r.dt / r.critical_dt; }, "dt / critical_dt")
      .def_property_readonly("exit_code", &R::exit_code, "the command line's exit code: 0, or 3 if unstable")
      .def("__str__", &R::text)
      .def("__repr__", [](const R& r) {
        std::ostringstream o;
        o << "<drumroll.CheckReport " << r.file << ": " << r.grains << " grains, dt " << r.dt << " s = "
          << r.dt / r.critical_dt << " x critical, " << r.steps << " steps" << (r.unstable ? ", unstable" : "") << ">";
        return o.str();
      });

  m.def(
      "check",
      [](const Scenario& s, int threads, double burst_seconds) {
        R report;
        std::ostringstream log;
        {
          ThreadCountGuard threads_guard(threads);
          py::gil_scoped_release release;
          CheckOptions options;
          options.burst_seconds = burst_seconds;
          static_cast<CheckReport&>(report) = check_scenario(s, options, log);
        }
        report.log = log.str();
        return report;
      },
      py::arg("scenario"), py::arg("threads"), py::arg("burst_seconds"));
}

}  // namespace drumroll::python
