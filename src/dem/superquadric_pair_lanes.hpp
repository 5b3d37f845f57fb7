#pragma once
// Warm-started super-quadric pairs, eight at a time. In a packed bed nearly every touching pair's
// midway point is accepted after the first Newton step from last step's point (1.07 steps per
// solve in the paper scene), so that first step - both gauges with their Hessians at the point
// and the bordered 4x4 solve - is the solve's cost. Here it runs for eight pairs at once, one pair
// per SIMD lane (AVX-512 holds the eight in one register): each lane does what the first pass of
// solve_midway (superquadric_contact.cpp) does, with the bordered system solved through the Schur
// complement of its symmetric 3x3 block instead of a 4x4 inverse. The finish (the common normal,
// the separating plane of a pair found apart, the exits' second-order guesses) runs in lanes as
// well, and the scalar solve's finish is that lane code run on one pair. A lane whose step is not
// accepted, or whose system is near singular, is solved by the scalar path from the same start,
// so its result is exactly the scalar one; accepted lanes agree with it to round-off. Both
// grains must be super-quadrics (SqBody::sphere false): sphere gauges are the scalar path's.
#include <cstdint>
#include <vector>

#include "dem/superquadric_contact.hpp"

namespace drumroll::dem {

constexpr int kSqPairLanes = 8;

// A pair screened Warm (screen_superquadric_pair): grains a and b (indices into the bodies),
// its warm start, and the start it gave.
struct SqWarmJob {
  std::int32_t a, b;
  SuperquadricWarmStart* warm;
  Vec3 x;
  double lambda;
};

// Eight pairs' grains and midway points, one pair per lane, and what one Newton step gives.
struct SqMidwayLanes {
  struct Grain {
    alignas(64) double centre[3][kSqPairLanes];
    alignas(64) double rotation[9][kSqPairLanes];  // body -> world, row-major
    alignas(64) double inv_half_axes[3][kSqPairLanes];
    alignas(64) double n[kSqPairLanes];
    alignas(64) double inv_n[kSqPairLanes];
    alignas(64) double bound[kSqPairLanes];
    // Out: gauge, gradient at the stepped point, Hessian (xx, yy, zz, xy, xz, yz) at the start.
    alignas(64) double g[kSqPairLanes];
    alignas(64) double grad[3][kSqPairLanes];
    alignas(64) double hess[6][kSqPairLanes];
  } a, b;
  alignas(64) double scale[kSqPairLanes];  // the smaller bounding radius
  alignas(64) double x[3][kSqPairLanes];   // in: the start; out: the stepped point
  alignas(64) double lambda[kSqPairLanes];
  alignas(64) std::int64_t accepted[kSqPairLanes];  // nonzero where the step was accepted
  // Out of finish_lanes, from x, lambda and the gauges: what finish_superquadric_pair keeps and
  // returns, but for exits whose second-order guess is not trusted (exit_trusted zero).
  struct Finish {
    alignas(64) std::int64_t touching[kSqPairLanes];
    alignas(64) double midway_body[3][kSqPairLanes];
    alignas(64) double normal[3][kSqPairLanes];  // from b into a
    alignas(64) double slack[kSqPairLanes];      // apart: the distance bound
    alignas(64) double plane[3][kSqPairLanes];   // apart: the normal in a's body frame
    alignas(64) double exit_a[kSqPairLanes], exit_b[kSqPairLanes];
    alignas(64) double curvature_a[kSqPairLanes], curvature_b[kSqPairLanes];
    alignas(64) std::int64_t exit_trusted_a[kSqPairLanes], exit_trusted_b[kSqPairLanes];
  } finish;
};

void load_midway_lane(SqMidwayLanes& p, int lane, const SqBody& a, const SqBody& b, const Vec3& x, double lambda);
// One Newton step of the midway-point system in every lane, and its acceptance test (kWarmAccept).
void midway_step_lanes(SqMidwayLanes& p);
// finish_superquadric_pair for every lane from its point, lambda and gauges (p.finish), and its
// result for lane `lane` (the untrusted exits solved there).
void finish_lanes(SqMidwayLanes& p);
SqResult finish_lane(const SqMidwayLanes& p, int lane, const SqBody& a, const SqBody& b, SuperquadricWarmStart& warm,
                     ContactGeometry& g);

// Solves every job (what solve_superquadric_pair would give for it), eight at a time; results
// and geometries by job. Returns the number of failed solves.
std::int64_t solve_warm_superquadric_pairs(const std::vector<SqBody>& bodies, const std::vector<SqWarmJob>& jobs,
                                           std::vector<SqResult>& results, std::vector<ContactGeometry>& geometry);

}  // namespace drumroll::dem
