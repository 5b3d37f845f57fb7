// Oblique sphere-plane impacts. Gross sliding (tan(theta) >= 3.5 mu (1 + e)): the rebound
// tangential velocity is V_t - mu (1 + e) V_n and the spin 5/2 mu (1 + e) V_n / R (Maw, Barber
// & Fawcett 1976; Thornton 1997). Sticking, without tangential damping and with k_t = 2/7 k_n:
// the contact-point velocity oscillates at w_t = sqrt(3.5 k_t / m) and ends at
// V_t cos(w_t t_c), so V_t' = V_t (1 - (1 - cos(w_t t_c)) / 3.5).
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/world.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {

constexpr double kR = 0.6e-3, kRho = 1600, kVn = 0.05;

struct Rebound {
  double vt, spin;
  double contact_time;
};

Rebound impact(const ContactLaw& law, double vt) {
  Particles p;
  SphereSpec s;
  s.radius = kR, s.density = kRho;
  s.position = Vec3(0, kR + 1e-7, 0), s.velocity = Vec3(vt, -kVn, 0);
  p.add_sphere(s);
  const double m = p.props.mass[0];
  WorldSettings ws;
  ws.gravity = Vec3::Zero();
  ws.dt = kPi / std::sqrt(law.k_n / m) / 400;
  World w(std::move(p), {make_plane_wall(Vec3::Zero(), Vec3::UnitY())}, law, law, ws);
  w.initialize();
  bool touched = false;
  int steps = 0;
  for (int k = 0; k < 1000000; ++k) {
    w.step();
    const bool touching = w.wall_contacts() > 0;
    touched |= touching;
    steps += touching;
    if (touched && !touching) break;
  }
  return {w.particles().state.v[0].x(), w.particles().state.omega[0].z(), steps * ws.dt};
}

ContactLaw make_law(double e, double mu, bool clip, double tangential_damping) {
  ContactLaw law;
  law.k_n = 600, law.k_t = 600 * 2.0 / 7.0, law.restitution = e, law.friction = mu;
  law.clip_attractive = clip, law.tangential_damping_ratio = tangential_damping;
  return law;
}

}  // namespace

TEST_CASE("oblique impacts in gross sliding follow the Coulomb impulse", "[dem]") {
  // Clipped so that friction acts over the whole normal impulse (an unclipped dashpot pulls at
  // the very end, where the Coulomb limit is zero); unclipped at high e, where that tail is small.
  for (auto [e, clip] : {std::pair{0.5, true}, std::pair{0.9, true}, std::pair{0.95, false}}) {
    const double mu = 0.1;
    const double vt = 3.0 * 3.5 * mu * (1 + e) * kVn;
    const Rebound r = impact(make_law(e, mu, clip, 1.0), vt);
    INFO("e = " << e << (clip ? " clipped" : ""));
    CHECK(r.vt == Approx(vt - mu * (1 + e) * kVn).epsilon(0.01));
    // Rolling forward (+x) on a floor below means omega_z < 0.
    CHECK(-r.spin == Approx(2.5 * mu * (1 + e) * kVn / kR).epsilon(0.01));
  }
}

TEST_CASE("oblique impacts in the sticking regime follow the linear tangential spring", "[dem]") {
  const double e = 0.95, mu = 0.5;
  const ContactLaw law = make_law(e, mu, false, 0.0);
  const double vt = 0.3 * 3.5 * mu * kVn;  // well inside the sticking regime
  const Rebound r = impact(law, vt);
  const double m = kRho * 4.0 / 3.0 * kPi * std::pow(kR, 3);
  const double wt = std::sqrt(3.5 * law.k_t / m);
  const double w0 = std::sqrt(law.k_n / m);
  const double tc = kPi / (w0 * std::sqrt(1 - damping_ratio(law) * damping_ratio(law)));
  const double expected = vt * (1 - (1 - std::cos(wt * tc)) / 3.5);
  CHECK(r.contact_time == Approx(tc).epsilon(0.01));
  CHECK(r.vt == Approx(expected).epsilon(0.01));
  // The impulse that slows the centre spins the sphere: I dw = -R m dv.
  CHECK(-r.spin * 0.4 * kR == Approx(vt - r.vt).epsilon(0.02));
}
