#pragma once
// How far each grain can have moved since the neighbour list was built, measured not in the lab
// but against a rigid motion common to the whole fill. Two grains that turn and translate together
// keep their distance, so a pair known apart by some margin stays apart while its two grains'
// drifts since then add up to less: the pair loop skips such candidates without reading either
// grain (pair_contacts.cpp). In the paper scene the fill mostly rolls with its container, so the
// lab-frame motion (~1 m/s) would use up any margin within a few steps, while the motion against
// the fill's rotation is a small fraction of it.
//
// The drift bounds the motion of every point of the grain within its bounding sphere (radius r)
// against where the step's rigid map T (velocity V, angular velocity Omega about X) takes it:
// T moves both grains of a pair rigidly, so their distance after T is their distance before, and
// the real positions are within the two drifts of T's. Over a step of dt the centre moves by
// v dt against T's (V + (R - 1)(x - X)) with R the turn by Omega dt: at most |u| dt plus the
// turn's second-order term (|Omega| dt)^2 / 2 |x - X|, where u = v - V - Omega x (x - X) is taken
// at the position the step started from. The orientation turns against R by at most
// |omega - Omega| dt plus second-order terms of the finite rotations (below 2 (|omega|^2 +
// |Omega|^2) dt^2, as in separation_loss), times the lever arm r. Any common (V, Omega, X) gives a
// valid bound; the tightest is the fill's own motion, fitted to the previous step's velocities
// (momentum, and angular momentum about the centre of mass against the centres' inertia). A
// non-finite velocity makes the drift NaN, and a NaN drift never lets a pair be skipped.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "dem/math.hpp"

namespace drumroll::dem {

// x in single precision, rounded towards -infinity (a margin stored must not grow); NaN stays NaN.
inline float rounded_down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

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

  // Grain i (mass m, bounding radius r) moved over the step just drifted with velocity v and
  // angular velocity omega for dt, ending at x: its drift grows by its motion against the
  // step's rigid map (the last term covers the rounding of the position update, eps |x| in
  // each component), and its momenta at the step's start go into `moments` for the next step's
  // map. Grains may be added in parallel.
  void add_step(std::size_t i, double m, double r, const Vec3& x, const Vec3& v, const Vec3& omega, double dt,
                MassMoments* moments) {
    const Vec3 start = x - dt * v;
    if (counting_) {
      const double centre = (v - rigid_.at(start)).norm() * dt + turn2_half_ * (start - rigid_.centre).norm();
      const double spin = (omega - rigid_.omega).norm() * dt + 2 * (omega.squaredNorm() + omega2_) * dt * dt;
      drift_[i] += centre + r * spin + kRoundoff * x.cwiseAbs().maxCoeff();
    }
    if (moments) moments->add(m, start, v);
  }
  // After every grain's add_step: the next step's rigid map, fitted to this one's velocities
  // and carried over the step (its centre moves with the fill).
  void finish_step(const MassMoments* moments, double dt);

  // Upper bound on how far any point of grain i has moved against the fill's rigid motion
  // since the build.
  double drift(std::size_t i) const { return drift_[i]; }
  const std::vector<double>& drifts() const { return drift_; }
  const RigidVelocity& rigid() const { return rigid_; }
  bool counting() const { return counting_; }

  // Checkpoints: the state as saved (drift(), rigid(), counting()) and the step it was kept for.
  void restore(std::vector<double> drift, const RigidVelocity& rigid, bool counting, double dt);

 private:
  void set_rigid(const RigidVelocity& rigid, double dt);

  std::vector<double> drift_;
  RigidVelocity rigid_;
  double turn2_half_ = 0, omega2_ = 0;  // (|Omega| dt)^2 / 2 and |Omega|^2 of rigid_
  bool counting_ = false;
};

}  // namespace drumroll::dem
