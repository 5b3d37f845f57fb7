#pragma once
// The run's time series: one row of energies, losses, loss rates and container state per
// sample, the stability watch on it, and the per-grain dissipation rates the snapshots show.
#include <optional>
#include <string>
#include <vector>

#include "coupling/container_motion.hpp"
#include "dem/world.hpp"
#include "io/run_output.hpp"
#include "restart/state_archive.hpp"
#include "run/summary.hpp"

namespace drumroll {

std::vector<std::string> series_columns(bool container);

class SeriesSampler {
 public:
  SeriesSampler(const Scenario& s, const Scene& scene, const SummaryBuilder& summary)
      : s_(s), scene_(scene), summary_(summary) {}
  // Appends a row; returns why the run must stop if it went unstable.
  std::optional<std::string> sample(const dem::World& world, const coupling::ContainerMotion* motion, io::RunOutput& out);
  // Dissipation rate of each grain over the last complete series interval: the one ending at
  // the snapshot when it falls on a sample, else at the sample before it. Always one
  // series_every long (but for a run's last, off-schedule sample), so snapshots compare: a
  // window cut at the snapshot could be a single step.
  io::ParticleFields fields(const dem::Particles& p) const;
  double worst_error() const { return worst_error_; }

  void save_state(restart::StateArchive& a) const;
  void restore_state(const restart::StateArchive& a);

 private:
  void remember(const dem::Particles& p, double t);

  const Scenario& s_;
  const Scene& scene_;
  const SummaryBuilder& summary_;
  double prev_t_ = 0, prev_dn_ = 0, prev_dt_ = 0;
  double worst_error_ = 0;
  // Cumulative losses of each grain at the previous sample, by grain id (the solver reorders).
  std::vector<double> normal_prev_, tangential_prev_;
  // Each grain's loss rates over the interval that ended at the previous sample, by grain id.
  std::vector<double> normal_rate_, tangential_rate_;
};

}  // namespace drumroll
