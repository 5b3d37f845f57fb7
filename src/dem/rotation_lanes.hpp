#pragma once
// The rotational update of four grains at once. One grain's DLM free rotation is a chain of five
// dependent axis rotations (each a multiply, a sine/cosine polynomial and a 2x2 turn), in a loop
// body too long for the CPU to overlap two grains: it is bound by latency, not arithmetic. On four
// lanes the chain is walked once for four grains (the paper scene's integration phase: 3.7 -> 1.8 s
// over 800 steps).
#include "dem/lanes.hpp"
#include "dem/math.hpp"

#include <cmath>

namespace drumroll::dem {

struct Vec3Lanes {
  Lanes c[3];
  Lanes& operator[](int k) { return c[k]; }
  const Lanes& operator[](int k) const { return c[k]; }
};

struct QuatLanes {
  Lanes w;
  Vec3Lanes v;
};

inline Vec3Lanes operator*(const Vec3Lanes& a, const Vec3Lanes& b) {  // component-wise
  return {{a[0] * b[0], a[1] * b[1], a[2] * b[2]}};
}
inline Vec3Lanes operator+(const Vec3Lanes& a, const Vec3Lanes& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
inline Vec3Lanes operator*(Lanes s, const Vec3Lanes& a) { return {{s * a[0], s * a[1], s * a[2]}}; }
inline Vec3Lanes cross(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

// q v q^-1 (body -> world) for unit q: v + w t + u x t with t = 2 u x v.
inline Vec3Lanes rotate(const QuatLanes& q, const Vec3Lanes& v) {
  const Vec3Lanes t = lanes(2.0) * cross(q.v, v);
  return v + q.w * t + cross(q.v, t);
}
// q^-1 v q (world -> body).
inline Vec3Lanes rotate_inverse(const QuatLanes& q, const Vec3Lanes& v) {
  const Vec3Lanes u{{-q.v[0], -q.v[1], -q.v[2]}};
  const Vec3Lanes t = lanes(2.0) * cross(u, v);
  return v + q.w * t + cross(u, t);
}

// sin and cos per lane: a Taylor polynomial, exact to round-off for |x| < 0.1 (a stable DEM step
// turns a grain by far less); lanes outside that take the library functions.
[[gnu::always_inline]] inline void sin_cos(Lanes x, Lanes& s, Lanes& c) {
  // Horner form with constant reciprocals (a division by a constant is not folded into a
  // multiplication without -ffast-math).
  constexpr double k6 = 1.0 / 6, k20 = 1.0 / 20, k42 = 1.0 / 42, k72 = 1.0 / 72;
  constexpr double k2 = 0.5, k12 = 1.0 / 12, k30 = 1.0 / 30, k56 = 1.0 / 56, k90 = 1.0 / 90;
  const Lanes x2 = x * x;
  // Below 1e-3 (a grain turning under 900 rad/s at the paper scene's step) the terms past x^5
  // and x^4 are under 1e-21: the short forms are as exact and shorten the chain of five turns
  // (paper scene, integration phase 0.50-0.51 s against 0.53-0.56 s, 200 steps, 1 thread).
  const LaneBits small = x2 < 1e-6;
  if (small[0] & small[1] & small[2] & small[3]) {
    s = x * (1 - x2 * k6 * (1 - x2 * k20));
    c = 1 - x2 * k2 * (1 - x2 * k12);
    return;
  }
  s = x * (1 - x2 * k6 * (1 - x2 * k20 * (1 - x2 * k42 * (1 - x2 * k72))));
  c = 1 - x2 * k2 * (1 - x2 * k12 * (1 - x2 * k30 * (1 - x2 * k56 * (1 - x2 * k90))));
  const LaneBits large = x2 > 0.01;
  if (large[0] | large[1] | large[2] | large[3]) {
    for (int k = 0; k < 4; ++k)
      if (large[k]) s[k] = std::sin(x[k]), c[k] = std::cos(x[k]);
  }
}

// Rotation about body axis K by the angle that axis's angular velocity sweeps in h: the
// orientation turns by +phi, the body-frame angular momentum L by -phi (dL/dt = L x omega).
// K is a template argument so the quaternion product touches only the components it changes.
template <int K>
[[gnu::always_inline]] inline void rotate_about_body_axis(QuatLanes& q, Vec3Lanes& L, const Vec3Lanes& inv_inertia,
                                                          double h) {
  constexpr int a = (K + 1) % 3, b = (K + 2) % 3;
  const Lanes half_phi = (0.5 * h) * L[K] * inv_inertia[K];
  Lanes sh, ch;
  sin_cos(half_phi, sh, ch);
  const Lanes s = 2 * sh * ch, c = 1 - 2 * sh * sh;  // of phi
  const Lanes la = L[a], lb = L[b];
  L[a] = c * la + s * lb;
  L[b] = -s * la + c * lb;
  // q * (ch, sh e_K): w' = w ch - v_K sh, v' = w sh e_K + ch v + sh (v x e_K), and v x e_K has
  // v_b in component a and -v_a in component b.
  const Lanes w = q.w, vk = q.v[K], va = q.v[a], vb = q.v[b];
  q.w = w * ch - vk * sh;
  q.v[K] = w * sh + ch * vk;
  q.v[a] = ch * va + sh * vb;
  q.v[b] = ch * vb - sh * va;
}

// Torque-free rotation over dt by the splitting x(dt/2) y(dt/2) z(dt) y(dt/2) x(dt/2)
// (integrator.hpp), renormalised, of N groups of four side by side: one group's chain of five
// dependent turns is too long for the CPU to overlap it with the next group's, so the groups
// take each turn together.
template <int N>
[[gnu::always_inline]] inline void free_rotation(QuatLanes* q, Vec3Lanes* L, const Vec3Lanes* inv_inertia, double dt) {
  for (int g = 0; g < N; ++g) rotate_about_body_axis<0>(q[g], L[g], inv_inertia[g], 0.5 * dt);
  for (int g = 0; g < N; ++g) rotate_about_body_axis<1>(q[g], L[g], inv_inertia[g], 0.5 * dt);
  for (int g = 0; g < N; ++g) rotate_about_body_axis<2>(q[g], L[g], inv_inertia[g], dt);
  for (int g = 0; g < N; ++g) rotate_about_body_axis<1>(q[g], L[g], inv_inertia[g], 0.5 * dt);
  for (int g = 0; g < N; ++g) rotate_about_body_axis<0>(q[g], L[g], inv_inertia[g], 0.5 * dt);
  for (int g = 0; g < N; ++g) {
    Lanes norm = q[g].w * q[g].w + q[g].v[0] * q[g].v[0] + q[g].v[1] * q[g].v[1] + q[g].v[2] * q[g].v[2];
    for (int k = 0; k < 4; ++k) norm[k] = std::sqrt(norm[k]);
    const Lanes inv_norm = 1.0 / norm;
    q[g].w *= inv_norm;
    for (int k = 0; k < 3; ++k) q[g].v[k] *= inv_norm;
  }
}
inline void free_rotation(QuatLanes& q, Vec3Lanes& L, const Vec3Lanes& inv_inertia, double dt) {
  free_rotation<1>(&q, &L, &inv_inertia, dt);
}

// Lane k of each quantity from one grain's Eigen values, and back.
inline void set_lane(Vec3Lanes& l, int k, const Vec3& v) {
  for (int c = 0; c < 3; ++c) l[c][k] = v[c];
}
inline Vec3 lane_of(const Vec3Lanes& l, int k) { return Vec3(l[0][k], l[1][k], l[2][k]); }
inline void set_lane(QuatLanes& l, int k, const Quat& q) {
  l.w[k] = q.w();
  set_lane(l.v, k, q.vec());
}
inline Quat lane_of(const QuatLanes& l, int k) { return Quat(l.w[k], l.v[0][k], l.v[1][k], l.v[2][k]); }

}  // namespace drumroll::dem
