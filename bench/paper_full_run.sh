#!/usr/bin/env bash
# The complete paper scene, issue 6's "under an hour" target: scenarios/ramp_release.toml (50 105
# super-quadrics, free rolling, the publication step 0.15 of critical) from the settled bed kept
# in validation/report/timeline_paper/, 0.9 s of simulated motion on 2 threads. About an hour:
# stop every other run on the machine first. Prints the wall time, the throughput and the time
# per phase (from --profile), and the share of the machine's CPU time the hypervisor gave to other
# guests meanwhile (steal, from /proc/stat: on this shared host a 221-step check had 48 % of it
# on 2026-12-20), and bench/host_gauge before and after. The run's folder keeps log.txt (progress), summary.json and host_steal.txt
# (a minute by minute record: time, cumulative steal and total ticks).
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
# The CPU line of /proc/stat: steal ticks and all ticks (user to steal), cumulative.
# "0 0" where there is no /proc/stat: the share is then reported as unknown.
cpu_ticks() { awk '/^cpu /{print $9, $2 + $3 + $4 + $5 + $6 + $7 + $8 + $9}' /proc/stat 2>/dev/null || echo "0 0"; }
(while :; do echo "$(date +%s) $(cpu_ticks)"; sleep 60; done) > "$out/host_steal.txt" &
sampler=$!
trap 'kill $sampler 2>/dev/null || true' EXIT
# The host's speed apart from our code (bench/host_gauge.cpp), before and after the run.
gauge() { [ -x build/host_gauge ] && build/host_gauge | sed "s/^/  host $1: /" || true; }
gauge_before=$(gauge before)
ticks_start=$(cpu_ticks)
start=$(date +%s)
OMP_WAIT_POLICY=PASSIVE $bin run scenarios/ramp_release.toml --threads 2 --profile --out "$out" \
  --set particles.from="\"$bed\"" --set simulation.t_end=${T_END:-0.9} --set stop.end_run=false \
  --set output.checkpoint_every=${CHECKPOINT_EVERY:-0} > "$out/log.txt" 2>&1
end=$(date +%s)
ticks_end=$(cpu_ticks)
echo "$end $ticks_end" >> "$out/host_steal.txt"
/usr/bin/python3 - "$out/summary.json" $((end - start)) $ticks_start $ticks_end <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
steal0, total0, steal1, total1 = map(int, sys.argv[3:7])
p, tp = s['profile_s'], s['this_process']
print('%g s of the paper scene: %d steps of dt = %.3g s in %d s wall (%.1f min), %.3g particle-steps/s' %
      (s['t_end'], tp['steps'], s['dt'], int(sys.argv[2]), int(sys.argv[2]) / 60, tp['particle_steps_per_second']))
print('  phases [s]: ' + ', '.join('%s %.0f' % (k, v) for k, v in sorted(p.items(), key=lambda kv: -kv[1]) if v > 0.5))
if total1 > total0:
    print('  host steal: %.1f %% of the machine\'s CPU time during the run (/proc/stat)' %
          (100.0 * (steal1 - steal0) / (total1 - total0)))
else:
    print('  host steal: unknown (no /proc/stat)')
PY
echo "$gauge_before"
gauge after
tail -n 12 "$out/log.txt"
