// The DEM world's part of a checkpoint: grains (every per-particle array, in the solver's
// current order), the per-contact history of both candidate lists, the walls' poses and loads,
// and the clock and ledger scalars.
#include <stdexcept>
#include <string>

#include "dem/world.hpp"
#include "restart/state_archive.hpp"

namespace drumroll::dem {

namespace {
const std::string kP = "world.particles.";
const std::string kC = "world.contacts.";

std::vector<double> history_values(const std::vector<ContactHistory>& h) {
  std::vector<double> v(5 * h.size());
  for (std::size_t k = 0; k < h.size(); ++k) {
    v[5 * k] = h[k].xi.x(), v[5 * k + 1] = h[k].xi.y(), v[5 * k + 2] = h[k].xi.z();
    v[5 * k + 3] = h[k].overlap, v[5 * k + 4] = h[k].damping;
  }
  return v;
}

std::vector<ContactHistory> history_from(const std::vector<double>& v, std::size_t n, const std::string& key) {
  if (v.size() != 5 * n) throw restart::CheckpointError("checkpoint entry '" + key + "' does not match its list");
  std::vector<ContactHistory> h(n);
  for (std::size_t k = 0; k < n; ++k) {
    h[k].xi = Vec3(v[5 * k], v[5 * k + 1], v[5 * k + 2]);
    h[k].overlap = v[5 * k + 3], h[k].damping = v[5 * k + 4];
  }
  return h;
}
}  // namespace

Particles restore_particles(const restart::StateArchive& a) {
  const std::size_t n = a.int_array(kP + "id").size();
  Particles p;
  p.state.x = a.vec3_array(kP + "x", n), p.state.v = a.vec3_array(kP + "v", n);
  p.state.omega = a.vec3_array(kP + "omega", n), p.state.q = a.quat_array(kP + "q", n);
  p.state.f = a.vec3_array(kP + "f", n), p.state.torque = a.vec3_array(kP + "torque", n);
  p.state.v_end = a.vec3_array(kP + "v_end", n), p.state.omega_end = a.vec3_array(kP + "omega_end", n);
  p.props.mass = a.real_array(kP + "mass"), p.props.inv_mass = a.real_array(kP + "inv_mass");
  p.props.inertia = a.vec3_array(kP + "inertia", n), p.props.inv_inertia = a.vec3_array(kP + "inv_inertia", n);
  p.props.bound_radius = a.real_array(kP + "bound_radius");
  p.props.half_axes = a.vec3_array(kP + "half_axes", n);
  p.props.blockiness = a.real_array(kP + "blockiness");
  for (std::int64_t k : a.int_array(kP + "shape")) p.props.shape.push_back(static_cast<ShapeKind>(k));
  p.props.id = a.int_array(kP + "id");
  for (int c = 0; c < kDissipationChannels; ++c)
    p.energy.dissipated[c] = a.real_array(kP + "dissipated." + std::to_string(c));
  p.energy.wall_work = a.real_array(kP + "wall_work");
  for (const auto* v : {&p.props.mass, &p.props.inv_mass, &p.props.bound_radius, &p.props.blockiness, &p.energy.wall_work})
    if (v->size() != n) throw restart::CheckpointError("checkpoint particle arrays differ in length");
  if (p.props.shape.size() != n || p.energy.dissipated[0].size() != n)
    throw restart::CheckpointError("checkpoint particle arrays differ in length");
  return p;
}

void World::save_state(restart::StateArchive& a) const {
  const ParticleState& s = particles_.state;
  const ParticleProperties& p = particles_.props;
  a.put(kP + "x", s.x), a.put(kP + "v", s.v), a.put(kP + "omega", s.omega), a.put(kP + "q", s.q);
  a.put(kP + "f", s.f), a.put(kP + "torque", s.torque);
  a.put(kP + "v_end", s.v_end), a.put(kP + "omega_end", s.omega_end);
  a.put(kP + "mass", p.mass), a.put(kP + "inv_mass", p.inv_mass);
  a.put(kP + "inertia", p.inertia), a.put(kP + "inv_inertia", p.inv_inertia);
  a.put(kP + "bound_radius", p.bound_radius), a.put(kP + "half_axes", p.half_axes);
  a.put(kP + "blockiness", p.blockiness);
  std::vector<std::int64_t> shape(p.shape.size());
  for (std::size_t i = 0; i < shape.size(); ++i) shape[i] = static_cast<std::int64_t>(p.shape[i]);
  a.put_ints(kP + "shape", shape);
  a.put_ints(kP + "id", p.id);
  for (int c = 0; c < kDissipationChannels; ++c)
    a.put(kP + "dissipated." + std::to_string(c), particles_.energy.dissipated[c]);
  a.put(kP + "wall_work", particles_.energy.wall_work);

  a.put_int_array(kC + "pair_start", nlist_.start);
  a.put_int_array(kC + "pair_partner", nlist_.partner);
  a.put_int_array(kC + "pair_slab_start", nlist_.slab_start);
  a.put(kC + "pair_x_at_build", nlist_.positions_at_build());
  a.put(kC + "pair_history", history_values(pair_history_));
  std::vector<double> warm(6 * pair_warm_.size());
  for (std::size_t k = 0; k < pair_warm_.size(); ++k) {
    const SuperquadricWarmStart& w = pair_warm_[k];
    const double v[6] = {w.midway_body.x(), w.midway_body.y(), w.midway_body.z(), w.lambda, w.slack, w.valid ? 1.0 : 0.0};
    std::copy(v, v + 6, warm.begin() + 6 * k);
  }
  // "pair_warm_distance": the slack is a distance [m] (minus the overlap while the pair touches;
  // older checkpoints held 0 there, and their touching pairs are solved again once); "pair_warm"
  // (older still) held it in gauge units.
  a.put(kC + "pair_warm_distance", warm);
  std::vector<double> plane(3 * pair_warm_.size());
  for (std::size_t k = 0; k < pair_warm_.size(); ++k)
    for (int c = 0; c < 3; ++c) plane[3 * k + c] = pair_warm_[k].plane_body[c];
  a.put(kC + "pair_warm_plane", plane);
  std::vector<double> carry(6 * pair_warm_.size());  // normal (3), point shift, motion, steps
  for (std::size_t k = 0; k < pair_warm_.size(); ++k) {
    const SuperquadricWarmStart& w = pair_warm_[k];
    const double v[6] = {w.normal_body.x(), w.normal_body.y(), w.normal_body.z(), w.point_shift, w.carried_motion,
                         static_cast<double>(w.carried_steps)};
    std::copy(v, v + 6, carry.begin() + 6 * k);
  }
  a.put(kC + "pair_warm_carry", carry);
  a.put_int_array(kC + "wall_start", wall_list_.start);
  std::vector<std::int64_t> cand(2 * wall_list_.candidate.size());
  for (std::size_t k = 0; k < wall_list_.candidate.size(); ++k)
    cand[2 * k] = wall_list_.candidate[k].wall, cand[2 * k + 1] = wall_list_.candidate[k].feature;
  a.put_ints(kC + "wall_candidate", cand);
  a.put(kC + "wall_history", history_values(wall_list_.history));
  std::vector<Vec3> support_warm(wall_list_.support_warm.size());  // three numbers each
  for (std::size_t k = 0; k < wall_list_.support_warm.size(); ++k) {
    const CylinderSideWarmStart& w = wall_list_.support_warm[k];
    support_warm[k] = Vec3(w.offset, w.drift, w.known ? 1.0 : 0.0);
  }
  a.put(kC + "wall_support_warm", support_warm);
  std::vector<double> clearance(8 * wall_list_.support_warm.size());  // farthest, centre, turn (w x y z)
  for (std::size_t k = 0; k < wall_list_.support_warm.size(); ++k) {
    const CylinderSideWarmStart& w = wall_list_.support_warm[k];
    const double v[8] = {w.farthest, w.centre_local.x(), w.centre_local.y(), w.centre_local.z(),
                         w.turn_local.w(), w.turn_local.x(), w.turn_local.y(), w.turn_local.z()};
    std::copy(v, v + 8, clearance.begin() + 8 * k);
  }
  a.put(kC + "wall_support_clearance", clearance);
  for (std::size_t w = 0; w < wall_list_.key_at_build.size(); ++w)
    a.put(kC + "wall_key_at_build." + std::to_string(w), wall_list_.key_at_build[w]);
  a.put(kC + "margins", std::vector<double>{pair_margin_, wall_margin_, pair_growth_, wall_growth_});

  a.put_int("world.walls", static_cast<std::int64_t>(walls_.size()));
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const std::string k = "world.wall." + std::to_string(w) + ".";
    const Wall& wall = walls_[w];
    a.put(k + "origin", wall.pose.origin), a.put(k + "orientation", wall.pose.orientation);
    a.put(k + "velocity", wall.twist.velocity), a.put(k + "angular_velocity", wall.twist.angular_velocity);
    a.put(k + "torque_reference", wall.torque_reference);
    a.put(k + "force", wall.force), a.put(k + "torque", wall.torque);
  }

  a.put("world.time", time_);
  a.put_int("world.steps", steps_);
  a.put("world.dt", settings_.dt);
  a.put("world.skin", settings_.skin);
  a.put("world.reference_height", reference_height_);
  a.put_int("world.reference_set", reference_set_ ? 1 : 0);
  a.put("world.initial_energy", initial_energy_);
  a.put_int("world.contact_failures", sq_failures_.load());
  a.put_int("world.rebuilds", profile_.rebuilds);
}

void World::restore_state(const restart::StateArchive& a) {
  if (a.real("world.dt") != settings_.dt || a.real("world.skin") != settings_.skin)
    throw restart::CheckpointError("the checkpoint was written with a different time step or neighbour skin");
  Particles p = restore_particles(a);
  if (p.all_spheres() == has_superquadrics_ && !p.empty())
    throw restart::CheckpointError("the checkpoint's grain shapes differ from the scenario's");
  const std::size_t n = p.size();
  particles_ = std::move(p);

  try {
    nlist_.restore(a.int_array_as<std::int32_t>(kC + "pair_start"), a.int_array_as<std::int32_t>(kC + "pair_partner"),
                   a.int_array_as<std::int32_t>(kC + "pair_slab_start"), a.vec3_array(kC + "pair_x_at_build", n));
  } catch (const std::invalid_argument&) {
    throw restart::CheckpointError("checkpoint pair list does not match the grains");
  }
  pair_history_ = history_from(a.real_array(kC + "pair_history"), nlist_.partner.size(), kC + "pair_history");
  mark_active_pairs();
  // An older checkpoint's slack is in other units: it is dropped (each pair is solved again once).
  const bool slack_is_distance = a.reals.count(kC + "pair_warm_distance") > 0;
  const auto& warm = a.real_array(kC + (slack_is_distance ? "pair_warm_distance" : "pair_warm"));
  pair_warm_.assign(warm.size() / 6, SuperquadricWarmStart{});
  for (std::size_t k = 0; k < pair_warm_.size(); ++k) {
    const double* v = warm.data() + 6 * k;
    pair_warm_[k].midway_body = Vec3(v[0], v[1], v[2]);
    pair_warm_[k].lambda = v[3];
    pair_warm_[k].slack = slack_is_distance ? v[4] : 0.0;
    pair_warm_[k].valid = v[5] != 0.0;
  }
  // Checkpoints from before the kept separating planes have none: each pair finds its own again.
  if (a.reals.count(kC + "pair_warm_plane")) {
    const auto& plane = a.real_array(kC + "pair_warm_plane");
    if (plane.size() != 3 * pair_warm_.size()) throw restart::CheckpointError("checkpoint pair planes do not match the pairs");
    for (std::size_t k = 0; k < pair_warm_.size(); ++k)
      pair_warm_[k].plane_body = Vec3(plane[3 * k], plane[3 * k + 1], plane[3 * k + 2]).cast<float>();
  }
  // Checkpoints from before the carried geometry have none: each touching pair is solved once.
  if (a.reals.count(kC + "pair_warm_carry")) {
    const auto& carry = a.real_array(kC + "pair_warm_carry");
    if (carry.size() != 6 * pair_warm_.size()) throw restart::CheckpointError("checkpoint pair carries do not match the pairs");
    for (std::size_t k = 0; k < pair_warm_.size(); ++k) {
      const double* v = carry.data() + 6 * k;
      SuperquadricWarmStart& w = pair_warm_[k];
      w.normal_body = Vec3(v[0], v[1], v[2]).cast<float>();
      w.point_shift = static_cast<float>(v[3]);
      w.carried_motion = static_cast<float>(v[4]);
      w.carried_steps = static_cast<std::uint8_t>(v[5]);
    }
  }
  wall_list_ = WallContactList{};
  wall_list_.start = a.int_array_as<std::int32_t>(kC + "wall_start");
  if (wall_list_.start.size() != n + 1) throw restart::CheckpointError("checkpoint wall list does not match the grains");
  const auto& cand = a.int_array(kC + "wall_candidate");
  wall_list_.candidate.resize(cand.size() / 2);
  for (std::size_t k = 0; k < wall_list_.candidate.size(); ++k)
    wall_list_.candidate[k] = {static_cast<std::int32_t>(cand[2 * k]), static_cast<std::int32_t>(cand[2 * k + 1])};
  wall_list_.history = history_from(a.real_array(kC + "wall_history"), wall_list_.candidate.size(), kC + "wall_history");
  // Older checkpoints kept other warm starts (a direction) or none: each such contact's search
  // starts cold once.
  const std::size_t candidates = wall_list_.candidate.size();
  wall_list_.support_warm.assign(candidates, CylinderSideWarmStart{});
  if (a.reals.count(kC + "wall_support_warm") > 0) {
    const std::vector<Vec3> kept = a.vec3_array(kC + "wall_support_warm", candidates);
    for (std::size_t k = 0; k < candidates; ++k) {
      CylinderSideWarmStart& w = wall_list_.support_warm[k];
      w.offset = kept[k][0], w.drift = kept[k][1], w.known = kept[k][2] != 0.0;
    }
  }
  // Older checkpoints have no clearance references: each grain near a side is searched once.
  if (a.reals.count(kC + "wall_support_clearance") > 0) {
    const std::vector<double>& c = a.real_array(kC + "wall_support_clearance");
    if (c.size() != 8 * candidates)
      throw restart::CheckpointError("checkpoint entry '" + kC + "wall_support_clearance' is not 8 values per wall candidate");
    for (std::size_t k = 0; k < candidates; ++k) {
      CylinderSideWarmStart& w = wall_list_.support_warm[k];
      const double* v = &c[8 * k];
      w.farthest = v[0];
      w.centre_local = Vec3(v[1], v[2], v[3]);
      w.turn_local = Quat(v[4], v[5], v[6], v[7]);
    }
  }
  wall_list_.key_at_build.assign(walls_.size(), {});
  for (std::size_t w = 0; w < walls_.size(); ++w)
    wall_list_.key_at_build[w] = a.vec3_array(kC + "wall_key_at_build." + std::to_string(w), n);
  const auto& m = a.real_array(kC + "margins");
  if (m.size() != 4) throw restart::CheckpointError("checkpoint entry '" + kC + "margins' is not 4 values");
  pair_margin_ = m[0], wall_margin_ = m[1], pair_growth_ = m[2], wall_growth_ = m[3];

  if (a.integer("world.walls") != static_cast<std::int64_t>(walls_.size()))
    throw restart::CheckpointError("the checkpoint has " + std::to_string(a.integer("world.walls")) +
                                   " walls, the scenario " + std::to_string(walls_.size()));
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const std::string k = "world.wall." + std::to_string(w) + ".";
    Wall& wall = walls_[w];
    wall.pose.origin = a.vec3(k + "origin"), wall.pose.orientation = a.quat(k + "orientation");
    wall.twist.velocity = a.vec3(k + "velocity"), wall.twist.angular_velocity = a.vec3(k + "angular_velocity");
    wall.torque_reference = a.vec3(k + "torque_reference");
    wall.force = a.vec3(k + "force"), wall.torque = a.vec3(k + "torque");
  }

  time_ = a.real("world.time");
  steps_ = a.integer("world.steps");
  reference_height_ = a.real("world.reference_height");
  reference_set_ = a.integer("world.reference_set") != 0;
  initial_energy_ = a.real("world.initial_energy");
  sq_failures_.store(a.integer("world.contact_failures"));
  profile_.rebuilds = a.integer("world.rebuilds");
  initialized_ = true;
}

}  // namespace drumroll::dem
