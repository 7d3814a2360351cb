#!/bin/sh
# get-cmsis-dsp.sh [DEST] - CMSIS-DSP's C sources (Apache-2.0, not kept in
# this repository) from the cmsisdsp sdist on PyPI, unpacked into DEST
# (default build/cmsis-dsp): DEST/Include, DEST/PrivateInclude, DEST/Source,
# DEST/LICENSE. Checks the archive's SHA-256; does nothing when DEST already
# holds this version.
#
# The sdist has no CMSIS-Core headers (cmsis_compiler.h): the firmware build
# compiles it with -D__GNUC_PYTHON__, CMSIS-DSP's own switch for building
# without CMSIS-Core (it only drops the DSP-extension intrinsics of the
# fixed-point functions; the float FFT does not use them).
set -eu
DEST=${1:-build/cmsis-dsp}
VER=1.10.3
SHA256=307d32298faa7c58db912851027fce35f886fec7eb1a27c4b309ce1a97f47519
PY=${PYTHON:-python3}

if [ -f "$DEST/.version" ] && [ "$(cat "$DEST/.version")" = "$VER" ]; then
    exit 0
fi
DL="$DEST.download"
rm -rf "$DL" "$DEST"
mkdir -p "$DL"
# The sdist alone; pip prepares its metadata, which needs setuptools' wheel
# support: without build isolation where the environment has it, else in an
# isolated environment.
"$PY" -m pip download -q --no-deps --no-binary :all: --no-build-isolation -d "$DL" "cmsisdsp==$VER" 2>/dev/null ||
    "$PY" -m pip download -q --no-deps --no-binary cmsisdsp -d "$DL" "cmsisdsp==$VER"
TAR="$DL/cmsisdsp-$VER.tar.gz"
got=$(sha256sum "$TAR" | cut -d' ' -f1)
if [ "$got" != "$SHA256" ]; then
    echo "get-cmsis-dsp.sh: $TAR: SHA-256 $got, expected $SHA256" >&2
    exit 1
fi
mkdir -p "$DEST"
tar xzf "$TAR" -C "$DEST" --strip-components=1 \
    "cmsisdsp-$VER/Include" "cmsisdsp-$VER/PrivateInclude" "cmsisdsp-$VER/Source" "cmsisdsp-$VER/LICENSE"
echo "$VER" > "$DEST/.version"
rm -rf "$DL"
echo "CMSIS-DSP $VER in $DEST"
