#!/usr/bin/env bash
# The super-quadric throughput anchor (issue 37): the same super-quadric drum in drumroll and in
# LIGGGHTS's own super-quadric build (../shared/peers/liggghts_src/build.sh with SUPERQUADRIC=1,
# -O3 -march=native -funroll-loops, cached in build/liggghts/lmp_fast_sq; 20-40 min once).
# Scene (scenarios/bench_sq_drum.toml): 5010 grains of one shape from the paper's population in
# a 20 mm slice of the paper's drum; k_n = 600 N/m, k_t = 171.4 N/m, e = 0.75, mu = 0.7,
# dt = 5 us, skin 0.3 mm. drumroll settles the bed once (cached); LIGGGHTS starts from that bed
# (bench/liggghts_sq/bed_to_liggghts.py), so both turn the same grains.
#  1. Physics (once): both codes turn the drum at OMEGA rad/s (default 5, Froude 0.1, rolling)
#     for T_ROT s (default 0.5; LIGGGHTS first rests 0.01 s, its overlaps of the same grains
#     being not quite drumroll's); validation/cross_liggghts/compare.py gives the kinetic
#     energies, the power the drum puts in (also from the bed's centroid) and the bed's surface
#     angle over the second half (build/bench/sq_anchor/table.md).
#  2. Throughput: ROUNDS interleaved rounds (default 3) of STEPS steps (default 4000) turning at
#     OMEGA from the bed, 2 threads against 2 MPI ranks, serial once; the median ratio.
#   bash bench/sq_anchor.sh              # everything, about an hour on 2 cores
#   SKIP_PHYSICS=1 ROUNDS=1 bash bench/sq_anchor.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=$PWD/build/bench/sq_anchor
mkdir -p $out
OMEGA=${OMEGA:-5.0}; T_ROT=${T_ROT:-0.5}; STEPS=${STEPS:-4000}; rounds=${ROUNDS:-3}
lmp=$PWD/build/liggghts/lmp_fast_sq
[ -x $lmp ] || { echo "building LIGGGHTS with super-quadrics into build/liggghts/ (once, 20-40 min)" >&2;
                 SUPERQUADRIC=1 bash ../shared/peers/liggghts_src/build.sh build/liggghts >&2; }
bed=$out/settled_bed.h5
if [ ! -f $bed ]; then
  ./build/drumroll run scenarios/bench_sq_drum.toml --quiet --out $out/settle --set simulation.t_end=5e-5 \
    --set particles.save_settled="\"$bed\""
fi
mkdir -p $out/liggghts
cp bench/liggghts_sq/in.sq_drum $out/liggghts/
[ -f $out/liggghts/cyl.stl ] || python3 ../shared/peers/liggghts_drum/make_cylinder_stl.py 0.0375 0.02 96 1 $out/liggghts/cyl.stl >/dev/null
read -r n_grains m_eff gamman < <(/usr/bin/python3 bench/liggghts_sq/bed_to_liggghts.py $bed $out/liggghts/bed.in 600 0.75)
period=$(/usr/bin/python3 -c "import math; print(2 * math.pi / $OMEGA)")
echo "bed: $n_grains grains, pair mass $m_eff kg, LIGGGHTS gamma_n = gamma_t = $gamman 1/s (e = 0.75)" >&2

drumroll_run() {  # threads t_end tag [extra --set ...]
  local threads=$1 t_end=$2 tag=$3; shift 3
  ./build/drumroll run scenarios/bench_sq_drum.toml --quiet --threads $threads --out $out/$tag \
    --set particles.from="\"$bed\"" --set simulation.t_end=$t_end \
    --set "wall=[{type=\"cylinder\", name=\"drum\", axis=[0,0,1], radius=0.0375, length=0.02, angular_velocity=[0,0,$OMEGA]}]" "$@" \
    2> >(grep -v "ignored: particles.shape" >&2)  # the generator's keys beside the cached bed: expected
}
liggghts_run() {  # serial|mpi2 nsettle nstep tag: prints the rotating phase's particle-steps/s
  local launch=$lmp
  [ $1 = mpi2 ] && launch="mpirun --allow-run-as-root --oversubscribe -np 2 $lmp"
  local dump_every=${DUMPEVERY:-$3}
  (cd $out/liggghts && $launch -in in.sq_drum -var GAMMAN $gamman -var NSETTLE $2 -var NSTEP $3 -var PERIOD $period \
     -var DUMPEVERY $dump_every -echo none -log log.$4 > out.$4 2>&1 || true)
  local t=$(awk '/Loop time of/ {t=$4} END {print t}' $out/liggghts/out.$4)
  /usr/bin/python3 -c "print('%.4g' % ($3 * $n_grains / float('$t')))" 2>/dev/null || { tail -5 $out/liggghts/out.$4 >&2; echo nan; }
}
pss() { /usr/bin/python3 -c "import json,sys; print('%.4g' % json.load(open(sys.argv[1]))['particle_steps_per_second'])" "$1/summary.json"; }

if [ -z "${SKIP_PHYSICS:-}" ]; then
  nstep=$(/usr/bin/python3 -c "print(round($T_ROT / 5e-6))")
  lt=$(DUMPEVERY=2000 liggghts_run mpi2 2000 $nstep physics)
  rm -rf $out/physics/liggghts && mkdir -p $out/physics/liggghts
  cp $out/liggghts/series.txt $out/liggghts/dump.positions $out/physics/liggghts/
  drumroll_run 2 $T_ROT physics/drumroll --set output.series_every=1e-3 --set output.snapshot_every=0.01
  echo "physics runs, particle-steps/s: drumroll $(pss $out/physics/drumroll), LIGGGHTS $lt" | tee $out/physics/throughput.txt
  mass=$(/usr/bin/python3 -c "import h5py, sys; print(h5py.File(sys.argv[1], 'r')['particles']['mass'][()].sum())" $bed)
  /usr/bin/python3 validation/cross_liggghts/compare.py $out/physics $OMEGA 0.006 $mass | tee $out/table.md
fi

t_steps=$(/usr/bin/python3 -c "print($STEPS * 5e-6)")
drumroll_run 1 $t_steps serial_drumroll; d1=$(pss $out/serial_drumroll)
l1=$(liggghts_run serial 200 $STEPS serial)
printf "\n%-44s %16s\n" "serial, $STEPS steps" "particle-steps/s" "drumroll, 1 thread" $d1 "LIGGGHTS super-quadric build, serial" $l1
/usr/bin/python3 -c "print('ratio drumroll / LIGGGHTS, serial: %.2f' % ($d1 / $l1))"
ratios=()
printf "\n%-6s %16s %16s %10s\n" round "drumroll 2 thr" "LIGGGHTS -np 2" ratio
for r in $(seq 1 $rounds); do
  drumroll_run 2 $t_steps round_$r; d2=$(pss $out/round_$r)
  l2=$(liggghts_run mpi2 200 $STEPS mpi2_$r)
  ratio=$(/usr/bin/python3 -c "print('%.2f' % ($d2 / $l2))")
  ratios+=($ratio)
  printf "%-6s %16s %16s %10s\n" $r $d2 $l2 $ratio
done
/usr/bin/python3 -c "import statistics, sys; print('median ratio drumroll / LIGGGHTS super-quadrics, 2 threads against 2 ranks: %.2f' % statistics.median(map(float, sys.argv[1:])))" "${ratios[@]}"
