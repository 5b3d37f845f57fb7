// Numerical stability at the extremes: each case either runs with its energy ledger closing
// within the stated tolerance, or stops early as unstable with a message naming the step and the
// critical value. Never NaN or Inf in the written series.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/hdf5_file.hpp"
#include "support/fixtures.hpp"
#include "run/run.hpp"
#include "scenario/scenario.hpp"

using namespace drumroll;
namespace fs = std::filesystem;

namespace {

// 300 paper-sized spheres poured from a lattice into a resting capped cylinder (the paper's
// radius, a short length): impacts, sliding, rolling and a settled bed in 0.15 s.
const char* kPour = R"(
[simulation]
t_end = 0.15
[particles]
count = 300
radius = 0.6e-3
region_min = [-0.012, -0.030, -0.006]
region_max = [0.012, 0.030, 0.006]
settle_time = 0.0
[[wall]]
type = "cylinder"
axis = [0, 0, 1]
radius = 0.0375
length = 0.014
[output]
series_every = 2e-3
)";

struct Outcome {
  RunStatus status;
  std::string message;
  nlohmann::json summary;
  bool finite_series = true;
  double max_overlap_ratio = 0;  // largest overlap / radius sampled
  double balance() const { return std::abs(summary["energy"]["balance_error"].get<double>()); }
};

Outcome run_case(const std::string& name, const std::string& toml, const std::vector<Override>& overrides) {
  const std::string dir = (fs::temp_directory_path() / ("drumroll_extreme_" + name)).string();
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir, opt.quiet = true;
  const RunResult r = run_scenario(parse_scenario(toml, name + ".toml", overrides), opt);
  Outcome o{r.status, r.message, {}};
  std::ifstream in(dir + "/summary.json");
  o.summary = nlohmann::json::parse(in);
  io::H5Handle f = io::open_file(dir + "/run.h5", false);
  std::size_t rows, cols;
  for (const char* series : {"kinetic_energy", "potential_energy", "elastic_energy", "dissipated_normal",
                             "dissipated_tangential", "work_walls"})
    for (double v : io::read_doubles(f.get(), std::string("/series/") + series, rows, cols))
      o.finite_series = o.finite_series && std::isfinite(v);
  for (double v : io::read_doubles(f.get(), "/series/max_overlap_ratio", rows, cols))
    o.max_overlap_ratio = std::max(o.max_overlap_ratio, v);
  return o;
}

// A completed run whose ledger closes within `tolerance` of the initial energy.
void require_stable(const Outcome& o, double tolerance) {
  INFO(o.message);
  CHECK(o.status == RunStatus::Completed);
  CHECK(o.finite_series);
  CHECK(o.balance() < tolerance);
}

}  // namespace

TEST_CASE("extreme restitution runs stably with a closed ledger", "[stability]") {
  for (const char* e : {"0.01", "0.99"}) {
    DYNAMIC_SECTION("e = " << e) {
      require_stable(run_case(std::string("e") + e, kPour, {{"contact.restitution", e}}), 0.01);
    }
  }
}

TEST_CASE("extreme friction runs stably with a closed ledger", "[stability]") {
  for (const char* mu : {"0.0", "2.0"}) {
    DYNAMIC_SECTION("mu = " << mu) {
      require_stable(run_case(std::string("mu") + mu, kPour, {{"contact.friction", mu}}), 0.01);
    }
  }
}

TEST_CASE("stiffness from 60 to 6e5 N/m with the step following", "[stability]") {
  // The step is a fixed fraction of the critical step, so it shrinks as sqrt(1/k_n).
  for (const char* k : {"60.0", "6.0e5"}) {
    DYNAMIC_SECTION("k_n = " << k) {
      const bool stiff = std::string(k) == "6.0e5";
      // The stiff case is 32x more steps: its lattice starts just above the shell, so it lands early.
      std::vector<Override> o = {{"contact.k_n", k}};
      if (stiff) o.insert(o.end(), {{"simulation.t_end", "0.03"}, {"particles.region_min", "[-0.012, -0.034, -0.006]"},
                                    {"particles.region_max", "[0.012, 0.0, 0.006]"}});
      const Outcome out = run_case(std::string("k") + k, kPour, o);
      require_stable(out, 0.01);
      CHECK(out.summary["energy"]["dissipated_normal"].get<double>() > 0.1 * out.summary["energy"]["initial"].get<double>());
    }
  }
}

TEST_CASE("the ledger error shrinks at least linearly with the step", "[stability]") {
  // Velocity Verlet is second order in the trajectory and the dashpot's work first order, so
  // halving the step must at least halve the energy balance error; an error that does not shrink
  // is a bias in the ledger, not a step error.
  std::vector<double> error;
  for (const char* fraction : {"0.05", "0.1", "0.2"}) {
    const Outcome o = run_case(std::string("dt") + fraction, kPour, {{"simulation.dt_fraction", fraction}});
    INFO("dt_fraction " << fraction << ": " << o.message);
    REQUIRE(o.status == RunStatus::Completed);
    CHECK(o.finite_series);
    error.push_back(o.balance());
  }
  INFO("balance errors at 0.05, 0.1, 0.2: " << error[0] << ", " << error[1] << ", " << error[2]);
  CHECK(error[0] < 0.01);
  CHECK(error[1] >= 2 * error[0]);
  CHECK(error[2] >= 2 * error[1]);
  // Extrapolated as a f + b f^2 through 0.1 and 0.2, the error at 0.5 exceeds the 20 % watch, so
  // a run at 0.5 must stop as unstable (the next test).
  const double b = (error[2] / 0.2 - error[1] / 0.1) / 0.1, a = error[1] / 0.1 - b * 0.1;
  CHECK(a * 0.5 + b * 0.25 > 0.2);
}

TEST_CASE("at 0.5 of the critical step and at the critical step the watch stops the run, naming the step", "[stability]") {
  for (const char* fraction : {"0.5", "1.0"}) {
    DYNAMIC_SECTION(fraction) {
      const Outcome o = run_case(std::string("dt") + fraction, kPour, {{"simulation.dt_fraction", fraction}, {"simulation.t_end", "0.5"}});
      CHECK(o.finite_series);
      CHECK(o.status == RunStatus::Unstable);
      CHECK_THAT(o.message, Catch::Matchers::Contains("the time step"));
      CHECK_THAT(o.message, Catch::Matchers::Contains(std::string(fraction == std::string("0.5") ? "0.5" : "1") + " x the critical step"));
    }
  }
}

TEST_CASE("grains ten times smaller and larger than the paper's", "[stability]") {
  // The whole scene scales with the grain, so the same pour happens at another size.
  SECTION("r = 0.06 mm") {
    require_stable(run_case("small", kPour, {{"particles.radius", "0.06e-3"},
                                             {"particles.region_min", "[-0.0012, -0.0030, -0.0006]"},
                                             {"particles.region_max", "[0.0012, 0.0030, 0.0006]"},
                                             {"wall.0.radius", "0.00375"}, {"wall.0.length", "0.0014"},
                                             {"simulation.t_end", "0.02"}}),
                   0.01);
  }
  SECTION("r = 6 mm") {
    require_stable(run_case("large", kPour, {{"particles.radius", "6e-3"},
                                             {"particles.region_min", "[-0.12, -0.30, -0.06]"},
                                             {"particles.region_max", "[0.12, 0.30, 0.06]"},
                                             {"wall.0.radius", "0.375"}, {"wall.0.length", "0.14"},
                                             {"simulation.t_end", "0.4"}}),
                   0.01);
  }
}

TEST_CASE("a bed of mixed sizes 1:10", "[stability]") {
  const char* mixed = R"(
[simulation]
t_end = 0.1
[particles]
count = 400
radius_min = 0.15e-3
radius_max = 1.5e-3
region_min = [-0.012, -0.030, -0.005]
region_max = [0.012, 0.030, 0.005]
settle_time = 0.0
[[wall]]
type = "cylinder"
axis = [0, 0, 1]
radius = 0.0375
length = 0.014
[output]
series_every = 2e-3
)";
  require_stable(run_case("mixed", mixed, {}), 0.01);
}

TEST_CASE("strong centrifuging: a drum at omega^2 R / g = 10", "[stability]") {
  // omega = sqrt(10 g / R) = 51.1 rad/s; the wall's work enters the ledger.
  const Outcome o = run_case("centrifuge", kPour, {{"wall.0.angular_velocity", "[0, 0, 51.1]"}, {"simulation.t_end", "0.1"}});
  require_stable(o, 0.01);
  CHECK(o.summary["energy"]["work_walls"].get<double>() > 0);
}

TEST_CASE("a grain dropped at 5 m/s onto a bed", "[stability]") {
  // The bed is still falling from its lattice (about 0.1 m/s) when the grain hits it at 5 m/s.
  const char* drop = R"(
[simulation]
t_end = 0.02
[particles]
count = 200
radius = 0.6e-3
region_min = [-0.004, 0.0, -0.004]
region_max = [0.004, 0.010, 0.004]
settle_time = 0.0
[[particle]]
shape = "sphere"
radius = 0.6e-3
density = 1600
position = [0.0, 0.05, 0.0]
velocity = [0.0, -5.0, 0.0]
[[wall]]
type = "plane"
normal = [0, 1, 0]
[output]
series_every = 1e-5
)";
  const Outcome o = run_case("drop", drop, {});
  require_stable(o, 0.01);
  // Closed form: the peak overlap of a linear spring-dashpot hit at speed v is
  // (v / w0) exp(-zeta / sqrt(1 - zeta^2) atan(sqrt(1 - zeta^2) / zeta)), w0 = sqrt(k / m*).
  // The grain meets the bed at 5.0-5.08 m/s (5 m/s plus 4 cm of fall, the bed falling at most
  // 8 cm/s); a head-on hit on a free grain (m* = m / 2) gives 0.253 r, and no hit can exceed that
  // on an immovable one (m* = m) at 5.08 m/s. A hit within 53 deg of head-on gives above 0.6 of
  // the free value.
  const double r = 0.6e-3, m = 1600 * 4.0 / 3.0 * kPi * r * r * r, k = 600, e = 0.75;
  const double zeta = -std::log(e) / std::sqrt(kPi * kPi + std::log(e) * std::log(e));
  const double damping = std::exp(-zeta / std::sqrt(1 - zeta * zeta) * std::atan(std::sqrt(1 - zeta * zeta) / zeta));
  auto peak = [&](double v, double reduced_mass) { return v * std::sqrt(reduced_mass / k) * damping / r; };
  INFO("free partner head-on " << peak(5.0, m / 2) << " r, immovable partner " << peak(5.08, m) << " r");
  CHECK(o.max_overlap_ratio > 0.6 * peak(5.0, m / 2));
  CHECK(o.max_overlap_ratio < peak(5.08, m));
}

TEST_CASE("a single grain and no grains", "[stability]") {
  const char* one = R"(
[simulation]
t_end = 0.05
[[particle]]
shape = "sphere"
radius = 0.6e-3
density = 1600
position = [0.0, 0.002, 0.0]
[[wall]]
type = "plane"
normal = [0, 1, 0]
)";
  require_stable(run_case("single", one, {}), 0.01);
  const Outcome none = run_case("none", kPour, {{"particles.count", "0"}, {"simulation.t_end", "0.01"}});
  CHECK(none.status == RunStatus::Completed);
  CHECK(none.summary["particles"] == 0);
  CHECK(none.finite_series);
}

namespace {
// A bed of 100 grains settled on a floor inside a tube until it is at rest (rms speed 1 um/s),
// then left alone. Measured: a bed released at 0.1 mm/s still compacts over the next 1e6 steps
// and its energy residual moves by 2e-8 E0 while it does; at rest the residual moves by 2e-12 E0.
const char* kResting = R"(
[simulation]
dt_fraction = 0.05
[particles]
count = 100
radius = 0.6e-3
region_min = [-0.003, 0.0, -0.003]
region_max = [0.003, 0.01, 0.003]
settle_time = 3.0
settle_speed = 1e-6
[[wall]]
type = "plane"
normal = [0, 1, 0]
[[wall]]
type = "cylinder"
origin = [0, 0.02, 0]
axis = [0, 1, 0]
radius = 0.0035
length = 0.04
capped = false
)";

// value(i) of every grain, indexed by grain id (the arrays are reordered by spatial sorts).
template <class Value>
auto by_id(const dem::Particles& p, Value value) {
  std::vector<decltype(value(std::size_t{0}))> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[static_cast<std::size_t>(p.props.id[i])] = value(i);
  return out;
}

// Energy not accounted for by the ledger, in J (the balance error times E0).
double residual(const dem::World& w) { return w.balance_error() * w.initial_energy(); }
}  // namespace

// A grain alone on the floor rolls on at its settling speed (1e-5 m/s here): the model has no
// rolling resistance, so that is physics, not creep. Nor is a grain that was still moving when
// settling ended and then rolls into a rest (one moved 0.11 mm at 4.4e-5 m/s). Creep is motion
// of grains at rest, held by contacts.
bool rolling_on_floor(const dem::Particles& p, std::size_t i) {
  const double r = p.props.half_axes[i].x();
  const Vec3 slip = p.state.v[i] - r * p.state.omega[i].cross(Vec3::UnitY());  // contact point velocity
  return p.state.x[i].y() < 1.001 * r && slip.norm() < 0.01 * p.state.v[i].norm();
}

TEST_CASE("grains resting in contact for 1e6 steps neither creep nor drift", "[stability][long]") {
  Scene scene = test::scene_from(kResting);
  dem::World& w = *scene.world;
  const dem::Particles& start = w.particles();
  const auto x0 = by_id(start, [&](std::size_t i) { return Vec3(start.state.x[i]); });
  const auto v0 = by_id(start, [&](std::size_t i) { return start.state.v[i].norm(); });
  const double r0 = residual(w), k0 = w.energy().kinetic();
  for (int k = 0; k < 1000000; ++k) w.step();
  const dem::Particles& p = w.particles();
  double creep = 0;
  int rolling = 0, moving = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t id = static_cast<std::size_t>(p.props.id[i]);
    if (rolling_on_floor(p, i)) ++rolling;
    else if (v0[id] > 1e-6) ++moving;  // above settle_speed when settling ended (at 3 s): not at rest
    else creep = std::max(creep, (p.state.x[i] - x0[id]).norm());
  }
  const double drift = residual(w) - r0;
  INFO("creep " << creep << " m, " << rolling << " grains rolling on the floor, " << moving
                << " others moving faster than 1e-6 m/s at the start, energy drift " << drift << " J of E0 "
                << w.initial_energy() << " J, kinetic " << k0 << " -> " << w.energy().kinetic() << " J");
  CHECK(rolling <= 5);
  CHECK(moving <= 5);
  CHECK(creep < 1e-4 * 0.6e-3);
  CHECK(std::abs(drift) < 1e-10 * w.initial_energy());
  CHECK(w.energy().kinetic() <= 1.01 * k0);  // nothing gains energy
}

TEST_CASE("a resting bed over 1e7 steps keeps its energy to round-off", "[stability][long]") {
  Scene scene = test::scene_from(kResting, "resting.toml");
  dem::World& w = *scene.world;
  const double r0 = residual(w);
  double worst = 0;
  for (int block = 0; block < 100; ++block) {
    for (int k = 0; k < 100000; ++k) w.step();
    worst = std::max(worst, std::abs(residual(w) - r0));
  }
  INFO("largest energy residual change " << worst << " J of E0 " << w.initial_energy() << " J after " << w.steps() << " steps");
  CHECK(worst < 1e-10 * w.initial_energy());
}
