#include "run/settled_sample.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "run/settling.hpp"

namespace drumroll {

namespace {

dem::Wall plane_wall(const std::string& name, const Vec3& origin, const Vec3& normal) {
  dem::Wall w;
  w.name = name;
  w.kind = dem::WallKind::Plane;
  w.plane.normal = normal;  // the pose is the identity: wall frame = world frame
  w.pose.origin = origin;
  return w;
}

// Grains held in place: 1e12 times heavier, at rest. Their contacts are computed every step as
// in a resting bed, but do not move them.
void hold_in_place(dem::Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.props.mass[i] *= 1e12, p.props.inv_mass[i] *= 1e-12;
    p.props.inertia[i] *= 1e12, p.props.inv_inertia[i] *= 1e-12;
    p.state.v[i] = p.state.v_end[i] = p.state.omega[i] = p.state.omega_end[i] = Vec3::Zero();
  }
}

// A bed the scene calls settled still moves at up to particles.settle_speed, and a contact pass
// costs more on grains that move (warm starts go stale, carried contacts are solved again): each
// grain spins about its centre, about an axis of its own, at that speed at its bounding radius.
// Spinning in place keeps the contacts that a drift would break over a burst.
void spin_in_place(dem::Particles& p, double speed) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> axis(0.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 a = Vec3(axis(rng), axis(rng), axis(rng)).normalized();
    p.state.omega[i] = p.state.omega_end[i] = (speed / p.props.bound_radius[i]) * a;
  }
}

}  // namespace

std::size_t bounding_overlaps(const dem::World& world) {
  const dem::NeighborList& nl = world.neighbors();
  const auto& x = world.particles().state.x;
  const auto& r = world.particles().props.bound_radius;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 1 < nl.start.size(); ++i)
    for (std::int32_t e = nl.start[i]; e < nl.start[i + 1]; ++e) {
      const auto j = static_cast<std::size_t>(nl.partner[e]);
      if ((x[i] - x[j]).squaredNorm() < (r[i] + r[j]) * (r[i] + r[j])) ++n;
    }
  return n;
}

SettledSample settle_sample(const dem::World& world, const Scenario& s, std::size_t max_grains) {
  SettledSample out;
  const std::size_t n_scene = world.particles().size();
  const Vec3 g = world.settings().gravity;
  if (n_scene == 0 || !(g.norm() > 0)) return out;  // nothing falls: no settled bed to stand for
  const Vec3 up = -g.normalized();
  const Vec3 side = (std::abs(up.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitZ()).cross(up).normalized();
  const Vec3 across = up.cross(side);

  // The sample on a loose cubic lattice in a square box, about as deep as it is wide, every
  // other layer shifted by half a cell and every grain by up to a fifth of a bounding radius
  // across: dropped straight, a lattice would stack into columns with a contact above and below.
  dem::Particles p = world.particles();
  const std::size_t n = std::min(n_scene, max_grains);
  p.truncate(n);
  const double rb = p.max_bound_radius();
  const double a = 2.5 * rb;
  const auto columns = static_cast<std::size_t>(std::ceil(std::cbrt(static_cast<double>(n))));
  const double width = (static_cast<double>(columns) + 0.5) * a;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-0.2 * rb, 0.2 * rb);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t layer = i / (columns * columns);
    const double shift = layer % 2 == 0 ? 0.5 : 1.0;
    const double ix = static_cast<double>(i % columns) + shift, iz = static_cast<double>((i / columns) % columns) + shift;
    const double iy = static_cast<double>(layer) + 0.5;
    p.state.x[i] = (ix * a + jitter(rng)) * side + (iz * a + jitter(rng)) * across + iy * a * up;
    p.state.v[i] = p.state.v_end[i] = p.state.omega[i] = p.state.omega_end[i] = Vec3::Zero();
  }
  std::vector<dem::Wall> box = {plane_wall("sample_floor", Vec3::Zero(), up),
                                plane_wall("sample_side_0", Vec3::Zero(), side),
                                plane_wall("sample_side_1", width * side, -side),
                                plane_wall("sample_across_0", Vec3::Zero(), across),
                                plane_wall("sample_across_1", width * across, -across)};
  dem::World sample(std::move(p), box, world.particle_law(), world.wall_law(), world.settings());
  sample.initialize();

  const double t0 = omp_get_wtime();
  const auto check = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(2e-3 / sample.dt())));
  while (sample.time() < 0.3) {
    sample.steps(check);
    if (sample.time() >= 0.05 && rms_speed(sample.particles()) < s.population.settle_speed) break;
  }
  out.grains = n, out.settle_time = sample.time(), out.settle_seconds = omp_get_wtime() - t0;

  // A grain against one of the box's walls would have a neighbour there in a large bed.
  std::size_t wall_overlaps = 0;
  const dem::Particles& settled = sample.particles();
  for (std::size_t i = 0; i < n; ++i)
    for (const dem::Wall& w : sample.walls())
      if ((settled.state.x[i] - w.pose.origin).dot(w.plane.normal) < settled.props.bound_radius[i]) ++wall_overlaps;
  out.pairs_per_grain_bed =
      (static_cast<double>(bounding_overlaps(sample)) + 0.5 * static_cast<double>(wall_overlaps)) / static_cast<double>(n);

  // Copies side by side, far enough apart that no pair spans two of them.
  const std::size_t copies = (n_scene + n - 1) / n;
  const auto row = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(copies))));
  const double pitch = width + 2.0 * world.particles().max_bound_radius() + 2.0 * world.settings().skin;
  dem::Particles tiles;
  tiles.reserve(copies * n);
  for (std::size_t c = 0; c < copies; ++c) {
    dem::Particles copy = settled;
    const Vec3 shift = static_cast<double>(c % row) * pitch * side + static_cast<double>(c / row) * pitch * across;
    for (Vec3& x : copy.state.x) x += shift;
    tiles.append(copy);
  }
  tiles.truncate(n_scene);
  hold_in_place(tiles);
  spin_in_place(tiles, s.population.settle_speed);
  dem::WorldSettings ws = world.settings();
  ws.gravity = Vec3::Zero();
  out.tiles = std::make_unique<dem::World>(std::move(tiles), std::vector<dem::Wall>{}, world.particle_law(),
                                           world.wall_law(), ws);
  out.tiles->initialize();
  out.pairs_per_grain_tiles = static_cast<double>(bounding_overlaps(*out.tiles)) / static_cast<double>(n_scene);
  return out;
}

std::unique_ptr<dem::World> grains_apart(const dem::World& world) {
  dem::Particles p = world.particles();
  const std::size_t n = p.size();
  const double rb = p.max_bound_radius();
  // Every gap a bounding radius wider than the neighbour skin: no pair is even a candidate.
  const double a = 3.0 * rb + world.settings().skin;
  const auto cells = static_cast<std::size_t>(std::ceil(std::cbrt(static_cast<double>(n))));
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 at(static_cast<double>(i % cells), static_cast<double>((i / cells) % cells),
                  static_cast<double>(i / (cells * cells)));
    p.state.x[i] = a * at;
  }
  hold_in_place(p);
  dem::WorldSettings ws = world.settings();
  ws.gravity = Vec3::Zero();
  auto probe = std::make_unique<dem::World>(std::move(p), std::vector<dem::Wall>{}, world.particle_law(),
                                            world.wall_law(), ws);
  probe->initialize();
  return probe;
}

}  // namespace drumroll
