#include "run/summary.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>

#include "coupling/motion_factory.hpp"
#include "io/durable_file.hpp"
#include "restart/build_id.hpp"
#include "scenario/fidelity.hpp"

namespace drumroll {

using nlohmann::json;

namespace {
json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
}  // namespace

double SummaryBuilder::system_balance_error(const dem::EnergyTotals& e, const coupling::ContainerSample& c) const {
  // Grains: E_g + D_g - W_walls - E_g0. Container: E_c + D_rigid - W_on_c - E_c0 (zero by how
  // D_rigid is measured). Their sum, with W_walls + W_on_c = 0 by action and reaction, plus the
  // driver's work when the motion is imposed.
  const double initial = world_.initial_energy() + container_e0_;
  const double now = e.mechanical() + e.dissipated_total() + c.kinetic + c.potential + c.dissipated_rigid;
  const double scale = std::max({std::abs(initial), e.dissipated_total() + c.dissipated_rigid, 1e-300});
  return (now - initial - c.work_by_driver) / scale;
}

void SummaryBuilder::write(const std::string& path, const RunResult& r, const RunTiming& timing,
                           double worst_error) const {
  const dem::EnergyTotals e = world_.energy();
  const std::size_t n = world_.particles().size();
  json j;
  j["scenario"] = s_.name;
  j["scenario_file"] = s_.file;
  j["drumroll_version"] = DRUMROLL_VERSION;
  j["build"] = build_identity();
  j["status"] = status_name(r.status);
  j["message"] = r.message;
  j["steps"] = world_.steps();
  j["resumed_at_s"] = resumed_at_;
  j["t_end"] = world_.time();
  j["dt"] = world_.dt();
  j["dt_critical"] = scene_.limits.critical;
  j["dt_fraction_of_critical"] = world_.dt() / scene_.limits.critical;
  j["contact_duration"] = scene_.limits.contact_duration;
  j["particles"] = n;
  j["threads"] = omp_get_max_threads();
  j["wall_time_s"] = timing.loop_seconds;
  j["total_wall_time_s"] = timing.total_seconds;
  auto particle_steps_per_second = [n](std::int64_t steps, double seconds) {
    return seconds > 0 ? static_cast<double>(steps) * static_cast<double>(n) / seconds : 0.0;
  };
  j["particle_steps_per_second"] = particle_steps_per_second(world_.steps(), timing.loop_seconds);
  j["this_process"] = {{"steps", timing.process_steps},
                       {"wall_time_s", timing.process_loop_seconds},
                       {"particle_steps_per_second", particle_steps_per_second(timing.process_steps, timing.process_loop_seconds)},
                       {"host_steal_share", timing.process_host_steal ? json(*timing.process_host_steal) : json(nullptr)}};
  j["contact_failures"] = world_.contact_failures();
  j["neighbor_rebuilds"] = world_.profile().rebuilds;
  const double initial = world_.initial_energy();
  j["energy"] = {
      {"initial", initial},
      {"kinetic", e.kinetic()},
      {"kinetic_rotational", e.kinetic_rotational},
      {"potential", e.potential},
      {"potential_reference_height", world_.reference_height()},
      {"elastic", e.elastic()},
      {"dissipated_normal", e.dissipated_normal()},
      {"dissipated_tangential", e.dissipated_tangential()},
      {"dissipated_total", e.dissipated_total()},
      {"tangential_share", e.dissipated_total() > 0 ? e.dissipated_tangential() / e.dissipated_total() : 0.0},
      {"channels",
       {{"normal_dashpot_particle_particle", e.dissipated[dem::kNormalDashpotPP]},
        {"tangential_dashpot_particle_particle", e.dissipated[dem::kTangentialDashpotPP]},
        {"sliding_particle_particle", e.dissipated[dem::kSlidingPP]},
        {"normal_dashpot_particle_wall", e.dissipated[dem::kNormalDashpotPW]},
        {"tangential_dashpot_particle_wall", e.dissipated[dem::kTangentialDashpotPW]},
        {"sliding_particle_wall", e.dissipated[dem::kSlidingPW]}}},
      {"work_walls", e.wall_work},
      {"balance_error", world_.balance_error()},
      {"worst_balance_error", worst_error},
  };
  if (scene_.population) {
    const PopulationInfo& p = *scene_.population;
    j["population"] = {{"count", p.count},
                       {"mass", p.mass},
                       {"solid_volume", p.solid_volume},
                       {"container_volume", p.container_volume},
                       {"fill_requested", optional_number(p.fill_requested)},
                       {"assumed_packing_fraction", p.packing_fraction},
                       {"bed_fill_at_assumed_packing", p.bed_fill()}};
  }
  if (scene_.settling)
    j["settling"] = {{"time", scene_.settling->time}, {"steps", scene_.settling->steps},
                     {"rms_speed", scene_.settling->rms_speed}, {"wall_time_s", scene_.settling->wall_time}};
  if (log_) {
    const coupling::ContainerSample& c = log_->last();
    j["stop_time_s"] = optional_number(log_->stop_time());
    j["stopping_distance_m"] = optional_number(log_->stopping_distance());
    j["stop_kind"] = !log_->stopped() ? nlohmann::json() : nlohmann::json(log_->rocking_amplitude() ? "rocking" : "at rest");
    j["rocking_amplitude_m"] = optional_number(log_->rocking_amplitude());
    j["foot_time_s"] = optional_number(log_->foot_time());
    j["flat_time_s"] = optional_number(log_->flat_time());
    j["reference"] = {{"stop_time_s", optional_number(s_.reference.stop_time)}, {"source", s_.reference.source}};
    j["energy"]["dissipated_rigid"] = c.dissipated_rigid;
    j["energy"]["container_kinetic"] = c.kinetic;
    j["energy"]["container_potential"] = c.potential;
    j["energy"]["container_initial"] = container_e0_;
    j["energy"]["work_by_driver"] = c.work_by_driver;
    j["energy"]["system_balance_error"] = system_balance_error(e, c);
    j["container"] = {{"mass", container_mass_},
                      {"inertia", container_inertia_},
                      {"outer_radius", s_.container.outer_radius},
                      {"inner_radius", s_.container.inner_radius},
                      {"ramp_angle_deg", s_.ramp.angle_deg},
                      {"ramp_length", s_.ramp.length},
                      {"transition_radius", s_.ramp.transition_radius},
                      {"flat_x", optional_number(coupling::flat_start_x(s_))},
                      {"motion", s_.motion.mode},
                      {"max_speed", log_->max_speed()},
                      {"final_x", c.x},
                      {"final_speed", std::hypot(c.vx, c.vy)}};
    // Prescribed motion has no Bullet steps to sub-divide.
    if (s_.motion.mode == "free") j["container"]["substeps"] = s_.motion.substeps;
  }
  j["warnings"] = s_.warnings;
  if (!s_.fidelity.level.empty()) {
    auto object = [](const std::vector<std::pair<std::string, std::string>>& kv) {
      json o = json::object();
      for (const auto& [k, v] : kv) o[k] = v;
      return o;
    };
    // The level's measured error band, so that a result is never shown without its error bar
    // (null when the bands have not been measured).
    const json band = s_.fidelity.band_json.empty() ? json(nullptr) : json::parse(s_.fidelity.band_json);
    j["fidelity"] = {{"level", s_.fidelity.level},
                     {"applied", object(s_.fidelity.applied)},
                     {"kept", object(s_.fidelity.kept)},
                     {"expected_error", band.is_null() ? json(nullptr) : band.value("expected_error", json(nullptr))},
                     {"band_seeds", band.is_null() ? json(nullptr) : band.value("seeds", json(nullptr))},
                     {"source", s_.fidelity.band_source},
                     {"band", s_.fidelity.band_text}};
  }
  // The intervals as run, in whole steps (output_schedule notes any rounding).
  const double dt = world_.dt();
  auto interval = [&](std::int64_t steps) { return steps > 0 ? json(static_cast<double>(steps) * dt) : json(nullptr); };
  j["output"] = {{"series_every_s", interval(schedule_.series_every)},
                 {"snapshot_every_s", interval(schedule_.snapshot_every)},
                 {"checkpoint_every_s", interval(schedule_.checkpoint_every)},
                 {"rounding_notes", schedule_.notes}};
  const dem::Profile& pr = world_.profile();
  j["profile_s"] = {{"integrate", pr.integrate}, {"walls_move", pr.walls_move}, {"neighbors", pr.neighbors},
                    {"pair_contacts", pr.pair_contacts}, {"wall_contacts", pr.wall_contacts},
                    {"ledger", pr.ledger}, {"output", pr.output}, {"coupling", pr.coupling}};
  io::write_file_atomically(path, j.dump(2) + "\n");
}

void SummaryBuilder::print(std::ostream& o, const RunResult& r) const {
  const dem::EnergyTotals e = world_.energy();
  o << "drumroll: " << status_name(r.status) << (r.message.empty() ? "" : " (" + r.message + ")") << " at t = "
    << world_.time() << " s after " << world_.steps() << " steps\n";
  const double d = e.dissipated_total();
  o << "  dissipated " << d << " J: normal " << (d > 0 ? 100 * e.dissipated_normal() / d : 0) << " %, tangential "
    << (d > 0 ? 100 * e.dissipated_tangential() / d : 0) << " %; energy balance error "
    << 100 * world_.balance_error() << " %\n";
  if (log_) print_container(o, r);
  if (!s_.fidelity.level.empty())
    o << "  " << fidelity_text(s_.fidelity) << "\n  error band of " << s_.fidelity.level << ": " << s_.fidelity.band_text << "\n";
  o << "  results in " << r.out_dir << "/ (run.h5, run.xdmf, summary.json" << (log_ ? ", kinematics.csv" : "") << ")\n";
}

void SummaryBuilder::print_container(std::ostream& o, const RunResult& r) const {
  const coupling::ContainerSample& c = log_->last();
  const std::streamsize precision = o.precision(4);
  o << "  container: ";
  if (log_->stopping_distance()) {
    if (log_->rocking_amplitude())
      o << "stopped, rocking in place, from t = " << *log_->stop_time() << " s, " << *log_->stopping_distance()
        << " m along the floor (swinging within +- " << 1e3 * *log_->rocking_amplitude() << " mm of it)";
    else
      o << "at rest at t = " << *log_->stop_time() << " s, " << *log_->stopping_distance() << " m along the floor";
  } else if (r.status != RunStatus::Completed) {
    o << "did not stop: the run ended early (" << status_name(r.status) << ": " << r.message << ") at x = " << c.x
      << " m, " << std::hypot(c.vx, c.vy) << " m/s";
  } else {
    o << "did not stop: still moving at t = " << world_.time() << " s (x = " << c.x << " m, " << std::hypot(c.vx, c.vy)
      << " m/s, spin " << c.omega << " rad/s); raise simulation.t_end";
  }
  o << "\n";
  if (s_.reference.stop_time)
    o << "  " << s_.reference.source << ": at rest at t = " << *s_.reference.stop_time << " s\n";
  if (log_->flat_time() && s_.ramp.present)
    o << "  reached the flat at t = " << *log_->flat_time() << " s (x = " << *coupling::flat_start_x(s_) << " m)\n";
  o.precision(precision);
}

void print_profile(std::ostream& o, const dem::Profile& p, double loop_seconds, std::int64_t steps, std::size_t n) {
  o << "profile (wall seconds, " << loop_seconds << " s in the loop):\n";
  const std::pair<const char*, double> rows[] = {
      {"integrate", p.integrate}, {"walls_move", p.walls_move}, {"neighbors", p.neighbors},
      {"pair_contacts", p.pair_contacts}, {"wall_contacts", p.wall_contacts}, {"ledger", p.ledger},
      {"output", p.output}, {"coupling", p.coupling}};
  for (const auto& [name, t] : rows)
    o << "  " << std::setw(18) << std::left << name << std::setw(10) << std::right << std::fixed << std::setprecision(3) << t
      << " s  " << std::setw(5) << std::setprecision(1) << (loop_seconds > 0 ? 100 * t / loop_seconds : 0) << " %\n";
  o << std::defaultfloat << "  neighbour rebuilds " << p.rebuilds << ", spatial sorts " << p.sorts << "; "
    << (loop_seconds > 0 ? static_cast<double>(steps) * static_cast<double>(n) / loop_seconds : 0) << " particle-steps/s\n";
}

}  // namespace drumroll
