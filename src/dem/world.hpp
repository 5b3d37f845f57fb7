#pragma once
// The DEM world: grains, walls, contact laws and the per-contact state, advanced by a
// velocity-Verlet step (step() below lists the phases in order).
#include <atomic>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

#include "dem/contact_lists.hpp"
#include "dem/contact_law.hpp"
#include "dem/contact_params.hpp"
#include "dem/energy_ledger.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/pair_lanes.hpp"
#include "dem/particles.hpp"
#include "dem/profile.hpp"
#include "dem/slab_schedule.hpp"
#include "dem/superquadric_contact.hpp"
#include "dem/wall.hpp"

// Checkpoints (src/restart) are a layer above the DEM core: the world only saves into and
// restores from their archive.
namespace drumroll::restart {
class StateArchive;
}

namespace drumroll::dem {

// Thrown when the state stops being finite; the run driver reports it and stops cleanly.
class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WorldSettings {
  double dt = 1e-6;                   // time step [s]
  Vec3 gravity = Vec3(0, -9.81, 0);   // [m/s^2]
  double skin = 0.0;                  // neighbour-list skin [m]
  CarryLimits carry;                  // touching super-quadric pairs between exact solves
  // A sphere's orientation never feeds back into its dynamics: false leaves it as it starts and
  // spares the integrator a pass over the orientations (bench/README.md).
  bool sphere_orientation = true;
};

class World;
// The grains of a checkpoint (World::save_state), in the order they were saved.
Particles restore_particles(const restart::StateArchive& a);

class World {
 public:
  World(Particles particles, std::vector<Wall> walls, const ContactLaw& particle_law,
        const ContactLaw& wall_law, const WorldSettings& settings);

  // Computes the forces of the initial state and records E_0. Call once before step().
  void initialize();
  void step();
  // n steps, with nothing looking at the grains in between: the state after them is the same to
  // the bit as after n step() calls, and each step's closing half kick shares one pass over the
  // grains with the next step's opening kick and drift (kick_then_kick_drift).
  void steps(std::int64_t n);

  // Removes every grain (the frozen-fill check hands them to the rigid body).
  Particles take_particles();

  // Starts the clock and the ledger again from the current state (after settling); the potential
  // reference is chosen again unless it was set explicitly.
  void restart_clock_and_ledger();

  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  double dt() const { return settings_.dt; }
  const WorldSettings& settings() const { return settings_; }
  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  std::vector<Wall>& walls() { return walls_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const ContactLaw& particle_law() const { return pp_law_; }
  const ContactLaw& wall_law() const { return pw_law_; }

  // Potential energy is m g (h - h_ref), h the height against gravity. Defaults to the lowest
  // grain bottom at initialize(); set it before initialize() to share a reference (the floor).
  void set_reference_height(double h) { reference_height_ = h, reference_set_ = true; }
  double reference_height() const { return reference_height_; }
  double height_of(const Vec3& x) const;

  EnergyTotals energy() const;
  double initial_energy() const { return initial_energy_; }
  // Energy balance residual relative to max(E_0, dissipated, |W|): the closure measure.
  double balance_error() const;

  std::size_t pair_contacts() const;
  std::size_t wall_contacts() const;
  // Largest overlap over all contacts divided by the smaller grain's bounding radius.
  double max_overlap_ratio() const;
  // Super-quadric contact solves that failed (reported, never returned as NaN).
  std::int64_t contact_failures() const { return sq_failures_.load(); }

  // Checkpoints (world_state.cpp): everything step() depends on, down to the neighbour lists and
  // the staleness bookkeeping, so a restored world continues bit for bit as the saved one would.
  void save_state(restart::StateArchive& a) const;
  void restore_state(const restart::StateArchive& a);

  const Profile& profile() const { return profile_; }
  Profile& profile() { return profile_; }  // drivers time their own phases into it
  const NeighborList& neighbors() const { return nlist_; }
  const std::vector<ContactHistory>& pair_history() const { return pair_history_; }
  const WallContactList& wall_list() const { return wall_list_; }

 private:
  void choose_reference_height();
  void advance_walls();
  bool contacts_stale(double max_speed);
  bool contacts_stale_exact(double& pair_metric, double& wall_metric) const;
  void rebuild_contacts();
  void sort_particles_spatially(std::vector<std::int32_t>& old_of_new);
  void build_wall_candidates(const std::vector<std::int32_t>& old_of_new);
  // The contact pass's stages (contact_pass.cpp), in order: forces reset to gravity (unless
  // kick_drift has done so: not reset_forces) and the super-quadrics' bodies and motion records
  // prepared; every range of grains' pairs, then its
  // wall contacts, on the slab schedule (returns the wall contacts' share of the time, their
  // thread time over the threads, for the profile); the walls' loads summed.
  void prepare_contact_pass(bool reset_forces);
  double contact_pass(double dt_history);
  void sum_wall_loads();
  friend class ContactPass;
  // Grain i's wall contacts, added to its f and torque and, per wall, to the loads at
  // wall_force and wall_torque (one entry per wall).
  void wall_contacts_of(std::size_t i, double dt_history, Vec3& f, Vec3& torque, Vec3* wall_force,
                        Vec3* wall_torque);
  void compute_forces(double dt_history, bool reset_forces);  // the three stages above, timed into the profile
  void mark_active_pairs();  // pair_active_ from pair_history_, after a restore (a rebuild sets it as it carries histories over)

  Particles particles_;
  std::vector<Wall> walls_;
  ContactLaw pp_law_, pw_law_;      // as given
  LawTerms pp_terms_, pw_terms_;    // what the contact loops read, derived from them once
  WorldSettings settings_;

  NeighborList nlist_;
  // The grid of the last spatial sort, which the pair list is then built on; kept, so that a
  // rebuild allocates only when it grows.
  CellGrid sort_grid_;
  std::vector<ContactHistory> pair_history_;
  // Aligned with pair_history_: which entries hold a live contact. The spheres' pair loop reads
  // these bytes in its first pass instead of every candidate's 40-byte history (most never
  // touch), and keeps them; a world with super-quadrics (one pass) does not use them.
  std::vector<PairActivity> pair_active_;
  WallContactList wall_list_;
  std::vector<SuperquadricWarmStart> pair_warm_;  // aligned with the list; empty without SQs
  // The list and its per-entry arrays before the last rebuild: a rebuild reads the previous
  // ones from here and refills the current ones in place. Kept, not freed, so that a rebuild
  // allocates (and the kernel zero-fills fresh pages) only when the lists grow.
  NeighborList previous_nlist_;
  std::vector<ContactHistory> previous_history_;
  std::vector<SuperquadricWarmStart> previous_warm_;
  WallContactList previous_wall_list_;
  std::vector<std::vector<WallCandidate>> wall_finds_;  // each thread's wall candidates at a rebuild
  // Per grain when there are super-quadrics, refreshed at the start of each contact pass (the
  // wall contacts use them too): the grain prepared for contact tests (rotation matrix,
  // reciprocals; each grain is in about a dozen pairs).
  std::vector<SqBody> sq_bodies_;
  // Per grain, refreshed with sq_bodies_: its motion in two cache lines (pair_lanes.hpp), read
  // by the pair and wall contacts.
  std::vector<GrainMotion> motion_;
  GrainMotion motion_from_arrays(std::size_t i) const {
    const ParticleState& s = particles_.state;
    return {s.v[i], s.omega[i], s.x[i], s.v_end[i], s.omega_end[i], particles_.props.inv_mass[i]};
  }
  SlabSchedule schedule_;  // the contact pass's runs of slabs and the threads' shares of them
  // Per wall, refreshed at the start of each contact pass: a plane's normal, a cylinder's axis,
  // in the world frame (each grain near the wall would otherwise turn it again).
  std::vector<Vec3> wall_direction_;
  // Per run and phase, then per wall: the loads its grains put on the walls (scratch).
  std::vector<Vec3> wall_slot_force_, wall_slot_torque_;
  bool has_superquadrics_ = false;
  std::atomic<std::int64_t> sq_failures_{0};

  // Staleness bookkeeping: exact checks are made only when the accumulated bound on how far
  // grains (and walls) can have moved since the last exact check reaches the margin it left.
  double pair_margin_ = 0.0, wall_margin_ = 0.0;
  double pair_growth_ = 0.0, wall_growth_ = 0.0;

  double time_ = 0.0;
  std::int64_t steps_ = 0;
  double reference_height_ = 0.0;
  bool reference_set_ = false;
  double initial_energy_ = 0.0;
  bool initialized_ = false;
  Profile profile_;
};

}  // namespace drumroll::dem
