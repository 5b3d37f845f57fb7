#include "dem/superquadric_pair_lanes.hpp"

#include <algorithm>

#include "dem/fast_pow.hpp"

namespace drumroll::dem {

namespace {

using V = Lanes8;
using Mask = decltype(V{} < V{});
constexpr int W = kSqPairLanes;

V load(const double (&a)[W]) {
  V v;
  __builtin_memcpy(&v, a, sizeof v);
  return v;
}
void store(double (&a)[W], const V& v) { __builtin_memcpy(a, &v, sizeof v); }

// Symmetric 3x3 as xx, yy, zz, xy, xz, yz.
struct Sym {
  V xx, yy, zz, xy, xz, yz;
};
V dot(const V (&a)[3], const V (&b)[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
void mul(const Sym& m, const V (&v)[3], V (&out)[3]) {
  out[0] = m.xx * v[0] + m.xy * v[1] + m.xz * v[2];
  out[1] = m.xy * v[0] + m.yy * v[1] + m.yz * v[2];
  out[2] = m.xz * v[0] + m.yz * v[1] + m.zz * v[2];
}

struct GaugeLanes {
  V g;
  V grad[3];
  Sym hess;
  Mask empty;  // the point at the grain's centre (no gauge gradient): left to the scalar path
};

// The gauge G = (sum |y_i / a_i|^n)^(1/n) of one grain in every lane, with its gradient and
// Hessian in the world frame: gauge_from_powers (superquadric_contact.cpp), lane by lane.
GaugeLanes gauge_lanes(const SqMidwayLanes::Grain& b, const V (&x)[3]) {
  V R[9];
  for (int e = 0; e < 9; ++e) R[e] = load(b.rotation[e]);
  const V d[3] = {x[0] - load(b.centre[0]), x[1] - load(b.centre[1]), x[2] - load(b.centre[2])};
  const V n = load(b.n), inv_n = load(b.inv_n);
  V ih[3], y[3], u[3], q[3];
  for (int i = 0; i < 3; ++i) {
    ih[i] = load(b.inv_half_axes[i]);
    y[i] = R[i] * d[0] + R[3 + i] * d[1] + R[6 + i] * d[2];  // body frame: R^T d
    u[i] = (y[i] < 0 ? -y[i] : y[i]) * ih[i];
    q[i] = pow_lanes(u[i], n - 1.0);
  }
  const V F = q[0] * u[0] + q[1] * u[1] + q[2] * u[2];
  GaugeLanes out;
  out.empty = !(F > 1e-300);
  const V f = out.empty ? V{} + 1.0 : F;
  out.g = pow_lanes(f, inv_n);
  V dF[3], gb[3];
  const V k = out.g * inv_n / f;
  for (int i = 0; i < 3; ++i) {
    dF[i] = n * (y[i] < 0 ? V{} - 1.0 : V{} + 1.0) * q[i] * ih[i];
    gb[i] = k * dF[i];
  }
  for (int r = 0; r < 3; ++r) out.grad[r] = R[3 * r] * gb[0] + R[3 * r + 1] * gb[1] + R[3 * r + 2] * gb[2];
  // Body-frame Hessian k [(1/n - 1)/F dF dF^T + diag(n (n - 1) u_i^(n-2) / a_i^2)].
  const V outer = k * (inv_n - 1.0) / f;
  V H[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) H[i][j] = H[j][i] = outer * dF[i] * dF[j];
  for (int i = 0; i < 3; ++i) {
    const V s = n == 2.0 ? V{} + 1.0 : (u[i] > 0 ? q[i] / u[i] : V{});
    H[i][i] += k * n * (n - 1.0) * s * ih[i] * ih[i];
  }
  // World frame: R H R^T.
  V T[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T[r][c] = R[3 * r] * H[0][c] + R[3 * r + 1] * H[1][c] + R[3 * r + 2] * H[2][c];
  auto world = [&](int r, int c) { return T[r][0] * R[3 * c] + T[r][1] * R[3 * c + 1] + T[r][2] * R[3 * c + 2]; };
  out.hess = Sym{world(0, 0), world(1, 1), world(2, 2), world(0, 1), world(0, 2), world(1, 2)};
  return out;
}

void store_gauge(SqMidwayLanes::Grain& b, const GaugeLanes& g) {
  store(b.g, g.g);
  for (int i = 0; i < 3; ++i) store(b.grad[i], g.grad[i]);
  const V h[6] = {g.hess.xx, g.hess.yy, g.hess.zz, g.hess.xy, g.hess.xz, g.hess.yz};
  for (int e = 0; e < 6; ++e) store(b.hess[e], h[e]);
}

}  // namespace

void load_midway_lane(SqMidwayLanes& p, int l, const SqBody& a, const SqBody& b, const Vec3& x, double lambda) {
  auto grain = [l](SqMidwayLanes::Grain& to, const SqBody& from) {
    for (int i = 0; i < 3; ++i) {
      to.centre[i][l] = from.centre[i];
      to.inv_half_axes[i][l] = from.inv_half_axes[i];
      for (int j = 0; j < 3; ++j) to.rotation[3 * i + j][l] = from.rotation(i, j);
    }
    to.n[l] = from.n, to.inv_n[l] = from.inv_n;
  };
  grain(p.a, a);
  grain(p.b, b);
  p.scale[l] = std::min(a.bound, b.bound);
  for (int i = 0; i < 3; ++i) p.x[i][l] = x[i];
  p.lambda[l] = lambda;
}

void midway_step_lanes(SqMidwayLanes& p) {
  V x[3] = {load(p.x[0]), load(p.x[1]), load(p.x[2])};
  GaugeLanes ga = gauge_lanes(p.a, x), gb = gauge_lanes(p.b, x);
  const V s = load(p.scale), lambda = load(p.lambda);
  // The bordered system of solve_midway in units of s:
  //   [M  gB] [xi]   [r1]        M = s^2 (H_A + lambda H_B) + 1e-9 I,   gA = s grad G_A, ...
  //   [c^T 0] [dl] = [r2],       c = gA - gB, r1 = -(gA + lambda gB), r2 = -(G_A - G_B).
  V gA[3], gB[3], c[3], r1[3];
  for (int i = 0; i < 3; ++i) {
    gA[i] = s * ga.grad[i], gB[i] = s * gb.grad[i];
    c[i] = gA[i] - gB[i];
    r1[i] = -(gA[i] + lambda * gB[i]);
  }
  const V r2 = gb.g - ga.g;
  const V merit = dot(r1, r1) + r2 * r2;
  const V s2 = s * s;
  const Sym M{s2 * (ga.hess.xx + lambda * gb.hess.xx) + 1e-9, s2 * (ga.hess.yy + lambda * gb.hess.yy) + 1e-9,
              s2 * (ga.hess.zz + lambda * gb.hess.zz) + 1e-9, s2 * (ga.hess.xy + lambda * gb.hess.xy),
              s2 * (ga.hess.xz + lambda * gb.hess.xz),        s2 * (ga.hess.yz + lambda * gb.hess.yz)};
  // M^-1 from its cofactors; the border through the Schur complement c^T M^-1 gB.
  const Sym cof{M.yy * M.zz - M.yz * M.yz, M.xx * M.zz - M.xz * M.xz, M.xx * M.yy - M.xy * M.xy,
                M.xz * M.yz - M.xy * M.zz, M.xy * M.yz - M.xz * M.yy, M.xy * M.xz - M.xx * M.yz};
  const V det = M.xx * cof.xx + M.xy * cof.xy + M.xz * cof.xz;
  const V inv_det = 1.0 / det;
  V y1[3], y2[3];
  mul(cof, r1, y1);
  mul(cof, gB, y2);
  for (int i = 0; i < 3; ++i) y1[i] *= inv_det, y2[i] *= inv_det;
  const V schur = dot(c, y2);
  const V dl = (dot(c, y1) - r2) / schur;
  V xi[3];
  for (int i = 0; i < 3; ++i) xi[i] = y1[i] - dl * y2[i];
  const V len2 = dot(xi, xi);
  // Accepted as solve_midway accepts; a near-singular system (the scalar path then solves the
  // full 4x4 by pivoting) or a point at a grain's centre goes to the scalar path. NaN fails every
  // comparison, so it is never accepted.
  const Mask conditioned = ((det < 0 ? -det : det) > 1e-12) & ((schur < 0 ? -schur : schur) > 1e-12);
  const Mask take = (len2 < kWarmAccept * kWarmAccept) & (merit < kWarmAccept * kWarmAccept) & conditioned &
                    ~ga.empty & ~gb.empty;
  // The stepped point and the gauges there to second order, as solve_midway leaves them.
  V dx[3], ha[3], hb[3];
  for (int i = 0; i < 3; ++i) dx[i] = s * xi[i], x[i] += dx[i];
  mul(ga.hess, dx, ha);
  mul(gb.hess, dx, hb);
  ga.g += dot(ga.grad, dx) + 0.5 * dot(dx, ha);
  gb.g += dot(gb.grad, dx) + 0.5 * dot(dx, hb);
  for (int i = 0; i < 3; ++i) ga.grad[i] += ha[i], gb.grad[i] += hb[i];
  const V stepped = lambda + dl, half = 0.5 * lambda;
  const Mask usable = (dot(ga.grad, ga.grad) > 0) & (dot(gb.grad, gb.grad) > 0) & (x[0] - x[0] == 0) &
                      (x[1] - x[1] == 0) & (x[2] - x[2] == 0);
  store(p.lambda, stepped > half ? stepped : half);
  for (int i = 0; i < 3; ++i) store(p.x[i], x[i]);
  store_gauge(p.a, ga);
  store_gauge(p.b, gb);
  const Mask accepted = take & usable;
  __builtin_memcpy(p.accepted, &accepted, sizeof accepted);
}

void midway_lane_result(const SqMidwayLanes& p, int l, Vec3& x, double& lambda, Gauge& ga, Gauge& gb) {
  x = Vec3(p.x[0][l], p.x[1][l], p.x[2][l]);
  lambda = p.lambda[l];
  auto gauge = [l](const SqMidwayLanes::Grain& b, Gauge& g) {
    g.g = b.g[l];
    g.grad = Vec3(b.grad[0][l], b.grad[1][l], b.grad[2][l]);
    const double xx = b.hess[0][l], yy = b.hess[1][l], zz = b.hess[2][l];
    const double xy = b.hess[3][l], xz = b.hess[4][l], yz = b.hess[5][l];
    g.hess << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  };
  gauge(p.a, ga);
  gauge(p.b, gb);
}

std::int64_t solve_warm_superquadric_pairs(const std::vector<SqBody>& bodies, const std::vector<SqWarmJob>& jobs,
                                           std::vector<SqResult>& results, std::vector<ContactGeometry>& geometry) {
  results.resize(jobs.size());
  geometry.resize(jobs.size());
  static thread_local SqMidwayLanes lanes;
  std::int64_t failures = 0;
  for (std::size_t first = 0; first < jobs.size(); first += W) {
    const int m = static_cast<int>(std::min<std::size_t>(W, jobs.size() - first));
    for (int l = 0; l < W; ++l) {  // unused lanes repeat the first pair
      const SqWarmJob& job = jobs[first + (l < m ? l : 0)];
      load_midway_lane(lanes, l, bodies[job.a], bodies[job.b], job.x, job.lambda);
    }
    midway_step_lanes(lanes);
    for (int l = 0; l < m; ++l) {
      const SqWarmJob& job = jobs[first + l];
      const SqBody &A = bodies[job.a], &B = bodies[job.b];
      SqResult& r = results[first + l];
      if (lanes.accepted[l]) {
        Vec3 x;
        double lambda;
        Gauge ga, gb;
        midway_lane_result(lanes, l, x, lambda, ga, gb);
        r = finish_superquadric_pair(A, B, *job.warm, x, lambda, ga, gb, geometry[first + l]);
      } else {
        r = solve_superquadric_pair(A, B, *job.warm, SqScreen::Warm, job.x, job.lambda, geometry[first + l]);
      }
      failures += r == SqResult::Failed;
    }
  }
  return failures;
}

}  // namespace drumroll::dem
