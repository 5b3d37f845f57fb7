#!/usr/bin/env bash
# Installs dependencies, builds, and runs the default test suite (ctest label "default").
# The long regression/stability suite is `ctest --test-dir build -L long`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build -L default --output-on-failure -j1
