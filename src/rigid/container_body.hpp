#pragma once
// Mass properties of the rolling container, and of the container with a glued (frozen) fill.
// Motion is planar: only the moment of inertia about the z axis matters.
#include <vector>

#include "dem/math.hpp"

namespace drumroll::rigid {

struct ContainerBody {
  double mass = 0;               // [kg]
  double inertia = 0;            // about the centre of mass, z axis [kg m^2]
  Vec3 com_offset = Vec3::Zero();  // centre of mass relative to the axis, container frame [m]
  double outer_radius = 0.04;    // rolling radius [m]
  double length = 0.2;           // along the axis [m]
  double friction = 0.8;         // against ramp and floor
  double restitution = 0.0;
  double rolling_resistance = 0.0;
};

// A tube of the given radii and length with two end caps of the same wall thickness on it:
// mass and moment of inertia about its axis.
void tube_with_caps(double inner_radius, double outer_radius, double inner_length, double density,
                    double& mass, double& inertia);

// Adds point-like grains (mass m_i at container-frame positions r_i, own inertia about z I_i) to
// a body whose centre of mass is on the axis: the combined mass, centre and inertia about it.
ContainerBody with_glued_fill(const ContainerBody& empty, const std::vector<double>& mass,
                              const std::vector<Vec3>& position, const std::vector<double>& inertia_z);

}  // namespace drumroll::rigid
