#!/usr/bin/env bash
# locosim — one-command set-up on Debian 12.
#   scripts/setup.sh run    install what is missing, build (Release), run the default
#                           scenario (Case 1) → results/case1_constant_speed.{h5,png}
#   scripts/setup.sh test   install what is missing, build (Release), run every test (ctest)
# Run as root (or with sudo available). Only Debian packages are used; nothing is downloaded
# at build time.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-}
if [ "$mode" != run ] && [ "$mode" != test ]; then
  echo "usage: scripts/setup.sh run|test" >&2
  exit 2
fi

packages=(cmake ninja-build g++ pkg-config
          libsimbody-dev liburdfdom-dev libhdf5-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
          libgtest-dev libbenchmark-dev
          python3 python3-numpy python3-h5py python3-matplotlib)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "locosim: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"

case "$mode" in
  run)
    build/src/locosim run configs/case1_constant_speed.yaml
    /usr/bin/python3 scripts/plot_results.py results/case1_constant_speed.h5
    ;;
  test)
    ctest --test-dir build --output-on-failure -j"$jobs"
    ;;
esac
