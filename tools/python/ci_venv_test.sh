#!/usr/bin/env bash
# ci_venv_test.sh - the committed tree (git HEAD, as a fresh clone has it) pip
# installed into a fresh virtual environment, then tests/python run against
# the installed package from outside the tree, with no CRPFB_LIB or PYTHONPATH.
#
#   bash tools/python/ci_venv_test.sh          (make python-package-test)
#
# PYTHON=python3.11 picks the interpreter; VENV=dir keeps the environment.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/../.." && pwd)
PY=${PYTHON:-python3}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
VENV=${VENV:-$WORK/venv}
SRC=$WORK/src

mkdir -p "$SRC"
git -C "$REPO" archive HEAD | tar -x -C "$SRC"

"$PY" -m venv "$VENV"
"$VENV/bin/python" -m pip install -q --upgrade pip
# The package (its build compiles libcrpfb.so with CMake) and the test needs.
"$VENV/bin/python" -m pip install -q "$SRC/tools/python[test]"

# The archive tests compare with crpfb-detect, built by the Makefile.
make -C "$SRC" -s -j2 cli
export CRPFB_DETECT="$SRC/build/bin/crpfb-detect"

cd "$WORK"
env -u CRPFB_LIB -u PYTHONPATH CRPFB_TEST_INSTALLED=1 \
    "$VENV/bin/python" -c 'import crpfb; print("crpfb", crpfb.__version__, "from", crpfb.__file__, "library", crpfb.library().path)'
env -u CRPFB_LIB -u PYTHONPATH CRPFB_TEST_INSTALLED=1 \
    "$VENV/bin/python" -m pytest -q -p no:cacheprovider "$SRC/tests/python"
