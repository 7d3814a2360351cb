#!/usr/bin/env bash
# install-deps.sh - everything the tests, the firmware and AArch64 builds and
# the Python bench need, on Debian (run as root). Used by `make deps` and CI.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
[ "$(id -u)" = 0 ] || SUDO=sudo
# arm64 packages (CMocka for the AArch64 unit tests under qemu-aarch64)
if [ "$(dpkg --print-architecture)" != arm64 ]; then
    $SUDO dpkg --add-architecture arm64
fi
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends \
    build-essential make cmake pkg-config libcmocka-dev python3-pip python3-venv \
    libcjson-dev libsndfile1-dev \
    clang llvm lld libclang-rt-14-dev libomp-dev valgrind cppcheck clang-tidy \
    gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm \
    gcc-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user libcmocka-dev:arm64
PY=${PYTHON:-python3}
# the archive runs (dask, distributed, pandas, pyarrow), the recordings they
# read (sigmf, soundfile) and the package build (scikit-build-core)
PIP_PKGS="numpy scipy matplotlib tqdm pytest dask distributed pandas pyarrow sigmf soundfile scikit-build-core crowsetta"
$PY -m pip install -q $PIP_PKGS 2>/dev/null ||
    $PY -m pip install -q --break-system-packages $PIP_PKGS
# GNU Radio 3.10 for the block of tools/python/crpfb/gnuradio.py (tests/cli/
# test_gnuradio.py): Debian's, after pip so that pip's packages stay as they
# were (Debian's python3-numpy and the rest land in /usr/lib/python3/
# dist-packages, behind pip's). 156 packages, 124 MB; 38 s on a Debian 12 machine.
$SUDO apt-get install -y -q --no-install-recommends gnuradio
