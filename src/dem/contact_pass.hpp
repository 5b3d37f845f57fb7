#pragma once
// One step's contact pass over a range of grains, what World::contact_pass schedules
// (contact_pass.cpp): the range's pairs, spheres only (sphere_pairs.cpp) or any shapes
// (mixed_pairs.cpp), then its wall contacts (wall_contacts.cpp). Each entry (i, j > i) of the
// neighbour list is evaluated once and its force, torques and losses are added to both grains
// directly: grain i's share gathered over its partners and added once, j's straight into its
// arrays. The schedule (slab_schedule.hpp) never lets two threads write one grain.
#include <cstdint>

#include "dem/world.hpp"

namespace drumroll::dem {

// How many live pairs ahead the force passes fetch what a pair reads and writes, enough to
// cover a miss.
inline constexpr std::size_t kPrefetchAhead = 8;

class ContactPass {
 public:
  ContactPass(World& world, double dt_history);

  // Spheres, grains [first, end), in two passes: first every candidate's distance, which lists
  // without a branch the pairs that touch or have just come apart (known from one activity byte
  // per candidate, not from its 40-byte history); then the forces of that list, kPairLanes pairs
  // at a time in SIMD lanes (pair_lanes.hpp), fetching the histories ahead, added to the grains
  // in list order. Most candidates are apart, so the first pass does not stream their histories.
  void sphere_pairs(std::int64_t first, std::int64_t end);
  // Any shapes, grains [first, end), in three passes: screening in list order (what needs no
  // solve is settled there, and cold starts are solved), the warm-started super-quadric solves
  // eight at a time (superquadric_pair_lanes.hpp), then the live pairs' forces in lanes as for
  // spheres, both grains' motion gathered from their two-line records (GrainMotion). Failed
  // solves are counted into `failures`.
  void mixed_pairs(std::int64_t first, std::int64_t end, std::int64_t& failures);
  // The range's wall contacts, right after its pairs while its grains are still in cache; the
  // loads on the walls go to force and torque (one entry per wall).
  void walls(std::int64_t first, std::int64_t end, Vec3* force, Vec3* torque);

 private:
  // What grain i gathers over its partners, added to its arrays once at the end.
  struct GrainSums {
    Vec3 f = Vec3::Zero(), torque = Vec3::Zero();
    double e_normal = 0, e_tangential = 0, e_sliding = 0;
  };
  // What a pair's contact adds to its two grains (i's share into sum, j's into its arrays): the
  // force on i, the torques arm x force about each centre (i receives +torque_i, j -torque_j),
  // and the step's losses, shared equally.
  void add_contact(GrainSums& sum, std::int32_t j, const Vec3& force, const Vec3& torque_i, const Vec3& torque_j,
                   double e_normal, double e_tangential, double e_sliding) {
    sum.f += force;
    sum.torque += torque_i;
    s_.f[j] -= force;
    s_.torque[j] -= torque_j;
    sum.e_normal += 0.5 * e_normal, sum.e_tangential += 0.5 * e_tangential, sum.e_sliding += 0.5 * e_sliding;
    diss_[kNormalDashpotPP][j] += 0.5 * e_normal;
    diss_[kTangentialDashpotPP][j] += 0.5 * e_tangential;
    diss_[kSlidingPP][j] += 0.5 * e_sliding;
  }
  // A pair found apart: if its contact has just opened, the tangential spring it leaves is lost
  // (half by each grain) and its history cleared.
  void release_if_open(GrainSums& sum, std::int32_t j, ContactHistory& hist) {
    if (activity_of(hist) != PairActivity::Active) return;
    const double released = 0.5 * tangential_elastic_energy(law_, hist.xi);
    sum.e_sliding += released;
    diss_[kSlidingPP][j] += released;
    hist = ContactHistory{};
  }
  void add_sums(std::int64_t i, const GrainSums& sum) {
    s_.f[i] += sum.f;
    s_.torque[i] += sum.torque;
    diss_[kNormalDashpotPP][i] += sum.e_normal;
    diss_[kTangentialDashpotPP][i] += sum.e_tangential;
    diss_[kSlidingPP][i] += sum.e_sliding;
  }
  // Lane l's pair, list entry k, from the lane kernels: its history and its share of the sums.
  void add_lane(const PairLanes& lanes, int l, GrainSums& sum, std::int32_t k) {
    const std::int32_t j = w_.nlist_.partner[k];
    ContactHistory& hist = w_.pair_history_[k];
    if (!lanes.touching[l]) return release_if_open(sum, j, hist);
    hist.xi = Vec3(lanes.spring[0][l], lanes.spring[1][l], lanes.spring[2][l]);
    hist.overlap = lanes.overlap[l];
    hist.damping = lanes.damping[l];
    add_contact(sum, j, Vec3(lanes.force[0][l], lanes.force[1][l], lanes.force[2][l]),
                Vec3(lanes.torque_i[0][l], lanes.torque_i[1][l], lanes.torque_i[2][l]),
                Vec3(lanes.torque_j[0][l], lanes.torque_j[1][l], lanes.torque_j[2][l]), lanes.e_normal[l],
                lanes.e_tangential[l], lanes.e_sliding[l]);
  }

  World& w_;
  ParticleState& s_;
  const ParticleProperties& pr_;
  std::array<std::vector<double>, kDissipationChannels>& diss_;
  const LawTerms& law_;
  double dt_, dt_history_;
  bool carry_;  // super-quadric contacts may be carried (not at initialisation: dt_history 0)
};

}  // namespace drumroll::dem
