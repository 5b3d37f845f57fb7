#!/usr/bin/env bash
# Installs dependencies, builds, and runs the default job: a container with 3000 coarse spheres
# released on a ramp (scenarios/ramp_release_quick.toml, a minute or two on 2 cores). Prints the
# stopping distance, the dissipation split and where the results are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/drumroll run scenarios/ramp_release_quick.toml "$@"
