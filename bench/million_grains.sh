#!/usr/bin/env bash
# Throughput and memory against grain count: the drum of drum_throughput.sh (50 000 spheres,
# analytic cylinder at 20 rad/s) and the same bed tiled 20 times along the axis in a drum 20
# times as long (1 000 000 spheres); the paper scene's settled super-quadric bed (50 105) in a
# drum at rest and tiled 4 times (200 420). STEPS (default 400) steps each, 2 threads. Prints
# particle-steps/s and the peak resident memory (GNU time) of each run, the large run's
# throughput per grain against the small one's, and kB per grain (the memory the added grains
# took, and each run's whole memory over its grains). About 10 min.
#   bash bench/million_grains.sh
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x /usr/bin/time ] || { echo "million_grains.sh: needs GNU time (apt-get install time)" >&2; exit 1; }
[ -n "${BIN:-}" ] || { bash scripts/build.sh; BIN=./build/drumroll; }
steps=${STEPS:-400}
out=$PWD/build/bench/million
mkdir -p "$out"
drum_bed=$PWD/build/bench/drum_settled.h5
if [ ! -f "$drum_bed" ]; then  # the bed drum_throughput.sh caches
  "$BIN" run scenarios/bench_drum.toml --set simulation.t_end=5e-5 --quiet --out build/bench/drum_settle \
    --set particles.save_settled="\"$drum_bed\""
fi
sq_bed=$PWD/validation/report/timeline_paper/settled_bed.h5  # validation/timeline.sh PAPER=1 settles it
[ -f $out/drum_x20.h5 ] || /usr/bin/python3 bench/tile_bed.py "$drum_bed" 20 0.2 $out/drum_x20.h5
[ -f "$sq_bed" ] && { [ -f $out/sq_x4.h5 ] || /usr/bin/python3 bench/tile_bed.py "$sq_bed" 4 0.2 $out/sq_x4.h5; }

run() {  # tag bed length dt [extra sets...]: prints grains, particle-steps/s, max RSS kB
  local tag=$1 bed=$2 length=$3 dt=$4
  shift 4
  rm -rf $out/$tag
  /usr/bin/time -f "%M" -o $out/$tag.rss "$BIN" run scenarios/bench_drum.toml --quiet --threads 2 --out $out/$tag \
    --set particles.from="\"$bed\"" --set simulation.dt=$dt --set simulation.t_end=$(/usr/bin/python3 -c "print($steps * $dt)") \
    --set "wall=[{type=\"cylinder\", name=\"drum\", axis=[0,0,1], radius=0.0375, length=$length, angular_velocity=[0,0,$omega]}]" \
    "$@" 2> >(grep -v "ignored: particles" >&2)
  /usr/bin/python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))
print(s['particles'], s['this_process']['particle_steps_per_second'], open(sys.argv[2]).read().strip())" $out/$tag/summary.json $out/$tag.rss
}
declare -A N R M
line() { printf "%-14s %10d %16.4g %12.1f %12.3f\n" $1 ${N[$1]} ${R[$1]} $((M[$1] / 1024)) $(/usr/bin/python3 -c "print(${M[$1]} / ${N[$1]})"); }
printf "%-14s %10s %16s %12s %12s\n" run grains "particle-steps/s" "max RSS MB" "kB / grain"
omega=20.0
for tag in drum_1x drum_20x; do
  bed=$drum_bed; length=0.2
  [ $tag = drum_20x ] && bed=$out/drum_x20.h5 && length=4.0
  read -r N[$tag] R[$tag] M[$tag] < <(run $tag $bed $length 5e-6)
  line $tag
done
if [ -f "$sq_bed" ]; then
  omega=0.0  # the paper's bed at rest in its container, its contacts touching: the super-quadric narrow phase's load
  for tag in sq_1x sq_4x; do
    bed=$sq_bed; length=0.2
    [ $tag = sq_4x ] && bed=$out/sq_x4.h5 && length=0.8
    read -r N[$tag] R[$tag] M[$tag] < <(run $tag $bed $length 2.26e-6 \
      --set simulation.skin=0.2e-3 --set simulation.contact_carry_steps=8 --set simulation.contact_carry_motion=3e-4)
    line $tag
  done
fi
echo
for pair in "drum_1x drum_20x" "sq_1x sq_4x"; do
  read -r a b <<< "$pair"
  [ -n "${N[$b]:-}" ] || continue
  /usr/bin/python3 -c "
import sys
na, ra, ma, nb, rb, mb = map(float, sys.argv[3:])
print('%s against %s: throughput per grain %.3f of the small run; the added grains took %.3f kB each' % (sys.argv[2], sys.argv[1], rb / ra, (mb - ma) / (nb - na)))" \
    $a $b ${N[$a]} ${R[$a]} ${M[$a]} ${N[$b]} ${R[$b]} ${M[$b]}
done
