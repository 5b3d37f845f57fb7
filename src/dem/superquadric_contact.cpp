#include "dem/superquadric_contact.hpp"

#include "dem/fast_pow.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace drumroll::dem {

namespace {

constexpr int kNewtonIterations = 40;
constexpr int kLineIterations = 30;

double sign(double v) { return v < 0 ? -1.0 : 1.0; }

// x^p for one value and for two at once, on the lane kernels: the same arithmetic as the grains'
// axis powers, so a pair's results equal each grain's alone.
double lane_pow(double x, double p) { return pow_lanes(Lanes{x, 1.0, 1.0, 1.0}, Lanes{p, 1.0, 1.0, 1.0})[0]; }
void lane_pow_pair(double xa, double pa, double xb, double pb, double& ra, double& rb) {
  const Lanes r = pow_lanes(Lanes{xa, xb, 1.0, 1.0}, Lanes{pa, pb, 1.0, 1.0});
  ra = r[0], rb = r[1];
}
// Two grains' three-lane powers in one 8-lane call (independent chains one vector carries).
void lane_pow_pair(const Lanes& xa, double pa, const Lanes& xb, double pb, Lanes& ra, Lanes& rb) {
  const Lanes8 r = pow_lanes(__builtin_shufflevector(xa, xb, 0, 1, 2, 3, 4, 5, 6, 7), Lanes8{pa, pa, pa, pa, pb, pb, pb, pb});
  ra = __builtin_shufflevector(r, r, 0, 1, 2, 3), rb = __builtin_shufflevector(r, r, 4, 5, 6, 7);
}

// Per body axis u = |y_i| / a_i and q = u^(n-1), with F = sum u^n = G^n and its gradient in the
// body frame. The three powers are one 4-lane log2 and exp2 (fast_pow.hpp); a pair's six, one
// 8-lane.
struct AxisPowers {
  Lanes u, q;
  double f = 0;
  Vec3 grad_body;
};
Lanes axis_ratios(const SqBody& b, const Vec3& y) {
  const Vec3& ih = b.inv_half_axes;
  return Lanes{std::abs(y[0]) * ih[0], std::abs(y[1]) * ih[1], std::abs(y[2]) * ih[2], 0.0};
}
AxisPowers axis_powers_from(const SqBody& b, const Vec3& y, const Lanes& u, const Lanes& q) {
  AxisPowers a;
  a.u = u, a.q = q;
  const Lanes p = q * u;
  a.f = p[0] + p[1] + p[2];
  for (int i = 0; i < 3; ++i) a.grad_body[i] = b.n * sign(y[i]) * q[i] * b.inv_half_axes[i];
  return a;
}
AxisPowers axis_powers(const SqBody& b, const Vec3& y) {
  const Lanes u = axis_ratios(b, y);
  return axis_powers_from(b, y, u, pow_lanes(u, Lanes{} + (b.n - 1.0)));
}
// Both grains' at once: six powers in one 8-lane log2 and exp2.
void axis_powers_pair(const SqBody& A, const Vec3& ya, const SqBody& B, const Vec3& yb, AxisPowers& a, AxisPowers& b) {
  const Lanes ua = axis_ratios(A, ya), ub = axis_ratios(B, yb);
  Lanes qa, qb;
  lane_pow_pair(ua, A.n - 1.0, ub, B.n - 1.0, qa, qb);
  a = axis_powers_from(A, ya, ua, qa);
  b = axis_powers_from(B, yb, ub, qb);
}

// F = G^n and its gradient (world frame): zero on the same surface as G - 1, without the n-th
// root, which is a log and an exp on the critical path of every evaluation.
struct ShapePower {
  double f = 0;
  Vec3 grad = Vec3::Zero();
};
ShapePower shape_power(const SqBody& b, const Vec3& x) {
  ShapePower out;
  const Vec3 d = x - b.centre;
  if (b.sphere) {
    const double ia2 = square(b.inv_half_axes.x());
    out.f = d.squaredNorm() * ia2;
    out.grad = 2.0 * ia2 * d;
    return out;
  }
  const AxisPowers a = axis_powers(b, b.rotation.transpose() * d);
  out.f = a.f;
  out.grad = b.rotation * a.grad_body;
  return out;
}

}  // namespace

double superquadric_exit_distance(const SqBody& b, const Vec3& x0, const Vec3& dir, double g0, const Vec3& grad0,
                                  double curv, bool trust_guess) {
  double lo = 0, hi = 4.0 * b.bound + (x0 - b.centre).norm();
  const double slope = grad0.dot(dir), rise = 1.0 - g0;
  double t = 0.0;
  if (slope > 0) t = std::min(2.0 * rise / (slope + std::sqrt(slope * slope + 2.0 * std::max(curv, 0.0) * rise)), hi);
  if (trust_guess && slope > 0 && curv >= 0 && t < kTrustedExit * b.bound) return t;
  for (int it = 0; it < kLineIterations; ++it) {
    const ShapePower q = shape_power(b, x0 + t * dir);
    const double f = q.f - 1.0;
    if (f == 0.0) return t;
    if (f < 0) lo = t; else hi = t;
    const double df = q.grad.dot(dir);
    double next = df > 0 ? t - f / df : 0.5 * (lo + hi);
    const bool newton = df > 0 && next >= lo && next <= hi;
    if (!newton) next = 0.5 * (lo + hi);
    // Newton's error after a correction dt is ~ dt^2 curvature: negligible once dt is small.
    if (newton && (std::abs(next - t) < 1e-11 * b.bound || std::abs(next - t) < 1e-4 * next)) return next;
    if (hi - lo < 1e-13 * b.bound) return 0.5 * (lo + hi);
    t = next;
  }
  return t;
}

namespace {

Gauge sphere_gauge(const SqBody& b, const Vec3& d, bool with_hessian) {
  Gauge out;
  const double r = d.norm();
  if (r == 0.0) return out;
  const double inv = b.inv_half_axes.x() / r;
  out.g = r * b.inv_half_axes.x();
  out.grad = d * inv;
  if (with_hessian) out.hess = (Mat3::Identity() - d * d.transpose() / (r * r)) * inv;
  return out;
}

// G = F^(1/n), given F's axis powers and G itself, with its gradient and Hessian (world frame).
Gauge gauge_from_powers(const SqBody& b, const AxisPowers& a, double g, bool with_hessian) {
  Gauge out;
  const double F = a.f, n = b.n;
  const Vec3& dF = a.grad_body;
  const Lanes &u = a.u, &q = a.q;
  out.g = g;
  const double k = g * b.inv_n / F;
  out.grad = b.rotation * (k * dF);
  if (with_hessian) {
    Mat3 H = (b.inv_n - 1.0) / F * (dF * dF.transpose());
    for (int i = 0; i < 3; ++i) {
      const double s = n == 2.0 ? 1.0 : (u[i] > 0 ? q[i] / u[i] : 0.0);  // u^(n-2)
      H(i, i) += n * (n - 1.0) * s * square(b.inv_half_axes[i]);
    }
    out.hess = b.rotation * (k * H) * b.rotation.transpose();
  }
  return out;
}

}  // namespace

Gauge gauge(const SqBody& b, const Vec3& x, bool with_hessian) {
  const Vec3 d = x - b.centre;
  if (b.sphere) return sphere_gauge(b, d, with_hessian);
  const AxisPowers a = axis_powers(b, b.rotation.transpose() * d);
  if (a.f <= 0) return Gauge{};
  return gauge_from_powers(b, a, lane_pow(a.f, b.inv_n), with_hessian);
}

void gauge_pair(const SqBody& A, const SqBody& B, const Vec3& x, bool with_hessian, Gauge& ga, Gauge& gb) {
  if (A.sphere || B.sphere) {
    ga = gauge(A, x, with_hessian), gb = gauge(B, x, with_hessian);
    return;
  }
  AxisPowers a, b;
  axis_powers_pair(A, A.rotation.transpose() * (x - A.centre), B, B.rotation.transpose() * (x - B.centre), a, b);
  double root_a, root_b;
  lane_pow_pair(std::max(a.f, 1e-300), A.inv_n, std::max(b.f, 1e-300), B.inv_n, root_a, root_b);
  ga = a.f > 0 ? gauge_from_powers(A, a, root_a, with_hessian) : Gauge{};
  gb = b.f > 0 ? gauge_from_powers(B, b, root_b, with_hessian) : Gauge{};
}

namespace {

// Support point from t = |a_i d_i| / max_j |a_j d_j| (lanes 0-2) and w = t^(1/(n-1)):
// x_i = sign(d_i) a_i w_i (sum w_j t_j)^(-1/n), with k the last factor.
Vec3 support_from(const Vec3& a, const Vec3& d, const Lanes& w, double k) {
  return Vec3(sign(d.x()) * a.x() * w[0] * k, sign(d.y()) * a.y() * w[1] * k, sign(d.z()) * a.z() * w[2] * k);
}

// t_i = |a_i d_i| / max_j |a_j d_j|; false for d = 0.
bool support_ratios(const Vec3& a, const Vec3& d, Lanes& t) {
  const Vec3 ad = a.cwiseProduct(d).cwiseAbs();
  const double m = ad.maxCoeff();
  if (m == 0) return false;
  const double im = 1.0 / m;
  t = Lanes{ad[0] * im, ad[1] * im, ad[2] * im, 0.0};
  return true;
}

double weighted_sum(const Lanes& w, const Lanes& t) {
  const Lanes wt = w * t;
  return wt[0] + wt[1] + wt[2];  // >= 1: the largest t_i is 1
}

bool is_round(const Vec3& a, double n) { return n == 2.0 && a.x() == a.y() && a.y() == a.z(); }

}  // namespace

Vec3 superquadric_support(const Vec3& a, double n, const Vec3& d) {
  if (is_round(a, n)) return a.x() * d.normalized();
  Lanes t;
  if (!support_ratios(a, d, t)) return Vec3::Zero();
  // Two 4-lane powers, not four scalar log/exp.
  const Lanes w = pow_lanes(t, Lanes{} + 1.0 / (n - 1.0));
  return support_from(a, d, w, lane_pow(weighted_sum(w, t), -1.0 / n));
}

double plane_gap(const SqBody& A, const SqBody& B, const Vec3& normal) {
  const Vec3 da = A.rotation.transpose() * (-normal), db = B.rotation.transpose() * normal;
  Vec3 sa, sb;
  Lanes ta, tb;
  if (is_round(A.half_axes, A.n) || is_round(B.half_axes, B.n) || !support_ratios(A.half_axes, da, ta) ||
      !support_ratios(B.half_axes, db, tb)) {
    sa = superquadric_support(A.half_axes, A.n, da), sb = superquadric_support(B.half_axes, B.n, db);
  } else {
    // Both support points at once, lane by lane the arithmetic of superquadric_support.
    Lanes wa, wb;
    lane_pow_pair(ta, 1.0 / (A.n - 1.0), tb, 1.0 / (B.n - 1.0), wa, wb);
    double ka, kb;
    lane_pow_pair(weighted_sum(wa, ta), -1.0 / A.n, weighted_sum(wb, tb), -1.0 / B.n, ka, kb);
    sa = support_from(A.half_axes, da, wa, ka), sb = support_from(B.half_axes, db, wb, kb);
  }
  // A reaches down to c_A.n - sa.da along the normal, B up to c_B.n + sb.db.
  return (A.centre - B.centre).dot(normal) - sa.dot(da) - sb.dot(db);
}

bool obb_overlap(const SqBody& A, const SqBody& B) {
  // Separating-axis test for two oriented boxes (Gottschalk, Lin & Manocha 1996): 15 axes.
  const Mat3& Ra = A.rotation;
  const Mat3& Rb = B.rotation;
  const Vec3& a = A.half_axes;
  const Vec3& b = B.half_axes;
  const Mat3 R = Ra.transpose() * Rb;
  const Vec3 t = Ra.transpose() * (B.centre - A.centre);
  Mat3 absR = R.cwiseAbs().array() + 1e-12;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > a[i] + b.dot(absR.row(i))) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > a.dot(absR.col(j)) + b[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = a[i1] * absR(i2, j) + a[i2] * absR(i1, j);
      const double rb = b[j1] * absR(i, j2) + b[j2] * absR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

namespace {

// Newton on the midway-point system from (X, lambda). False if it did not converge.
bool solve_midway(const SqBody& A, const SqBody& B, Vec3& X, double& lambda, Gauge& ga, Gauge& gb, double accept);

}  // namespace

SqScreen screen_superquadric_pair(const SqBody& A, const SqBody& B, SuperquadricWarmStart& warm, Vec3& X,
                                  double& lambda) {
  const Vec3 d = B.centre - A.centre;
  const double reach = A.bound + B.bound;
  if (d.squaredNorm() >= reach * reach) return SqScreen::Apart;
  // A pair found apart keeps its separating direction; while the planes normal to it still
  // part the grains, that is the answer, at the cost of two support points instead of the box
  // test and a solve. (In the paper scene a third of the solves in the packed bed, three quarters
  // while it centrifuges, only found the pair apart; the kept plane settles 96 % of those.) Any
  // direction gives a true bound, so a plane carried wrongly costs speed, never a contact. The
  // margin covers the round-off of the support points and of the centres' coordinates (~1e-16 of
  // the container's size, ~1e-13 of a grain).
  if (warm.valid && !warm.plane_body.isZero()) {
    const Vec3 n = (A.rotation * warm.plane_body.cast<double>()).normalized();
    const double gap = plane_gap(A, B, n) - 1e-10 * std::min(A.bound, B.bound);
    if (gap > 0) {
      warm.slack = gap;
      return SqScreen::Apart;
    }
  }

  // The boxes only filter out pairs not worth a solve; a pair that touched last step (warm, no
  // plane kept) is worth one.
  const bool touched = warm.valid && warm.plane_body.isZero();
  if (!touched && !obb_overlap(A, B)) return SqScreen::Apart;
  if (!warm.valid) return SqScreen::Cold;
  // Last step's midway point, unless the grains have since moved it off the pair.
  X = A.centre + A.rotation * warm.midway_body;
  lambda = warm.lambda;
  if ((X - A.centre).squaredNorm() < reach * reach && (X - B.centre).squaredNorm() < reach * reach)
    return SqScreen::Warm;
  return SqScreen::Cold;
}

SqResult solve_superquadric_pair(const SqBody& A, const SqBody& B, SuperquadricWarmStart& warm, SqScreen screen,
                                 Vec3 X, double lambda, ContactGeometry& g) {
  Gauge ga, gb;
  // Warm: accept after a step below kWarmAccept of the grain size (an error ~1e-5 of it, a
  // normal off by ~1e-5 rad). Grains move ~1e-3 of their size per step, so a warm solve usually
  // ends after its first step, and the next step's solve refines it: the error does not
  // accumulate.
  bool converged = screen == SqScreen::Warm && solve_midway(A, B, X, lambda, ga, gb, kWarmAccept);
  if (!converged) {  // cold start on the line of centres, split in the ratio of the bounding radii
    X = A.centre + (B.centre - A.centre) * (A.bound / (A.bound + B.bound));
    Gauge a0, b0;
    gauge_pair(A, B, X, false, a0, b0);
    lambda = b0.grad.norm() > 0 ? a0.grad.norm() / b0.grad.norm() : 1.0;
    converged = solve_midway(A, B, X, lambda, ga, gb, 1e-6);  // cold: to ~1e-12 of the grain size
  }
  if (!converged) {
    warm.valid = false;
    warm.slack = 0;
    warm.plane_body.setZero();
    warm.normal_body.setZero();
    return SqResult::Failed;
  }
  return finish_superquadric_pair(A, B, warm, X, lambda, ga, gb, g);
}

bool carry_superquadric_contact(const SqBody& A, const SqBody& B, const StepMotion& ma, const StepMotion& mb,
                                double dt, const CarryLimits& limits, SuperquadricWarmStart& warm, ContactGeometry& g) {
  // Only a pair that touched at the last step (a pair found apart keeps a slack of 0 or more).
  const double overlap = -warm.slack;
  if (!(overlap > 0) || warm.carried_steps >= limits.steps || !warm.valid || warm.normal_body.isZero()) return false;
  // Stored from a unit vector, the normal is off unit length by the float rounding only
  // (|n|^2 = 1 + d, |d| < 2e-7): one Newton step for 1/|n|, 1 - d/2, leaves an error of
  // 3 d^2 / 8 < 2e-14, without the latency of a square root and a division.
  Vec3 n = A.rotation * warm.normal_body.cast<double>();
  n *= 1.5 - 0.5 * n.squaredNorm();
  const Vec3 p = A.centre + A.rotation * warm.midway_body + static_cast<double>(warm.point_shift) * n;
  // A's surface point at p against B's, written out per component: with Eigen's cross products
  // GCC paired the components through stack stores that the loads could not be forwarded from.
  const double ra[3] = {p[0] - ma.centre[0], p[1] - ma.centre[1], p[2] - ma.centre[2]};
  const double rb[3] = {p[0] - mb.centre[0], p[1] - mb.centre[1], p[2] - mb.centre[2]};
  const Vec3 &wa = ma.omega, &wb = mb.omega;
  const double u[3] = {
      (ma.v[0] - mb.v[0]) + (wa[1] * ra[2] - wa[2] * ra[1]) - (wb[1] * rb[2] - wb[2] * rb[1]),
      (ma.v[1] - mb.v[1]) + (wa[2] * ra[0] - wa[0] * ra[2]) - (wb[2] * rb[0] - wb[0] * rb[2]),
      (ma.v[2] - mb.v[2]) + (wa[0] * ra[1] - wa[1] * ra[0]) - (wb[0] * rb[1] - wb[1] * rb[0])};
  const double w[3] = {wa[0] - wb[0], wa[1] - wb[1], wa[2] - wb[2]};
  const double u_norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const double w_norm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  // The normal, kept in A's frame, turns against B's surface with the relative rotation; as a
  // distance, by that angle times the grains' mean bounding radius.
  const double moved = warm.carried_motion + dt * (u_norm + w_norm * 0.5 * (A.bound + B.bound));
  if (!(moved <= limits.motion * std::min(A.bound, B.bound))) return false;
  // n points from B into A: A moving along -n presses in.
  const double carried = overlap - dt * (u[0] * n[0] + u[1] * n[1] + u[2] * n[2]);
  if (!(carried > 0)) return false;
  g.normal = n;
  g.point = p;
  g.overlap = carried;
  warm.slack = -carried;
  warm.carried_motion = static_cast<float>(moved);
  ++warm.carried_steps;
  return true;
}

SqResult superquadric_pair(const SqBody& A, const SqBody& B, SuperquadricWarmStart& warm, ContactGeometry& g) {
  Vec3 X = Vec3::Zero();
  double lambda = 1.0;
  const SqScreen screen = screen_superquadric_pair(A, B, warm, X, lambda);
  if (screen == SqScreen::Apart) return SqResult::Apart;
  return solve_superquadric_pair(A, B, warm, screen, X, lambda, g);
}

namespace {

bool solve_midway(const SqBody& A, const SqBody& B, Vec3& X, double& lambda, Gauge& ga, Gauge& gb, double accept) {
  // Newton in units of the smaller grain (s): unknowns xi = dX / s and d(lambda), so every entry
  // of the bordered Jacobian is of order one and its closed-form 4x4 inverse is accurate.
  const double s = std::min(A.bound, B.bound);
  auto merit = [&](const Gauge& a, const Gauge& b, double lam) {
    return (s * (a.grad + lam * b.grad)).squaredNorm() + square(a.g - b.g);
  };
  gauge_pair(A, B, X, true, ga, gb);
  double m = merit(ga, gb, lambda);
  for (int it = 0; it < kNewtonIterations; ++it) {
    const Vec3 gA = s * ga.grad, gB = s * gb.grad;
    Eigen::Matrix4d J;
    // A tiny ridge keeps the Hessian block regular where it is not (flat faces of very blocky
    // grains, where the midway point may slide along the faces): the step is then the smallest.
    J.topLeftCorner<3, 3>() = (s * s) * (ga.hess + lambda * gb.hess) + 1e-9 * Mat3::Identity();
    J.topRightCorner<3, 1>() = gB;
    J.bottomLeftCorner<1, 3>() = (gA - gB).transpose();
    J(3, 3) = 0;
    Eigen::Vector4d rhs;
    rhs.head<3>() = -(gA + lambda * gB);
    rhs[3] = -(ga.g - gb.g);
    Eigen::Matrix4d inv;
    bool invertible = false;
    J.computeInverseWithCheck(inv, invertible, 1e-24);
    const Eigen::Vector4d step = invertible ? Eigen::Vector4d(inv * rhs) : Eigen::Vector4d(J.partialPivLu().solve(rhs));
    if (!step.allFinite()) return false;
    Vec3 xi = step.head<3>();
    double dl = step[3];
    const double len = xi.norm();
    if (len > 0.5) xi *= 0.5 / len, dl *= 0.5 / len;
    // Quadratic convergence: after a step of relative size |xi| the error is ~|xi|^2. Once the
    // step and the residual (it is what the step is computed from: a stalled iteration takes
    // small steps far from the answer) are below `accept`, the stepped point is the answer; its
    // values and gradients follow from the Taylor expansion to the same accuracy.
    if (len < accept && m < accept * accept) {
      const Vec3 dX = s * xi;
      X += dX;
      lambda = std::max(lambda + dl, 0.5 * lambda);
      // The gauges to second order: the exit distances start from them (superquadric_exit_distance).
      ga.g += ga.grad.dot(dX) + 0.5 * dX.dot(ga.hess * dX);
      gb.g += gb.grad.dot(dX) + 0.5 * dX.dot(gb.hess * dX);
      ga.grad += ga.hess * dX, gb.grad += gb.hess * dX;
      return X.allFinite() && ga.grad.squaredNorm() > 0 && gb.grad.squaredNorm() > 0;
    }
    // Backtracking on the merit keeps a far-off start from wandering away.
    double scale = 1.0;
    for (int bt = 0; bt < 12; ++bt) {
      const double nl = std::max(lambda + scale * dl, 0.5 * lambda);
      const Vec3 nx = X + scale * s * xi;
      Gauge na, nb;
      gauge_pair(A, B, nx, true, na, nb);
      const double nm = merit(na, nb, nl);
      if (nm <= m) {
        X = nx, lambda = nl, ga = na, gb = nb, m = nm;
        break;
      }
      if (bt == 11) return false;  // no descent: the caller starts again from the line of centres
      scale *= 0.5;
    }
  }
  return false;
}

}  // namespace

SqResult superquadric_plane(const SqBody& a, const Vec3& origin, const Vec3& normal, ContactGeometry& g) {
  if ((a.centre - origin).dot(normal) >= a.bound) return SqResult::Apart;
  const Vec3 s = a.centre + a.rotation * superquadric_support(a.half_axes, a.n, a.rotation.transpose() * (-normal));
  const double depth = -(s - origin).dot(normal);
  if (depth <= 0) return SqResult::Apart;
  g.normal = normal;
  g.overlap = depth;
  g.point = s + 0.5 * depth * normal;
  return SqResult::Touching;
}

SqResult superquadric_cylinder_side(const SqBody& a, const Vec3& origin, const Vec3& axis, double radius,
                                    double half_length, ContactGeometry& g, CylinderSideWarmStart* kept) {
  CylinderSideWarmStart scratch;
  CylinderSideWarmStart& warm = kept ? *kept : scratch;
  // The grain's point farthest from the axis has a radial outward normal: iterate the support
  // point in the radial direction through the current estimate (converges in a few steps for a
  // grain much smaller than the cylinder).
  auto radial_of = [&](const Vec3& p) {
    const Vec3 q = p - origin;
    return Vec3(q - q.dot(axis) * axis);
  };
  Vec3 rad = radial_of(a.centre);
  // A grain whose centre is outside the shell (one that left an open tube past its rim) does
  // not touch its inside.
  const double centre_distance = rad.norm();
  if (centre_distance + a.bound <= radius || centre_distance >= radius) {
    warm = CylinderSideWarmStart{};
    if (centre_distance < radius) warm.farthest = centre_distance + a.bound;  // the bounding sphere's
    return SqResult::Apart;
  }
  if (rad.squaredNorm() == 0) rad = axis.unitOrthogonal();
  const Vec3 u_centre = rad.normalized(), w_centre = axis.cross(u_centre);
  // Start from last step's direction placed relative to the centre's radial direction, so that
  // it has moved round the axis with the grain, and moved on by its drift of the last step (what
  // the grain's turning about its centre does to it changes little from step to step). At
  // t = 0.6 s of the paper scene, kept in the world frame, the start was 1e-5 rad off: 2 support
  // points per contact (3.2 with the grains near the wall but not on it starting cold), so
  // placed and moved on, 1e-9 rad: one.
  const bool warm_start = warm.known && std::abs(warm.offset) < 0.5;
  const double offset = warm_start ? warm.offset + warm.drift : 0.0;
  Vec3 e = (u_centre + offset * w_centre).normalized(), s = a.centre;
  bool settled = false;
  for (int it = 0; it < 8 && !settled; ++it) {
    s = a.centre + a.rotation * superquadric_support(a.half_axes, a.n, a.rotation.transpose() * e);
    const Vec3 next = radial_of(s).normalized();
    // A direction error eps changes the depth by ~eps^2 R: 1e-6 is far below round-off.
    settled = (next - e).squaredNorm() < 1e-12;
    e = next;
  }
  // Kept whether or not the grain touches: one within reach of the wall but not on it would
  // otherwise start cold at every step.
  const double found = e.dot(w_centre) / e.dot(u_centre);
  const double rho = radial_of(s).norm();
  // The farthest distance decides contact below, so a skip that trusts it is as sure as this
  // test; a search that did not settle leaves none.
  warm = {found, warm_start ? found - warm.offset : 0.0, true, settled ? rho : -1.0, Vec3::Zero(), Quat::Identity()};
  const double depth = rho - radius;
  if (depth <= 0 || std::abs((s - origin).dot(axis)) > half_length) return SqResult::Apart;
  g.normal = -e;
  g.overlap = depth;
  g.point = s - 0.5 * depth * e;
  return SqResult::Touching;
}

bool side_out_of_reach(const CylinderSideWarmStart& warm, const Vec3& centre_local, const Quat& turn_local,
                       double bound, double radius) {
  if (warm.farthest < 0) return false;
  // |R(q) b - R(p) b| <= 2 |q - p| |b| for unit quaternions; q and -q are the same turn.
  const double turned = std::sqrt(std::min((turn_local.coeffs() - warm.turn_local.coeffs()).squaredNorm(),
                                           (turn_local.coeffs() + warm.turn_local.coeffs()).squaredNorm()));
  const double moved = (centre_local - warm.centre_local).norm() + 2.0 * turned * bound;
  // The margin covers the round-off of the distances (~1e-16 of the radius).
  return warm.farthest + moved < radius * (1.0 - 1e-9);
}

SqResult superquadric_cylinder_cap(const SqBody& a, const Vec3& origin, const Vec3& axis, double radius,
                                   double half_length, int side, ContactGeometry& g) {
  const Vec3 n = -side * axis;  // from the cap into the grain
  if ((a.centre - origin).dot(axis) * side >= half_length) return SqResult::Apart;  // centre beyond the cap
  const SqResult r = superquadric_plane(a, origin + side * half_length * axis, n, g);
  if (r != SqResult::Touching) return r;
  const Vec3 q = g.point - origin;
  if ((q - q.dot(axis) * axis).squaredNorm() > radius * radius) return SqResult::Apart;
  return r;
}

SqResult superquadric_triangle(const SqBody& a, const Vec3& p0, const Vec3& p1, const Vec3& p2,
                               ContactGeometry& g, ClosestPoint& where) {
  // Face: the support point against the face normal (oriented towards the grain), if it lies
  // over the triangle.
  Vec3 n = (p1 - p0).cross(p2 - p0).normalized();
  if (n.dot(a.centre - p0) < 0) n = -n;
  const SqResult face = superquadric_plane(a, p0, n, g);
  if (face == SqResult::Apart) return face;
  const Vec3 deepest = g.point - 0.5 * g.overlap * n;
  const ClosestPoint cp = closest_point_on_triangle(deepest, p0, p1, p2);
  if (cp.region == TriangleRegion::Face) {
    where = cp;
    return SqResult::Touching;
  }
  // Edges and vertices inside the grain: the deepest one (smallest gauge) pushes the grain out
  // along -grad G, by the distance from that point to the grain's surface.
  const Vec3 v[3] = {p0, p1, p2};
  double best = 1.0;
  Vec3 best_point = Vec3::Zero();
  ClosestPoint best_where;
  for (int k = 0; k < 3; ++k) {
    const Vec3 e0 = v[k], e1 = v[(k + 1) % 3];
    const Vec3 e = e1 - e0;
    // Minimise G along the edge: convex in t; Newton with clamping.
    double t = std::clamp((a.centre - e0).dot(e) / e.squaredNorm(), 0.0, 1.0);
    for (int it = 0; it < 12; ++it) {
      const Gauge q = gauge(a, e0 + t * e, true);
      const double d1 = q.grad.dot(e), d2 = e.dot(q.hess * e);
      if (!(d2 > 0)) break;
      const double next = std::clamp(t - d1 / d2, 0.0, 1.0);
      if (std::abs(next - t) < 1e-12) { t = next; break; }
      t = next;
    }
    const double gq = gauge(a, e0 + t * e, false).g;
    if (gq < best) {
      best = gq;
      best_point = e0 + t * e;
      best_where.point = best_point;
      if (t <= 0.0) best_where.region = TriangleRegion::Vertex, best_where.local_index = k;
      else if (t >= 1.0) best_where.region = TriangleRegion::Vertex, best_where.local_index = (k + 1) % 3;
      else best_where.region = TriangleRegion::Edge, best_where.local_index = k;
    }
  }
  if (best >= 1.0) return SqResult::Apart;
  const Gauge q = gauge(a, best_point, false);
  if (q.grad.squaredNorm() == 0) return SqResult::Failed;
  const Vec3 out = q.grad.normalized();
  const double depth = superquadric_exit_distance(a, best_point, out, q.g, q.grad);
  g.normal = -out;
  g.overlap = depth;
  g.point = best_point + 0.5 * depth * out;
  where = best_where;
  return SqResult::Touching;
}

SuperquadricWarmStart warm_start_seen_from_other_grain(SuperquadricWarmStart w, const Vec3& xi, const Quat& qi,
                                                       const Vec3& xj, const Quat& qj) {
  if (!w.valid) return w;
  const Vec3 X = xj + qj * w.midway_body;
  w.midway_body = qi.conjugate() * (X - xi);
  w.lambda = 1.0 / w.lambda;
  const Vec3 plane = -(qj * w.plane_body.cast<double>());
  w.plane_body = (qi.conjugate() * plane).cast<float>();
  w.normal_body.setZero();
  return w;
}

}  // namespace drumroll::dem
