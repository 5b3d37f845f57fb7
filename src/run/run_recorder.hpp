#pragma once
// Everything a run records: run.h5 (series, snapshots, the container's table), checkpoints,
// progress lines, and at the end summary.json, kinematics.csv and the closing report. A resumed
// run's recorder reopens the folder and restores the state its checkpoint holds, in one place.
#include <algorithm>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/container_log.hpp"
#include "io/run_output.hpp"
#include "run/progress.hpp"
#include "run/run.hpp"
#include "run/run_scene.hpp"
#include "run/run_start.hpp"
#include "run/series_sampler.hpp"
#include "run/summary.hpp"

namespace drumroll {

class RunRecorder {
 public:
  // Opens the outputs in start.out_dir. From a checkpoint, restores the world, the container
  // motion and every record to the checkpoint's state; otherwise records the state at t = 0.
  // `wall_start`: omp_get_wtime() when the run began (set-up and settling count in its total).
  RunRecorder(const Scenario& s, RunScene& rs, const RunStart& start, const RunOptions& options, double wall_start,
              std::ostream& info, std::ostream& log);

  // After each step: the container's row, the series row and snapshot when due, the flush and
  // the progress line. Returns why the run must stop if the series shows it went unstable.
  std::optional<std::string> after_step();
  // The reason the run ended (the container stopped or left the track), if it has.
  std::optional<std::string> ended() const;
  // Why the run cannot take its first step: the state at t = 0 is already unstable, or the run
  // resumed from the checkpoint written at its end keeps the reason it ended.
  const std::optional<std::string>& unstable_at_start() const { return unstable_at_start_; }
  const std::optional<std::string>& ended_at_start() const { return ended_at_start_; }
  // Steps from now to the next one after which the recorder reads the grains (a series row, a
  // snapshot, a checkpoint) or the run ends, at least 1: the time loop may take them without a
  // look in between (dem::World::steps).
  std::int64_t steps_to_next_record() const {
    const std::int64_t k = world_.steps();
    std::int64_t n = std::max<std::int64_t>(total_steps_ - k, 1);
    for (std::int64_t every : {series_every_, snapshot_every_, checkpoint_every_})
      if (every > 0) n = std::min(n, every - k % every);
    return n;
  }
  void checkpoint_if_due() {
    if (checkpoint_every_ > 0 && world_.steps() % checkpoint_every_ == 0 && world_.steps() < total_steps_) checkpoint();
  }
  // The final checkpoint (interrupted, or checkpointing asked for), the last sample, the final
  // state, kinematics.csv and summary.json; reports the result. `trouble`: why the run went
  // unstable, if it did.
  void finish(RunResult& result, std::optional<std::string> trouble);

  // A write failure, with where the run stopped and what can resume it.
  io::WriteError write_failed(const io::WriteError& e) const;

 private:
  void restore(const restart::Checkpoint& c);
  void checkpoint();
  std::optional<std::string> sample();
  void snapshot();

  const Scenario& s_;
  dem::World& world_;
  coupling::ContainerMotion* motion_;
  RunScene& rs_;
  std::string out_dir_;
  std::ostream& info_;
  std::ostream& log_;
  const RunOptions& options_;
  std::int64_t series_every_, snapshot_every_, checkpoint_every_, total_steps_;

  std::unique_ptr<io::RunOutput> out_;
  SummaryBuilder summary_;
  SeriesSampler sampler_;
  std::unique_ptr<coupling::ContainerLog> container_log_;
  std::optional<Progress> progress_;

  std::int64_t last_sample_ = -1;             // the step of the newest series row
  double wall_start_, loop_start_ = 0;
  double loop_before_ = 0, total_before_ = 0;  // wall time of the run before its last resume
  std::int64_t steps_at_start_ = 0;
  std::vector<double> resumed_at_;
  std::optional<double> checkpoint_time_;     // of the newest checkpoint in the folder
  std::optional<std::string> unstable_at_start_, ended_at_start_;
};

}  // namespace drumroll
