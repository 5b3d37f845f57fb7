#!/usr/bin/env bash
# Throughput of the rotating-drum benchmark scene (scenarios/bench_drum.toml): 50 000 spheres,
# r = 0.6 mm, k_n = 600 N/m, e = 0.75, mu = 0.7, dt = 5 us, drum R = 37.5 mm, L = 200 mm at
# 20 rad/s, timed over 10 000 steps after the bed has settled. drumroll with its analytic
# cylinder and with the same triangle mesh LIGGGHTS uses; LIGGGHTS built from source with the
# same compiler and flags (the anchor; built once into build/liggghts/, 20-30 min) and Debian's
# package, serial and with `mpirun -np 2`, on ../shared/peers/liggghts_drum's input.
# This VM's speed swings by up to 2x from one spell to the next, and LIGGGHTS and drumroll are
# hit differently, so the 2-core comparison goes in ROUNDS rounds (default 3), each running
# drumroll (analytic, mesh) and both LIGGGHTS builds with 2 ranks back to back; the ratios are
# per round, and their median is the result. Serial runs go once. About 20 minutes with ROUNDS=3.
# LIGGGHTS's spheres (atom_style sphere) keep no orientation, so drumroll's runs leave theirs
# unturned too (output.sphere_orientation = false; the dynamics are bit-identical either way);
# each round also times the analytic drum with the orientations turned, which is drumroll's
# default, and prints what turning them costs.
#   bash bench/drum_throughput.sh            # everything
#   ROUNDS=1 bash bench/drum_throughput.sh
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
drum() {  # variant threads tag
  local wall
  if [ $1 = analytic ]; then wall="wall=[{type=\"cylinder\", name=\"drum\", axis=[0,0,1], radius=0.0375, length=0.2, $rotating}]"
  else wall="wall=[{type=\"mesh\", name=\"drum\", file=\"$out/cyl.stl\", $rotating}]"; fi
  ./build/drumroll run scenarios/bench_drum.toml --quiet --threads $2 --out $out/drum_$3 \
    --set particles.from="\"$out/drum_settled.h5\"" --set "$wall" --set output.sphere_orientation=${4:-false}
  pss $out/drum_$3
}
# The peer: LIGGGHTS-PUBLIC built from source with drumroll's compiler and flags
# (../shared/peers/liggghts_src/build.sh: -O3 -march=native -funroll-loops; 20-30 min once,
# cached in build/liggghts/), and Debian's package (generic x86-64, -O2) as a second column.
lmp_source=$PWD/build/liggghts/lmp_fast
if [ -z "${SKIP_LIGGGHTS:-}" ]; then
  [ -x $lmp_source ] || { echo "building LIGGGHTS from source into build/liggghts/ (once, 20-30 min)" >&2;
                          bash ../shared/peers/liggghts_src/build.sh build/liggghts >&2; }
  command -v liggghts >/dev/null || { echo "installing liggghts" >&2; apt-get install -y -qq liggghts openmpi-bin >/dev/null; }
  rm -rf $out/liggghts && cp -r $peer $out/liggghts && cp $out/cyl.stl $out/liggghts/
fi
liggghts_run() {  # binary serial|mpi2 tag: the input's own settling, then 10 000 timed steps
  local launch="$1"
  [ $2 = mpi2 ] && launch="mpirun --allow-run-as-root --oversubscribe -np 2 $1"
  (cd $out/liggghts && $launch -in in.drum -var N 50000 -var YTOP -0.018 -var NSETTLE 10000 -var NSTEP 10000 \
     -var PERIOD 0.314159 -echo none -log log.$3 > out.$3 2>&1 || true)
  # The last "Loop time" line of the log is the timed rotating phase.
  local t=$(awk '/Loop time of/ {t=$4} END {print t}' $out/liggghts/out.$3)
  /usr/bin/python3 -c "print('%.4g' % (10000*50000/float('$t')))" 2>/dev/null || echo nan
}
rounds=${ROUNDS:-3}
a1=$(drum analytic 1 analytic_1); m1=$(drum mesh 1 mesh_1)
if [ -z "${SKIP_LIGGGHTS:-}" ]; then
  ls=$(liggghts_run $lmp_source serial source_serial); ld=$(liggghts_run liggghts serial debian_serial)
fi
printf "\n%-40s %16s\n" "serial" "particle-steps/s"
printf "%-40s %16s\n" "drumroll analytic cylinder, 1 thread" "$a1" "drumroll triangle mesh, 1 thread" "$m1"
[ -z "${SKIP_LIGGGHTS:-}" ] && printf "%-40s %16s\n" "LIGGGHTS from source, mesh, serial" "$ls" "LIGGGHTS Debian, mesh, serial" "$ld" && \
  /usr/bin/python3 -c "print('ratio drumroll / LIGGGHTS from source, serial: mesh %.2f, analytic %.2f (Debian: %.2f, %.2f)' % ($m1 / $ls, $a1 / $ls, $m1 / $ld, $a1 / $ld))"
ratios=()
printf "\n%-6s %16s %16s %16s %16s %16s %10s %10s %10s %10s\n" "round" "analytic 2 thr" "mesh 2 thr" "turned 2 thr" "source -np 2" "Debian -np 2" "analytic" "mesh" "Debian" "turned"
turn_costs=()
for r in $(seq 1 $rounds); do
  a2=$(drum analytic 2 analytic_2_$r); m2=$(drum mesh 2 mesh_2_$r); q2=$(drum analytic 2 turned_2_$r true)
  rq=$(/usr/bin/python3 -c "print('%.3f' % ($q2 / $a2))"); turn_costs+=("$rq")
  if [ -z "${SKIP_LIGGGHTS:-}" ]; then
    l2=$(liggghts_run $lmp_source mpi2 source_mpi2_$r); d2=$(liggghts_run liggghts mpi2 debian_mpi2_$r)
    read -r ra rm rd < <(/usr/bin/python3 -c "print('%.2f %.2f %.2f' % ($a2 / $l2, $m2 / $l2, $a2 / $d2))")
    ratios+=("$ra $rm $rd")
  else l2=-; d2=-; ra=-; rm=-; rd=-; fi
  printf "%-6s %16s %16s %16s %16s %16s %10s %10s %10s %10s\n" $r $a2 $m2 $q2 $l2 $d2 $ra $rm $rd $rq
done
printf "%s\n" "${turn_costs[@]}" | /usr/bin/python3 -c "
import sys, statistics
v = [float(l) for l in sys.stdin if l.strip()]
print('analytic drum with the orientations turned against without, median of %d rounds: %.3f (%.3f-%.3f)' % (len(v), statistics.median(v), min(v), max(v)))"
if [ ${#ratios[@]} -gt 0 ]; then
  printf "%s\n" "${ratios[@]}" | /usr/bin/python3 -c "
import sys, statistics
rows = [tuple(map(float, l.split())) for l in sys.stdin if l.strip()]
m = lambda k: (statistics.median(r[k] for r in rows), min(r[k] for r in rows), max(r[k] for r in rows))
print('ratio drumroll / LIGGGHTS from source on 2 cores, median of %d rounds: analytic %.2f (%.2f-%.2f), mesh %.2f (%.2f-%.2f)' % ((len(rows),) + m(0) + m(1)))
print('analytic against Debian\'s LIGGGHTS: %.2f (%.2f-%.2f)' % m(2))"
fi
