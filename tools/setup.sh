#!/usr/bin/env bash
# One-stop, idempotent set-up on a fresh Debian 12 machine (root, only the distribution's
# archive reachable): installs the distribution's packages, prepares the OpenFOAM headers of
# exactly the installed version, configures and builds pcdd into build/.
# A second run does no network work and only rebuilds what changed.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PCDD_BUILD_DIR:-$here/build}
jobs=${PCDD_JOBS:-$(nproc)}

# libgmock-dev is not used by the code, but libgtest-dev's CMake config (GMockTargets.cmake)
# checks that libgmock.a exists: find_package(GTest) fails without it. python3-numpy: the
# figure scripts of doc/figures (and matplotlib itself) use it; libcli11-dev: the command
# lines of pcdd-riser-stats and uniform_gas_peer; libhwy-dev: Google Highway, the portable
# vector code of pcdd::core's kernel pair sums (core/src/porosity_pair_sums.cpp).
packages=(
  build-essential cmake pkg-config libhwy-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev libcli11-dev
  libopenmpi-dev openmpi-bin
  liggghts libliggghts-dev liggghts-doc
  openfoam
  dpkg-dev xz-utils bzip2
  python3 python3-numpy python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "[setup] installing from the distribution: ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    echo "[setup] ERROR: packages missing and not root; install them: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "[setup] distribution packages present"
fi

# OpenFOAM ships no headers: fetch the source package of the installed version and build
# the lnInclude folders with OpenFOAM's own wmakeLnInclude (cached under the build folder).
mkdir -p "$build"
if [[ -x $here/tools/openfoam-headers.sh ]]; then
  "$here/tools/openfoam-headers.sh" "$build/openfoam-headers"
fi

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DPCDD_OPENFOAM_HEADERS="$build/openfoam-headers" >"$build/cmake-configure.log" 2>&1 || {
  cat "$build/cmake-configure.log" >&2
  echo "[setup] ERROR: cmake configure failed (log above)" >&2
  exit 1
}
sed -n '/pcdd configuration summary/,/^-- [A-Z]/p' "$build/cmake-configure.log" | grep -v '^-- [A-Z][a-z]* done' || true
cmake --build "$build" -j "$jobs"
