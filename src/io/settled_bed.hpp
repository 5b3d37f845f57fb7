#pragma once
// A settled grain bed saved to HDF5 and reused, so runs need not repeat the settling. Positions
// and orientations are stored in the frame of the container they settled in (the world frame if
// there is none), so a bed settled once can be placed in a container released elsewhere.
#include <string>

#include "dem/particles.hpp"
#include "dem/wall.hpp"

namespace drumroll::io {

void write_settled_bed(const std::string& path, const dem::Particles& p, const dem::WallPose& frame);
// Velocities are kept (in the frame); throws InputError if the file is missing or malformed.
dem::Particles read_settled_bed(const std::string& path, const dem::WallPose& frame);

}  // namespace drumroll::io
