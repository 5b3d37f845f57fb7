// The closed-form checks of the test suite in one table, each measured at two steps: the tests'
// fine step and the production default (0.05 of the critical step), so a user sees both the
// model's exactness and what the default step costs in accuracy.
//   ./build/analytic_checks [--out validation/report/analytic_checks.md]
#include <CLI/CLI.hpp>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "coupling/motion_factory.hpp"
#include "dem/contact_closed_form.hpp"
#include "dem/time_step.hpp"
#include "dem/world.hpp"
#include "run/scene.hpp"
#include "scenario/scenario.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {

constexpr double kR = 0.6e-3, kRho = 1600, kG = 9.81;

ContactLaw law_with(double e, double mu = 0.7, bool clip = false) {
  ContactLaw law;
  law.k_n = 600, law.k_t = 600 * 2.0 / 7.0, law.restitution = e, law.friction = mu, law.clip_attractive = clip;
  return law;
}

Particles one_sphere(const Vec3& x, const Vec3& v) {
  Particles p;
  SphereSpec s;
  s.radius = kR, s.density = kRho, s.position = x, s.velocity = v;
  p.add_sphere(s);
  return p;
}

double critical_step(const Particles& p, const ContactLaw& law) { return step_limits(p, law, law).critical; }

// Steps until the single contact has opened again; returns steps in contact and the max overlap.
void through_contact(World& w, int& steps, double& max_overlap) {
  w.initialize();
  bool touched = false;
  steps = 0, max_overlap = 0;
  for (int k = 0; k < 2000000; ++k) {
    w.step();
    const bool touching = w.pair_contacts() + w.wall_contacts() > 0;
    for (const auto& h : w.pair_history()) max_overlap = std::max(max_overlap, h.overlap);
    for (const auto& h : w.wall_list().history) max_overlap = std::max(max_overlap, h.overlap);
    if (touching) touched = true, ++steps;
    if (touched && !touching) return;
  }
}

struct Row {
  std::string check, quantity;
  double expected, fine, coarse;  // closed form; measured at the fine and the default step
  std::string fine_step, coarse_step;
};

std::string pct(double measured, double expected) {
  std::ostringstream o;
  o << std::showpos << std::setprecision(2) << std::fixed << 100 * (measured - expected) / expected << " %";
  return o.str();
}

std::string g4(double v) {
  std::ostringstream o;
  o << std::setprecision(5) << v;
  return o.str();
}

// Head-on impacts: sphere-sphere (m* = m/2) and sphere-plane (m* = m).
void head_on(std::vector<Row>& rows, bool plane) {
  for (double e : {0.1, 0.5, 0.75, 0.95}) {
    const ContactLaw law = law_with(e);
    const double v0 = 0.2;
    double measured[2][3];
    std::string steps_label[2];
    for (int coarse = 0; coarse < 2; ++coarse) {
      Particles p;
      SphereSpec a;
      a.radius = kR, a.density = kRho;
      if (plane) {
        a.position = Vec3(0, kR + 1e-7, 0), a.velocity = Vec3(0, -v0, 0);
        p.add_sphere(a);
      } else {
        SphereSpec b = a;
        a.position = Vec3(-kR - 1e-7, 0, 0), a.velocity = Vec3(v0 / 2, 0, 0);
        b.position = Vec3(kR + 1e-7, 0, 0), b.velocity = Vec3(-v0 / 2, 0, 0);
        p.add_sphere(a), p.add_sphere(b);
      }
      const LinearContactOscillator osc(law, plane ? p.props.mass[0] : 0.5 * p.props.mass[0]);
      WorldSettings ws;
      ws.gravity = Vec3::Zero();
      ws.dt = coarse ? 0.05 * critical_step(p, law) : osc.duration() / 200;
      std::vector<Wall> walls;
      if (plane) walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitY()));
      World w(std::move(p), walls, law, law, ws);
      int steps;
      double overlap;
      through_contact(w, steps, overlap);
      const auto& v = w.particles().state.v;
      measured[coarse][0] = plane ? v[0].y() / v0 : (v[1].x() - v[0].x()) / v0;
      measured[coarse][1] = steps * ws.dt;
      measured[coarse][2] = overlap;
      steps_label[coarse] = std::to_string(static_cast<int>(std::lround(osc.duration() / ws.dt))) + " steps/contact";
      if (coarse == 0) {
        const double expected[3] = {e, osc.duration(), osc.max_overlap(v0)};
        const char* names[3] = {"restitution", "contact duration [s]", "max overlap [m]"};
        for (int q = 0; q < 3; ++q) rows.push_back({std::string(plane ? "sphere-plane" : "sphere-sphere") + " head-on, e = " + g4(e), names[q], expected[q], 0, 0, "", ""});
      }
    }
    for (int q = 0; q < 3; ++q) {
      Row& r = rows[rows.size() - 3 + static_cast<std::size_t>(q)];
      r.fine = measured[0][q], r.coarse = measured[1][q], r.fine_step = steps_label[0], r.coarse_step = steps_label[1];
    }
  }
}

// Oblique impact in gross sliding: V_t' = V_t - mu (1 + e) V_n, spin 5/2 mu (1 + e) V_n / R.
void oblique(std::vector<Row>& rows) {
  const double e = 0.5, mu = 0.1, vn = 0.05, vt = 3.0 * 3.5 * mu * (1 + e) * vn;
  const ContactLaw law = law_with(e, mu, true);
  double out[2][2];
  std::string label[2];
  for (int coarse = 0; coarse < 2; ++coarse) {
    Particles p = one_sphere(Vec3(0, kR + 1e-7, 0), Vec3(vt, -vn, 0));
    const double m = p.props.mass[0];
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.dt = coarse ? 0.05 * critical_step(p, law) : kPi / std::sqrt(law.k_n / m) / 400;
    label[coarse] = g4(ws.dt) + " s";
    World w(std::move(p), {make_plane_wall(Vec3::Zero(), Vec3::UnitY())}, law, law, ws);
    int steps;
    double overlap;
    through_contact(w, steps, overlap);
    out[coarse][0] = w.particles().state.v[0].x();
    out[coarse][1] = -w.particles().state.omega[0].z();
  }
  rows.push_back({"oblique sphere-plane, gross sliding (e 0.5, mu 0.1, clipped)", "rebound V_t [m/s]", vt - mu * (1 + e) * vn, out[0][0], out[1][0], label[0], label[1]});
  rows.push_back({"oblique sphere-plane, gross sliding (e 0.5, mu 0.1, clipped)", "spin [rad/s]", 2.5 * mu * (1 + e) * vn / kR, out[0][1], out[1][1], label[0], label[1]});
}

// A sphere on an incline: rolling at 5/7 g sin(theta) below atan(3.5 mu), slipping above.
void incline(std::vector<Row>& rows) {
  for (auto [deg, mu] : {std::pair{20.0, 0.3}, std::pair{40.0, 0.1}}) {
    const double th = deg * kPi / 180;
    const bool rolls = std::tan(th) < 3.5 * mu;
    const ContactLaw law = law_with(0.75, mu);
    double a[2];
    std::string label[2];
    for (int coarse = 0; coarse < 2; ++coarse) {
      Particles p = one_sphere(Vec3::Zero(), Vec3::Zero());
      const double m = p.props.mass[0];
      p.state.x[0] = Vec3(0, kR - m * kG * std::cos(th) / law.k_n, 0);
      WorldSettings ws;
      ws.gravity = Vec3(kG * std::sin(th), -kG * std::cos(th), 0);
      ws.dt = coarse ? 0.05 * critical_step(p, law) : 2e-6;
      label[coarse] = g4(ws.dt) + " s";
      World w(std::move(p), {make_plane_wall(Vec3::Zero(), Vec3::UnitY())}, law, law, ws);
      w.initialize();
      while (w.time() < 5e-3) w.step();
      const double t0 = w.time(), v0 = w.particles().state.v[0].x();
      while (w.time() < 25e-3) w.step();
      a[coarse] = (w.particles().state.v[0].x() - v0) / (w.time() - t0);
    }
    const double expected = rolls ? 5.0 / 7.0 * kG * std::sin(th) : kG * (std::sin(th) - mu * std::cos(th));
    rows.push_back({"sphere on a " + g4(deg) + " deg incline, mu " + g4(mu) + (rolls ? " (rolls)" : " (slips)"),
                    "acceleration [m/s^2]", expected, a[0], a[1], label[0], label[1]});
  }
}

// The empty container (Bullet) rolling down the ramp: g sin(theta) / (1 + I / (m R^2)).
void container(std::vector<Row>& rows, const std::string& source_dir) {
  std::ostringstream log;
  const Scenario s = load_scenario(source_dir + "/scenarios/empty_container.toml");
  Scene scene = build_scene(s, coupling::initial_container_pose(s), log);
  auto motion = coupling::make_container_motion(s, *scene.world, scene.container_wall, log);
  const double th = s.ramp.angle_deg * kPi / 180, R = s.container.outer_radius;
  const double expected = kG * std::sin(th) / (1 + *s.container.inertia / (*s.container.mass * R * R));
  double v_at[2] = {0, 0};
  const double t_at[2] = {0.05, 0.25};
  for (int i = 0; i < 2; ++i) {
    while (scene.world->time() < t_at[i]) {
      motion->before_step(*scene.world);
      scene.world->step();
      motion->after_step(*scene.world);
    }
    const coupling::ContainerSample c = motion->sample();
    v_at[i] = std::hypot(c.vx, c.vy);
  }
  const double a = (v_at[1] - v_at[0]) / (t_at[1] - t_at[0]);
  rows.push_back({"empty container on the " + g4(s.ramp.angle_deg) + " deg ramp (Bullet)", "acceleration [m/s^2]", expected, a, a,
                  g4(scene.world->dt()) + " s", "same"});
}

// The energy ledger over a pour and settle of 2000 spheres.
void ledger(std::vector<Row>& rows) {
  const char* pour = R"(
[simulation]
t_end = 0.2
[particles]
count = 2000
radius_min = 0.5e-3
radius_max = 0.7e-3
seed = 3
region_min = [-0.008, 0.0, -0.008]
region_max = [0.008, 0.03, 0.008]
settle_time = 0.0
[[wall]]
type = "plane"
normal = [0, 1, 0]
[[wall]]
type = "cylinder"
origin = [0, 0.02, 0]
axis = [0, 1, 0]
radius = 0.0115
length = 0.04
capped = false
)";
  double worst[2];
  std::string label[2];
  for (int coarse = 0; coarse < 2; ++coarse) {
    std::ostringstream log;
    const Scenario s = parse_scenario(pour, "pour.toml", {{"simulation.dt_fraction", coarse ? "0.05" : "0.02"}});
    Scene scene = build_scene(s, std::nullopt, log);
    World& w = *scene.world;
    worst[coarse] = 0;
    while (w.time() < 0.2) {
      for (int k = 0; k < 200; ++k) w.step();
      worst[coarse] = std::max(worst[coarse], std::abs(w.balance_error()));
    }
    label[coarse] = coarse ? "0.05 critical" : "0.02 critical";
  }
  // The closed form is exact closure: report the residual as measured - 1.
  rows.push_back({"energy ledger, pour and settle of 2000 spheres", "1 + worst abs(balance error)", 1.0, 1.0 + worst[0], 1.0 + worst[1], label[0], label[1]});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"drumroll's closed-form checks in one table"};
  std::string out = "validation/report/analytic_checks.md";
  app.add_option("--out", out, "markdown table to write");
  CLI11_PARSE(app, argc, argv);
  std::vector<Row> rows;
  head_on(rows, false);
  head_on(rows, true);
  oblique(rows);
  incline(rows);
  container(rows, DRUMROLL_SOURCE_DIR);
  ledger(rows);
  std::ostringstream md;
  md << "# Closed-form checks\n\nGenerated by `./build/analytic_checks` (validation/checks/analytic_checks.cpp). "
        "Each check at a fine step (the unit tests' step, which assert 1 %) and at the production default, "
        "0.05 of the critical step.\n\n"
     << "| check | quantity | closed form | fine step | measured | error | default step | measured | error |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
    md << "| " << r.check << " | " << r.quantity << " | " << g4(r.expected) << " | " << r.fine_step << " | " << g4(r.fine)
       << " | " << pct(r.fine, r.expected) << " | " << r.coarse_step << " | " << g4(r.coarse) << " | " << pct(r.coarse, r.expected) << " |\n";
  std::cout << md.str();
  std::ofstream(out) << md.str();
  return 0;
}
