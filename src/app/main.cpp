// drumroll: the command line. `run` a scenario, `check` it without running, `sweep` over cases.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>

#include <omp.h>

#include "io/durable_file.hpp"
#include "restart/build_id.hpp"
#include "restart/state_archive.hpp"
#include "run/check.hpp"
#include "run/run.hpp"
#include "scenario/accuracy.hpp"
#include "scenario/fidelity.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "sweep/sweep.hpp"

namespace {

std::vector<drumroll::Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<drumroll::Override> out;
  for (const std::string& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw drumroll::InputError("--set " + kv + ": expected key=value, e.g. contact.friction=0.3");
    out.push_back({kv.substr(0, eq), kv.substr(eq + 1)});
  }
  return out;
}

// --fidelity LEVEL is simulation.fidelity = "LEVEL", after every --set.
drumroll::Override fidelity_override(const std::string& level) {
  const auto& names = drumroll::fidelity_levels();
  if (std::find(names.begin(), names.end(), level) == names.end())
    throw drumroll::InputError("--fidelity " + level + ": must be one of draft, design, publication");
  return {"simulation.fidelity", "\"" + level + "\""};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"drumroll: DEM solver for tumbling granular-flow dampers"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("drumroll ") + DRUMROLL_VERSION + "\nbuild: " + drumroll::build_identity());
  std::string scenario, out_dir, resume_dir;
  std::vector<std::string> sets;
  int threads = 0;
  bool profile = false, quiet = false, accept_other_build = false;

  CLI::App* run = app.add_subcommand("run", "run a scenario");
  run->add_option("scenario", scenario, "scenario file (TOML)")->required();
  run->add_option("--out", out_dir, "output folder (default: [output] dir, else out/<scenario>)");
  run->add_option("--set", sets, "override a scenario key: --set contact.friction=0.3 (repeatable)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)");
  run->add_flag("--profile", profile, "print where the time went, by phase");
  run->add_flag("--quiet", quiet, "no progress lines");
  run->add_option("--resume", resume_dir,
                  "continue the run in this folder from its checkpoint.h5 (same scenario and --set; "
                  "simulation.t_end and [output] may change)");
  run->add_flag("--accept-other-build", accept_other_build,
                "with --resume: continue a checkpoint written by another build (warns: the result may then "
                "differ from an uninterrupted run)");

  std::string fidelity, accuracy;
  run->add_option("--accuracy", accuracy,
                  "the cheapest fidelity level whose measured error band meets these tolerances, e.g. "
                  "distance=2%,stop_time=20ms (docs/scenario_reference.md)")
      ->excludes(run->add_option("--fidelity", fidelity,
                  "draft, design or publication: the level's step, grain model, coarse-graining, contact carry and "
                  "sub-steps for every such key the scenario leaves unset (simulation.fidelity)"));

  CLI::App* check = app.add_subcommand(
      "check", "assemble a scenario's scene without running it: every refusal `run` makes, and the run's cost");
  check->add_option("scenario", scenario, "scenario file (TOML)")->required();
  check->add_option("--set", sets, "override a scenario key (repeatable)");
  check->add_option("--threads", threads, "OpenMP threads for the forecast (default: all cores)");
  check->add_option("--accuracy", accuracy, "as for run")
      ->excludes(check->add_option("--fidelity", fidelity, "draft, design or publication, as for run"));
  bool no_forecast = false;
  check->add_flag("--no-forecast", no_forecast, "skip the timed burst of steps behind the wall-time forecast");

  CLI::App* sweep = app.add_subcommand("sweep", "run every case of a parameter sweep (also under mpirun)");
  std::string sweep_file;
  int only_case = 0;
  bool table_only = false, emit_slurm = false;
  sweep->add_option("sweep", sweep_file, "sweep file (TOML: [sweep] base, [set], [vary])")->required();
  CLI::Option* case_option = sweep->add_option("--case", only_case, "run only this case (a Slurm array task)");
  sweep->add_flag("--table", table_only, "run nothing; gather the table and plot from the case folders");
  sweep->add_flag("--emit-slurm", emit_slurm, "write a Slurm job-array script for the sweep and exit");
  sweep->add_option("--threads", threads, "OpenMP threads per case (default: cores divided among the cases)");
  bool sweep_accept_other_build = false;
  sweep->add_flag("--accept-other-build", sweep_accept_other_build,
                  "resume a case's checkpoint written by another build instead of setting it aside (warns, as run does)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a usage error is bad input like any other: exit 2.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (sweep->parsed()) {
      const drumroll::sweep::SweepSpec spec = drumroll::sweep::load_sweep(sweep_file);
      // A bad [set] would fail every case: refuse it before any run. A bad varied value fails
      // only its own cases, which the table reports.
      (void)drumroll::load_scenario(spec.base_scenario, spec.fixed);
      const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
      if (emit_slurm) {
        drumroll::sweep::emit_slurm(spec, exe, std::cout);
        return 0;
      }
      drumroll::sweep::Ranks ranks(&argc, &argv);
      drumroll::sweep::SweepOptions opt;
      opt.exe = exe, opt.table_only = table_only, opt.threads_per_case = threads;
      opt.accept_other_build = sweep_accept_other_build;
      if (case_option->count() > 0) opt.only_case = only_case;
      return drumroll::sweep::run_sweep(spec, opt, ranks, std::cerr);
    }
    std::vector<drumroll::Override> overrides = parse_overrides(sets);
    if (!accuracy.empty()) {
      const drumroll::LevelChoice c =
          drumroll::choose_level(drumroll::parse_accuracy(accuracy),
                                 drumroll::bands_file_for(std::filesystem::path(scenario).stem().string()));
      std::cerr << "drumroll: --accuracy " << accuracy << ": chose " << c.why << "\n";
      fidelity = c.level;
    }
    if (!fidelity.empty()) overrides.push_back(fidelity_override(fidelity));
    const drumroll::Scenario s = drumroll::load_scenario(scenario, overrides);
    for (const std::string& w : s.warnings) std::cerr << "drumroll: warning: " << w << "\n";
    if (!s.fidelity.level.empty())
      std::cerr << "drumroll: " << drumroll::fidelity_text(s.fidelity) << "\ndrumroll: error band of " << s.fidelity.level
                << ": " << s.fidelity.band_text << "\n";
    if (threads > 0) omp_set_num_threads(threads);
    if (check->parsed()) {
      drumroll::CheckOptions opt;
      if (no_forecast) opt.burst_seconds = 0;
      const drumroll::CheckReport report = drumroll::check_scenario(s, opt, std::cout);
      drumroll::print_check_report(std::cout, report);
      return report.exit_code();
    }
    drumroll::RunOptions opt;
    opt.out_dir = out_dir, opt.threads = threads, opt.profile = profile, opt.quiet = quiet;
    opt.resume_dir = resume_dir, opt.accept_other_build = accept_other_build;
    if (!resume_dir.empty() && !out_dir.empty() &&
        std::filesystem::weakly_canonical(resume_dir) != std::filesystem::weakly_canonical(out_dir))
      throw drumroll::InputError("--resume " + resume_dir + " --out " + out_dir +
                                 ": a resumed run appends to the folder it resumes; drop --out");
    return drumroll::run_scenario(s, opt).exit_code();
  } catch (const drumroll::InputError& e) {
    std::cerr << "drumroll: error: " << e.what() << "\n";
    return 2;
  } catch (const drumroll::restart::CheckpointError& e) {
    std::cerr << "drumroll: error: " << e.what() << "\n";
    return 2;
  } catch (const drumroll::io::WriteError& e) {
    std::cerr << "drumroll: error: " << e.what() << "\n";
    return 4;  // an output could not be written (full disk, quota, file size limit)
  } catch (const std::exception& e) {
    std::cerr << "drumroll: error: " << e.what() << "\n";
    return 1;
  }
}
