#include "dem/particles.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "dem/superquadric_geometry.hpp"

namespace drumroll::dem {

namespace {
template <class T>
void permute_vector(std::vector<T>& v, const std::vector<std::int32_t>& new_to_old) {
  // The arrays of one element type pass one buffer along (each takes the scratch and leaves its
  // old storage as the next one's scratch): a rebuild's sort allocates nothing once warm, where
  // fresh arrays each time cost page faults on every rebuild.
  static thread_local std::vector<T> scratch;
  std::vector<T>& out = scratch;  // this thread's, named so in the parallel loop
  out.resize(v.size());
  const std::int64_t n = static_cast<std::int64_t>(new_to_old.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) out[i] = v[new_to_old[i]];
  v.swap(out);
}

// Applies f to every per-particle array: the one list of them that sizing and reordering a set
// go through.
template <class F>
void for_each_array(Particles& p, F f) {
  f(p.state.x), f(p.state.v), f(p.state.omega), f(p.state.q), f(p.state.f), f(p.state.torque);
  f(p.state.v_end), f(p.state.omega_end);
  f(p.props.mass), f(p.props.inv_mass), f(p.props.inertia), f(p.props.inv_inertia);
  f(p.props.bound_radius), f(p.props.shape), f(p.props.half_axes), f(p.props.blockiness), f(p.props.id);
  for (auto& d : p.energy.dissipated) f(d);
  f(p.energy.wall_work);
}
}  // namespace

void Particles::reserve(std::size_t n) {
  for_each_array(*this, [n](auto& v) { v.reserve(n); });
}

void Particles::truncate(std::size_t n) {
  if (n > size()) throw std::invalid_argument("Particles::truncate: more grains than there are");
  for_each_array(*this, [n](auto& v) { v.resize(n); });
}

void Particles::push_common(double mass, const Vec3& inertia, double bound_radius,
                            ShapeKind shape, const Vec3& half_axes, double blockiness,
                            const Vec3& x, const Vec3& v, const Vec3& omega, const Quat& q) {
  if (!(mass > 0) || !(inertia.minCoeff() > 0) || !(bound_radius > 0))
    throw std::invalid_argument("particle mass, inertia and size must be positive");
  state.x.push_back(x);
  state.v.push_back(v);
  state.omega.push_back(omega);
  state.q.push_back(q.normalized());
  state.f.push_back(Vec3::Zero());
  state.torque.push_back(Vec3::Zero());
  state.v_end.push_back(v);
  state.omega_end.push_back(omega);
  props.mass.push_back(mass);
  props.inv_mass.push_back(1.0 / mass);
  props.inertia.push_back(inertia);
  props.inv_inertia.push_back(inertia.cwiseInverse());
  props.bound_radius.push_back(bound_radius);
  props.shape.push_back(shape);
  props.half_axes.push_back(half_axes);
  props.blockiness.push_back(blockiness);
  props.id.push_back(static_cast<std::int64_t>(props.id.size()));
  for (auto& d : energy.dissipated) d.push_back(0.0);
  energy.wall_work.push_back(0.0);
}

void Particles::add_sphere(const SphereSpec& s) {
  const double r = s.radius;
  const double m = s.density * 4.0 / 3.0 * kPi * r * r * r;
  const double i = 0.4 * m * r * r;
  push_common(m, Vec3::Constant(i), r, ShapeKind::Sphere, Vec3::Constant(r), 2.0, s.position,
              s.velocity, s.angular_velocity, s.orientation);
}

void Particles::add_superquadric(const SuperquadricSpec& s) {
  const SuperquadricMass m = superquadric_mass(s.half_axes, s.blockiness, s.density);
  push_common(m.mass, m.inertia, superquadric_bound_radius(s.half_axes, s.blockiness),
              ShapeKind::Superquadric, s.half_axes, s.blockiness, s.position, s.velocity,
              s.angular_velocity, s.orientation);
}

void Particles::permute(const std::vector<std::int32_t>& new_to_old) {
  for_each_array(*this, [&](auto& v) { permute_vector(v, new_to_old); });
}

void Particles::append(const Particles& o) {
  for (std::size_t i = 0; i < o.size(); ++i) {
    push_common(o.props.mass[i], o.props.inertia[i], o.props.bound_radius[i], o.props.shape[i],
                o.props.half_axes[i], o.props.blockiness[i], o.state.x[i], o.state.v[i],
                o.state.omega[i], o.state.q[i]);
  }
}

bool Particles::all_spheres() const {
  return std::all_of(props.shape.begin(), props.shape.end(),
                     [](ShapeKind k) { return k == ShapeKind::Sphere; });
}

double Particles::max_bound_radius() const {
  double r = 0;
  for (double b : props.bound_radius) r = std::max(r, b);
  return r;
}

double Particles::min_mass() const {
  double m = 0;
  for (double x : props.mass) m = (m == 0) ? x : std::min(m, x);
  return m;
}

}  // namespace drumroll::dem
