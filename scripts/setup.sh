#!/usr/bin/env bash
# Install what lcefsi needs (Debian bookworm packages, only those missing),
# then configure and build it in ./build. Called by scripts/run.sh (the
# program only) and scripts/test.sh (everything); safe to run again (an
# up-to-date build does nothing).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libdolfinx-dev python3-ffcx python3-basix python3-ufl
  libpetsc-real-dev libopenmpi-dev openmpi-bin
  libeigen3-dev gmsh libgmsh-dev
  libtomlplusplus-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev python3-matplotlib python3-numpy python3-h5py
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

build=${LCEFSI_BUILD_DIR:-$root/build}
build_type=${LCEFSI_BUILD_TYPE:-Release}
t0=$(date +%s)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" >"$build.configure.log" 2>&1 \
  || { cat "$build.configure.log"; exit 1; }
# LCEFSI_BUILD_TARGET: only this target and what it needs (scripts/run.sh
# builds the lcefsi program alone, not the tests); default: everything
target=${LCEFSI_BUILD_TARGET:-all}
cmake --build "$build" -j "$(nproc)" --target "$target"
echo "setup: build ready in $build ($(( $(date +%s) - t0 )) s)"
