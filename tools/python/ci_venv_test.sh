#!/usr/bin/env bash
# ci_venv_test.sh - pip install the crpfb package into a fresh virtual
# environment and run tests/python against the installed package, from a
# directory outside the tree, with no CRPFB_LIB or PYTHONPATH.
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

"$PY" -m venv "$VENV"
"$VENV/bin/python" -m pip install -q --upgrade pip
# The package (its build compiles libcrpfb.so with CMake) and the test needs.
"$VENV/bin/python" -m pip install -q "$REPO/tools/python[test]"

# The archive tests compare with crpfb-detect, built by the Makefile.
make -C "$REPO" -s cli
export CRPFB_DETECT="$REPO/build/bin/crpfb-detect"

cd "$WORK"
env -u CRPFB_LIB -u PYTHONPATH CRPFB_TEST_INSTALLED=1 \
    "$VENV/bin/python" -c 'import crpfb; print("crpfb", crpfb.__version__, "from", crpfb.__file__, "library", crpfb.library().path)'
env -u CRPFB_LIB -u PYTHONPATH CRPFB_TEST_INSTALLED=1 \
    "$VENV/bin/python" -m pytest -q -p no:cacheprovider "$REPO/tests/python"
