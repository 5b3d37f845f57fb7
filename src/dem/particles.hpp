#pragma once
// Particle storage as structures of arrays. Hot state (read and written every step by the
// integrator and the contact loops) lives apart from cold properties (set at creation, read-only
// afterwards) and from the per-particle energy accumulators of the ledger.
#include <array>
#include <cstdint>
#include <vector>

#include "dem/math.hpp"
#include "dem/shape.hpp"

namespace drumroll::dem {

struct ParticleState {
  std::vector<Vec3> x;       // centre of mass, world frame [m]
  std::vector<Vec3> v;       // velocity [m/s]
  std::vector<Vec3> omega;   // angular velocity, world frame [rad/s]
  std::vector<Quat> q;       // orientation, body -> world
  std::vector<Vec3> f;       // total force of the current step [N]
  std::vector<Vec3> torque;  // total torque about the centre of mass, world frame [N m]
  // Velocities predicted at the end of the step, v(n+1/2) + dt/2 a(n), for the dashpots.
  std::vector<Vec3> v_end, omega_end;
};

struct ParticleProperties {
  std::vector<double> mass;          // [kg]
  std::vector<double> inv_mass;      // [1/kg]
  std::vector<Vec3> inertia;         // principal moments, body frame [kg m^2]
  std::vector<Vec3> inv_inertia;     // [1/(kg m^2)]
  std::vector<double> bound_radius;  // radius of the bounding sphere about the centre [m]
  std::vector<ShapeKind> shape;
  std::vector<Vec3> half_axes;       // (a, b, c) [m]; a = b = c = radius for a sphere
  std::vector<double> blockiness;    // super-quadric exponent n; 2 for a sphere
  std::vector<std::int64_t> id;      // creation index: output is written in this order
};

// Where a particle's energy went, accumulated per particle so the contact loops never race and
// the totals can be summed in a fixed order (thread-count independent).
enum Dissipation : int {
  kNormalDashpotPP = 0,      // normal dashpot, particle-particle
  kTangentialDashpotPP = 1,  // tangential dashpot, particle-particle
  kSlidingPP = 2,            // Coulomb sliding (and tangential springs released), particle-particle
  kNormalDashpotPW = 3,      // the same three for particle-wall contacts
  kTangentialDashpotPW = 4,
  kSlidingPW = 5,
  kDissipationChannels = 6
};

struct ParticleEnergy {
  std::array<std::vector<double>, kDissipationChannels> dissipated;  // cumulative [J]
  std::vector<double> wall_work;  // cumulative work done on the particle by moving walls [J]
};

struct SphereSpec {
  double radius = 0, density = 0;
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
  Quat orientation = Quat::Identity();
};

struct SuperquadricSpec {
  Vec3 half_axes = Vec3::Zero();
  double blockiness = 2, density = 0;
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
  Quat orientation = Quat::Identity();
};

class Particles {
 public:
  ParticleState state;
  ParticleProperties props;
  ParticleEnergy energy;

  std::size_t size() const { return state.x.size(); }
  bool empty() const { return state.x.empty(); }

  void add_sphere(const SphereSpec& s);
  void add_superquadric(const SuperquadricSpec& s);
  void reserve(std::size_t n);
  // Appends all grains of `other` (their ids continue this set's numbering; ledger zeroed).
  void append(const Particles& other);

  // Keeps the first n grains (n <= size()), dropping the rest from every per-particle array.
  void truncate(std::size_t n);

  // Reorders every per-particle array: new slot i takes old slot new_to_old[i].
  void permute(const std::vector<std::int32_t>& new_to_old);

  bool all_spheres() const;
  double max_bound_radius() const;
  double min_mass() const;

 private:
  void push_common(double mass, const Vec3& inertia, double bound_radius, ShapeKind shape,
                   const Vec3& half_axes, double blockiness, const Vec3& x, const Vec3& v,
                   const Vec3& omega, const Quat& q);
};

}  // namespace drumroll::dem
