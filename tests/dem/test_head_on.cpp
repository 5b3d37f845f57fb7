// Head-on impacts against the closed-form linear spring-dashpot: restitution, contact duration
// and maximum overlap, sphere-sphere and sphere-plane, with and without force clipping.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "dem/contact_closed_form.hpp"
#include "dem/world.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {

struct Impact {
  double restitution = 0, duration = 0, max_overlap = 0;
};

using Oscillator = LinearContactOscillator;

constexpr double kRadius = 0.6e-3, kDensity = 1600, kSpeed = 0.2;

ContactLaw law_with(double e, bool clip = false) {
  ContactLaw law;
  law.k_n = 600;
  law.k_t = 600 * 2.0 / 7.0;
  law.restitution = e;
  law.friction = 0.7;
  law.clip_attractive = clip;
  return law;
}

double sphere_mass() { return kDensity * 4.0 / 3.0 * kPi * std::pow(kRadius, 3); }

// Steps a world with one contact until it has opened again, measuring what the tests compare.
Impact measure(World& w, const std::function<double()>& normal_velocity, double v_in) {
  Impact out;
  w.initialize();
  int contact_steps = 0;
  bool touched = false;
  for (int k = 0; k < 2000000; ++k) {
    w.step();
    const bool touching = (w.pair_contacts() + w.wall_contacts()) > 0;
    double ov = 0;
    for (const auto& h : w.pair_history()) ov = std::max(ov, h.overlap);
    for (const auto& h : w.wall_list().history) ov = std::max(ov, h.overlap);
    out.max_overlap = std::max(out.max_overlap, ov);
    if (touching) touched = true, ++contact_steps;
    if (touched && !touching) break;
  }
  out.duration = contact_steps * w.dt();
  out.restitution = normal_velocity() / v_in;
  return out;
}

}  // namespace

TEST_CASE("head-on sphere-sphere impacts rebound with the configured restitution", "[dem]") {
  for (double e : {0.1, 0.5, 0.75, 0.95}) {
    const ContactLaw law = law_with(e);
    const double m_eff = 0.5 * sphere_mass();
    const Oscillator osc(law, m_eff);
    Particles p;
    SphereSpec a, b;
    a.radius = b.radius = kRadius, a.density = b.density = kDensity;
    a.position = Vec3(-kRadius - 1e-6, 0, 0), b.position = Vec3(kRadius + 1e-6, 0, 0);
    a.velocity = Vec3(kSpeed / 2, 0, 0), b.velocity = Vec3(-kSpeed / 2, 0, 0);
    p.add_sphere(a), p.add_sphere(b);
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.dt = osc.duration() / 200;  // 200 steps per contact
    World w(std::move(p), {}, law, law, ws);
    const Impact m = measure(w, [&] {
      const auto& v = w.particles().state.v;
      const auto& id = w.particles().props.id;
      return (id[0] == 1 ? 1 : -1) * (v[0].x() - v[1].x());
    }, kSpeed);
    INFO("e = " << e << ": measured " << m.restitution);
    CHECK(m.restitution == Approx(e).epsilon(0.01));
    CHECK(m.duration == Approx(osc.duration()).epsilon(0.01));
    CHECK(m.max_overlap == Approx(osc.max_overlap(kSpeed)).epsilon(0.01));
  }
}

TEST_CASE("head-on sphere-plane impacts rebound with the configured restitution", "[dem]") {
  for (bool clip : {false, true}) {
    for (double e : {0.1, 0.5, 0.75, 0.95}) {
      const ContactLaw law = law_with(e, clip);
      const Oscillator osc(law_with(e), sphere_mass());  // unclipped closed form
      Particles p;
      SphereSpec a;
      a.radius = kRadius, a.density = kDensity;
      a.position = Vec3(0, kRadius + 1e-6, 0), a.velocity = Vec3(0, -kSpeed, 0);
      p.add_sphere(a);
      WorldSettings ws;
      ws.gravity = Vec3::Zero();
      ws.dt = osc.duration() / (clip ? 1000 : 200);  // a clipped contact ends early: resolve it finer
      World w(std::move(p), {make_plane_wall(Vec3::Zero(), Vec3::UnitY())}, law, law, ws);
      const Impact m = measure(w, [&] { return w.particles().state.v[0].y(); }, kSpeed);
      INFO("e = " << e << (clip ? " (clipped)" : "") << ": measured " << m.restitution);
      CHECK(m.restitution == Approx(e).epsilon(0.01));
      if (!clip) {  // the closed forms below are those of the unclipped oscillator
        CHECK(m.duration == Approx(osc.duration()).epsilon(0.01));
        CHECK(m.max_overlap == Approx(osc.max_overlap(kSpeed)).epsilon(0.01));
      }
    }
  }
}

namespace {
// Restitution of the clipped oscillator in closed form. x'' + 2 zeta x' + x = 0, x(0) = 0,
// x'(0) = 1: x = exp(-zeta t) sin(w t) / w with w = sqrt(1 - zeta^2) (sinh and sqrt(zeta^2 - 1)
// when overdamped). The force x + 2 zeta x' vanishes first where tan(w t) = 2 zeta w / (2 zeta^2 - 1)
// (tanh when overdamped), before x does; the rebound speed is -x' there.
double clipped_restitution_closed_form(double zeta) {
  if (zeta < 1) {
    const double w = std::sqrt(1 - zeta * zeta), wt = std::atan2(2 * zeta * w, 2 * zeta * zeta - 1);
    return -std::exp(-zeta * wt / w) * (std::cos(wt) - zeta / w * std::sin(wt));
  }
  const double w = std::sqrt(zeta * zeta - 1), wt = std::atanh(2 * zeta * w / (2 * zeta * zeta - 1));
  return -std::exp(-zeta * wt / w) * (std::cosh(wt) - zeta / w * std::sinh(wt));
}
}  // namespace

TEST_CASE("the clipped model's restitution is the closed form's, and its damping is re-derived to keep e", "[dem]") {
  // clipped_restitution integrates the oscillator (RK4, step 1e-4, the crossing interpolated
  // linearly): its error is of order the step squared, 1e-8.
  for (double zeta : {0.01, 0.05, 0.1, 0.25, 0.5, 0.7, 0.9, 0.99, 1.01, 1.2, 2.0, 3.0}) {
    INFO("zeta = " << zeta);
    CHECK(clipped_restitution(zeta) == Approx(clipped_restitution_closed_form(zeta)).margin(1e-7).epsilon(0));
  }
  for (double e : {0.1, 0.5, 0.75, 0.95}) {
    const double zeta = damping_ratio_for_clipped_restitution(e);
    INFO("e = " << e << ": zeta = " << zeta);
    CHECK(clipped_restitution_closed_form(zeta) == Approx(e).margin(1e-7).epsilon(0));
    CHECK(zeta > damping_ratio_for_restitution(e));  // clipping alone would raise e
  }
}
