#include "run/run_recorder.hpp"

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>

#include "coupling/motion_factory.hpp"
#include "restart/build_id.hpp"

namespace drumroll {

namespace {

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

RunRecorder::RunRecorder(const Scenario& s, RunScene& rs, const RunStart& start, const RunOptions& options,
                         double wall_start, std::ostream& info, std::ostream& log)
    : s_(s),
      world_(*rs.scene.world),
      motion_(rs.motion.get()),
      rs_(rs),
      out_dir_(start.out_dir),
      info_(info),
      log_(log),
      options_(options),
      series_every_(rs.schedule.series_every),
      snapshot_every_(rs.schedule.snapshot_every),
      checkpoint_every_(rs.schedule.checkpoint_every),
      total_steps_(rs.schedule.total_steps),
      summary_(s, rs.scene, *rs.scene.world, rs.schedule),
      sampler_(s, rs.scene, summary_),
      wall_start_(wall_start) {
  const std::map<std::string, std::string> attributes = {
      {"scenario", s.name}, {"scenario_file", s.file}, {"drumroll_version", DRUMROLL_VERSION}, {"build", build_identity()}};
  const auto columns = series_columns(motion_ != nullptr);
  std::string output_note;
  out_ = start.checkpoint ? std::make_unique<io::RunOutput>(out_dir_, columns, attributes, start.checkpoint->state, output_note)
                          : std::make_unique<io::RunOutput>(out_dir_, columns, attributes);
  if (!output_note.empty()) log_ << "drumroll: warning: " << output_note << "\n";
  out_->set_flush_seconds(options.flush_seconds);
  if (motion_) {
    container_log_ = std::make_unique<coupling::ContainerLog>(
        &out_->add_table("container", {"t", "x", "y", "angle", "vx", "vy", "omega"}), s.stop, world_.dt(),
        coupling::flat_start_x(s));
    const coupling::ContainerSample c0 = motion_->sample();
    if (!start.checkpoint) container_log_->record(world_.time(), c0);
    summary_.set_container(container_log_.get(), motion_->mass(), motion_->inertia(), c0.kinetic + c0.potential);
  }
  if (start.checkpoint) restore(*start.checkpoint);
  loop_start_ = omp_get_wtime();
  steps_at_start_ = world_.steps();
  progress_.emplace(s.output.progress_every, options.quiet, world_.time(), world_.steps());
  if (start.checkpoint) {
    ended_at_start_ = ended();
    return;
  }
  try {
    unstable_at_start_ = sample();
    if (snapshot_every_ > 0) snapshot();
  } catch (const io::WriteError& e) {
    throw write_failed(e);
  }
}

void RunRecorder::restore(const restart::Checkpoint& c) {
  const restart::StateArchive& a = c.state;
  world_.restore_state(a);
  if (motion_) motion_->restore_state(a), container_log_->restore_state(a);
  sampler_.restore_state(a);
  restore_setup(a, rs_.scene);
  loop_before_ = a.real("run.loop_seconds"), total_before_ = a.real("run.total_seconds");
  resumed_at_ = a.real_array("run.resumed_at");
  if (a.integer("run.sampled_at_checkpoint") != 0) last_sample_ = world_.steps();
  resumed_at_.push_back(world_.time());
  summary_.set_resumed_at(resumed_at_);
  checkpoint_time_ = c.header.time;
  info_ << "resumed from " << restart::checkpoint_path(out_dir_) << " at t = " << world_.time() << " s (step "
        << world_.steps() << ")\n";
}

io::WriteError RunRecorder::write_failed(const io::WriteError& e) const {
  const std::string path = restart::checkpoint_path(out_dir_);
  return io::WriteError(std::string(e.what()) + "; the run stopped at t = " + std::to_string(world_.time()) + " s; " +
                        (checkpoint_time_ ? path + " (t = " + std::to_string(*checkpoint_time_) + " s) resumes it"
                                          : std::string("there is no checkpoint to resume from (output.checkpoint_every writes them)")) +
                        "; " + out_->h5_path() + " holds the results up to its last flush");
}

std::optional<std::string> RunRecorder::sample() {
  dem::ScopedTimer t(world_.profile().ledger);
  last_sample_ = world_.steps();
  return sampler_.sample(world_, motion_, *out_);
}

void RunRecorder::snapshot() {
  dem::ScopedTimer t(world_.profile().output);
  out_->write_snapshot(world_.time(), world_.particles(), sampler_.fields(world_.particles()));
}

std::optional<std::string> RunRecorder::after_step() {
  try {
    if (motion_) {
      dem::ScopedTimer t(world_.profile().coupling);
      container_log_->record(world_.time(), motion_->sample());
    }
    const std::int64_t k = world_.steps();
    std::optional<std::string> trouble;
    if (k % series_every_ == 0) trouble = sample();
    if (snapshot_every_ > 0 && k % snapshot_every_ == 0) snapshot();
    out_->flush_if_due();
    progress_->update(world_.time(), s_.simulation.t_end, k, world_.particles().size());
    return trouble;
  } catch (const io::WriteError& e) {
    throw write_failed(e);
  }
}

std::optional<std::string> RunRecorder::ended() const {
  if (!motion_) return std::nullopt;
  if (std::string why = motion_->end_reason(); !why.empty()) return why;
  if (container_log_->stopped() && s_.stop.end_run) return std::string("the container stopped");
  return std::nullopt;
}

void RunRecorder::checkpoint() {
  dem::ScopedTimer t(world_.profile().output);
  if (!std::isfinite(world_.energy().mechanical())) return;  // never save a state that blew up
  restart::StateArchive a;
  world_.save_state(a);
  if (motion_) motion_->save_state(a), container_log_->save_state(a);
  sampler_.save_state(a);
  out_->save_state(a);
  save_setup(a, rs_.scene);
  a.put("run.loop_seconds", loop_before_ + omp_get_wtime() - loop_start_);
  a.put("run.total_seconds", total_before_ + omp_get_wtime() - wall_start_);
  a.put("run.resumed_at", resumed_at_);
  a.put_int("run.sampled_at_checkpoint", last_sample_ == world_.steps() ? 1 : 0);
  restart::CheckpointHeader h;
  h.drumroll_version = DRUMROLL_VERSION, h.build = build_identity(), h.scenario_file = s_.file;
  h.scenario_keys = s_.state_keys, h.time = world_.time(), h.steps = world_.steps();
  const double t0 = omp_get_wtime();
  const std::string path = restart::checkpoint_path(out_dir_);
  try {
    // A failed checkpoint stops the run (io::WriteError): a long run must not go on unprotected.
    restart::write_checkpoint(path, h, a);
  } catch (const io::WriteError& e) {
    throw write_failed(e);
  }
  checkpoint_time_ = world_.time();
  std::error_code ec;
  info_ << "checkpoint at t = " << world_.time() << " s: " << path << " (" << std::filesystem::file_size(path, ec) / 1e6
        << " MB, " << omp_get_wtime() - t0 << " s)\n";
}

void RunRecorder::finish(RunResult& result, std::optional<std::string> trouble) {
  try {
    if (!trouble && (result.status == RunStatus::Interrupted || checkpoint_every_ > 0)) {
      // The state at the end, so an interrupted run can be resumed and a finished one extended
      // (resume with a larger simulation.t_end). It is written before the last, off-schedule
      // sample below, which a resumed run drops again: its series then matches an uninterrupted one.
      checkpoint();
    }
    if (!trouble && last_sample_ != world_.steps()) trouble = sample();
    if (trouble) {
      result.status = RunStatus::Unstable;
      result.message = "unstable: " + *trouble;
      log_ << "drumroll: " << result.message << "\n";
    }
    const double loop_time = loop_before_ + omp_get_wtime() - loop_start_;
    const std::optional<double> loop_steal = progress_->steal_since_start();
    {
      dem::ScopedTimer t(world_.profile().output);
      out_->write_final(world_.time(), world_.particles(), sampler_.fields(world_.particles()));
    }
    if (container_log_) container_log_->write_kinematics_csv(out_dir_ + "/kinematics.csv");
    out_->close();
    summary_.write(out_dir_ + "/summary.json", result,
                   {loop_time, total_before_ + omp_get_wtime() - wall_start_, loop_time - loop_before_,
                    world_.steps() - steps_at_start_, loop_steal},
                   sampler_.worst_error());
    progress_->finish();
    summary_.print(info_, result);
    if (options_.profile) print_profile(log_, world_.profile(), loop_time, world_.steps(), world_.particles().size());
  } catch (const io::WriteError& e) {
    throw write_failed(e);
  }
}

}  // namespace drumroll
