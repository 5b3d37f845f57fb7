#pragma once
// Quantities in scenario files: a bare number is in SI units (degrees for keys named *_deg);
// a string carries its unit, e.g. "37.5 mm", "5 us", "600 N/m", "1600 kg/m^3", "20 rpm".
// The unit must have the dimension the key expects, so "5 mm" for a time step is refused.
#include <optional>
#include <string>

namespace drumroll {

struct Dimension {
  int length = 0, mass = 0, time = 0;
  bool operator==(const Dimension&) const = default;
};

namespace dim {
inline constexpr Dimension kNone{0, 0, 0};
inline constexpr Dimension kLength{1, 0, 0};
inline constexpr Dimension kMass{0, 1, 0};
inline constexpr Dimension kTime{0, 0, 1};
inline constexpr Dimension kVelocity{1, 0, -1};
inline constexpr Dimension kAcceleration{1, 0, -2};
inline constexpr Dimension kRate{0, 0, -1};  // angular velocity [rad/s], frequency
inline constexpr Dimension kStiffness{0, 1, -2};
inline constexpr Dimension kDensity{-3, 1, 0};
inline constexpr Dimension kInertia{2, 1, 0};
inline constexpr Dimension kEnergy{2, 1, -2};
}  // namespace dim

std::string describe(const Dimension& d);

struct Quantity {
  double value = 0;  // SI
  Dimension dimension;
};

// Parses "<number> <unit>"; returns nullopt with `error` set if the text is not understood.
std::optional<Quantity> parse_quantity(const std::string& text, std::string& error);

}  // namespace drumroll
