#include "run/scene.hpp"

#include <cmath>
#include <ostream>
#include <sstream>

#include "dem/superquadric_contact.hpp"
#include "io/settled_bed.hpp"
#include "io/stl_reader.hpp"
#include "run/settling.hpp"
#include "scenario/input_error.hpp"

namespace drumroll {

namespace {

std::shared_ptr<dem::TriangleMesh> load_mesh(const std::string& file, double scale, const Vec3& translate) {
  auto soup = io::read_stl(file);
  Vec3 lo = soup[0][0] * scale, hi = lo;
  for (auto& t : soup)
    for (Vec3& v : t) {
      v = v * scale + translate;
      lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    }
  const double size = (hi - lo).norm();
  return std::make_shared<dem::TriangleMesh>(dem::TriangleMesh::from_triangles(soup, 1e-9 * size));
}

std::string vec_text(const Vec3& v) {
  std::ostringstream o;
  o.precision(6);
  o << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return o.str();
}

// How deep grain i cuts into wall w (<= 0 when clear), with the grain's true shape; c: the
// clearance of its centre, wall_clearance(w, x_i, 2 r) (for a closed mesh that takes a ray test
// against every triangle, so it is computed once).
double wall_overlap(const dem::Particles& p, std::size_t i, const dem::Wall& w, double c) {
  const double r = p.props.bound_radius[i];
  if (p.props.shape[i] == dem::ShapeKind::Sphere || c >= r || w.kind == dem::WallKind::Mesh) return r - c;
  const dem::SqBody b = dem::superquadric_body(p, i);
  dem::ContactGeometry g;
  double depth = 0;
  auto take = [&](dem::SqResult res) { if (res == dem::SqResult::Touching) depth = std::max(depth, g.overlap); };
  if (w.kind == dem::WallKind::Plane) {
    take(dem::superquadric_plane(b, w.pose.origin, w.direction_to_world(w.plane.normal), g));
  } else {
    const Vec3 axis = w.direction_to_world(Vec3::UnitZ());
    const double hl = 0.5 * w.cylinder.length;
    take(dem::superquadric_cylinder_side(b, w.pose.origin, axis, w.cylinder.radius, hl, g));
    if (w.cylinder.capped)
      for (int side : {-1, 1}) take(dem::superquadric_cylinder_cap(b, w.pose.origin, axis, w.cylinder.radius, hl, side, g));
  }
  return depth;
}

// Every grain must start inside its walls and clear of them; grains of a settled bed may keep
// the small overlaps of their resting contacts (`tolerance`, a fraction of the bounding radius).
void check_inside(const Scenario& s, const dem::Particles& p, const std::vector<dem::Wall>& walls,
                  const std::string& what, double tolerance = 0.0) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.props.bound_radius[i];
    for (const dem::Wall& w : walls) {
      const double centre = dem::wall_clearance(w, p.state.x[i], 2 * r);
      const double overlap = wall_overlap(p, i, w, centre);
      if (centre >= 0 && overlap <= tolerance * r) continue;
      std::ostringstream o;
      o << s.file << ": " << what << " " << p.props.id[i] << " at " << vec_text(p.state.x[i]) << " m "
        << (centre < 0 ? "is outside" : "overlaps") << " wall '" << w.name << "' (overlap " << overlap
        << " m, bounding radius " << r << " m)";
      throw InputError(o.str());
    }
  }
}

void add_explicit(const Scenario& s, dem::Particles& p) {
  for (const ParticleDef& d : s.particles) {
    if (d.shape == dem::ShapeKind::Sphere) {
      dem::SphereSpec sp;
      sp.radius = d.radius, sp.density = d.density, sp.position = d.position;
      sp.velocity = d.velocity, sp.angular_velocity = d.angular_velocity, sp.orientation = d.orientation;
      p.add_sphere(sp);
    } else {
      dem::SuperquadricSpec sq;
      sq.half_axes = d.half_axes, sq.blockiness = d.blockiness, sq.density = d.density;
      sq.position = d.position, sq.velocity = d.velocity, sq.angular_velocity = d.angular_velocity;
      sq.orientation = d.orientation;
      p.add_superquadric(sq);
    }
  }
}

}  // namespace

std::vector<dem::Wall> build_walls(const Scenario& s) {
  std::vector<dem::Wall> walls;
  for (const WallDef& d : s.walls) {
    dem::Wall w;
    if (d.type == "plane") w = dem::make_plane_wall(d.point, d.normal);
    else if (d.type == "cylinder") w = dem::make_cylinder_wall(d.origin, d.axis, d.radius, d.length, d.capped);
    else w = dem::make_mesh_wall(load_mesh(d.file, d.scale, d.translate));
    w.name = d.name;
    w.twist.velocity = d.velocity;
    w.twist.angular_velocity = d.angular_velocity;
    walls.push_back(std::move(w));
  }
  return walls;
}

dem::Wall build_container_wall(const Scenario& s, const dem::WallPose& pose) {
  const ContainerDef& c = s.container;
  dem::Wall w = c.mesh.empty() ? dem::make_cylinder_wall(Vec3::Zero(), Vec3::UnitZ(), c.inner_radius, c.inner_length, true)
                               : dem::make_mesh_wall(load_mesh(c.mesh, 1.0, Vec3::Zero()));
  w.name = "container";
  w.pose = pose;
  w.torque_reference = pose.origin;
  w.externally_driven = true;
  return w;
}

Scene assemble_scene(const Scenario& s, const std::optional<dem::WallPose>& container_pose, std::ostream& log,
                     const dem::Particles* resumed_grains) {
  Scene scene;
  std::vector<dem::Wall> walls = build_walls(s);
  const dem::Wall* container = nullptr;
  if (s.container.present) {
    walls.push_back(build_container_wall(s, *container_pose));
    scene.container_wall = static_cast<int>(walls.size()) - 1;
  }
  if (scene.container_wall >= 0) container = &walls[scene.container_wall];
  else
    for (const dem::Wall& w : walls)
      if (w.kind == dem::WallKind::Cylinder) { container = &w; break; }

  dem::Particles particles;
  if (resumed_grains) {
    particles = *resumed_grains;  // the caller restores the world's state before the first step
  } else {
    add_explicit(s, particles);
    check_inside(s, particles, walls, "particle");
  }
  if (s.population.present && !resumed_grains) {
    dem::Particles bed;
    if (!s.population.from.empty()) {
      // Beds are stored in the frame of the scenario's [container], if it has one.
      const dem::WallPose frame = scene.container_wall >= 0 ? container->pose : dem::WallPose{};
      bed = io::read_settled_bed(s.population.from, frame);
      check_inside(s, bed, walls, "settled grain (from " + s.population.from + ")", 0.05);
      log << "loaded " << bed.size() << " settled grains from " << s.population.from << "\n";
    } else {
      PopulationInfo info;
      bed = generate_population(s.population, walls, container, s.simulation.gravity, s.file, info);
      scene.population = info;
      scene.needs_settling = s.population.settle_time > 0;
      log << "generated " << info.count << " grains (" << info.mass * 1e3 << " g, solid volume "
          << info.solid_volume * 1e6 << " cm^3";
      if (info.container_volume > 0) log << ", bed ~" << 100 * info.bed_fill() << " % of the container at packing " << info.packing_fraction;
      log << ")\n";
    }
    particles.append(bed);
  }

  scene.limits = dem::step_limits(particles, s.particle_law, s.wall_law);
  // An overflowing stiffness or grain mass makes the step 0 or infinite: refuse it here rather
  // than run a scene whose first step is already nonsense.
  if (!particles.empty() && !(scene.limits.critical > 0 && std::isfinite(scene.limits.critical)))
    throw InputError(s.file + ": the critical step of these grains is " + number_text(scene.limits.critical) +
                     " s (from contact.k_n = " + number_text(s.particle_law.k_n) + " N/m, contact.wall.k_n = " +
                     number_text(s.wall_law.k_n) + " N/m and the grain masses): a stiffness or a density is out of range");
  if (s.simulation.dt) {
    scene.dt = *s.simulation.dt;
    if (scene.dt > scene.limits.critical) {
      std::ostringstream o;
      o << s.file << ": key 'simulation.dt' = " << scene.dt << ": exceeds the critical step "
        << scene.limits.critical << " s (stability limit of the stiffest contact of the lightest grain); use dt <= "
        << scene.limits.critical << " or set dt_fraction < 1";
      throw InputError(o.str());
    }
  } else {
    scene.dt = std::isfinite(scene.limits.critical) ? s.simulation.dt_fraction * scene.limits.critical : 1e-5;
  }
  log << "time step " << scene.dt << " s = " << scene.dt / scene.limits.critical << " x critical step "
      << scene.limits.critical << " s; contact duration " << scene.limits.contact_duration << " s ("
      << scene.limits.contact_duration / scene.dt << " steps per contact)\n";

  dem::WorldSettings ws;
  ws.dt = scene.dt;
  ws.gravity = s.simulation.gravity;
  ws.skin = s.simulation.skin;
  ws.carry = {static_cast<int>(s.simulation.contact_carry_steps), s.simulation.contact_carry_motion};
  ws.sphere_orientation = s.output.sphere_orientation;
  scene.world = std::make_unique<dem::World>(std::move(particles), std::move(walls), s.particle_law, s.wall_law, ws);
  dem::World& world = *scene.world;
  if (s.container.present) world.set_reference_height(0.0);  // potential energy from the floor
  if (!resumed_grains) world.initialize();
  return scene;
}


Scene build_scene(const Scenario& s, const std::optional<dem::WallPose>& container_pose, std::ostream& log) {
  Scene scene = assemble_scene(s, container_pose, log);
  settle_bed(s, scene, log);
  return scene;
}

}  // namespace drumroll
