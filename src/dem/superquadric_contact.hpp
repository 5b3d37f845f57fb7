#pragma once
// Contact detection for super-quadric grains, |x/a|^n + |y/b|^n + |z/c|^n <= 1 in the body frame.
//
// Shape function: the gauge G(y) = (sum |y_i / a_i|^n)^(1/n), homogeneous of degree one (G = 1 on
// the surface, G < 1 inside), which keeps Newton well conditioned for blocky shapes.
//
// Grain-grain: the midway-point method of Podlozhnyuk, Pirker & Kloss, "Efficient implementation
// of superquadric particles in Discrete Element Method within an open-source framework", Comp.
// Part. Mech. 4 (2017) 101-118. The midway point X solves
//     grad G_A(X) + lambda grad G_B(X) = 0,   G_A(X) = G_B(X)    (lambda > 0),
// i.e. it minimises max(G_A, G_B): the grains overlap iff G_A(X) < 1. The contact normal is the
// common normal at X; the surface points of A and B on the normal line through X bound the
// overlap, and the contact point is their midpoint. Newton on the bordered system, warm-started
// from the last step's midway point (stored in A's body frame); a damped Newton with
// backtracking is the fallback; a solve that still fails is counted, never returned as NaN.
// For two spheres (n = 2, a = b = c) this is exactly the sphere contact of sphere_geometry.hpp.
//
// Grain-wall: planes and end caps use the closed-form support point; the inside of a cylinder
// iterates the support point towards the farthest point from the axis; triangles test the face
// (support point), then edges (minimum of G along the segment) and vertices (G at the vertex).
#include <algorithm>

#include "dem/contact_geometry.hpp"
#include "dem/contact_lists.hpp"
#include "dem/math.hpp"
#include "dem/particles.hpp"
#include "dem/triangle_mesh.hpp"

namespace drumroll::dem {

// A grain prepared for contact tests. The reciprocals are taken once here: a pair's solve
// evaluates its shape function about four times, each needing 1/a_i and 1/n. Three cache lines,
// aligned: the pair screening fetches a partner's lines ahead and reads its centre, bounding
// radius and kind from the first, not from three particle arrays (a line each).
struct alignas(64) SqBody {
  SqBody() = default;
  SqBody(const Vec3& c, const Mat3& r, const Vec3& h, double blockiness, double bound_radius, bool is_sphere)
      : centre(c), bound(bound_radius), sphere(is_sphere), rotation(r), half_axes(h), inv_half_axes(h.cwiseInverse()),
        n(blockiness), inv_n(1.0 / blockiness) {}
  Vec3 centre = Vec3::Zero();
  double bound = 0;  // bounding radius
  bool sphere = false;
  Mat3 rotation = Mat3::Identity();  // body -> world
  Vec3 half_axes = Vec3::Ones();
  Vec3 inv_half_axes = Vec3::Ones();
  double n = 2, inv_n = 0.5;
};
static_assert(sizeof(SqBody) == 192);

inline SqBody superquadric_body(const Particles& p, std::size_t i) {
  return SqBody(p.state.x[i], p.state.q[i].toRotationMatrix(), p.props.half_axes[i], p.props.blockiness[i],
                p.props.bound_radius[i], p.props.shape[i] == ShapeKind::Sphere);
}

struct SuperquadricWarmStart {
  Vec3 midway_body = Vec3::Zero();  // last midway point in the lower-index grain's body frame
  double lambda = 1.0;
  // Apart: a lower bound on the distance between the two grains [m]. It shrinks with the
  // grains' motion; while positive no solve is needed. Touching: minus the last overlap, for
  // carry_superquadric_contact, which so finds it in the line the screening has already
  // fetched: the pair's history, loaded there for its overlap, missed the cache while few pairs
  // touched.
  double slack = 0.0;
  // The last solve's separating direction (common normal, from the higher-index grain into the
  // lower-index one) in the lower-index grain's body frame, kept while the pair is apart; zero
  // otherwise. Any direction tests separation exactly (support points), so single precision is
  // enough.
  Eigen::Vector3f plane_body = Eigen::Vector3f::Zero();
  bool valid = false;
  // While the pair touches, the last exact solve's geometry, for carry_superquadric_contact: the
  // normal in the lower-index grain's body frame (zero if there is none to carry), the contact
  // point's offset along it from the midway point, how many steps it has been carried since,
  // and how far the grains' surfaces may have moved against each other meanwhile [m].
  std::uint8_t carried_steps = 0;
  Eigen::Vector3f normal_body = Eigen::Vector3f::Zero();
  float point_shift = 0;
  float carried_motion = 0;
};

// A pair's warm start after a neighbour-list rebuild swapped which of its grains has the lower
// index (the grains were re-sorted): the midway point and the separating direction move from the
// other grain's body frame into the new lower-index grain's (i), the direction reversed; a
// carried contact normal is dropped (the next step solves the pair). xi, qi, xj, qj: the grains'
// centres and orientations now.
SuperquadricWarmStart warm_start_seen_from_other_grain(SuperquadricWarmStart w, const Vec3& xi, const Quat& qi,
                                                       const Vec3& xj, const Quat& qj);

// One grain's motion over a step: centre, its velocity and angular velocity over the step (the
// drift's v(n+1/2) and the rotation's omega), bounding radius.
struct StepMotion {
  Vec3 centre, v, omega;
  double bound;
};

// Bound on how much the distance between grains a and b can have shrunk over a step dt. Seen from
// a's frame, b's points moved by (v_b - v_a - w_a x d) dt + (w_b - w_a) x r dt (d = c_b - c_a,
// |r| <= bound_b) plus second-order terms of the finite rotations and of the angular velocity's
// change within the step (each below |w|^2 dt^2 per unit of lever arm; covered twice over); seen
// from b's frame likewise. A pair turning together, as the whole fill does while it rolls with its
// container, so loses only what its relative motion costs. The cruder bound every point of each
// grain moves at most |v| dt + |w| dt bound relative to the other's centre (with the spin twice,
// for the angular velocity's change) also holds; the smallest of the three is returned.
inline double separation_loss(const StepMotion& a, const StepMotion& b, double dt) {
  const Vec3 d = b.centre - a.centre, dv = b.v - a.v, dw = b.omega - a.omega;
  const double turn = dw.norm();
  const double seen_from_a = (dv - a.omega.cross(d)).norm() + turn * b.bound;
  const double seen_from_b = (dv - b.omega.cross(d)).norm() + turn * a.bound;
  // d is the separation at the step's end; its change over the step, dv dt, turns with w too.
  const double second_order =
      2.0 * dt * ((a.omega.squaredNorm() + b.omega.squaredNorm()) * (d.norm() + a.bound + b.bound) +
                  (a.omega.norm() + b.omega.norm()) * dv.norm());
  const double each_spinning = dv.norm() + 2.0 * (a.omega.norm() * a.bound + b.omega.norm() * b.bound);
  return dt * std::min(std::min(seen_from_a, seen_from_b) + second_order, each_spinning);
}

enum class SqResult { Apart, Touching, Failed };

// How long a touching pair's geometry may be carried instead of solved (0 steps: solve every
// step), and the relative motion of its surfaces, as a fraction of the smaller bounding radius,
// after which it is solved again.
struct CarryLimits {
  int steps = 0;
  double motion = 0;
};
// Carried geometry: the last exact solve's normal and contact point move with grain a; the
// overlap changes by the normal relative velocity at the point times dt (so the elastic energy
// changes by the normal force's work over the step, to first order). What is neglected is
// second order in the relative motion s since the exact solve: ~ kappa s^2 / 2 in the overlap and
// ~ kappa s in the normal (kappa the surfaces' curvature). Returns false, touching nothing,
// when the pair must be solved: apart at the last step (warm.slack not negative), no geometry
// kept, carried limits.steps times already, moved further than limits.motion, or the carried
// overlap no longer positive. The last step's overlap is -warm.slack; ma, mb: this step's
// motions (the drift velocities).
bool carry_superquadric_contact(const SqBody& a, const SqBody& b, const StepMotion& ma, const StepMotion& mb,
                                double dt, const CarryLimits& limits, SuperquadricWarmStart& warm, ContactGeometry& g);

// Gauge value, gradient and (optionally) Hessian at the world point x.
struct Gauge {
  double g = 0;
  Vec3 grad = Vec3::Zero();
  Mat3 hess = Mat3::Zero();
};
Gauge gauge(const SqBody& b, const Vec3& x, bool with_hessian);
// Both grains' gauges at one point, as gauge() gives them (the n-th roots taken together).
void gauge_pair(const SqBody& a, const SqBody& b, const Vec3& x, bool with_hessian, Gauge& ga, Gauge& gb);

// Support point in the body frame: the surface point farthest along body direction d.
Vec3 superquadric_support(const Vec3& half_axes, double n, const Vec3& d);

// How far apart the planes normal to `normal` (unit, world, pointing from b towards a) that
// touch a from below and b from above are: a lower bound on the grains' distance if positive,
// exact up to round-off for any direction (no iteration: two support points).
double plane_gap(const SqBody& a, const SqBody& b, const Vec3& normal);

// A against B; on Touching, g.normal points from B into A. It is the three stages below in turn.
SqResult superquadric_pair(const SqBody& a, const SqBody& b, SuperquadricWarmStart& warm, ContactGeometry& g);

// The stages of superquadric_pair, for callers that solve many pairs together
// (superquadric_pair_lanes.hpp). Screening settles the pairs that need no solve (bounding spheres,
// the kept separating plane, the oriented boxes) and says how the rest start: from last step's
// midway point (Warm, with X and lambda set) or from the line of centres (Cold).
enum class SqScreen { Apart, Warm, Cold };
SqScreen screen_superquadric_pair(const SqBody& a, const SqBody& b, SuperquadricWarmStart& warm, Vec3& X,
                                  double& lambda);
// A warm start is accepted after a Newton step below this fraction of the smaller bounding radius
// with the residual below it as well; a cold one after 1e-6.
constexpr double kWarmAccept = 1e-3;
// Newton from (X, lambda) for a Warm screen, from the line of centres for a Cold one or when the
// warm solve fails; then the finish below.
SqResult solve_superquadric_pair(const SqBody& a, const SqBody& b, SuperquadricWarmStart& warm, SqScreen screen,
                                 Vec3 X, double lambda, ContactGeometry& g);
// From the converged midway point X (with lambda and both gauges there, their Hessians at the
// point of the last Newton step): the warm start kept for next step, and either the separating
// plane (Apart) or the contact geometry (Touching). (Defined with the lane version it runs on,
// superquadric_pair_lanes.cpp.)
SqResult finish_superquadric_pair(const SqBody& a, const SqBody& b, SuperquadricWarmStart& warm, const Vec3& X,
                                  double lambda, const Gauge& ga, const Gauge& gb, ContactGeometry& g);

// Solves G(x0 + t dir) = 1 for t >= 0 where G(x0) = g0 < 1, with gradient grad0 and curvature
// curv = dir.H.dir there (dir a unit vector). The second-order guess starts Newton within
// ~(t / size)^2 t of the root, so one correction is usually all it takes. Newton runs on
// F = G^n, which has the same root: F is convex along the line, so Newton overshoots at most
// once; a bracket guards it.
// trust_guess: g0 and grad0 come from the converged midway solve (g0 to second order in its last
// step), so a guess shorter than kTrustedExit of the grain is the root to within ~1e-5 of itself
// (paper scene, 10^7 exits: mean 3e-8, worst 1.2e-5) and the check, one shape evaluation, is
// skipped. With g0 only to first order the guess was off by up to 2e-3 of itself.
constexpr double kTrustedExit = 3e-3;
double superquadric_exit_distance(const SqBody& b, const Vec3& x0, const Vec3& dir, double g0, const Vec3& grad0,
                                  double curv = 0.0, bool trust_guess = false);
SqResult superquadric_plane(const SqBody& a, const Vec3& origin, const Vec3& normal, ContactGeometry& g);
// warm (optional, in/out): the support iteration starts from it and leaves in it where this
// step's farthest point is, touching or not, or "not known" when the grain is out of reach;
// also the grain's farthest distance from the axis (-1 if the search did not settle; the
// caller adds where the grain was, for side_out_of_reach).
SqResult superquadric_cylinder_side(const SqBody& a, const Vec3& origin, const Vec3& axis, double radius,
                                    double half_length, ContactGeometry& g, CylinderSideWarmStart* warm = nullptr);
// True if a grain of bounding radius `bound`, now at centre_local with orientation turn_local
// in the cylinder's frame (axis z through the origin), cannot reach `radius`: since its farthest
// distance from the axis was warm.farthest no point of it has moved by more than
// |centre - warm.centre_local| + 2 |turn - warm.turn_local| bound, and the farthest distance
// moves by no more than the points do.
bool side_out_of_reach(const CylinderSideWarmStart& warm, const Vec3& centre_local, const Quat& turn_local,
                       double bound, double radius);
SqResult superquadric_cylinder_cap(const SqBody& a, const Vec3& origin, const Vec3& axis, double radius,
                                   double half_length, int side, ContactGeometry& g);
// Two-sided triangle; `where` reports the region the contact lies in (for shared-feature rules).
SqResult superquadric_triangle(const SqBody& a, const Vec3& p0, const Vec3& p1, const Vec3& p2,
                               ContactGeometry& g, ClosestPoint& where);

// Oriented-box rejection (separating-axis test) before any exact test.
bool obb_overlap(const SqBody& a, const SqBody& b);

}  // namespace drumroll::dem
