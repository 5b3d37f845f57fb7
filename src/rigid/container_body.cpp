#include "rigid/container_body.hpp"

namespace drumroll::rigid {

void tube_with_caps(double ri, double ro, double length, double density, double& mass, double& inertia) {
  const double t = ro - ri;
  const double tube = density * kPi * (ro * ro - ri * ri) * length;
  const double cap = density * kPi * ro * ro * t;
  mass = tube + 2 * cap;
  inertia = 0.5 * tube * (ro * ro + ri * ri) + 2 * 0.5 * cap * ro * ro;
}

ContainerBody with_glued_fill(const ContainerBody& empty, const std::vector<double>& m,
                              const std::vector<Vec3>& r, const std::vector<double>& iz) {
  ContainerBody b = empty;
  double M = empty.mass;
  Vec3 first = empty.mass * empty.com_offset;
  for (std::size_t i = 0; i < m.size(); ++i) M += m[i], first += m[i] * r[i];
  const Vec3 com = first / M;
  auto planar2 = [](const Vec3& d) { return d.x() * d.x() + d.y() * d.y(); };
  double I = empty.inertia + empty.mass * planar2(empty.com_offset - com);
  for (std::size_t i = 0; i < m.size(); ++i) I += iz[i] + m[i] * planar2(r[i] - com);
  b.mass = M;
  b.inertia = I;
  b.com_offset = Vec3(com.x(), com.y(), 0);
  return b;
}

}  // namespace drumroll::rigid
