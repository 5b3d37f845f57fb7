#include "run/run.hpp"

#include <omp.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "coupling/motion_factory.hpp"
#include "io/durable_file.hpp"
#include "io/run_output.hpp"
#include "restart/build_id.hpp"
#include "restart/checkpoint_file.hpp"
#include "run/output_schedule.hpp"
#include "run/progress.hpp"
#include "run/scene.hpp"
#include "run/series_sampler.hpp"
#include "run/settling.hpp"
#include "run/summary.hpp"
#include "scenario/input_error.hpp"

namespace drumroll {

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

struct SignalGuard {
  using Handler = void (*)(int);
  Handler old_int = SIG_ERR, old_term = SIG_ERR, old_xfsz;
  explicit SignalGuard(bool catch_signals) {
    g_signal.store(0);
    if (catch_signals) old_int = std::signal(SIGINT, on_signal), old_term = std::signal(SIGTERM, on_signal);
    // A file size limit (ulimit -f) then fails the write with EFBIG, reported like a full disk,
    // instead of killing the run with a core dump.
    old_xfsz = std::signal(SIGXFSZ, SIG_IGN);
  }
  ~SignalGuard() {
    if (old_int != SIG_ERR) std::signal(SIGINT, old_int);
    if (old_term != SIG_ERR) std::signal(SIGTERM, old_term);
    std::signal(SIGXFSZ, old_xfsz);
  }
};

// Who ended the run early: a signal, or the embedding's monitor (RunOptions::monitor).
std::string interrupted_by() {
  return g_signal.load() != 0 ? "by signal " + std::to_string(g_signal.load()) : std::string("by the caller");
}

// Set-up facts of the original run that a resumed run reports in its summary.
void save_setup(restart::StateArchive& a, const Scene& scene) {
  if (const auto& p = scene.population) {
    a.put_int("setup.population.count", p->count);
    a.put("setup.population.solid_volume", p->solid_volume), a.put("setup.population.mass", p->mass);
    a.put("setup.population.container_volume", p->container_volume);
    a.put("setup.population.fill_requested", p->fill_requested);
    a.put("setup.population.packing_fraction", p->packing_fraction);
  }
  if (const auto& st = scene.settling) {
    a.put("setup.settling.time", st->time), a.put_int("setup.settling.steps", st->steps);
    a.put("setup.settling.rms_speed", st->rms_speed), a.put("setup.settling.wall_time", st->wall_time);
  }
}

void restore_setup(const restart::StateArchive& a, Scene& scene) {
  if (a.ints.count("setup.population.count")) {
    PopulationInfo p;
    p.count = a.integer("setup.population.count");
    p.solid_volume = a.real("setup.population.solid_volume"), p.mass = a.real("setup.population.mass");
    p.container_volume = a.real("setup.population.container_volume");
    p.fill_requested = a.optional_real("setup.population.fill_requested");
    p.packing_fraction = a.real("setup.population.packing_fraction");
    scene.population = p;
  }
  if (a.reals.count("setup.settling.time")) {
    SettlingInfo st;
    st.time = a.real("setup.settling.time"), st.steps = a.integer("setup.settling.steps");
    st.rms_speed = a.real("setup.settling.rms_speed"), st.wall_time = a.real("setup.settling.wall_time");
    scene.settling = st;
  }
}

}  // namespace

RunResult run_scenario(const Scenario& s, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  std::ostream& log = std::cerr;
  std::ostringstream silent;
  std::ostream& info = options.quiet ? static_cast<std::ostream&>(silent) : log;
  const double wall_start = omp_get_wtime();

  RunResult result;
  std::optional<restart::Checkpoint> resume;
  if (!options.resume_dir.empty()) {
    result.out_dir = options.resume_dir;
    const std::string path = restart::checkpoint_path(options.resume_dir);
    resume = restart::read_checkpoint(path);
    const std::string warning =
        restart::check_compatible(resume->header, path, DRUMROLL_VERSION, s.state_keys, options.accept_other_build);
    if (!warning.empty()) log << "drumroll: warning: " << warning << "\n";
    if (s.container.frozen_fill)
      throw restart::CheckpointError(s.file + ": container.frozen_fill runs are checks of a few seconds and cannot be resumed");
  } else {
    result.out_dir = !options.out_dir.empty() ? options.out_dir : !s.output.dir.empty() ? s.output.dir : "out/" + s.name;
  }
  info << "drumroll " << DRUMROLL_VERSION << ": " << s.file << " -> " << result.out_dir << " ("
       << omp_get_max_threads() << " threads)\n";

  const auto pose = coupling::initial_container_pose(s);
  std::optional<dem::Particles> resumed_grains;
  if (resume) resumed_grains = dem::restore_particles(resume->state);
  // Signals are caught from here on: settling a paper-sized bed takes half an hour.
  SignalGuard signals(options.catch_signals);
  const auto stop_requested = [&](const RunProgress& p) {
    return g_signal.load() != 0 || (options.monitor && options.monitor(p));
  };
  Scene scene = assemble_scene(s, pose, info, resumed_grains ? &*resumed_grains : nullptr);
  resumed_grains.reset();
  try {
    settle_bed(s, scene, info, [&] {
      const dem::World& w = *scene.world;
      return stop_requested({true, w.time(), s.population.settle_time, w.steps(), 0, w.particles().size()});
    });
  } catch (const SettlingInterrupted& e) {
    result.status = RunStatus::Interrupted;
    result.message = "interrupted " + interrupted_by() + " while settling the bed, at t = " +
                     std::to_string(e.time) + " s of at most " + std::to_string(s.population.settle_time) +
                     " s: nothing written, nothing to resume (checkpoints begin with the time loop)";
    log << "drumroll: " << result.message << "\n";
    return result;
  }
  dem::World& world = *scene.world;
  auto motion = coupling::make_container_motion(s, world, scene.container_wall, info);
  const OutputSchedule schedule = output_schedule(s, world.dt());
  for (const std::string& note : schedule.notes) info << "drumroll: note: " << note << "\n";

  const auto columns = series_columns(motion != nullptr);
  const std::map<std::string, std::string> attributes = {
      {"scenario", s.name}, {"scenario_file", s.file}, {"drumroll_version", DRUMROLL_VERSION}, {"build", build_identity()}};
  std::string output_note;
  auto out = resume ? std::make_unique<io::RunOutput>(result.out_dir, columns, attributes, resume->state, output_note)
                    : std::make_unique<io::RunOutput>(result.out_dir, columns, attributes);
  if (!output_note.empty()) log << "drumroll: warning: " << output_note << "\n";
  out->set_flush_seconds(options.flush_seconds);
  SummaryBuilder summary(s, scene, world, schedule);
  SeriesSampler sampler(s, scene, summary);
  std::unique_ptr<coupling::ContainerLog> container_log;
  if (motion) {
    container_log = std::make_unique<coupling::ContainerLog>(
        &out->add_table("container", {"t", "x", "y", "angle", "vx", "vy", "omega"}), s.stop, world.dt(),
        coupling::flat_start_x(s));
    const coupling::ContainerSample c0 = motion->sample();
    if (!resume) container_log->record(world.time(), c0);
    summary.set_container(container_log.get(), motion->mass(), motion->inertia(), c0.kinetic + c0.potential);
  }

  std::int64_t last_sample = -1;  // the step of the newest series row
  double loop_before = 0, total_before = 0;  // wall time of the run before its last resume
  std::vector<double> resumed_at;
  if (resume) {
    const restart::StateArchive& a = resume->state;
    world.restore_state(a);
    if (motion) motion->restore_state(a), container_log->restore_state(a);
    sampler.restore_state(a);
    restore_setup(resume->state, scene);
    loop_before = a.real("run.loop_seconds"), total_before = a.real("run.total_seconds");
    resumed_at = a.real_array("run.resumed_at");
    if (a.integer("run.sampled_at_checkpoint") != 0) last_sample = world.steps();
    resumed_at.push_back(world.time());
    summary.set_resumed_at(resumed_at);
    info << "resumed from " << restart::checkpoint_path(result.out_dir) << " at t = " << world.time() << " s (step "
         << world.steps() << ")\n";
  }
  const double loop_start = omp_get_wtime();
  const std::int64_t steps_at_start = world.steps();
  // A failed write stops the run: the message says where, and what can resume it.
  std::optional<double> checkpoint_time;
  if (resume) checkpoint_time = resume->header.time;
  const auto write_failed = [&](const io::WriteError& e) {
    const std::string path = restart::checkpoint_path(result.out_dir);
    return io::WriteError(std::string(e.what()) + "; the run stopped at t = " + std::to_string(world.time()) + " s; " +
                          (checkpoint_time ? path + " (t = " + std::to_string(*checkpoint_time) + " s) resumes it"
                                           : std::string("there is no checkpoint to resume from (output.checkpoint_every writes them)")) +
                          "; " + out->h5_path() + " holds the results up to its last flush");
  };
  auto checkpoint = [&]() {
    dem::ScopedTimer t(world.profile().output);
    if (!std::isfinite(world.energy().mechanical())) return;  // never save a state that blew up
    restart::StateArchive a;
    world.save_state(a);
    if (motion) motion->save_state(a), container_log->save_state(a);
    sampler.save_state(a);
    out->save_state(a);
    save_setup(a, scene);
    a.put("run.loop_seconds", loop_before + omp_get_wtime() - loop_start);
    a.put("run.total_seconds", total_before + omp_get_wtime() - wall_start);
    a.put("run.resumed_at", resumed_at);
    a.put_int("run.sampled_at_checkpoint", last_sample == world.steps() ? 1 : 0);
    restart::CheckpointHeader h;
    h.drumroll_version = DRUMROLL_VERSION, h.build = build_identity(), h.scenario_file = s.file;
    h.scenario_keys = s.state_keys, h.time = world.time(), h.steps = world.steps();
    const double t0 = omp_get_wtime();
    const std::string path = restart::checkpoint_path(result.out_dir);
    // A failed checkpoint stops the run (io::WriteError): a long run must not go on unprotected.
    restart::write_checkpoint(path, h, a);
    checkpoint_time = world.time();
    std::error_code ec;
    info << "checkpoint at t = " << world.time() << " s: " << path << " ("
         << std::filesystem::file_size(path, ec) / 1e6 << " MB, " << omp_get_wtime() - t0 << " s)\n";
  };

  const double dt = world.dt();
  const std::int64_t total_steps = schedule.total_steps, series_every = schedule.series_every;
  const std::int64_t snapshot_every = schedule.snapshot_every, checkpoint_every = schedule.checkpoint_every;
  auto sample = [&]() {
    dem::ScopedTimer t(world.profile().ledger);
    return sampler.sample(world, motion.get(), *out);
  };
  auto snapshot = [&]() {
    dem::ScopedTimer t(world.profile().output);
    out->write_snapshot(world.time(), world.particles(), sampler.fields(world.particles()));
  };

  Progress progress(s.output.progress_every, options.quiet, world.time(), world.steps());
  std::optional<std::string> trouble;
  try {
    if (!resume) {
      trouble = sample(), last_sample = world.steps();
      if (snapshot_every > 0) snapshot();
    }
  } catch (const io::WriteError& e) {
    throw write_failed(e);
  }
  // A run resumed from the checkpoint written at its end keeps the reason it ended.
  auto ended = [&]() -> std::optional<std::string> {
    if (!motion) return std::nullopt;
    if (std::string why = motion->end_reason(); !why.empty()) return why;
    if (container_log->stopped() && s.stop.end_run) return std::string("the container stopped");
    return std::nullopt;
  };
  if (resume) {
    if (auto why = ended()) result.status = RunStatus::Stopped, result.message = *why;
  }
  try {
    for (std::int64_t n = world.steps(); n < total_steps && !trouble && result.status == RunStatus::Completed; ++n) {
      if (motion) {
        dem::ScopedTimer t(world.profile().coupling);
        motion->before_step(world);
      }
      world.step();
      if (motion) {
        dem::ScopedTimer t(world.profile().coupling);
        motion->after_step(world);
        container_log->record(world.time(), motion->sample());
      }
      const std::int64_t k = world.steps();
      if (k % series_every == 0) trouble = sample(), last_sample = k;
      if (snapshot_every > 0 && k % snapshot_every == 0) snapshot();
      out->flush_if_due();
      progress.update(world.time(), s.simulation.t_end, k, world.particles().size());
      if (g_signal.load() != 0 ||
          ((k & 63) == 0 && stop_requested({false, world.time(), s.simulation.t_end, k, total_steps, world.particles().size()}))) {
        result.status = RunStatus::Interrupted;
        result.message = "interrupted " + interrupted_by() + " at t = " + std::to_string(world.time()) + " s";
        break;
      }
      if (auto why = ended()) {
        result.status = RunStatus::Stopped;
        result.message = *why;
        break;
      }
      if (checkpoint_every > 0 && k % checkpoint_every == 0 && k < total_steps && !trouble) checkpoint();
    }
  } catch (const dem::InstabilityError& e) {
    trouble = std::string(e.what()) + "; the time step " + std::to_string(dt) + " s is " +
              std::to_string(dt / scene.limits.critical) + " x the critical step";
  } catch (const io::WriteError& e) {
    throw write_failed(e);
  }
  try {
    if (!trouble && (result.status == RunStatus::Interrupted || checkpoint_every > 0)) {
      // The state at the end, so an interrupted run can be resumed and a finished one extended
      // (resume with a larger simulation.t_end). It is written before the last, off-schedule
      // sample below, which a resumed run drops again: its series then matches an uninterrupted one.
      checkpoint();
    }
    if (!trouble && last_sample != world.steps()) trouble = sample();
    if (trouble) {
      result.status = RunStatus::Unstable;
      result.message = "unstable: " + *trouble;
      log << "drumroll: " << result.message << "\n";
    }
    const double loop_time = loop_before + omp_get_wtime() - loop_start;
    const std::optional<double> loop_steal = progress.steal_since_start();
    {
      dem::ScopedTimer t(world.profile().output);
      out->write_final(world.time(), world.particles(), sampler.fields(world.particles()));
    }
    if (container_log) container_log->write_kinematics_csv(result.out_dir + "/kinematics.csv");
    out->close();
    summary.write(result.out_dir + "/summary.json", result,
                  {loop_time, total_before + omp_get_wtime() - wall_start, loop_time - loop_before,
                   world.steps() - steps_at_start, loop_steal},
                  sampler.worst_error());
    progress.finish();
    summary.print(info, result);
    if (options.profile) print_profile(log, world.profile(), loop_time, world.steps(), world.particles().size());
    return result;
  } catch (const io::WriteError& e) {
    throw write_failed(e);
  }
}

}  // namespace drumroll
