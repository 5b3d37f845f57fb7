#include "dem/superquadric_pair_lanes.hpp"

#include <algorithm>
#include <cmath>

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
V sqrt_lanes(V x) {
  for (int l = 0; l < W; ++l) x[l] = std::sqrt(x[l]);  // one vector square root (-fno-math-errno)
  return x;
}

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
    to.n[l] = from.n, to.inv_n[l] = from.inv_n, to.bound[l] = from.bound;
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

void finish_lanes(SqMidwayLanes& p) {
  SqMidwayLanes::Finish& out = p.finish;
  const SqMidwayLanes::Grain &A = p.a, &B = p.b;
  V RA[9];
  for (int e = 0; e < 9; ++e) RA[e] = load(A.rotation[e]);
  auto body_of_a = [&](const V (&v)[3], int i) { return RA[i] * v[0] + RA[3 + i] * v[1] + RA[6 + i] * v[2]; };
  const V x[3] = {load(p.x[0]), load(p.x[1]), load(p.x[2])};
  const V ca[3] = {load(A.centre[0]), load(A.centre[1]), load(A.centre[2])};
  const V cb[3] = {load(B.centre[0]), load(B.centre[1]), load(B.centre[2])};
  const V xa[3] = {x[0] - ca[0], x[1] - ca[1], x[2] - ca[2]};
  for (int i = 0; i < 3; ++i) store(out.midway_body[i], body_of_a(xa, i));
  // Common normal (from B into A) from the unit gradients (a zero vector stays zero, as in
  // Eigen's normalized()).
  const V ga[3] = {load(A.grad[0]), load(A.grad[1]), load(A.grad[2])};
  const V gb[3] = {load(B.grad[0]), load(B.grad[1]), load(B.grad[2])};
  const V la = sqrt_lanes(dot(ga, ga)), lb = sqrt_lanes(dot(gb, gb));
  V d[3], n[3];
  for (int i = 0; i < 3; ++i) d[i] = (lb > 0 ? gb[i] / lb : gb[i]) - (la > 0 ? ga[i] / la : ga[i]);
  const V ld = sqrt_lanes(dot(d, d));
  for (int i = 0; i < 3; ++i) n[i] = ld > 0 ? d[i] / ld : d[i], store(out.normal[i], n[i]);
  const V level = 0.5 * (load(A.g) + load(B.g));
  const Mask touching = level < 1.0;
  __builtin_memcpy(out.touching, &touching, sizeof touching);
  // Apart: the bound and the plane (finish_superquadric_pair's derivation).
  const V ab[3] = {ca[0] - cb[0], ca[1] - cb[1], ca[2] - cb[2]};
  const V ba = load(A.bound), bb = load(B.bound);
  const V gap = (1.0 - 1.0 / level) * dot(ab, n) - 1e-5 * (ba < bb ? ba : bb);
  store(out.slack, gap > 0.0 ? gap : V{});
  for (int i = 0; i < 3; ++i) store(out.plane[i], body_of_a(n, i));
  // Touching: each grain's exit along the normal line from its second-order guess
  // (superquadric_exit_distance with trust_guess).
  auto exit_guess = [&](const SqMidwayLanes::Grain& b, const V (&c)[3], const V (&grad)[3], double sign,
                        double (&t_out)[W], double (&curv_out)[W], std::int64_t (&trusted_out)[W]) {
    const V h[6] = {load(b.hess[0]), load(b.hess[1]), load(b.hess[2]), load(b.hess[3]), load(b.hess[4]), load(b.hess[5])};
    const V curv = h[0] * n[0] * n[0] + h[1] * n[1] * n[1] + h[2] * n[2] * n[2] +
                   2.0 * (h[3] * n[0] * n[1] + h[4] * n[0] * n[2] + h[5] * n[1] * n[2]);
    const V r[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
    const V bound = load(b.bound);
    const V hi = 4.0 * bound + sqrt_lanes(dot(r, r));
    const V slope = sign * dot(grad, n), rise = 1.0 - load(b.g);
    const V guess = 2.0 * rise / (slope + sqrt_lanes(slope * slope + 2.0 * (curv > 0.0 ? curv : V{}) * rise));
    const V t = slope > 0 ? (guess < hi ? guess : hi) : V{};
    const Mask trusted = (slope > 0) & (curv >= 0) & (t < kTrustedExit * bound);
    store(t_out, t);
    store(curv_out, curv);
    __builtin_memcpy(trusted_out, &trusted, sizeof trusted);
  };
  exit_guess(A, ca, ga, -1.0, out.exit_a, out.curvature_a, out.exit_trusted_a);
  exit_guess(B, cb, gb, 1.0, out.exit_b, out.curvature_b, out.exit_trusted_b);
}

SqResult finish_lane(const SqMidwayLanes& p, int l, const SqBody& A, const SqBody& B, SuperquadricWarmStart& warm,
                     ContactGeometry& g) {
  const SqMidwayLanes::Finish& f = p.finish;
  warm.midway_body = Vec3(f.midway_body[0][l], f.midway_body[1][l], f.midway_body[2][l]);
  warm.lambda = p.lambda[l];
  warm.valid = true;
  if (!f.touching[l]) {
    warm.slack = f.slack[l];
    warm.plane_body = Eigen::Vector3f(static_cast<float>(f.plane[0][l]), static_cast<float>(f.plane[1][l]),
                                      static_cast<float>(f.plane[2][l]));
    warm.normal_body.setZero();
    return SqResult::Apart;
  }
  warm.plane_body.setZero();
  const Vec3 x(p.x[0][l], p.x[1][l], p.x[2][l]), n(f.normal[0][l], f.normal[1][l], f.normal[2][l]);
  auto grad = [l](const SqMidwayLanes::Grain& b) { return Vec3(b.grad[0][l], b.grad[1][l], b.grad[2][l]); };
  const double ta = f.exit_trusted_a[l] ? f.exit_a[l]
                                         : superquadric_exit_distance(A, x, -n, p.a.g[l], grad(p.a), f.curvature_a[l], true);
  const double tb = f.exit_trusted_b[l] ? f.exit_b[l]
                                         : superquadric_exit_distance(B, x, n, p.b.g[l], grad(p.b), f.curvature_b[l], true);
  g.normal = n;
  g.overlap = ta + tb;
  g.point = x + 0.5 * (tb - ta) * n;
  warm.slack = g.overlap > 0 ? -g.overlap : 0.0;  // a touching pair's overlap, for the carry
  // What carry_superquadric_contact needs (the midway point is already in A's frame).
  warm.normal_body = (A.rotation.transpose() * n).cast<float>();
  warm.point_shift = static_cast<float>(0.5 * (tb - ta));
  warm.carried_steps = 0;
  warm.carried_motion = 0;
  return SqResult::Touching;
}

SqResult finish_superquadric_pair(const SqBody& A, const SqBody& B, SuperquadricWarmStart& warm, const Vec3& X,
                                  double lambda, const Gauge& ga, const Gauge& gb, ContactGeometry& g) {
  // One pair in lane 0 (the other lanes run on stale inputs, unused): the scalar solve's pairs
  // (cold starts, and warm starts that needed more than one step) are rare.
  static thread_local SqMidwayLanes p;
  load_midway_lane(p, 0, A, B, X, lambda);
  auto put = [](SqMidwayLanes::Grain& b, const Gauge& from) {
    b.g[0] = from.g;
    for (int i = 0; i < 3; ++i) b.grad[i][0] = from.grad[i];
    const double h[6] = {from.hess(0, 0), from.hess(1, 1), from.hess(2, 2), from.hess(0, 1), from.hess(0, 2), from.hess(1, 2)};
    for (int e = 0; e < 6; ++e) b.hess[e][0] = h[e];
  };
  put(p.a, ga);
  put(p.b, gb);
  finish_lanes(p);
  return finish_lane(p, 0, A, B, warm, g);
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
    finish_lanes(lanes);
    for (int l = 0; l < m; ++l) {
      const SqWarmJob& job = jobs[first + l];
      const SqBody &A = bodies[job.a], &B = bodies[job.b];
      SqResult& r = results[first + l];
      if (lanes.accepted[l]) {
        r = finish_lane(lanes, l, A, B, *job.warm, geometry[first + l]);
      } else {
        r = solve_superquadric_pair(A, B, *job.warm, SqScreen::Warm, job.x, job.lambda, geometry[first + l]);
      }
      failures += r == SqResult::Failed;
    }
  }
  return failures;
}

}  // namespace drumroll::dem
