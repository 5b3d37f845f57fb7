#!/usr/bin/env bash
# Configures and builds drumroll (Release, -O3 -march=native) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" 2>&1 | grep -E "error:|warning:" || true
test -x build/drumroll
