#!/usr/bin/env bash
# install-deps.sh - everything the tests, the firmware build and the Python
# bench need, on Debian (run as root). Used by `make deps` and CI.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
[ "$(id -u)" = 0 ] || SUDO=sudo
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends \
    build-essential make cmake pkg-config libcmocka-dev python3-pip \
    clang llvm lld libclang-rt-14-dev libomp-dev valgrind cppcheck clang-tidy \
    gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
PY=${PYTHON:-python3}
$PY -m pip install -q numpy scipy matplotlib pytest 2>/dev/null ||
    $PY -m pip install -q --break-system-packages numpy scipy matplotlib pytest
