// The contact pass: particle-particle contacts, then each range's particle-wall contacts. Each
// entry (i, j > i) of the neighbour list is evaluated once and its force, torques and losses are
// added to both grains directly. Runs of slabs that share no grain go in parallel (see
// neighbor_list.hpp): no grain is written by two threads at once, and every grain's
// contributions arrive in the same order whatever the thread count.
//
// A bed of spheres goes in two passes per slab range: first every candidate's distance, which
// lists without a branch the pairs that touch or have just come apart (known from one activity
// byte per candidate, not from its 40-byte history); then the forces of that list, eight pairs
// at a time in SIMD lanes (pair_lanes.hpp), fetching the histories ahead, and added to
// the grains in list order. Most candidates are apart (in the rotating drum about one in
// fifteen touches), so the first pass does not stream their histories. The pairs and the order
// of every sum are those of a one-pass loop; the lanes call the one contact law (contact_law.hpp).
//
// Scenes with super-quadrics go in three passes per range: screening in list order (what needs
// no solve is settled there, and cold starts are solved), the warm-started solves eight at a
// time (superquadric_pair_lanes.hpp), then the live pairs' forces in lanes as for spheres, in
// list order, both grains' motion gathered from their two-line records (GrainMotion).
//
// Each range's wall contacts follow its pairs (wall_contacts.cpp), while the range's grains are
// still in cache.
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "dem/contact_force.hpp"
#include "dem/sphere_geometry.hpp"
#include "dem/pair_lanes.hpp"
#include "dem/run_blocks.hpp"
#include "dem/superquadric_contact.hpp"
#include "dem/superquadric_pair_lanes.hpp"
#include "dem/world.hpp"

namespace drumroll::dem {

namespace {

// What grain i gathers over its partners, added to its arrays once at the end.
struct GrainSums {
  Vec3 f = Vec3::Zero(), torque = Vec3::Zero();
  double e_normal = 0, e_tangential = 0, e_sliding = 0;
};

// How many live pairs ahead the second pass fetches histories, enough to cover a miss.
constexpr std::size_t kPrefetchAhead = 8;
// How many candidates ahead the mixed loop's screening fetches the partner (its prepared body,
// three cache lines, and position) and the warm start. The screening waits on these loads, not
// on arithmetic, so fetching them ahead shortens the paper scene's pair phase (bench/README.md).
constexpr std::int32_t kScreenAhead = 8;

struct PairRef {
  std::int32_t i, k;  // grain i and its list entry k
};

// A candidate of the mixed loop that adds to its grains: touching, just come apart (its
// history still active), or waiting for its super-quadric solve (job >= 0).
struct LivePair {
  std::int32_t i, k, job;
  bool touching;
  ContactGeometry geometry;
};

// Pair (i, j) with history h into lane l.
void load_lane(PairLanes& p, int l, const ParticleState& s, const ParticleProperties& pr,
               std::int32_t i, std::int32_t j, const ContactHistory& h) {
  for (int d = 0; d < 3; ++d) {
    p.xi[d][l] = s.x[i][d], p.xj[d][l] = s.x[j][d];
    p.vi[d][l] = s.v[i][d], p.wi[d][l] = s.omega[i][d];
    p.vj[d][l] = s.v[j][d], p.wj[d][l] = s.omega[j][d];
    p.vi_end[d][l] = s.v_end[i][d], p.wi_end[d][l] = s.omega_end[i][d];
    p.vj_end[d][l] = s.v_end[j][d], p.wj_end[d][l] = s.omega_end[j][d];
    p.spring[d][l] = h.xi[d];
  }
  p.ri[l] = pr.bound_radius[i], p.rj[l] = pr.bound_radius[j];
  p.inv_mi[l] = pr.inv_mass[i], p.inv_mj[l] = pr.inv_mass[j];
  p.damping[l] = h.damping;
}

// The same from the grains' motion records (mixed loop: the geometry is given, so the bounding
// radii are not needed).
void load_lane(PairLanes& p, int l, const GrainMotion& a, const GrainMotion& b, const ContactHistory& h) {
  for (int d = 0; d < 3; ++d) {
    p.xi[d][l] = a.x[d], p.xj[d][l] = b.x[d];
    p.vi[d][l] = a.v[d], p.wi[d][l] = a.omega[d];
    p.vj[d][l] = b.v[d], p.wj[d][l] = b.omega[d];
    p.vi_end[d][l] = a.v_end[d], p.wi_end[d][l] = a.omega_end[d];
    p.vj_end[d][l] = b.v_end[d], p.wj_end[d][l] = b.omega_end[d];
    p.spring[d][l] = h.xi[d];
  }
  p.inv_mi[l] = a.inv_mass, p.inv_mj[l] = b.inv_mass;
  p.damping[l] = h.damping;
}

Vec3 lane_vec(const double (&lanes)[3][kPairLanes], int l) {
  return Vec3(lanes[0][l], lanes[1][l], lanes[2][l]);
}

}  // namespace

double World::compute_contacts(double dt_history) {
  ParticleState& s = particles_.state;
  const ParticleProperties& pr = particles_.props;
  auto& diss = particles_.energy.dissipated;
  const std::int64_t n = static_cast<std::int64_t>(particles_.size());
  const LawTerms& law = pp_terms_;
  const Vec3 gravity = settings_.gravity;

  const double dt = settings_.dt;
  const bool only_spheres = !has_superquadrics_;
  // Not at initialisation (dt_history 0): the first forces come from exact solves.
  const bool carry = settings_.carry.steps > 0 && dt_history > 0;
  if (has_superquadrics_) sq_bodies_.resize(n), motion_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    s.f[i] = pr.mass[i] * gravity;
    s.torque[i] = Vec3::Zero();
    if (has_superquadrics_) {
      sq_bodies_[i] = superquadric_body(particles_, i);
      motion_[i] = motion_from_arrays(i);
    }
  }

  // What a pair's contact adds to its two grains (i's share into sum, j's into its arrays): the
  // force on i, the torques arm x force about each centre (i receives +torque_i, j -torque_j),
  // and the step's losses, shared equally. Both the scalar and the lane path go through these.
  auto add_contact = [&](GrainSums& sum, std::int32_t j, const Vec3& force, const Vec3& torque_i,
                         const Vec3& torque_j, double e_normal, double e_tangential, double e_sliding) {
    sum.f += force;
    sum.torque += torque_i;
    s.f[j] -= force;
    s.torque[j] -= torque_j;
    sum.e_normal += 0.5 * e_normal, sum.e_tangential += 0.5 * e_tangential, sum.e_sliding += 0.5 * e_sliding;
    diss[kNormalDashpotPP][j] += 0.5 * e_normal;
    diss[kTangentialDashpotPP][j] += 0.5 * e_tangential;
    diss[kSlidingPP][j] += 0.5 * e_sliding;
  };
  // A pair found apart: if its contact has just opened, the tangential spring it leaves is lost
  // (half by each grain) and its history cleared.
  auto release_if_open = [&](GrainSums& sum, std::int32_t j, ContactHistory& hist) {
    if (activity_of(hist) != PairActivity::Active) return;
    const double released = 0.5 * tangential_elastic_energy(law, hist.xi);
    sum.e_sliding += released;
    diss[kSlidingPP][j] += released;
    hist = ContactHistory{};
  };

  auto add_sums = [&](std::int64_t i, const GrainSums& sum) {
    s.f[i] += sum.f;
    s.torque[i] += sum.torque;
    diss[kNormalDashpotPP][i] += sum.e_normal;
    diss[kTangentialDashpotPP][i] += sum.e_tangential;
    diss[kSlidingPP][i] += sum.e_sliding;
  };
  // Lane l's pair, list entry k, from the lane kernels: its history and its share of the sums.
  auto add_lane = [&](const PairLanes& lanes, int l, GrainSums& sum, std::int32_t k) {
    const std::int32_t j = nlist_.partner[k];
    ContactHistory& hist = pair_history_[k];
    if (!lanes.touching[l]) return release_if_open(sum, j, hist);
    hist.xi = lane_vec(lanes.spring, l);
    hist.overlap = lanes.overlap[l];
    hist.damping = lanes.damping[l];
    add_contact(sum, j, lane_vec(lanes.force, l), lane_vec(lanes.torque_i, l), lane_vec(lanes.torque_j, l),
                lanes.e_normal[l], lanes.e_tangential[l], lanes.e_sliding[l]);
  };

  // Spheres, grains [first, end): the two passes (see the top of the file).
  auto sphere_range = [&](std::int64_t first, std::int64_t end) {
    // Each thread keeps its list between steps: no allocation once it has grown.
    static thread_local std::vector<PairRef> live;
    live.resize(std::max<std::size_t>(live.size(), static_cast<std::size_t>(nlist_.start[end] - nlist_.start[first])));
    std::size_t count = 0;
    for (std::int64_t i = first; i < end; ++i) {
      const Vec3 xi = s.x[i];
      const double ri = pr.bound_radius[i];
      for (std::int32_t k = nlist_.start[i]; k < nlist_.start[i + 1]; ++k) {
        const std::int32_t j = nlist_.partner[k];
        const double reach = ri + pr.bound_radius[j];
        const bool keep = ((xi - s.x[j]).squaredNorm() < reach * reach) | (pair_active_[k] == PairActivity::Active);
        live[count] = {static_cast<std::int32_t>(i), k};
        count += keep;
      }
    }
    // Then the live pairs' forces, kPairLanes at a time, added to the grains in list order.
    static thread_local PairLanes lanes;
    std::int32_t current = count > 0 ? live[0].i : 0;
    GrainSums sum;
    for (std::size_t e0 = 0; e0 < count; e0 += kPairLanes) {
      const int m = static_cast<int>(std::min<std::size_t>(kPairLanes, count - e0));
      for (int l = 0; l < m; ++l) {
        const std::size_t e = e0 + l;
        // The histories of the live pairs are scattered through the list: fetch ahead.
        if (e + kPrefetchAhead < count) __builtin_prefetch(&pair_history_[live[e + kPrefetchAhead].k]);
        load_lane(lanes, l, s, pr, live[e].i, nlist_.partner[live[e].k], pair_history_[live[e].k]);
      }
      solve_sphere_pairs(law, dt_history, lanes);
      for (int l = 0; l < m; ++l) {
        const std::int32_t i = live[e0 + l].i, k = live[e0 + l].k;
        if (i != current) {
          add_sums(current, sum);
          sum = GrainSums{}, current = i;
        }
        add_lane(lanes, l, sum, k);
        pair_active_[k] = lanes.touching[l] ? PairActivity::Active : PairActivity::Apart;
      }
    }
    if (count > 0) add_sums(current, sum);
  };

  // Any shapes, grains [first, end), in three passes. First each candidate is screened in list
  // order (bounding spheres, the distance bound, the kept plane, the boxes): sphere pairs and
  // cold starts are settled there, warm-started super-quadric pairs become jobs; then the jobs
  // are solved eight at a time (superquadric_pair_lanes.hpp); then the live pairs' forces are
  // added in list order. (failures: the calling thread's count.)
  auto mixed_range = [&](std::int64_t first, std::int64_t end, std::int64_t& failures) {
    // Each thread keeps its lists between steps: no allocation once they have grown.
    static thread_local std::vector<LivePair> live;
    static thread_local std::vector<SqWarmJob> jobs;
    static thread_local std::vector<SqResult> job_results;
    static thread_local std::vector<ContactGeometry> job_geometry;
    live.clear();
    jobs.clear();
    const std::int32_t entries = static_cast<std::int32_t>(nlist_.entries());
    for (std::int64_t i = first; i < end; ++i) {
      const bool sphere_i = pr.shape[i] == ShapeKind::Sphere;
      const Vec3 xi = s.x[i];
      const double ri = pr.bound_radius[i];
      const StepMotion motion_i{xi, s.v[i], s.omega[i], ri};  // for the slack and the carry
      for (std::int32_t k = nlist_.start[i]; k < nlist_.start[i + 1]; ++k) {
        if (k + kScreenAhead < entries) {
          const std::int32_t ja = nlist_.partner[k + kScreenAhead];
          const char* body = reinterpret_cast<const char*>(&sq_bodies_[ja]);
          __builtin_prefetch(body);
          __builtin_prefetch(body + 64);
          __builtin_prefetch(body + 128);
          __builtin_prefetch(&motion_[ja]);
          __builtin_prefetch(&pair_warm_[k + kScreenAhead]);
        }
        const std::int32_t j = nlist_.partner[k];
        const SqBody& body_j = sq_bodies_[j];  // its centre and bounding radius: those of s and pr
        const GrainMotion& mj = motion_[j];  // its v and omega
        LivePair e{static_cast<std::int32_t>(i), k, -1, false, {}};
        if (sphere_i && body_j.sphere) {
          e.touching = sphere_sphere(xi, ri, body_j.centre, body_j.bound, e.geometry);
        } else {
          SuperquadricWarmStart& warm = pair_warm_[k];
          const double reach = ri + body_j.bound;
          Vec3 x = Vec3::Zero();
          double lambda = 1.0;
          if ((body_j.centre - xi).squaredNorm() >= reach * reach) {
            // Bounding spheres apart. The slack is not kept up to date meanwhile, so it is
            // void; the bound it would take from the spheres is ~0 where they start to overlap.
            if (warm.slack != 0) warm.slack = 0;
          } else if (warm.slack > 0 &&
                     (warm.slack = std::max(
                          warm.slack - separation_loss(motion_i, {body_j.centre, mj.v, mj.omega, body_j.bound}, dt),
                          0.0)) > 0) {
            // Known to be apart: no solve while the margin lasts. (A spent margin is 0, not
            // negative: a negative slack is a touching pair's overlap, for the carry.)
          } else if (carry && !sphere_i && !body_j.sphere &&
                     carry_superquadric_contact(sq_bodies_[i], body_j, motion_i,
                                                {body_j.centre, mj.v, mj.omega, body_j.bound}, dt,
                                                settings_.carry, warm, e.geometry)) {
            e.touching = true;  // last step's geometry, carried (superquadric_contact.hpp)
          } else if (const SqScreen screen = screen_superquadric_pair(sq_bodies_[i], body_j, warm, x, lambda);
                     screen == SqScreen::Warm && !sphere_i && !body_j.sphere) {
            e.job = static_cast<std::int32_t>(jobs.size());
            jobs.push_back({static_cast<std::int32_t>(i), j, &warm, x, lambda});
          } else if (screen != SqScreen::Apart) {
            const SqResult res = solve_superquadric_pair(sq_bodies_[i], body_j, warm, screen, x, lambda, e.geometry);
            failures += (res == SqResult::Failed);
            e.touching = res == SqResult::Touching;
          }
        }
        // Apart with no contact to release: nothing to add (known from the activity byte, as for
        // spheres, without loading the history).
        if (e.touching || e.job >= 0 || pair_active_[k] == PairActivity::Active) live.push_back(e);
      }
    }
    failures += solve_warm_superquadric_pairs(sq_bodies_, jobs, job_results, job_geometry);
    // The live pairs' forces, kPairLanes at a time, added to the grains in list order.
    static thread_local PairLanes lanes;
    std::int32_t current = live.empty() ? 0 : live[0].i;
    GrainSums sum;
    for (std::size_t e0 = 0; e0 < live.size(); e0 += kPairLanes) {
      const int m = static_cast<int>(std::min<std::size_t>(kPairLanes, live.size() - e0));
      for (int l = 0; l < m; ++l) {
        const LivePair& e = live[e0 + l];
        if (e0 + l + kPrefetchAhead < live.size()) {  // what the pair ahead will read and write
          const LivePair& ahead = live[e0 + l + kPrefetchAhead];
          const std::int32_t ja = nlist_.partner[ahead.k];
          __builtin_prefetch(&pair_history_[ahead.k]);
          __builtin_prefetch(&s.f[ja], 1);
          __builtin_prefetch(&s.torque[ja], 1);
          __builtin_prefetch(&motion_[ja]);
          __builtin_prefetch(reinterpret_cast<const char*>(&motion_[ja]) + 64);
          __builtin_prefetch(&diss[kNormalDashpotPP][ja], 1);
          __builtin_prefetch(&diss[kTangentialDashpotPP][ja], 1);
          __builtin_prefetch(&diss[kSlidingPP][ja], 1);
        }
        const bool job = e.job >= 0;
        const ContactGeometry& g = job ? job_geometry[e.job] : e.geometry;
        load_lane(lanes, l, motion_[e.i], motion_[nlist_.partner[e.k]], pair_history_[e.k]);
        lanes.touching[l] = job ? job_results[e.job] == SqResult::Touching : e.touching;
        for (int d = 0; d < 3; ++d) lanes.normal[d][l] = g.normal[d], lanes.point[d][l] = g.point[d];
        lanes.overlap[l] = g.overlap;
      }
      solve_pairs_at_contacts(law, dt_history, lanes);
      for (int l = 0; l < m; ++l) {
        const LivePair& e = live[e0 + l];
        if (e.i != current) {
          add_sums(current, sum);
          sum = GrainSums{}, current = e.i;
        }
        add_lane(lanes, l, sum, e.k);
        pair_active_[e.k] = lanes.touching[l] ? PairActivity::Active : PairActivity::Apart;
      }
    }
    if (!live.empty()) add_sums(current, sum);
  };

  // Slabs go in runs of consecutive slabs. First every run but its last slab, the runs in
  // parallel and each swept in order by one thread, so the next slab's grains, loaded as
  // partners, are still in cache when their own turn comes; then the runs' last slabs (each
  // writes into the next run's first slab, and no two of them meet), in parallel. (Two slabs
  // of one phase are never adjacent: runs are at least two slabs long.) The runs
  // depend on the slab count only: every grain's contributions arrive in the same order
  // whatever the thread count.
  const std::int64_t slabs = static_cast<std::int64_t>(nlist_.slab_start.size()) - 1;
  const std::int64_t run = std::clamp<std::int64_t>(slabs / 16, 2, 8);
  const std::int64_t runs = (slabs + run - 1) / run;
  // The wall contacts of a range's grains, right after its pairs: the grains' prepared bodies,
  // motion records and force sums are still in cache. In a pass of their own after all pairs,
  // the paper scene's 8 000 grains on the cylinder side missed on them: against that pass, loop
  // time 0.97 (t = 0.1 s), 0.985 (0.9 s) and 0.95 (0.3 s) of 400 steps, the wall share down by
  // a quarter; the drum 0.90-0.92 (analytic) and 0.76-0.99 (mesh) of 3000 steps. Each range's
  // loads on the walls go to its own slot, summed in a fixed order at the end.
  const std::size_t nw = walls_.size();
  wall_slot_force_.assign(2 * runs * nw, Vec3::Zero());
  wall_slot_torque_.assign(2 * runs * nw, Vec3::Zero());
  auto walls_of_range = [&](std::int64_t first, std::int64_t end, Vec3* force, Vec3* torque) {
    for (std::int64_t i = first; i < end; ++i)
      if (wall_list_.start[i] != wall_list_.start[i + 1])
        wall_contacts_of(i, dt_history, s.f[i], s.torque[i], force, torque);
  };
  auto evaluate_run = [&](std::int64_t r, int phase, std::int64_t& failures, double& wall_seconds) {
    // The final run has no next run to write into: all of it goes in the first phase.
    const bool final_run = r == runs - 1;
    const std::int64_t last = std::min(slabs, (r + 1) * run) - 1;
    const std::int64_t first_slab = phase == 0 ? r * run : (final_run ? last + 1 : last);
    const std::int64_t end_slab = (phase == 0 && !final_run) ? last : last + 1;
    const std::int64_t first = nlist_.slab_start[first_slab], end = nlist_.slab_start[end_slab];
    if (only_spheres) sphere_range(first, end);
    else mixed_range(first, end, failures);
    const double walls_start = omp_get_wtime();
    const std::size_t slot = static_cast<std::size_t>(phase * runs + r) * nw;  // data(): valid with no walls
    walls_of_range(first, end, wall_slot_force_.data() + slot, wall_slot_torque_.data() + slot);
    wall_seconds += omp_get_wtime() - walls_start;
  };
  // Each thread owns one block of consecutive runs per phase rather than taking runs as it
  // comes free: its runs are then the grains the integrator's static split gives the same
  // thread, which stay in that core's cache (with runs handed out dynamically the integration
  // took 1.4 s instead of 1.0 s, 2000 drum steps). The blocks hold about equal shares of the time
  // each run took at the last step (smoothed), or, with no such times yet, of candidates: a run's
  // cost is not proportional to its candidates (touching super-quadric pairs cost far more than
  // the rest). A thread done with its block takes what is left of the others from their ends
  // (run_blocks.hpp). Split by candidates alone, the two threads of the paper scene waited at
  // the phases' ends 0.45 and 0.61 s of a 5.95 s pair phase (400 steps after release), against
  // 0.23 and 0.11 s of a 5.82 s one so split. Which thread evaluates a run changes no sum.
  auto first_entry_of_run = [&](std::int64_t r) { return nlist_.start[nlist_.slab_start[std::min(slabs, r * run)]]; };
  for (auto& seconds : run_seconds_)
    if (static_cast<std::int64_t>(seconds.size()) != runs) seconds.assign(runs, 0.0);
  std::vector<double>(&cost)[2] = run_cost_prefix_;
  for (int phase = 0; phase < 2; ++phase) {
    cost[phase].resize(runs + 1);
    cost[phase][0] = 0;
    for (std::int64_t r = 0; r < runs; ++r) cost[phase][r + 1] = cost[phase][r] + run_seconds_[phase][r];
    if (!(cost[phase][runs] > 0))  // no times yet: candidates
      for (std::int64_t r = 0; r <= runs; ++r) cost[phase][r] = static_cast<double>(first_entry_of_run(r));
  }
  auto first_run_of_thread = [&](int t, int threads, int phase) {
    if (t == threads) return runs;
    const double target = cost[phase][runs] * t / threads;
    // the first run whose preceding runs' cost reaches target
    return static_cast<std::int64_t>(std::lower_bound(cost[phase].begin(), cost[phase].begin() + runs, target) -
                                     cost[phase].begin());
  };
  for (RunBlocks& blocks : run_blocks_) blocks.reset(omp_get_max_threads());
  std::int64_t failures = 0;
  double wall_seconds = 0;
  int threads_used = 1;
#pragma omp parallel reduction(+ : failures, wall_seconds)
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
#pragma omp single nowait
    threads_used = threads;
    for (int phase = 0; phase < 2; ++phase)
      run_blocks_[phase].set(t, first_run_of_thread(t, threads, phase), first_run_of_thread(t + 1, threads, phase));
    for (int phase = 0; phase < 2; ++phase) {
#pragma omp barrier
      for (std::int64_t r; (r = run_blocks_[phase].take(t)) >= 0;) {
        const double start = omp_get_wtime();
        evaluate_run(r, phase, failures, wall_seconds);
        const double took = omp_get_wtime() - start;
        double& seconds = run_seconds_[phase][r];
        seconds = seconds > 0 ? 0.5 * (seconds + took) : took;
      }
    }
  }
  sq_failures_ += failures;
  for (std::size_t w = 0; w < nw; ++w) {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    for (std::int64_t slot = 0; slot < 2 * runs; ++slot)
      force += wall_slot_force_[slot * nw + w], torque += wall_slot_torque_[slot * nw + w];
    walls_[w].force = force;
    walls_[w].torque = torque;
  }
  return wall_seconds / threads_used;
}

}  // namespace drumroll::dem
