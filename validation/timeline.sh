#!/usr/bin/env bash
# The seed's timeline, free and prescribed, with the calibrated track and container. By default
# with the cheap proxy fill (scenarios/ramp_release_quick.toml: 4250 spheres, the paper fill's
# 96 g; ~3 min); PAPER=1 runs the paper scene itself (50 105 super-quadrics; hours:
# checkpointed every 0.02 s, so rerunning the script resumes where it stopped).
# Writes into validation/report/timeline_{proxy,paper}/: free/ and prescribed/ runs, the
# dissipation power history with the events (Fig. 4), snapshot strips coloured by speed (Fig. 2),
# snapshots coloured by dissipation rate at the seed's events and at the run's own peaks
# (Figs. 5-7), and table.md against the seed.
#   bash validation/timeline.sh            # proxy
#   PAPER=1 bash validation/timeline.sh    # paper scene
#   PAPER=1 PAPER_DT_FRACTION=0.3 bash validation/timeline.sh   # the paper scene at a larger step
# DRUMROLL=path runs another binary (a copy, so rebuilding build/ during the hours-long paper
# runs cannot touch them).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -n "${DRUMROLL:-}" ] || bash scripts/build.sh
bin=${DRUMROLL:-./build/drumroll}
py=/usr/bin/python3
if [ -n "${PAPER:-}" ]; then
  out=validation/report/timeline_paper
  scenario=scenarios/ramp_release.toml
  bed=$PWD/$out/settled_bed.h5
  # Both runs start from one settled bed (the same grains; settling, ~40 min, is not covered by
  # the checkpoints, so it is done once, on its own).
  if [ ! -f $bed ]; then
    $bin run $scenario --out $out/settle --set simulation.t_end=1e-5 --set particles.save_settled="\"$bed\""
  fi
  sets=(--set output.checkpoint_every=0.02 --set stop.end_run=false --set particles.from="\"$bed\"")
  # The scenario's step (0.15 of the critical, the publication step) or another fraction.
  [ -z "${PAPER_DT_FRACTION:-}" ] || sets+=(--set simulation.dt_fraction=$PAPER_DT_FRACTION)
  prescribed_sets=("${sets[@]}")
else
  out=validation/report/timeline_proxy
  scenario=scenarios/ramp_release_quick.toml
  # The calibrated experiment with the proxy fill, as the calibration ran it.
  sets=(--set simulation.t_end=1.2 --set stop.end_run=false
        --set output.snapshot_every=0.02 --set output.checkpoint_every=0.1)
  prescribed_sets=("${sets[@]}")
fi
mkdir -p $out
run() {  # run DIR ARGS...: resumes from DIR's checkpoint if a previous attempt left one
  local dir=$1; shift
  if [ -f $dir/summary.json ] && grep -q '"status": "\(completed\|stopped\)"' $dir/summary.json; then return; fi
  if [ -f $dir/checkpoint.h5 ]; then $bin run $scenario "$@" --resume $dir
  else $bin run $scenario "$@" --out $dir; fi
}
start=$(date +%s)
# A free run of which only the series, summary and trace were kept (its folder is git-ignored
# and gone) is not rerun: delete $out/free_summary.json to run it again.
if [ -d $out/free ] || [ ! -f $out/free_summary.json ]; then run $out/free "${sets[@]}"
else echo "free run: the kept $out/free_{series.h5,summary.json} and kinematics_free.csv"; fi
free_time=$(( $(date +%s) - start ))
start=$(date +%s)
# The free run's 20 ms trace: from its folder, or the copy kept in the repository when the
# (git-ignored) folder is gone. The prescribed run ends where the trace does (a free run stopped
# early leaves a shorter trace).
kin=$PWD/$out/free/kinematics.csv
[ -f $kin ] || kin=$PWD/$out/kinematics_free.csv
trace_end=$(tail -n 1 $kin | cut -d, -f1)
run $out/prescribed "${prescribed_sets[@]}" --set simulation.t_end=$trace_end \
  --set motion.mode='"prescribed"' --set motion.kinematics="\"$kin\""
prescribed_time=$(( $(date +%s) - start ))
echo "wall time: free ${free_time} s, prescribed ${prescribed_time} s (0 if already done)"
$py validation/timeline_report.py $out
for mode in free prescribed; do
  [ -f $out/$mode/run.h5 ] || continue  # a run of which only the series was kept
  $py validation/render_snapshot.py $out/$mode --all --every 0.16 --out $out/fig2_speed_$mode.png
  # Figs. 5-7: at the seed's three events (340, 540, 790 ms) and at this run's own peaks.
  $py validation/render_events.py $out/$mode
done
# Keep what the report needs once the git-ignored run folders are gone: each run's series and
# summary, and the free run's 20 ms trace that the prescribed run replays.
for mode in free prescribed; do
  [ -f $out/$mode/run.h5 ] || continue
  $py -c 'import h5py, sys
with h5py.File(sys.argv[1], "r") as src, h5py.File(sys.argv[2], "w") as dst:
    src.copy("series", dst)' $out/$mode/run.h5 $out/${mode}_series.h5
  cp $out/$mode/summary.json $out/${mode}_summary.json
done
[ ! -f $out/free/kinematics.csv ] || cp $out/free/kinematics.csv $out/kinematics_free.csv
