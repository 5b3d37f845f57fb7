#include "dem/integrator.hpp"

#include <algorithm>
#include <cmath>

namespace drumroll::dem {

namespace {

// sin and cos of x; a Taylor polynomial (exact to round-off for |x| < 0.1, the angles one step
// sweeps) instead of the library call that dominated the rotation's cost.
inline void sin_cos(double x, double& s, double& c) {
  if (std::abs(x) > 0.1) {
    s = std::sin(x), c = std::cos(x);
    return;
  }
  // Horner form with constant reciprocals (a division by a constant is not folded into a
  // multiplication without -ffast-math).
  constexpr double k6 = 1.0 / 6, k20 = 1.0 / 20, k42 = 1.0 / 42, k72 = 1.0 / 72;
  constexpr double k2 = 0.5, k12 = 1.0 / 12, k30 = 1.0 / 30, k56 = 1.0 / 56, k90 = 1.0 / 90;
  const double x2 = x * x;
  s = x * (1 - x2 * k6 * (1 - x2 * k20 * (1 - x2 * k42 * (1 - x2 * k72))));
  c = 1 - x2 * k2 * (1 - x2 * k12 * (1 - x2 * k30 * (1 - x2 * k56 * (1 - x2 * k90))));
}

// Rotation about body axis K by the angle that axis's angular velocity sweeps in h: the
// orientation turns by +phi, the body-frame angular momentum by -phi (dL/dt = L x omega).
// K is a template argument so the quaternion product below touches only the components it
// changes (with a run-time axis the compiler built e_K on the stack and read it back as a
// vector: perf put a quarter of this function's samples on that reload; over 800 steps of the
// paper scene the integrate phase took 3.41 s against 3.47 s from t = 0.12 s and 3.64 s against
// 3.98 s from t = 0.18 s without it).
template <int K>
void rotate_about_body_axis(Quat& q, Vec3& L, const Vec3& inertia, double h) {
  constexpr int a = (K + 1) % 3, b = (K + 2) % 3;
  const double phi = h * L[K] / inertia[K];
  double sh, ch;  // of phi / 2
  sin_cos(0.5 * phi, sh, ch);
  const double s = 2 * sh * ch, c = 1 - 2 * sh * sh;
  const double la = L[a], lb = L[b];
  L[a] = c * la + s * lb;
  L[b] = -s * la + c * lb;
  // q * (ch, sh e_K), written out: w' = w ch - v_K sh, v' = w sh e_K + ch v + sh (v x e_K), and
  // v x e_K has v_b in component a and -v_a in component b.
  const double w = q.w();
  const Vec3 v = q.vec();
  Vec3 nv;
  nv[K] = w * sh + ch * v[K];
  nv[a] = ch * v[a] + sh * v[b];
  nv[b] = ch * v[b] - sh * v[a];
  q = Quat(w * ch - v[K] * sh, nv.x(), nv.y(), nv.z());
}

inline bool isotropic(const ParticleProperties& pr, std::size_t i) {
  return pr.shape[i] == ShapeKind::Sphere;
}

// Half kick of the angular state: omega (world) via the body-frame angular momentum.
inline void angular_half_kick(const Quat& q, const Vec3& inertia, const Vec3& torque,
                              double half_dt, Vec3& omega) {
  const Vec3 L = inertia.cwiseProduct(q.conjugate() * omega) + half_dt * (q.conjugate() * torque);
  omega = q * L.cwiseQuotient(inertia);
}

}  // namespace

void free_rotation(Quat& q, Vec3& L, const Vec3& inertia, double dt) {
  rotate_about_body_axis<0>(q, L, inertia, 0.5 * dt);
  rotate_about_body_axis<1>(q, L, inertia, 0.5 * dt);
  rotate_about_body_axis<2>(q, L, inertia, dt);
  rotate_about_body_axis<1>(q, L, inertia, 0.5 * dt);
  rotate_about_body_axis<0>(q, L, inertia, 0.5 * dt);
  q.normalize();
}

double kick_drift(Particles& p, double dt) {
  ParticleState& s = p.state;
  const ParticleProperties& pr = p.props;
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
  double vmax2 = 0;
#pragma omp parallel for schedule(static) reduction(max : vmax2)
  for (std::size_t i = 0; i < n; ++i) {
    s.v[i] += h * pr.inv_mass[i] * s.f[i];
    s.x[i] += dt * s.v[i];
    s.v_end[i] = s.v[i] + h * pr.inv_mass[i] * s.f[i];
    vmax2 = std::max(vmax2, s.v[i].squaredNorm());
    if (isotropic(pr, i)) {
      s.omega[i] += h * pr.inv_inertia[i].x() * s.torque[i];
      // A sphere's orientation never feeds back into its dynamics; it is tracked for output
      // only, so the cheaper first-order update q += dt/2 (0, omega) q, renormalised, is enough.
      const Vec3 w = h * s.omega[i];
      const Quat& q0 = s.q[i];
      Quat dq;
      dq.w() = -w.dot(q0.vec());
      dq.vec() = q0.w() * w + w.cross(q0.vec());
      s.q[i] = Quat(q0.w() + dq.w(), q0.x() + dq.x(), q0.y() + dq.y(), q0.z() + dq.z()).normalized();
      s.omega_end[i] = s.omega[i] + h * pr.inv_inertia[i].x() * s.torque[i];
    } else {
      Vec3 L = pr.inertia[i].cwiseProduct(s.q[i].conjugate() * s.omega[i]) +
               h * (s.q[i].conjugate() * s.torque[i]);
      free_rotation(s.q[i], L, pr.inertia[i], dt);
      s.omega[i] = s.q[i] * L.cwiseQuotient(pr.inertia[i]);
      s.omega_end[i] = s.omega[i] + h * angular_acceleration(pr, s, i);
    }
  }
  return std::sqrt(vmax2);
}

void kick(Particles& p, double dt) {
  ParticleState& s = p.state;
  const ParticleProperties& pr = p.props;
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    s.v[i] += h * pr.inv_mass[i] * s.f[i];
    if (isotropic(pr, i)) s.omega[i] += h * pr.inv_inertia[i].x() * s.torque[i];
    else angular_half_kick(s.q[i], pr.inertia[i], s.torque[i], h, s.omega[i]);
  }
}

}  // namespace drumroll::dem
