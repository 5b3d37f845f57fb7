#include "scenario/population.hpp"

#include <algorithm>
#include <cmath>

#include "dem/superquadric_geometry.hpp"
#include "scenario/input_error.hpp"
#include "scenario/random.hpp"

namespace drumroll {

namespace {

struct Grain {
  dem::ShapeKind shape;
  double radius;    // sphere
  Vec3 half_axes;   // super-quadric
  double n;
  double bound, volume;
  Quat q;
};

Grain draw(const PopulationDef& d, Random& rng) {
  Grain g;
  g.shape = d.shape;
  if (d.shape == dem::ShapeKind::Sphere) {
    g.radius = rng.uniform(d.radius_min, d.radius_max);
    g.half_axes = Vec3::Constant(g.radius);
    g.n = 2;
    g.bound = g.radius;
    g.volume = 4.0 / 3.0 * kPi * std::pow(g.radius, 3);
    g.q = Quat::Identity();
  } else {
    const double major = rng.uniform(d.major_axis_min, d.major_axis_max);
    const double a = d.major_axis_is_full_length ? 0.5 * major : major;
    const double b = a * rng.uniform(d.aspect_min, d.aspect_max);
    const double c = a * rng.uniform(d.aspect_min, d.aspect_max);
    g.half_axes = Vec3(a, b, c);
    g.n = rng.uniform(d.blockiness_min, d.blockiness_max);
    g.bound = dem::superquadric_bound_radius(g.half_axes, g.n);
    g.volume = dem::superquadric_mass(g.half_axes, g.n, 1.0).volume;
    g.q = rng.rotation();
    g.radius = g.bound;
    if (d.spheres_of_equal_volume) {
      g.shape = dem::ShapeKind::Sphere;
      g.radius = g.bound = std::cbrt(3.0 * g.volume / (4.0 * kPi));
      g.half_axes = Vec3::Constant(g.radius);
      g.n = 2;
      g.q = Quat::Identity();
    }
  }
  return g;
}

void region_of(const PopulationDef& d, const dem::Wall* container, const std::string& file, Vec3& lo, Vec3& hi) {
  if (d.region_min) {
    lo = *d.region_min, hi = *d.region_max;
    return;
  }
  if (!container || container->kind == dem::WallKind::Plane)
    throw InputError(file + ": [particles] needs 'region_min' and 'region_max' (no container to fill)");
  Vec3 half;
  if (container->kind == dem::WallKind::Cylinder) {
    half = Vec3(container->cylinder.radius, container->cylinder.radius, 0.5 * container->cylinder.length);
  } else {
    Vec3 mlo = container->mesh->vertices[0], mhi = mlo;
    for (const Vec3& p : container->mesh->vertices) mlo = mlo.cwiseMin(p), mhi = mhi.cwiseMax(p);
    half = mlo.cwiseAbs().cwiseMax(mhi.cwiseAbs());
  }
  lo = hi = container->to_world(Vec3(-half.x(), -half.y(), -half.z()));
  for (int k = 0; k < 8; ++k) {
    const Vec3 c((k & 1) ? half.x() : -half.x(), (k & 2) ? half.y() : -half.y(), (k & 4) ? half.z() : -half.z());
    const Vec3 w = container->to_world(c);
    lo = lo.cwiseMin(w), hi = hi.cwiseMax(w);
  }
}

double container_volume(const dem::Wall* c) {
  if (c && c->kind == dem::WallKind::Cylinder) return kPi * c->cylinder.radius * c->cylinder.radius * c->cylinder.length;
  return 0.0;
}

}  // namespace

dem::Particles generate_population(const PopulationDef& def, const std::vector<dem::Wall>& walls,
                                   const dem::Wall* container, const Vec3& gravity,
                                   const std::string& file, PopulationInfo& info) {
  Random rng(def.seed);
  info = PopulationInfo{};
  info.container_volume = container_volume(container);
  info.packing_fraction = def.packing_fraction;
  info.fill_requested = def.fill;

  std::vector<Grain> grains;
  if (def.count) {
    grains.reserve(*def.count);
    for (std::int64_t i = 0; i < *def.count; ++i) grains.push_back(draw(def, rng));
  } else {
    if (info.container_volume <= 0)
      throw InputError(file + ": [particles] 'fill' needs a cylindrical container; give 'count' instead");
    const double target = *def.fill * info.container_volume * def.packing_fraction;
    double solid = 0;
    while (solid < target) {
      grains.push_back(draw(def, rng));
      solid += grains.back().volume;
    }
  }

  if (grains.empty()) return dem::Particles{};
  double rmax = 0;
  for (const Grain& g : grains) rmax = std::max(rmax, g.bound);
  const double spacing = 2.02 * rmax;
  const double jitter = 0.005 * rmax;  // breaks the lattice symmetry; neighbours can never touch
  const double clearance = rmax * 1.005 + jitter * std::sqrt(3.0);
  Vec3 lo, hi;
  region_of(def, container, file, lo, hi);

  std::vector<Vec3> sites;
  const Eigen::Vector3i n = ((hi - lo) / spacing).array().floor().cast<int>().cwiseMax(0);
  for (int iz = 0; iz <= n.z(); ++iz)
    for (int iy = 0; iy <= n.y(); ++iy)
      for (int ix = 0; ix <= n.x(); ++ix) {
        const Vec3 p = lo + Vec3(ix + 0.5, iy + 0.5, iz + 0.5) * spacing;
        if ((p.array() > hi.array()).any()) continue;
        bool ok = true;
        for (const dem::Wall& w : walls)
          if (dem::wall_clearance(w, p, 2 * clearance) < clearance) { ok = false; break; }
        if (ok) sites.push_back(p);
      }
  const Vec3 up = gravity.norm() > 0 ? Vec3(-gravity.normalized()) : Vec3::UnitZ();
  std::stable_sort(sites.begin(), sites.end(), [&](const Vec3& a, const Vec3& b) { return a.dot(up) < b.dot(up) - 1e-12; });
  if (sites.size() < grains.size())
    throw InputError(file + ": [particles]: " + std::to_string(grains.size()) + " grains requested but only " +
                     std::to_string(sites.size()) + " fit without overlap in the fill region (lattice spacing " +
                     std::to_string(spacing * 1e3) + " mm); reduce the count or enlarge the region");

  dem::Particles p;
  p.reserve(grains.size());
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const Grain& g = grains[i];
    const Vec3 x = sites[i] + Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * jitter;
    if (g.shape == dem::ShapeKind::Sphere) {
      dem::SphereSpec s;
      s.radius = g.radius, s.density = def.density, s.position = x;
      p.add_sphere(s);
    } else {
      dem::SuperquadricSpec s;
      s.half_axes = g.half_axes, s.blockiness = g.n, s.density = def.density, s.position = x, s.orientation = g.q;
      p.add_superquadric(s);
    }
    info.solid_volume += g.volume;
    info.mass += p.props.mass.back();
  }
  info.count = static_cast<std::int64_t>(grains.size());
  return p;
}

}  // namespace drumroll
