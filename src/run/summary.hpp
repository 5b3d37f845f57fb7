#pragma once
// summary.json: what a run did and what it found, for people and for sweeps.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "coupling/container_log.hpp"
#include "dem/world.hpp"
#include "run/output_schedule.hpp"
#include "run/run.hpp"
#include "run/scene.hpp"

namespace drumroll {

struct RunTiming {
  double loop_seconds = 0;   // the time loop only
  double total_seconds = 0;  // including set-up and settling
  // This process alone: a resumed run's totals above include the processes before it.
  double process_loop_seconds = 0;
  std::int64_t process_steps = 0;
  // The host's steal over this process's time loop (host_steal.hpp); unknown off Linux.
  std::optional<double> process_host_steal;
};

class SummaryBuilder {
 public:
  SummaryBuilder(const Scenario& s, const Scene& scene, const dem::World& world, const OutputSchedule& schedule)
      : s_(s), scene_(scene), world_(world), schedule_(schedule) {}
  void set_container(const coupling::ContainerLog* log, double mass, double inertia, double initial_energy) {
    log_ = log, container_mass_ = mass, container_inertia_ = inertia, container_e0_ = initial_energy;
  }
  // Simulated times at which the run was resumed from a checkpoint.
  void set_resumed_at(std::vector<double> t) { resumed_at_ = std::move(t); }
  // Balance of grains and container together, relative to their initial energy.
  double system_balance_error(const dem::EnergyTotals& e, const coupling::ContainerSample& c) const;
  void write(const std::string& path, const RunResult& r, const RunTiming& timing, double worst_error) const;
  void print(std::ostream& o, const RunResult& r) const;

 private:
  // Where the container stopped and how (at rest or rocking), or why it did not; the
  // experiment's own rest time beside it when the scenario gives one ([reference]).
  void print_container(std::ostream& o, const RunResult& r) const;

  const Scenario& s_;
  const Scene& scene_;
  const dem::World& world_;
  const OutputSchedule& schedule_;
  const coupling::ContainerLog* log_ = nullptr;
  double container_mass_ = 0, container_inertia_ = 0, container_e0_ = 0;
  std::vector<double> resumed_at_;
};

void print_profile(std::ostream& o, const dem::Profile& p, double loop_seconds, std::int64_t steps, std::size_t particles);

}  // namespace drumroll
