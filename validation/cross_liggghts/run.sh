#!/usr/bin/env bash
# Physics cross-check against LIGGGHTS 3.8 (Debian package `liggghts`): the same sphere drum in
# both codes (N spheres r = 0.6 mm, 1600 kg/m^3, k_n = 600 N/m, k_t = 171.4 N/m, gamma_n =
# gamma_t = 5250 1/s on the pair's effective mass (e = 0.75), mu = 0.7, dt = 5 us; the drum
# R = 37.5 mm, L = 200 mm settled for 0.1 s, then rotating at OMEGA rad/s for T_ROT s). Compares
# the time-averaged kinetic energy, the power the drum puts in (= the dissipation rate once the
# flow is steady) and the bed's dynamic angle of repose over the last half of the rotation.
# drumroll uses its analytic cylinder, LIGGGHTS the 96 x 8 triangle mesh of the benchmark
# (the mesh is within 0.02 mm of the circle).
#   bash validation/cross_liggghts/run.sh      (N=20000 OMEGA=5 T_ROT=2.0 by default; ~20 min)
set -euo pipefail
cd "$(dirname "$0")/../.."
bash scripts/build.sh
N=${N:-20000}; OMEGA=${OMEGA:-5.0}; T_ROT=${T_ROT:-2.0}
out=validation/report/cross_liggghts
peer=$(cd .. && pwd)/shared/peers/liggghts_drum
mkdir -p $out/liggghts
command -v liggghts >/dev/null || { echo "installing liggghts" >&2; apt-get install -y -qq liggghts openmpi-bin >/dev/null; }
[ -f $out/liggghts/cyl.stl ] || python3 $peer/make_cylinder_stl.py 0.0375 0.2 96 8 $out/liggghts/cyl.stl >/dev/null
cp validation/cross_liggghts/in.drum_physics $out/liggghts/
nstep=$(/usr/bin/python3 -c "print(round($T_ROT / 5e-6))")
period=$(/usr/bin/python3 -c "import math; print(2 * math.pi / $OMEGA)")
dump_every=$(/usr/bin/python3 -c "print(round(0.05 / 5e-6))")
start=$(date +%s)
(cd $out/liggghts && mpirun --allow-run-as-root --oversubscribe -np 2 liggghts -in in.drum_physics -var N $N \
   -var YTOP -0.018 -var NSETTLE 20000 -var NSTEP $nstep -var PERIOD $period -var DUMPEVERY $dump_every \
   -echo none -log log.liggghts > out.liggghts 2>&1)
liggghts_time=$(( $(date +%s) - start ))
start=$(date +%s)
./build/drumroll run scenarios/bench_drum.toml --quiet --out $out/drumroll \
  --set particles.count=$N --set particles.settle_time=0.1 --set particles.settle_speed=1e-9 \
  --set simulation.t_end=$T_ROT --set output.series_every=1e-3 --set output.snapshot_every=0.05 \
  --set "wall=[{type=\"cylinder\", name=\"drum\", axis=[0,0,1], radius=0.0375, length=0.2, angular_velocity=[0,0,$OMEGA]}]"
drumroll_time=$(( $(date +%s) - start ))
echo "wall time (2 cores): LIGGGHTS ${liggghts_time} s, drumroll ${drumroll_time} s" | tee $out/wall_time.txt
/usr/bin/python3 validation/cross_liggghts/compare.py $out $OMEGA
