#!/usr/bin/env bash
# Throughput of the paper scene itself (scenarios/ramp_release.toml: 50 105 super-quadrics, free
# rolling) at the publication step (dt_fraction 0.15), from the settled bed kept in the
# repository: the first STEPS steps after release (default 1000), while the bed is still packed
# and the step is at its most expensive. 1 and 2 threads; prints particle-steps/s, the time per
# phase, and what 0.9 s of simulated motion would take at this rate (an upper bound: the run gets
# ~2x faster once the fill centrifuges, see bench/README.md, "Where the time goes").
#   BIN=path/to/drumroll bash bench/paper_scene.sh   # time another build
#   THREADS=2 STEPS=600 bash bench/paper_scene.sh     # one thread count, fewer steps
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BIN:-./build/drumroll}
[ -n "${BIN:-}" ] || bash scripts/build.sh
steps=${STEPS:-1000}
bed=$PWD/validation/report/timeline_paper/settled_bed.h5
out=$PWD/build/bench/paper_scene
mkdir -p $out
dt=$($bin run scenarios/ramp_release.toml --out $out/probe --set simulation.t_end=1e-12 --quiet \
       --set particles.from="\"$bed\"" >/dev/null && /usr/bin/python3 -c "import json; print(json.load(open('$out/probe/summary.json'))['dt'])")
t_end=$(python3 -c "print($steps * $dt)")
# OpenMP's own waiting (a thread spins a while at a barrier, then sleeps). Forcing
# OMP_WAIT_POLICY=PASSIVE, as the benchmark runs did until 2026-12-20, made the paper scene's loop
# 11-14 % slower (a sleeping thread is slow to wake on this VM, it seems); export it only when
# another job must share the cores, where spinning threads collapse (validation/README.md).
for threads in ${THREADS:-1 2}; do
  $bin run scenarios/ramp_release.toml --threads $threads --quiet --out $out/threads_$threads \
    --set particles.from="\"$bed\"" --set simulation.t_end=$t_end --set stop.end_run=false >/dev/null
  /usr/bin/python3 - $out/threads_$threads/summary.json $threads <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
p = s['profile_s']
steps, pss = s['this_process']['steps'], s['this_process']['particle_steps_per_second']
print('%s thread(s): %d steps of dt = %.3g s, %.3g particle-steps/s, %.1f steps/s; 0.9 s would take %.2f h' %
      (sys.argv[2], steps, s['dt'], pss, pss / s['particles'], 0.9 / s['dt'] / (pss / s['particles']) / 3600))
print('  phases [s]: ' + ', '.join('%s %.2f' % (k, v) for k, v in sorted(p.items(), key=lambda kv: -kv[1]) if v > 0.005))
PY
done
