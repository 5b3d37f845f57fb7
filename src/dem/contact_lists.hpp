#pragma once
// Per-contact state kept across steps, aligned with the candidate lists it belongs to.
#include <cstdint>
#include <vector>

#include "dem/math.hpp"

namespace drumroll::dem {

// History of one candidate contact: the tangential spring and the overlap of the last step.
struct ContactHistory {
  Vec3 xi = Vec3::Zero();  // tangential spring displacement of i relative to its partner [m]
  double overlap = 0.0;    // overlap at the last force evaluation, 0 if apart [m]
  double damping = 0.0;    // C_n of the pair, set when the contact starts [N s/m]
};

// Whether a candidate's history holds a live contact (an overlap or a spring). An enum, not a
// uint8_t: a store through a char type may alias anything and would make the compiler reload
// every array pointer of the pair loop after it.
enum class PairActivity : std::uint8_t { Apart = 0, Active = 1 };

inline PairActivity activity_of(const ContactHistory& h) {
  return (h.overlap > 0 || h.xi.squaredNorm() > 0) ? PairActivity::Active : PairActivity::Apart;
}

struct WallCandidate {
  std::int32_t wall = 0;
  std::int32_t feature = 0;  // cylinder part, or triangle index of a mesh
};

// Particle-wall candidates, CSR by particle, ordered by (wall, feature) within a particle.
struct WallContactList {
  std::vector<std::int32_t> start;         // N + 1
  std::vector<WallCandidate> candidate;
  std::vector<ContactHistory> history;
  // Per candidate, a super-quadric's contact with a cylinder side: the outward radial direction
  // of last step's contact (world frame), zero if none; it warm-starts this step's support.
  std::vector<Vec3> support_direction;
  std::vector<std::vector<Vec3>> key_at_build;  // [wall][particle]: Wall::gap_key at build
};

}  // namespace drumroll::dem
