#!/usr/bin/env bash
# Installs drumroll's build and test dependencies from Debian packages. Idempotent: packages that
# are present are left alone, and nothing is fetched when all are installed.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libhdf5-dev zlib1g-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev catch2
  libbullet-dev            # provides bullet-float64.pc: double-precision Bullet
  openmpi-bin libopenmpi-dev   # sweeps over MPI ranks (mpirun)
  python3-h5py python3-matplotlib python3-numpy   # validation plots (run with /usr/bin/python3)
  pybind11-dev python3-dev   # the Python module (build/python/drumroll*.so)
  python3-pytest python3-scipy python3-pandas   # its tests (tests/python/) and examples/
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "installing: ${missing[*]}" >&2
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
