#!/usr/bin/env bash
# The time-step knob measured on super-quadrics (the speed-accuracy study's time-step rows are
# spheres): settles one bed of 1500 coarse paper-shaped grains, runs validation/sweeps/sq_time_step.toml
# (dt_fraction 0.05, 0.1, 0.15, 0.25, 0.3, two cases at a time) and writes report/sq_time_step/table.md.
#   bash validation/sq_time_step.sh     (~10 min on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=validation/report/sq_time_step
mkdir -p $out
if [ ! -f $out/settled_bed.h5 ]; then
  ./build/drumroll run scenarios/ramp_release.toml --quiet --out $out/settle --set particles.count=1500 \
    --set particles.major_axis_min=2.58e-3 --set particles.major_axis_max=5.15e-3 --set simulation.t_end=1e-5 \
    --set particles.save_settled="\"$PWD/$out/settled_bed.h5\""
fi
./build/drumroll sweep validation/sweeps/sq_time_step.toml
/usr/bin/python3 validation/sq_time_step.py $out | tee $out/table.md
