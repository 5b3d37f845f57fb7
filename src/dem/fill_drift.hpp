#pragma once
// How far each grain can have moved since the neighbour list was built, measured not in the lab
// but against a rigid motion common to the whole fill. Two grains that turn and translate together
// keep their distance, so a pair whose bounding spheres were apart at the build by more than the
// sum of its two grains' drifts is still apart: the pair loop skips such candidates without
// reading either grain (pair_contacts.cpp). In the paper scene the fill mostly rolls with its
// container, so the lab-frame motion (~1 m/s) would void this within a few steps, while the
// motion against the fill's rotation is a small fraction of it.
//
// Each step grain i's drift grows by |u_i| dt, where u_i = v_i - V - Omega x (x_i - X) is its
// velocity against the rigid motion (V, Omega about X), taken at the position the step started
// from. Over the step's straight drift the separation d of two grains becomes
// d + (Omega x d) dt + (u_i - u_j) dt, and |d + (Omega x d) dt| >= |d| since the two terms are
// perpendicular: |d| shrinks by at most (|u_i| + |u_j|) dt. That holds for any common
// (V, Omega, X); the tightest is the fill's own motion, fitted to the previous step's velocities
// (momentum, and angular momentum about the centre of mass against the centres' inertia).
#include <cstddef>
#include <limits>
#include <vector>

#include "dem/math.hpp"

namespace drumroll::dem {

// A rigid velocity field: v(x) = velocity + omega x (x - centre).
struct RigidVelocity {
  Vec3 velocity = Vec3::Zero(), omega = Vec3::Zero(), centre = Vec3::Zero();
  Vec3 at(const Vec3& x) const { return velocity + omega.cross(x - centre); }
};

// Sums over point masses from which their best rigid velocity field is fitted.
struct MassMoments {
  double mass = 0;
  Vec3 mx = Vec3::Zero(), mv = Vec3::Zero(), mx_cross_v = Vec3::Zero();
  Mat3 mxx = Mat3::Zero();  // sum of m x x^T

  void add(double m, const Vec3& x, const Vec3& v) {
    mass += m;
    mx += m * x;
    mv += m * v;
    mx_cross_v += m * x.cross(v);
    mxx.noalias() += m * x * x.transpose();
  }
  MassMoments& operator+=(const MassMoments& o) {
    mass += o.mass, mx += o.mx, mv += o.mv, mx_cross_v += o.mx_cross_v, mxx += o.mxx;
    return *this;
  }
  // The rigid motion with the masses' momentum and angular momentum about their centre; no turn
  // if their inertia is singular (fewer than three grains off one line) or there is no mass.
  RigidVelocity rigid_fit() const;
};

class FillDrift {
 public:
  static constexpr double kRoundoff = 4 * std::numeric_limits<double>::epsilon();

  // The list was built at the current positions: every drift starts again from zero, and the
  // step whose motion came before the build is not counted.
  void restart(std::size_t grains);

  // Grain i moved over the step just drifted with velocity v for dt, ending at x: its drift
  // grows by its motion against the step's rigid field. Grains may be added in parallel.
  // Grain i (mass m) moved over the step just drifted with velocity v for dt, ending at x: its
  // drift grows by its motion against the step's rigid field (the last term covers the rounding
  // of the position update, eps |x| in each component), and its momenta at the step's start go
  // into `moments` for the next step's field. Grains may be added in parallel.
  void add_step(std::size_t i, double m, const Vec3& x, const Vec3& v, double dt, MassMoments& moments) {
    const Vec3 start = x - dt * v;
    if (counting_) drift_[i] += (v - rigid_.at(start)).norm() * dt + kRoundoff * x.cwiseAbs().maxCoeff();
    moments.add(m, start, v);
  }
  // After every grain's add_step: the next step's rigid field, fitted to this one's velocities
  // and carried over the step (its centre moves with the fill).
  void finish_step(const MassMoments& moments, double dt);

  // Upper bound on how far grain i has moved against the fill's rigid motion since the build.
  double drift(std::size_t i) const { return drift_[i]; }
  const std::vector<double>& drifts() const { return drift_; }
  const RigidVelocity& rigid() const { return rigid_; }

 private:
  std::vector<double> drift_;
  RigidVelocity rigid_;
  bool counting_ = false;
};

}  // namespace drumroll::dem
