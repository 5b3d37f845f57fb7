#!/usr/bin/env bash
# Configures and builds drumroll (Release, -O3 -march=native) into build/. A failed build fails
# the script (so a stale binary never passes for a new one) and shows the compiler's errors; a
# good build prints only its warnings.
#
# DRUMROLL_ARCH=x86-64-v3 bash scripts/build.sh builds for a portable instruction set instead
# (any -march value; x86-64-v3 = AVX2 + FMA, x86-64-v2, x86-64) into build-<arch>/, leaving
# build/ as it is: a binary for a cluster whose nodes differ from this machine.
set -euo pipefail
cd "$(dirname "$0")/.."
arch="${DRUMROLL_ARCH:-native}"
if [ "$arch" = native ]; then dir=build; else dir="build-$arch"; fi
bash scripts/install_deps.sh
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DDRUMROLL_ARCH="$arch" >/dev/null
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! cmake --build "$dir" -j"$(nproc)" >"$log" 2>&1; then
  # The errors with the lines the compiler adds under them; a failure without "error:" (a link
  # step, a killed compiler) gets the end of the log instead.
  grep -E -A4 "error:|Error [0-9]+" "$log" | head -n 80 >&2 || true
  grep -qE "error:" "$log" || tail -n 30 "$log" >&2
  echo "build.sh: the build failed (full log: cmake --build $dir)" >&2
  exit 1
fi
grep -E "warning:" "$log" || true
test -x "$dir/drumroll"
