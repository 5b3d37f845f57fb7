#!/usr/bin/env bash
# Throughput of the rotating-drum benchmark scene (scenarios/bench_drum.toml): 50 000 spheres,
# r = 0.6 mm, k_n = 600 N/m, e = 0.75, mu = 0.7, dt = 5 us, drum R = 37.5 mm, L = 200 mm at
# 20 rad/s, timed over 10 000 steps after the bed has settled. drumroll with its analytic
# cylinder and with the same triangle mesh LIGGGHTS uses; LIGGGHTS 3.8 (Debian package
# `liggghts`) serial and with `mpirun -np 2`, from ../shared/peers/liggghts_drum.
#   bash bench/drum_throughput.sh            # everything
#   SKIP_LIGGGHTS=1 bash bench/drum_throughput.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=$PWD/build/bench
mkdir -p $out
peer=$(cd .. && pwd)/shared/peers/liggghts_drum
[ -f $out/cyl.stl ] || python3 $peer/make_cylinder_stl.py 0.0375 0.2 96 8 $out/cyl.stl >/dev/null
# Settle once (cached): the timed runs start from this bed.
if [ ! -f $out/drum_settled.h5 ]; then
  ./build/drumroll run scenarios/bench_drum.toml --set simulation.t_end=5e-5 --quiet --out $out/drum_settle \
    --set particles.save_settled="\"$out/drum_settled.h5\""
fi
# Particle-steps per second of a run; refuses a run that did not time the full 50 000-grain bed
# (a stale or truncated cached bed would otherwise report a meaningless number).
pss() { /usr/bin/python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))
if s['particles'] != 50000: sys.exit('%s: %d grains, not 50000: delete build/bench/drum_settled.h5 and rerun' % (sys.argv[1], s['particles']))
print('%.4g' % s['particle_steps_per_second'])" "$1/summary.json"; }
rotating='angular_velocity=[0,0,20.0]'
declare -A result
for threads in 1 2; do
  ./build/drumroll run scenarios/bench_drum.toml --quiet --threads $threads --out $out/drum_analytic_$threads \
    --set particles.from="\"$out/drum_settled.h5\"" \
    --set "wall=[{type=\"cylinder\", name=\"drum\", axis=[0,0,1], radius=0.0375, length=0.2, $rotating}]"
  result[analytic_$threads]=$(pss $out/drum_analytic_$threads)
  ./build/drumroll run scenarios/bench_drum.toml --quiet --threads $threads --out $out/drum_mesh_$threads \
    --set particles.from="\"$out/drum_settled.h5\"" \
    --set "wall=[{type=\"mesh\", name=\"drum\", file=\"$out/cyl.stl\", $rotating}]"
  result[mesh_$threads]=$(pss $out/drum_mesh_$threads)
done
if [ -z "${SKIP_LIGGGHTS:-}" ]; then
  command -v liggghts >/dev/null || { echo "installing liggghts" >&2; apt-get install -y -qq liggghts openmpi-bin >/dev/null; }
  rm -rf $out/liggghts && cp -r $peer $out/liggghts && cp $out/cyl.stl $out/liggghts/
  (cd $out/liggghts && bash run_bench.sh >/dev/null 2>&1 || true)
  lt() { awk '/Loop time of/ {t=$4} END {print t}' "$1"; }
  # The last "Loop time" line of each log is the timed rotating phase.
  for run in serial mpi2; do
    t=$(lt $out/liggghts/out.$run)
    result[liggghts_$run]=$(/usr/bin/python3 -c "print('%.4g' % (10000*50000/float('$t')))" 2>/dev/null || echo nan)
  done
fi
printf "\n%-34s %16s\n" "code / variant" "particle-steps/s"
printf "%-34s %16s\n" "drumroll analytic cylinder, 1 thread" "${result[analytic_1]}"
printf "%-34s %16s\n" "drumroll analytic cylinder, 2 threads" "${result[analytic_2]}"
printf "%-34s %16s\n" "drumroll triangle mesh, 1 thread" "${result[mesh_1]}"
printf "%-34s %16s\n" "drumroll triangle mesh, 2 threads" "${result[mesh_2]}"
if [ -n "${result[liggghts_serial]:-}" ]; then
  printf "%-34s %16s\n" "LIGGGHTS mesh, serial" "${result[liggghts_serial]}"
  printf "%-34s %16s\n" "LIGGGHTS mesh, mpirun -np 2" "${result[liggghts_mpi2]}"
  /usr/bin/python3 -c "
a2, m2, l2 = float('${result[analytic_2]}'), float('${result[mesh_2]}'), float('${result[liggghts_mpi2]}')
print('ratio drumroll / LIGGGHTS on 2 cores: mesh %.2f, analytic %.2f' % (m2 / l2, a2 / l2))"
fi
