#!/usr/bin/env bash
# froude quick start, step 1: install what a fresh Debian 12 machine lacks (apt), build, and run
# the quick-start demo: the towing tank on a small planing hull (tows/demo.yaml, about 10 minutes
# on 2 cores). Idempotent: quick when everything is already there.
#   ./setup.sh             install + build + demo
#   ./setup.sh --no-demo   install + build only (what CI runs)
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
          libhdf5-dev libcgal-dev libdart-dev libgtest-dev libbenchmark-dev python3-matplotlib python3-numpy python3-scipy
          libthrust-dev libcub-dev libopenmpi-dev openmpi-bin) # Thrust: the device backend's OpenMP build (CUDA's own copy is used when present)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# FROUDE_PRESET=ci (what .ci/run sets) builds with warnings as errors.
preset="${FROUDE_PRESET:-release}"
cmake --preset "$preset" > /dev/null
cmake --build --preset "$preset"

if [ "${1:-}" != "--no-demo" ]; then
  echo "setup: running the demo (froude tow tows/demo.yaml: a planing hull in the towing tank, about 10 minutes)"
  ./build/apps/froude tow tows/demo.yaml -o out/demo
  echo "setup: demo results in $(pwd)/out/demo (report.md, results.csv, plots/; runs/*/snapshots/particles.pvd in ParaView)"
fi
