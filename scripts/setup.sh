#!/usr/bin/env bash
# locosim — one-command set-up on Debian 12.
#   scripts/setup.sh run    install what is missing, build (Release), run the default
#                           scenario (Case 1) → results/case1_constant_speed.{h5,png}
#   scripts/setup.sh test   install what is missing, build (Release), run every test (ctest),
#                           then build build-sanitize/ (LOCOSIM_SANITIZE=ON: ASan + UBSan, -O1)
#                           and run the unit tests (ctest -L unit) under the sanitizers
#                           (docs/testing.md). LOCOSIM_SKIP_SANITIZE=1 leaves that step out.
#                           Also installs Slurm and MUNGE, for the test of a one-node cluster.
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
          libsimbody-dev liburdfdom-dev libhdf5-dev libdeflate-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
          libgtest-dev libbenchmark-dev libssl-dev
          python3 python3-numpy python3-h5py python3-matplotlib python3-yaml
          python3-scipy python3-xarray python3-h5netcdf python3-netcdf4 python3-pandas netcdf-bin hdf5-tools)
# The tests also run a private one-node Slurm cluster (scripts/slurm_one_node.sh, docs/slurm.md).
# Installing these starts no service where systemd is not running (invoke-rc.d blocks it); under
# systemd only munge.service starts (Slurm's units wait for /etc/slurm/slurm.conf).
test_packages=(slurm-wlm munge)
if [ "$mode" = test ]; then
  packages+=("${test_packages[@]}")
fi
source scripts/debian_packages.sh
install_missing_packages "locosim" "${packages[@]}"

jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"

case "$mode" in
  run)
    build/src/locosim run configs/case1_constant_speed.yaml   # writes the .h5 and its .png
    ;;
  test)
    status=0   # a failing ctest still lets the sanitizer step run; both decide the exit status
    ctest --test-dir build --output-on-failure -j"$jobs" || status=$?
    if [ "${LOCOSIM_SKIP_SANITIZE:-0}" != 1 ]; then
      # The unit tests and the fuzz replays again, under AddressSanitizer (with leak
      # detection) and UBSan; any report fails the test. -O1 keeps the build short.
      cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1 \
        -DLOCOSIM_SANITIZE=ON -DLOCOSIM_BUILD_BENCHMARKS=OFF
      cmake --build build-sanitize -j"$jobs" --target locosim_tests \
        scenario_loader_replay model_loader_replay urdf_loader_replay sweep_loader_replay
      ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        ctest --test-dir build-sanitize -L unit --output-on-failure -j"$jobs" || status=$?
    fi
    exit "$status"
    ;;
esac
