#!/bin/sh
# stale_build.sh - a build folder rebuilds when its flags change: `make`
# then `make DOUBLE=1` in the same folder must give a double library (it
# used to say "Nothing to be done" and leave the float one for double
# callers). Checked through the library's own ABI tag.
set -eu
cd "$(dirname "$0")/../.."
B=${BUILD:-build}/stale-check
PY=${PYTHON:-python3}
real_size() {
    $PY - "$1" <<'PYEOF'
import ctypes, sys
class Abi(ctypes.Structure):
    _fields_ = [(n, ctypes.c_uint32) for n in ("version", "real_size", "config_size",
                "detector_size", "result_size", "max_threads")]
lib = ctypes.CDLL(sys.argv[1])
a = Abi()
lib.crpfb_abi_get(ctypes.byref(a))
print(a.real_size, a.max_threads)
PYEOF
}
rm -rf "$B"
make --no-print-directory -s BUILD="$B" OPENMP=1 "$B/libcrpfb.so" > /dev/null
first=$(real_size "$B/libcrpfb.so")
make --no-print-directory -s BUILD="$B" OPENMP=1 DOUBLE=1 "$B/libcrpfb.so" > /dev/null
second=$(real_size "$B/libcrpfb.so")
make --no-print-directory -s BUILD="$B" OPENMP=0 DOUBLE=1 "$B/libcrpfb.so" > /dev/null
third=$(real_size "$B/libcrpfb.so")
rm -rf "$B"
echo "stale-build: float $first, then DOUBLE=1 $second, then OPENMP=0 $third (real size, threads)"
[ "$first" = "4 4" ] && [ "$second" = "8 4" ] && [ "$third" = "8 1" ] || {
    echo "stale-build: the build folder kept objects of another configuration"; exit 1; }
