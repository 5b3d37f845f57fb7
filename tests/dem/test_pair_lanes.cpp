// The pair loops solve their live pairs in SIMD lanes (pair_lanes.hpp). Every lane must give
// what sphere_sphere() + contact_force() give for the same pair, or contact_force() alone for a
// given geometry (as super-quadric pairs have it): the force, both
// torques, the three losses and the history kept, over sticking and sliding contacts, fresh and
// old ones, the clipped law and frictionless and very rough grains. The lanes do the same
// arithmetic with selects instead of branches; only the compiler's fusing of multiply-adds may
// differ, so the tolerance is a few ulps of each quantity's scale.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "dem/contact_force.hpp"
#include "dem/sphere_geometry.hpp"
#include "dem/pair_lanes.hpp"
#include "dem/world.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {

struct Grain {
  Vec3 x, v, w, v_end, w_end;
  double r, inv_m;
};

struct Expected {
  bool touching = false;
  Vec3 force = Vec3::Zero(), torque_i = Vec3::Zero(), torque_j = Vec3::Zero(), spring = Vec3::Zero();
  double e_normal = 0, e_tangential = 0, e_sliding = 0, overlap = 0, damping = 0;
  bool sliding = false;
};

// What the scalar contact law (the one walls use) gives for pair (a, b) touching with geometry g.
Expected scalar_law(const LawTerms& law, double dt, const Grain& a, const Grain& b, const ContactGeometry& g,
                    Vec3 spring, double damping) {
  Expected out;
  out.touching = true;
  const Vec3 arm_i = g.point - a.x, arm_j = g.point - b.x;
  const Vec3 v_half = a.v + a.w.cross(arm_i) - b.v - b.w.cross(arm_j);
  const Vec3 v_end = a.v_end + a.w_end.cross(arm_i) - b.v_end - b.w_end.cross(arm_j);
  if (damping == 0.0) damping = normal_damping(law, 1.0 / (a.inv_m + b.inv_m));
  const ContactResult c = contact_force(law, g, v_half, v_end, damping, dt, spring);
  out.force = c.force;
  out.torque_i = arm_i.cross(c.force), out.torque_j = arm_j.cross(c.force);
  out.e_normal = c.e_normal, out.e_tangential = c.e_tangential, out.e_sliding = c.e_sliding;
  out.spring = spring, out.overlap = g.overlap, out.damping = damping;
  out.sliding = c.e_sliding != 0.0;
  return out;
}

// The same with the spheres' own geometry, sphere_sphere().
Expected scalar_pair(const LawTerms& law, double dt, const Grain& a, const Grain& b, Vec3 spring,
                     double damping) {
  ContactGeometry g;
  if (!sphere_sphere(a.x, a.r, b.x, b.r, g)) return Expected{};
  return scalar_law(law, dt, a, b, g, spring, damping);
}

void put(double (&lane)[3][kPairLanes], int l, const Vec3& v) {
  for (int d = 0; d < 3; ++d) lane[d][l] = v[d];
}
Vec3 get(const double (&lane)[3][kPairLanes], int l) {
  return Vec3(lane[0][l], lane[1][l], lane[2][l]);
}

}  // namespace

TEST_CASE("Pairs in lanes match the scalar contact law", "[dem]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double scale) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * scale; };
  const double r = 0.6e-3, dt = 5e-6;

  LawTerms base{ContactLaw{}};
  LawTerms clipped = base, frictionless = base, rough = base;
  clipped.floor = 0.0;  // the clipped law
  clipped.zeta = 1.2;   // strong enough that the clip is reached
  frictionless.mu = 0.0;
  rough.mu = 2.0;

  int touching = 0, sliding = 0, sticking = 0, apart = 0, clipped_steps = 0;
  // Lane l of `lanes` against the scalar law's e (normal: the contact normal it used).
  auto check = [&](const LawTerms& law, const PairLanes& lanes, int l, const Expected& e, const Vec3& spring_before,
                   const Vec3& normal) {
    // Scales: the elastic normal force (a clipped contact's force can round to zero on one
    // path and not the other), its lever arm, and the work it does over a step.
    const double f_scale = std::max(e.force.norm(), law.k_n * e.overlap);
    clipped_steps += law.floor == 0.0 && std::abs(e.force.dot(normal)) <= 1e-12 * f_scale;
    const double t_scale = f_scale * 2 * r, e_scale = f_scale * 1e-5;
    CHECK((get(lanes.force, l) - e.force).norm() <= 1e-12 * f_scale);
    CHECK((get(lanes.torque_i, l) - e.torque_i).norm() <= 1e-12 * t_scale);
    CHECK((get(lanes.torque_j, l) - e.torque_j).norm() <= 1e-12 * t_scale);
    CHECK((get(lanes.spring, l) - e.spring).norm() <= 1e-12 * (e.spring.norm() + spring_before.norm() + e.overlap));
    CHECK(std::abs(lanes.e_normal[l] - e.e_normal) <= 1e-12 * e_scale + 1e-12 * std::abs(e.e_normal));
    CHECK(std::abs(lanes.e_tangential[l] - e.e_tangential) <= 1e-12 * e_scale + 1e-12 * std::abs(e.e_tangential));
    CHECK(std::abs(lanes.e_sliding[l] - e.e_sliding) <= 1e-10 * e_scale + 1e-10 * std::abs(e.e_sliding));
    // The overlap is r_i + r_j less the distance: its round-off is that of an O(r) number
    // (1e-14 r is ~30 units in the last place of the distance), not of the overlap itself.
    CHECK(std::abs(lanes.overlap[l] - e.overlap) <= 1e-12 * e.overlap + 1e-14 * r);
    CHECK(lanes.damping[l] == Approx(e.damping).epsilon(1e-14));
  };
  for (const LawTerms* law : {&base, &clipped, &frictionless, &rough}) {
    for (int round = 0; round < 200; ++round) {
      PairLanes lanes;
      Grain a[kPairLanes], b[kPairLanes];
      Vec3 spring[kPairLanes];
      double damping[kPairLanes];
      for (int l = 0; l < kPairLanes; ++l) {
        a[l] = {vec(0.05), vec(0.5), vec(500.0), vec(0.5), vec(500.0), r * (1.0 + 0.5 * u(rng)), 1.0 / 1.45e-6};
        b[l] = a[l];
        b[l].v = vec(0.5), b[l].w = vec(500.0), b[l].v_end = vec(0.5), b[l].w_end = vec(500.0);
        b[l].r = r * (1.0 + 0.5 * u(rng)), b[l].inv_m = 1.0 / (2e-6 * (1.5 + u(rng)));
        // Centre distance from 0.97 to 1.03 of the radii's sum: most pairs overlap by up to 3 %.
        const double gap = (a[l].r + b[l].r) * (0.995 + 0.035 * u(rng));
        b[l].x = a[l].x - vec(1.0).normalized() * gap;
        // Springs: none (a fresh contact), small (sticking) or beyond the Coulomb cap (sliding).
        const int kind = round % 3;
        spring[l] = kind == 0 ? Vec3(Vec3::Zero()) : vec(kind == 1 ? 1e-7 : 1e-4);
        damping[l] = (round % 2 == 0) ? 0.0 : normal_damping(*law, 1.0 / (a[l].inv_m + b[l].inv_m));
        put(lanes.xi, l, a[l].x), put(lanes.xj, l, b[l].x);
        put(lanes.vi, l, a[l].v), put(lanes.wi, l, a[l].w), put(lanes.vj, l, b[l].v), put(lanes.wj, l, b[l].w);
        put(lanes.vi_end, l, a[l].v_end), put(lanes.wi_end, l, a[l].w_end);
        put(lanes.vj_end, l, b[l].v_end), put(lanes.wj_end, l, b[l].w_end);
        lanes.ri[l] = a[l].r, lanes.rj[l] = b[l].r, lanes.inv_mi[l] = a[l].inv_m, lanes.inv_mj[l] = b[l].inv_m;
        put(lanes.spring, l, spring[l]);
        lanes.damping[l] = damping[l];
      }
      // The same pairs with a given geometry (as super-quadrics have it): the spheres' own,
      // tilted, shifted and deepened, so that it is not what the sphere kernel would compute.
      PairLanes given = lanes;
      ContactGeometry tilted[kPairLanes];
      for (int l = 0; l < kPairLanes; ++l) {
        ContactGeometry& g = tilted[l];
        given.touching[l] = sphere_sphere(a[l].x, a[l].r, b[l].x, b[l].r, g);
        g.normal = (g.normal + vec(0.2)).normalized();
        g.point += vec(0.2 * r);
        g.overlap *= 1.3;
        put(given.normal, l, g.normal), put(given.point, l, g.point);
        given.overlap[l] = g.overlap;
      }
      solve_sphere_pairs(*law, dt, lanes);
      solve_pairs_at_contacts(*law, dt, given);
      for (int l = 0; l < kPairLanes; ++l) {
        const Expected e = scalar_pair(*law, dt, a[l], b[l], spring[l], damping[l]);
        REQUIRE((lanes.touching[l] != 0) == e.touching);
        REQUIRE((given.touching[l] != 0) == e.touching);
        if (!e.touching) {
          ++apart;
          continue;
        }
        ++touching;
        (e.sliding ? sliding : sticking) += 1;
        check(*law, lanes, l, e, spring[l], (a[l].x - b[l].x).normalized());
        check(*law, given, l, scalar_law(*law, dt, a[l], b[l], tilted[l], spring[l], damping[l]), spring[l],
              tilted[l].normal);
      }
    }
  }
  // The random pairs must have exercised every branch the lanes replace.
  CHECK(apart > 100);
  CHECK(sliding > 500);
  CHECK(sticking > 500);
  CHECK(touching > 3000);
  CHECK(clipped_steps > 50);
}

namespace {

// A cloud of spheres in free space on a jittered lattice, a little wider than touching, with
// random velocities: within a few hundred steps pairs collide, stick, slide and come apart.
// With `with_superquadric` one super-quadric rests far from it, which sends the whole world
// through the loop of mixed shapes (screening pass, then the law in lanes on given geometries)
// instead of the sphere loop.
EnergyTotals collide_cloud(bool with_superquadric) {
  const double r = 0.6e-3;
  Particles p;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      for (int c = 0; c < 6; ++c) {
        SphereSpec s;
        s.radius = r * (1.0 + 0.1 * u(rng)), s.density = 1600;
        s.position = Vec3(a, b, c) * 2.1 * r + Vec3(u(rng), u(rng), u(rng)) * 0.05 * r;
        s.velocity = Vec3(u(rng), u(rng), u(rng)) * 0.2;
        s.angular_velocity = Vec3(u(rng), u(rng), u(rng)) * 200.0;
        p.add_sphere(s);
      }
  if (with_superquadric) {
    SuperquadricSpec q;
    q.half_axes = Vec3(0.8e-3, 0.6e-3, 0.5e-3), q.blockiness = 3, q.density = 1600;
    q.position = Vec3(-0.02, 0, 0);  // 20 mm from the cloud: never within reach in 4 ms
    p.add_superquadric(q);
  }
  ContactLaw law;
  law.restitution = 0.99;  // little damping: contacts open with their springs loaded (released energy 3 % of sliding)
  WorldSettings ws;
  ws.gravity = Vec3::Zero();
  ws.dt = 5e-6;
  World w(std::move(p), {}, law, law, ws);
  w.initialize();
  for (int k = 0; k < 800; ++k) w.step();
  return w.energy();
}

}  // namespace

TEST_CASE("A sphere bed loses the same energy through the sphere loop as through the mixed-shape loop", "[dem]") {
  // The lanes' results reach the grains through each loop's own bookkeeping (the spring
  // released when a contact opens, the halves of each loss): the two loops must agree channel by
  // channel. They differ only by round-off, which the collisions amplify over the run.
  const EnergyTotals lanes = collide_cloud(false), mixed = collide_cloud(true);
  INFO("sliding " << lanes.dissipated[kSlidingPP] << " vs " << mixed.dissipated[kSlidingPP] << " J");
  CHECK(mixed.dissipated[kSlidingPP] > 0.05 * mixed.dissipated_total());  // contacts slid and opened
  for (int c : {kNormalDashpotPP, kTangentialDashpotPP, kSlidingPP})
    CHECK(lanes.dissipated[c] == Approx(mixed.dissipated[c]).epsilon(1e-6));
  CHECK(lanes.kinetic_translational == Approx(mixed.kinetic_translational).epsilon(1e-6));
  CHECK(lanes.kinetic_rotational == Approx(mixed.kinetic_rotational).epsilon(1e-6));
}
