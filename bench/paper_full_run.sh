#!/usr/bin/env bash
# The complete paper scene, issue 6's "under an hour" target: scenarios/ramp_release.toml (50 105
# super-quadrics, free rolling, the publication step 0.15 of critical) from the settled bed kept
# in validation/report/timeline_paper/, 0.9 s of simulated motion on 2 threads. About an hour:
# stop every other run on the machine first. Prints the wall time, the throughput and the time
# per phase (from --profile), the share of the machine's CPU time the hypervisor gave to other
# guests meanwhile (steal: on this shared host a 221-step check had 48 % of it on 2026-12-20), and
# bench/host_gauge before and after. The run's folder keeps log.txt (progress lines, each with
# the steal of its interval) and summary.json.
#   BIN=path/to/drumroll bash bench/paper_full_run.sh        # another build (a copy is safest)
#   OUT=dir CHECKPOINT_EVERY=0.1 bash bench/paper_full_run.sh  # keep a checkpoint every 0.1 s
#   T_END=0.001 bash bench/paper_full_run.sh                  # a short check of the script
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BIN:-./build/drumroll}
[ -n "${BIN:-}" ] || bash scripts/build.sh
bed=$PWD/validation/report/timeline_paper/settled_bed.h5
out=${OUT:-$PWD/build/bench/paper_full_run}
if [ -n "$(ls -A "$out" 2>/dev/null)" ] && [ ! -f "$out/log.txt" ]; then
  echo "paper_full_run.sh: $out exists and holds no earlier run of this script; not overwriting it" >&2
  exit 1
fi
rm -rf "$out"
mkdir -p "$out"
# The host's speed apart from our code (bench/host_gauge.cpp), before and after the run.
gauge() { [ -x build/host_gauge ] && build/host_gauge | sed "s/^/  host $1: /" || true; }
gauge_before=$(gauge before)
# OpenMP's own waiting (a thread spins a while at a barrier, then sleeps). Forcing
# OMP_WAIT_POLICY=PASSIVE, as these runs did until 2026-12-20, made the paper scene's loop
# 11-14 % slower (a sleeping thread is slow to wake on this VM, it seems); export it only when
# another job must share the cores, where spinning threads collapse (validation/README.md).
start=$(date +%s)
$bin run scenarios/ramp_release.toml --threads 2 --profile --out "$out" \
  --set particles.from="\"$bed\"" --set simulation.t_end=${T_END:-0.9} --set stop.end_run=false \
  --set output.checkpoint_every=${CHECKPOINT_EVERY:-0} > "$out/log.txt" 2>&1
end=$(date +%s)
/usr/bin/python3 - "$out/summary.json" $((end - start)) <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
p, tp = s['profile_s'], s['this_process']
print('%g s of the paper scene: %d steps of dt = %.3g s in %d s wall (%.1f min), %.3g particle-steps/s' %
      (s['t_end'], tp['steps'], s['dt'], int(sys.argv[2]), int(sys.argv[2]) / 60, tp['particle_steps_per_second']))
print('  phases [s]: ' + ', '.join('%s %.0f' % (k, v) for k, v in sorted(p.items(), key=lambda kv: -kv[1]) if v > 0.5))
steal = tp.get('host_steal_share')
print('  host steal: ' + ('%.1f %% of the machine\'s CPU time during the loop' % (100 * steal) if steal is not None
                          else 'unknown (no /proc/stat, or a build from before it was reported)'))
PY
echo "  OMP_WAIT_POLICY: ${OMP_WAIT_POLICY:-unset, the OpenMP default}"
echo "$gauge_before"
gauge after
tail -n 12 "$out/log.txt"
