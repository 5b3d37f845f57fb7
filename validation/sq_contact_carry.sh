#!/usr/bin/env bash
# The contact-carry knob measured (simulation.contact_carry_steps / contact_carry_motion): the
# bed of validation/sq_time_step.sh (settled here if missing), validation/sweeps/sq_contact_carry.toml
# (the publication step with the carry off and at three settings, and two smaller steps with it
# off), two cases at a time, and report/sq_contact_carry/table.md.
#   bash validation/sq_contact_carry.sh     (~4 min on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
bed=validation/report/sq_time_step
mkdir -p $bed validation/report/sq_contact_carry
if [ ! -f $bed/settled_bed.h5 ]; then
  ./build/drumroll run scenarios/ramp_release.toml --quiet --out $bed/settle --set particles.count=1500 \
    --set particles.major_axis_min=2.58e-3 --set particles.major_axis_max=5.15e-3 --set simulation.t_end=1e-5 \
    --set particles.save_settled="\"$PWD/$bed/settled_bed.h5\""
fi
./build/drumroll sweep validation/sweeps/sq_contact_carry.toml
/usr/bin/python3 validation/sq_contact_carry.py validation/report/sq_contact_carry | tee validation/report/sq_contact_carry/table.md
