#!/usr/bin/env bash
# What the portable build costs: the rotating-drum scene of drum_throughput.sh (50 000 spheres,
# analytic cylinder, 2 threads) from the same settled bed, STEPS (default 2000) steps, run by the
# native build (build/) and by a portable one (build-$ARCH/, default x86-64-v3), interleaved in
# ROUNDS (default 3) rounds: native, portable, native, portable, ... Prints particle-steps/s of
# each run (summary.json: this_process), the host's steal beside it, and the median of the
# per-round ratios portable / native. About 1 minute a round.
#   bash bench/arch_cost.sh
#   ROUNDS=5 STEPS=4000 ARCH=x86-64-v2 bash bench/arch_cost.sh
set -euo pipefail
cd "$(dirname "$0")/.."
arch=${ARCH:-x86-64-v3}
rounds=${ROUNDS:-3}
steps=${STEPS:-2000}
bash scripts/build.sh
DRUMROLL_ARCH=$arch bash scripts/build.sh
out=$PWD/build/bench
mkdir -p $out
if [ ! -f $out/drum_settled.h5 ]; then  # the bed drum_throughput.sh caches, settled once by the native build
  ./build/drumroll run scenarios/bench_drum.toml --set simulation.t_end=5e-5 --quiet --out $out/drum_settle \
    --set particles.save_settled="\"$out/drum_settled.h5\""
fi
t_end=$(/usr/bin/python3 -c "print($steps * 5e-6)")
run() {  # bin tag: prints particle-steps/s and the steal share
  rm -rf $out/arch_$2
  $1/drumroll run scenarios/bench_drum.toml --quiet --threads 2 --out $out/arch_$2 --set simulation.t_end=$t_end \
    --set particles.from="\"$out/drum_settled.h5\"" \
    --set 'wall=[{type="cylinder", name="drum", axis=[0,0,1], radius=0.0375, length=0.2, angular_velocity=[0,0,20.0]}]' \
    2> >(grep -v "ignored: particles" >&2)  # the generator's keys, unused beside the bed
  /usr/bin/python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))['this_process']
st = s['host_steal_share']
print('%.4g %s' % (s['particle_steps_per_second'], '-' if st is None else '%.1f' % (100 * st)))" $out/arch_$2/summary.json
}
echo "native:   $(./build/drumroll --version | tail -1)"
echo "portable: $(./build-$arch/drumroll --version | tail -1)"
printf "\n%-6s %18s %8s %18s %8s %8s\n" round "native pst/s" "steal %" "$arch pst/s" "steal %" ratio
ratios=()
for r in $(seq 1 $rounds); do
  read -r n ns < <(run ./build native_$r)
  read -r p ps < <(run ./build-$arch portable_$r)
  ratio=$(/usr/bin/python3 -c "print('%.3f' % ($p / $n))")
  ratios+=("$ratio")
  printf "%-6s %18s %8s %18s %8s %8s\n" $r $n $ns $p $ps $ratio
done
printf "%s\n" "${ratios[@]}" | /usr/bin/python3 -c "
import sys, statistics
r = [float(l) for l in sys.stdin if l.strip()]
print('portable / native, median of %d rounds: %.3f (%.3f-%.3f)' % (len(r), statistics.median(r), min(r), max(r)))"
