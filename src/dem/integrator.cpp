#include "dem/integrator.hpp"

#include "dem/rotation_lanes.hpp"

#include <algorithm>
#include <cmath>

namespace drumroll::dem {

namespace {

inline bool isotropic(const ParticleProperties& pr, std::size_t i) {
  return pr.shape[i] == ShapeKind::Sphere;
}

// Bit k set: grain 4 block + k exists and has a full inertia tensor.
int anisotropic_members(const Particles& p, std::size_t block) {
  int members = 0;
  const std::size_t first = 4 * block, end = std::min(first + 4, p.size());
  for (std::size_t i = first; i < end; ++i)
    if (!isotropic(p.props, i)) members |= 1 << (i - first);
  return members;
}

// The grains of one block of four indices with a full inertia tensor, loaded into lanes (the
// others, and the indices past the end, get a harmless identity rotation) and stored back.
// Which path a block takes (and with which partner block, kick_drift) depends on the grains'
// order only, never on the thread count, so a grain's arithmetic is the same in every run.
struct AnisotropicBlock {
  std::size_t first = 0;
  int members = 0;
  QuatLanes q{lanes(1.0), {{Lanes{}, Lanes{}, Lanes{}}}};
  Vec3Lanes omega{{Lanes{}, Lanes{}, Lanes{}}}, torque = omega;
  Vec3Lanes inertia{{lanes(1.0), lanes(1.0), lanes(1.0)}}, inv_inertia = inertia;

  AnisotropicBlock() = default;
  AnisotropicBlock(const Particles& p, std::size_t block, int members_mask) : first(4 * block), members(members_mask) {
    if (members == 0xF) {
      // Four members (the rule where grains have full tensors): each lane vector formed in
      // registers. Written lane by lane into memory, every vector read that follows would wait
      // for its four stores to reach the cache (no store forwards to a wider load).
      const ParticleState& s = p.state;
      const ParticleProperties& pr = p.props;
      const std::size_t i = first;
      auto column = [i](const std::vector<Vec3>& a, int c) { return Lanes{a[i][c], a[i + 1][c], a[i + 2][c], a[i + 3][c]}; };
      auto vec3 = [&](const std::vector<Vec3>& a) { return Vec3Lanes{{column(a, 0), column(a, 1), column(a, 2)}}; };
      const Quat* qs = &s.q[i];
      q.w = Lanes{qs[0].w(), qs[1].w(), qs[2].w(), qs[3].w()};
      for (int c = 0; c < 3; ++c) q.v[c] = Lanes{qs[0].vec()[c], qs[1].vec()[c], qs[2].vec()[c], qs[3].vec()[c]};
      omega = vec3(s.omega), torque = vec3(s.torque), inertia = vec3(pr.inertia), inv_inertia = vec3(pr.inv_inertia);
      return;
    }
    for_each([&](std::size_t i, int k) {
      set_lane(q, k, p.state.q[i]);
      set_lane(omega, k, p.state.omega[i]);
      set_lane(torque, k, p.state.torque[i]);
      set_lane(inertia, k, p.props.inertia[i]);
      set_lane(inv_inertia, k, p.props.inv_inertia[i]);
    });
  }
  template <class F>
  void for_each(F&& f) const {
    for (int k = 0; k < 4; ++k)
      if (members & (1 << k)) f(first + k, k);
  }
  // Body-frame angular momentum after a half kick h.
  Vec3Lanes kicked_momentum(double h) const {
    return inertia * rotate_inverse(q, omega) + lanes(h) * rotate_inverse(q, torque);
  }
  Vec3Lanes angular_velocity(const Vec3Lanes& L) const { return rotate(q, L * inv_inertia); }
  Vec3Lanes angular_acceleration() const { return rotate(q, inv_inertia * rotate_inverse(q, torque)); }
};

std::size_t blocks_of_four(std::size_t n) { return (n + 3) / 4; }

// The opening kick's rotational part and the turn of N blocks of grains with full inertia
// tensors, their free rotations side by side (rotation_lanes.hpp): faster than one block at a
// time (bench/README.md), with results that differ from that form at round-off level.
template <int N>
void kick_and_turn(ParticleState& s, AnisotropicBlock* g, double h, double dt) {
  QuatLanes q[N];
  Vec3Lanes L[N], inv_inertia[N];
  for (int b = 0; b < N; ++b) q[b] = g[b].q, L[b] = g[b].kicked_momentum(h), inv_inertia[b] = g[b].inv_inertia;
  free_rotation<N>(q, L, inv_inertia, dt);
  for (int b = 0; b < N; ++b) {
    g[b].q = q[b];
    const Vec3Lanes omega = g[b].angular_velocity(L[b]);
    const Vec3Lanes omega_end = omega + lanes(h) * g[b].angular_acceleration();
    g[b].for_each([&](std::size_t i, int k) {
      s.q[i] = lane_of(g[b].q, k);
      s.omega[i] = lane_of(omega, k);
      s.omega_end[i] = lane_of(omega_end, k);
    });
  }
}

// Four grains' values spread over their 12 Vec3 elements, as three vectors of four:
// g0 g0 g0 g1 | g1 g1 g2 g2 | g2 g3 g3 g3. Formed in registers by shuffles, not written as 12
// scalars and read back as vectors: no store forwards to a wider load, so each such read would
// wait for its stores to reach the cache.
inline void spread_over_elements(const Lanes& four, Lanes (&out)[3]) {
  constexpr LaneBits k0{0, 0, 0, 1}, k1{1, 1, 2, 2}, k2{2, 3, 3, 3};
  out[0] = __builtin_shuffle(four, k0), out[1] = __builtin_shuffle(four, k1), out[2] = __builtin_shuffle(four, k2);
}

// Four spheres in a row. Their Vec3 entries are 12 consecutive doubles in each array, so the
// translational and angular kicks and the drift run as three vectors of four doubles each;
// grain by grain the same arithmetic costs ~140 scalar instructions. Every element gets exactly
// the grain-by-grain operations.
struct SphereBlock {
  Lanes hm[3], hi[3];  // h / m and h / I of each element's grain
  SphereBlock(const ParticleProperties& pr, std::size_t first, double h) {
    const double* m = &pr.inv_mass[first];
    spread_over_elements(h * Lanes{m[0], m[1], m[2], m[3]}, hm);
    spread_over_elements(h * Lanes{pr.inv_inertia[first].x(), pr.inv_inertia[first + 1].x(),
                                   pr.inv_inertia[first + 2].x(), pr.inv_inertia[first + 3].x()},
                         hi);
  }
};

// Lanes c (elements 4c..4c+3) of a block's 12 doubles.
inline Lanes load_lanes(const double* a, int c) {
  Lanes v;
  __builtin_memcpy(&v, a + 4 * c, sizeof v);
  return v;
}
inline void store_lanes(double* a, int c, const Lanes& v) { __builtin_memcpy(a + 4 * c, &v, sizeof v); }

// Half kick of four spheres: v and omega advance by h a.
void kick_spheres(ParticleState& st, const SphereBlock& b, std::size_t first) {
  double* __restrict v = st.v[first].data();
  double* __restrict w = st.omega[first].data();
  const double* __restrict f = st.f[first].data();
  const double* __restrict t = st.torque[first].data();
  for (int c = 0; c < 3; ++c) {
    store_lanes(v, c, load_lanes(v, c) + b.hm[c] * load_lanes(f, c));
    store_lanes(w, c, load_lanes(w, c) + b.hi[c] * load_lanes(t, c));
  }
}

// Opening kick and drift of four spheres, with the end-of-step velocity predictions; returns the
// largest squared speed after the kick.
double kick_drift_spheres(ParticleState& st, const SphereBlock& b, std::size_t first, double dt) {
  kick_spheres(st, b, first);
  double* __restrict x = st.x[first].data();
  double* __restrict v_end = st.v_end[first].data();
  double* __restrict w_end = st.omega_end[first].data();
  const double* __restrict v = st.v[first].data();
  const double* __restrict w = st.omega[first].data();
  const double* __restrict f = st.f[first].data();
  const double* __restrict t = st.torque[first].data();
  for (int c = 0; c < 3; ++c) {
    const Lanes vc = load_lanes(v, c);
    store_lanes(x, c, load_lanes(x, c) + dt * vc);
    store_lanes(v_end, c, vc + b.hm[c] * load_lanes(f, c));
    store_lanes(w_end, c, load_lanes(w, c) + b.hi[c] * load_lanes(t, c));
  }
  double vmax2 = 0;
  for (int k = 0; k < 4; ++k) vmax2 = std::max(vmax2, v[3 * k] * v[3 * k] + v[3 * k + 1] * v[3 * k + 1] + v[3 * k + 2] * v[3 * k + 2]);
  return vmax2;
}

// A sphere's orientation never feeds back into its dynamics; it is tracked for output only, so
// the cheaper first-order update q += h (0, omega) q, renormalised, is enough (omega: the
// angular velocity after the opening kick). q: the coefficients (x, y, z, w), omega: three.
// Writes the unnormalised q1 and returns |q1|^2 - 1, a tiny e ~ |h omega|^2.
inline double first_order_turn(const double* __restrict q, const double* __restrict omega, double h,
                               double* __restrict q1) {
  const double wx = h * omega[0], wy = h * omega[1], wz = h * omega[2];
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  q1[0] = x + (w * wx + wy * z - wz * y), q1[1] = y + (w * wy + wz * x - wx * z);
  q1[2] = z + (w * wz + wx * y - wy * x), q1[3] = w - (wx * x + wy * y + wz * z);
  return (q1[0] * q1[0] + q1[1] * q1[1] + q1[2] * q1[2] + q1[3] * q1[3]) - 1.0;
}
constexpr double kSeriesLimit = 1e-5;
// 1/sqrt(1 + e) by its series, exact to round-off for |e| below kSeriesLimit and far cheaper than
// a square root and a division.
inline double series_scale(double e) { return 1.0 - e * (0.5 - 0.375 * e); }

// 1/sqrt(1 + e): the series where it is exact, else the exact form.
inline double renormalisation(double e) { return std::abs(e) < kSeriesLimit ? series_scale(e) : 1.0 / std::sqrt(1.0 + e); }

inline void turn_sphere(double* __restrict q, const double* __restrict omega, double h) {
  double q1[4];
  const double scale = renormalisation(first_order_turn(q, omega, h, q1));
  for (int c = 0; c < 4; ++c) q[c] = scale * q1[c];
}

// turn_sphere for the block of four spheres from `first`. The series is the rule (|e| below 1e-5
// means |h omega| below 3e-3 rad): only a block with a larger e pays for square roots and
// divisions, which the SIMD form evaluated for every lane and which were then the hot spot of
// kick_drift. Test: test_sphere_turn.cpp.
void turn_spheres(ParticleState& st, std::size_t first, double h) {
  static_assert(sizeof(Quat) == 4 * sizeof(double) && sizeof(Vec3) == 3 * sizeof(double));
  double* __restrict q = st.q[first].coeffs().data();
  const double* __restrict omega = st.omega[first].data();
  double q1[16], e[4];
  bool series = true;
  for (int k = 0; k < 4; ++k) {
    e[k] = first_order_turn(q + 4 * k, omega + 3 * k, h, q1 + 4 * k);
    series = series && std::abs(e[k]) < kSeriesLimit;
  }
  auto store = [&](int k, double scale) {
    for (int c = 0; c < 4; ++c) q[4 * k + c] = scale * q1[4 * k + c];
  };
  if (series)
    for (int k = 0; k < 4; ++k) store(k, series_scale(e[k]));
  else
    for (int k = 0; k < 4; ++k) store(k, renormalisation(e[k]));
}

// Opening kick, drift and (if turn) turn of four whole spheres from `first`, after the step
// before's closing kick if closing_kick; returns the largest squared speed.
double kick_drift_sphere_block(ParticleState& s, const ParticleProperties& pr, std::size_t first, double h,
                               double dt, bool turn, bool closing_kick = false) {
  const SphereBlock b(pr, first, h);
  if (closing_kick) kick_spheres(s, b, first);
  const double vmax2 = kick_drift_spheres(s, b, first, dt);
  if (turn) turn_spheres(s, first, h);
  return vmax2;
}

// Force m gravity and torque zero for the four spheres from `first`, as three vectors of four
// doubles each: the same products as grain by grain.
void reset_sphere_block_forces(ParticleState& s, const ParticleProperties& pr, std::size_t first, const Vec3& g) {
  const double* m = &pr.mass[first];
  Lanes mass[3];
  spread_over_elements(Lanes{m[0], m[1], m[2], m[3]}, mass);
  const Lanes gravity[3] = {Lanes{g[0], g[1], g[2], g[0]}, Lanes{g[1], g[2], g[0], g[1]}, Lanes{g[2], g[0], g[1], g[2]}};
  double* __restrict f = s.f[first].data();
  double* __restrict t = s.torque[first].data();
  for (int c = 0; c < 3; ++c) store_lanes(f, c, mass[c] * gravity[c]), store_lanes(t, c, Lanes{});
}

// True when blocks [b0, b1) are four whole spheres each.
bool sphere_blocks(const Particles& p, std::size_t b0, std::size_t b1) {
  for (std::size_t block = b0; block < b1; ++block)
    if (anisotropic_members(p, block) != 0 || 4 * block + 4 > p.size()) return false;
  return true;
}

// kick_drift of blocks [b0, b1) holding a grain with a full inertia tensor or fewer than four
// grains: spheres one by one, the blocks with full tensors turned side by side. Kept out of line
// so that the sphere blocks' loop does not set up its two AnisotropicBlocks (1 kB of stores) at
// every pair. Returns the largest squared speed.
[[gnu::noinline]] double kick_drift_mixed(Particles& p, std::size_t b0, std::size_t b1, double h, double dt,
                                          bool turn) {
  ParticleState& s = p.state;
  const ParticleProperties& pr = p.props;
  AnisotropicBlock turning[2];
  int count = 0;
  double vmax2 = 0;
  for (std::size_t block = b0; block < b1; ++block) {
    const std::size_t first = 4 * block, end = std::min(first + 4, p.size());
    const int members = anisotropic_members(p, block);
    if (members == 0 && end == first + 4) {
      vmax2 = std::max(vmax2, kick_drift_sphere_block(s, pr, first, h, dt, turn));
      continue;
    }
    for (std::size_t i = first; i < end; ++i) {
      s.v[i] += h * pr.inv_mass[i] * s.f[i];
      s.x[i] += dt * s.v[i];
      s.v_end[i] = s.v[i] + h * pr.inv_mass[i] * s.f[i];
      vmax2 = std::max(vmax2, s.v[i].squaredNorm());
      if (!isotropic(pr, i)) continue;
      s.omega[i] += h * pr.inv_inertia[i].x() * s.torque[i];
      if (turn) turn_sphere(s.q[i].coeffs().data(), s.omega[i].data(), h);
      s.omega_end[i] = s.omega[i] + h * pr.inv_inertia[i].x() * s.torque[i];
    }
    if (members != 0) turning[count++] = AnisotropicBlock(p, block, members);
  }
  if (count == 2) kick_and_turn<2>(s, turning, h, dt);
  else if (count == 1) kick_and_turn<1>(s, turning, h, dt);
  return vmax2;
}

// The closing half kick of the four grains of `block` (fewer at the end): v and omega advance
// by h a.
void kick_block(Particles& p, std::size_t block, double h) {
  ParticleState& s = p.state;
  const ParticleProperties& pr = p.props;
  const std::size_t first = 4 * block, end = std::min(first + 4, p.size());
  const int members = anisotropic_members(p, block);
  if (members == 0 && end == first + 4) {
    kick_spheres(s, SphereBlock(pr, first, h), first);
    return;
  }
  for (std::size_t i = first; i < end; ++i) {
    s.v[i] += h * pr.inv_mass[i] * s.f[i];
    if (isotropic(pr, i)) s.omega[i] += h * pr.inv_inertia[i].x() * s.torque[i];
  }
  if (members == 0) return;
  const AnisotropicBlock g(p, block, members);
  const Vec3Lanes omega = g.angular_velocity(g.kicked_momentum(h));
  g.for_each([&](std::size_t i, int k) { s.omega[i] = lane_of(omega, k); });
}

// kick_drift, after the step before's closing kick if closing_kick: one pass over the grains
// for both (every grain gets the same operations as from kick, then kick_drift).
double kick_drift_pass(Particles& p, double dt, bool sphere_orientation, const Vec3& gravity, bool closing_kick) {
  ParticleState& s = p.state;
  const ParticleProperties& pr = p.props;
  const std::size_t n = p.size();
  const std::size_t blocks = blocks_of_four(n);
  const double h = 0.5 * dt;
  double vmax2 = 0;
  // Blocks go in pairs so that two blocks with full inertia tensors turn side by side.
  const std::size_t pairs = (blocks + 1) / 2;
#pragma omp parallel for schedule(static) reduction(max : vmax2)
  for (std::size_t pair = 0; pair < pairs; ++pair) {
    const std::size_t b0 = 2 * pair, b1 = std::min(blocks, b0 + 2);
    // After each block, its forces' last reader is done with them: their lines are still in cache.
    if (!sphere_blocks(p, b0, b1)) {
      if (closing_kick)
        for (std::size_t block = b0; block < b1; ++block) kick_block(p, block, h);
      vmax2 = std::max(vmax2, kick_drift_mixed(p, b0, b1, h, dt, sphere_orientation));
      for (std::size_t i = 4 * b0, end = std::min(4 * b1, n); i < end; ++i) {
        s.f[i] = pr.mass[i] * gravity;
        s.torque[i] = Vec3::Zero();
      }
    } else {
      for (std::size_t block = b0; block < b1; ++block) {
        vmax2 = std::max(vmax2, kick_drift_sphere_block(s, pr, 4 * block, h, dt, sphere_orientation, closing_kick));
        reset_sphere_block_forces(s, pr, 4 * block, gravity);
      }
    }
  }
  return std::sqrt(vmax2);
}

}  // namespace

void free_rotation(Quat& q, Vec3& L, const Vec3& inertia, double dt) {
  QuatLanes ql{lanes(1.0), {{Lanes{}, Lanes{}, Lanes{}}}};
  Vec3Lanes Ll{{Lanes{}, Lanes{}, Lanes{}}}, inv{{lanes(1.0), lanes(1.0), lanes(1.0)}};
  set_lane(ql, 0, q);
  set_lane(Ll, 0, L);
  set_lane(inv, 0, inertia.cwiseInverse());
  free_rotation(ql, Ll, inv, dt);
  q = lane_of(ql, 0);
  L = lane_of(Ll, 0);
}

double kick_drift(Particles& p, double dt, bool sphere_orientation, const Vec3& gravity) {
  return kick_drift_pass(p, dt, sphere_orientation, gravity, false);
}

double kick_then_kick_drift(Particles& p, double dt, bool sphere_orientation, const Vec3& gravity) {
  return kick_drift_pass(p, dt, sphere_orientation, gravity, true);
}

void kick(Particles& p, double dt) {
  const std::size_t blocks = blocks_of_four(p.size());
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t block = 0; block < blocks; ++block) kick_block(p, block, h);
}

}  // namespace drumroll::dem
