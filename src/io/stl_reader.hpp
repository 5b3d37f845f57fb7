#pragma once
// STL files (ASCII or binary) as triangle soups.
#include <array>
#include <string>
#include <vector>

#include "dem/math.hpp"

namespace drumroll::io {

// Throws InputError naming the file (and line for ASCII) when the file is missing or malformed.
std::vector<std::array<Vec3, 3>> read_stl(const std::string& path);

}  // namespace drumroll::io
