// drumroll._core.run: run_scenario() (src/run/run.cpp) in this process with the GIL released.
// The run's monitor hook (RunOptions::monitor, every 64 steps) takes the GIL back briefly, at
// most every kSignalPoll, to let Python run its signal handlers (PyErr_CheckSignals: Ctrl-C
// raises KeyboardInterrupt there) and, every `progress_every` wall seconds, to call the user's
// progress callable. An exception from either ends the run as SIGINT ends the command line's:
// with a checkpoint if it is in its time loop. The exception is handed back to the package
// (python/drumroll/runner.py), which raises it once run_scenario has returned.
#include <pybind11/stl.h>

#include <chrono>

#include "python/bindings.hpp"
#include "run/run.hpp"

namespace py = pybind11;

namespace drumroll::python {

namespace {

using Clock = std::chrono::steady_clock;

// How long a Ctrl-C may wait to be seen. Each look takes the GIL, which another Python thread
// may hold for up to its switch interval (5 ms): at 0.1 s that costs a busy run at most 5 %.
constexpr std::chrono::milliseconds kSignalPoll{100};

class Monitor {
 public:
  Monitor(py::object progress, double progress_every)
      : progress_(std::move(progress)),
        every_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(progress_every))),
        last_signals_(Clock::now()), last_progress_(Clock::now() - every_) {}

  // Called by the run without the GIL; true ends the run.
  bool operator()(const RunProgress& p) {
    if (stopped_) return true;
    const Clock::time_point now = Clock::now();
    const bool signals_due = now - last_signals_ >= kSignalPoll;
    const bool progress_due = !progress_.is_none() && now - last_progress_ >= every_;
    if (!signals_due && !progress_due) return false;
    py::gil_scoped_acquire gil;
    try {
      last_signals_ = now;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (progress_due) {
        last_progress_ = now;
        progress_(p);
      }
    } catch (py::error_already_set& e) {
      error_ = e.value();
      if (e.trace()) PyException_SetTraceback(error_.ptr(), e.trace().ptr());
      stopped_ = true;
    }
    return stopped_;
  }

  // The exception that ended the run, or None (needs the GIL).
  py::object error() const { return error_ ? error_ : py::none(); }

 private:
  py::object progress_;
  Clock::duration every_;
  Clock::time_point last_signals_, last_progress_;
  py::object error_;
  bool stopped_ = false;
};


}  // namespace

void bind_run(py::module_& m) {
  py::class_<RunProgress>(m, "Progress", "Where a run is, as its progress callback sees it.")
      .def_readonly("settling", &RunProgress::settling,
                    "True while the generated bed settles before t = 0 (then t, t_end are the settling's)")
      .def_readonly("t", &RunProgress::t, "simulated time [s]")
      .def_readonly("t_end", &RunProgress::t_end, "simulated time at the end [s] (settling: particles.settle_time, at most)")
      .def_readonly("step", &RunProgress::step, "steps done")
      .def_readonly("total_steps", &RunProgress::total_steps, "steps of the whole time loop (0 while settling)")
      .def_readonly("particles", &RunProgress::particles, "grains stepped")
      .def_property_readonly("fraction", [](const RunProgress& p) { return p.t_end > 0 ? p.t / p.t_end : 1.0; },
                             "t / t_end")
      .def("__repr__", [](const RunProgress& p) {
        return std::string("<drumroll.Progress ") + (p.settling ? "settling " : "") + "t = " + std::to_string(p.t) +
               " / " + std::to_string(p.t_end) + " s, step " + std::to_string(p.step) + ">";
      });

  m.def(
      "run",
      [](const Scenario& s, const std::string& out, bool resume, int threads, bool quiet, bool accept_other_build,
         py::object progress, double progress_every, double flush_seconds) {
        Monitor monitor(std::move(progress), progress_every);
        RunOptions o;
        (resume ? o.resume_dir : o.out_dir) = out;
        o.threads = threads, o.quiet = quiet, o.accept_other_build = accept_other_build;
        o.flush_seconds = flush_seconds;
        o.catch_signals = false;  // Python's own handlers stay in place; the monitor runs them
        // A reference, not a copy: the Monitor's Python objects may only be copied with the GIL.
        o.monitor = [&monitor](const RunProgress& p) { return monitor(p); };
        RunResult r;
        {
          ThreadCountGuard threads_guard(threads);
          py::gil_scoped_release release;
          r = run_scenario(s, o);
        }
        py::dict d;
        d["status"] = status_name(r.status);
        d["message"] = r.message;
        d["out_dir"] = r.out_dir;
        d["error"] = monitor.error();
        return d;
      },
      py::arg("scenario"), py::arg("out"), py::arg("resume"), py::arg("threads"), py::arg("quiet"),
      py::arg("accept_other_build"), py::arg("progress"), py::arg("progress_every"), py::arg("flush_seconds"));
}

}  // namespace drumroll::python
