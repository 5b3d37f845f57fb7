#!/usr/bin/env bash
# Cost of a super-quadric particle-step relative to a sphere particle-step in the same settled bed
# (scenarios/bench_sq_bed.toml: 2000 grains of the paper's population; the spheres have the same
# volumes). Settles each bed once (cached in build/bench/), then times 2000 steps at rest with 1
# and 2 threads. Prints particle-steps/s and the ratio.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=build/bench
mkdir -p $out
run() { ./build/drumroll run scenarios/bench_sq_bed.toml --quiet "$@"; }
pss() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['particle_steps_per_second'])" "$1/summary.json"; }
for shape in superquadric sphere; do
  eq=false; [ $shape = sphere ] && eq=true
  if [ ! -f $out/bed_$shape.h5 ]; then
    run --set particles.spheres_of_equal_volume=$eq --set particles.save_settled="\"$PWD/$out/bed_$shape.h5\"" \
        --set simulation.t_end=1e-5 --out $out/settle_$shape
  fi
done
printf "%-14s %8s %16s\n" shape threads particle-steps/s
for threads in 1 2; do
  for shape in superquadric sphere; do
    eq=false; [ $shape = sphere ] && eq=true
    run --set particles.spheres_of_equal_volume=$eq --set particles.from="\"$PWD/$out/bed_$shape.h5\"" \
        --threads $threads --out $out/timed_${shape}_$threads
    printf "%-14s %8s %16s\n" $shape $threads "$(pss $out/timed_${shape}_$threads)"
  done
  /usr/bin/python3 -c "
import json; s=json.load(open('$out/timed_superquadric_$threads/summary.json')); p=json.load(open('$out/timed_sphere_$threads/summary.json'))
print('  super-quadric / sphere cost per particle-step, $threads thread(s): %.2f' % (p['particle_steps_per_second']/s['particle_steps_per_second']))"
done
