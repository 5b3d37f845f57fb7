#!/usr/bin/env bash
# The grain-shape knob of the speed-accuracy study: the calibrated paper scene
# (scenarios/ramp_release.toml) coarse-grained to 4250 grains of the paper's shape distribution
# (major axis scaled by (50105/4250)^(1/3) = 2.28: 1.82-3.64 mm full length, the same 96 g), run
# with super-quadrics and with spheres of the same volumes (same seed: the same grains' sizes).
# Compares rest, distance, dissipation, tangential share and dissipation peaks, and wall time.
#   bash validation/shape_knob.sh     (~15 min on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=validation/report/shape_knob
mkdir -p $out
sets=(--set particles.count=4250 --set particles.major_axis_min=1.82e-3 --set particles.major_axis_max=3.64e-3
      --set simulation.t_end=1.2 --set output.snapshot_every=0.0 --set output.checkpoint_every=0.1)
for shape in superquadric sphere; do
  dir=$out/$shape
  [ -f $dir/summary.json ] && grep -q '"status": "completed"' $dir/summary.json && continue
  eq=false; [ $shape = sphere ] && eq=true
  if [ -f $dir/checkpoint.h5 ]; then
    ./build/drumroll run scenarios/ramp_release.toml "${sets[@]}" --set particles.spheres_of_equal_volume=$eq --resume $dir
  else
    ./build/drumroll run scenarios/ramp_release.toml "${sets[@]}" --set particles.spheres_of_equal_volume=$eq --out $dir
  fi
done
/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
sys.path.insert(0, "validation")
from timeline_report import load, peaks, rest_time
out = sys.argv[1]
rows = {}
for shape in ("superquadric", "sphere"):
    s, snaps, summary = load(os.path.join(out, shape))
    e = summary["energy"]
    rows[shape] = {"rest [s]": rest_time(s, summary), "x at the end [m]": summary["container"]["final_x"],
                   "dissipated by the grains [J]": e["dissipated_total"], "tangential share": e["tangential_share"],
                   "dissipation peaks [ms]": ", ".join("%.0f" % (1000 * t) for t in peaks(s)),
                   "time step [s]": summary["dt"], "wall time [s]": summary["total_wall_time_s"],
                   "particle-steps/s": summary["particle_steps_per_second"]}
lines = ["| quantity | super-quadrics | spheres of equal volume | spheres vs super-quadrics |", "|---|---|---|---|"]
for k in rows["superquadric"]:
    a, b = rows["superquadric"][k], rows["sphere"][k]
    rel = "%+.1f %%" % (100 * (b / a - 1)) if isinstance(a, float) and a else "-"
    fmt = (lambda v: v) if isinstance(a, str) else (lambda v: "%.4g" % v)
    lines.append("| %s | %s | %s | %s |" % (k, fmt(a), fmt(b), rel))
open(os.path.join(out, "table.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
