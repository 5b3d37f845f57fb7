#!/usr/bin/env bash
# How well `drumroll check` forecasts a run's wall time: for each shipped scenario that runs in
# minutes, `check` (its timed bursts) and then the `run` itself, back to back, on THREADS
# (default 2) threads. Prints the forecast wall time (time loop to t_end plus settling at most)
# against the run's total wall time; the forecast for the steps the run made (settling ends once
# the bed rests, and with stop.end_run the time loop once the container stops, which check
# cannot know), against the same; and the forecast's particle-steps/s of the time loop (the
# burst's, with what contacts add for a generated bed) against the time loop's. bench_drum
# (50 000 grains settled for 0.25 s) and ramp_release (the paper scene, an hour and more) are
# left out unless SCENARIOS lists them.
#   bash bench/forecast_accuracy.sh
#   SCENARIOS="scenarios/ramp_release_quick.toml" THREADS=1 bash bench/forecast_accuracy.sh
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${THREADS:-2}
scenarios=${SCENARIOS:-"scenarios/bench_sq_bed.toml scenarios/critical_angle.toml scenarios/empty_container.toml
  scenarios/frozen_fill.toml scenarios/ramp_release_quick.toml scenarios/repose_drum.toml scenarios/settling_bed.toml
  scenarios/stop_regression.toml"}
[ -n "${BIN:-}" ] || { bash scripts/build.sh; BIN=./build/drumroll; }
out=$PWD/build/bench/forecast
mkdir -p "$out"
printf "%-22s %12s %12s %7s %12s %7s %14s %14s %7s\n" scenario "forecast s" "actual s" ratio "for steps s" ratio "forecast pst/s" "loop pst/s" ratio
for f in $scenarios; do
  name=$(basename "$f" .toml)
  "$BIN" check "$f" --threads "$threads" > "$out/$name.check.txt" 2>&1
  rm -rf "$out/$name"
  "$BIN" run "$f" --threads "$threads" --quiet --out "$out/$name" > "$out/$name.run.txt" 2>&1 || true
  /usr/bin/python3 - "$name" "$out/$name.check.txt" "$out/$name/summary.json" <<'PY'
import json, math, re, sys
name, check, summary = sys.argv[1:]
text = open(check).read()
rate = re.search(r"forecast: ([0-9.e+-]+) steps/s \(([0-9.e+-]+) particle-steps/s\)", text)
steps = re.search(r"run: \S+ s = (\d+) steps", text)
settle = re.search(r"after settling for at most \S+ s = (\d+) steps", text)
s = json.load(open(summary))
if not rate or not steps:
    print("%-22s no forecast in %s" % (name, check)); sys.exit()
# check's forecast of the whole run (settling at most, the time loop to t_end), and of the steps
# the run made (settling ends when the bed rests, the time loop with stop.end_run when the
# container stops): the fall at the burst's rate, the rest at the settled one
total = re.search(r"-> about (?:.*\(([0-9.e+-]+) s\)|([0-9.e+-]+) s)$", text, re.M)
seconds = float(total.group(1) or total.group(2))
loose = 1 / float(rate.group(1))
settled = re.search(r", ([0-9.e+-]+) steps/s once settled", text)
packed = 1 / float(settled.group(1)) if settled else loose
fall = re.search(r"the loose bed lands in ([0-9.e+-]+) s", text)
dt = float(re.search(r"time step (?:\S+ = )?([0-9.e+-]+) s", text).group(1))
settle_made = (s.get("settling") or {}).get("steps", 0)
made = s["this_process"]["steps"] + settle_made
falling = min(settle_made or made, math.ceil(float(fall.group(1)) / dt)) if fall else 0
seconds_made = falling * loose + (made - falling) * packed
grains = s["particles"]
forecast_rate, actual = grains / packed, s["total_wall_time_s"]
loop = s["this_process"]["particle_steps_per_second"]
print("%-22s %12.3g %12.3g %7.2f %12.3g %7.2f %14.3g %14.3g %7.2f" % (name, seconds, actual, seconds / actual,
      seconds_made, seconds_made / actual, forecast_rate, loop, forecast_rate / loop))
PY
done
