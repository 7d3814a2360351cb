#!/bin/sh
# check.sh BUILD_DIR CONSUMER_DIR [CMAKE] [CC] [CONFIG]
#
# Installs the crpfb build in BUILD_DIR into a scratch prefix, then builds and
# runs the consumer in CONSUMER_DIR three ways: CMake find_package(crpfb) with
# crpfb::crpfb (static) and crpfb::shared, and plain cc with pkg-config:
# crpfb.pc (shared, started without LD_LIBRARY_PATH by the run path it
# carries) and crpfb-static.pc (static: no libcrpfb.so needed). Everything is
# removed afterwards.
# CONSUMER_CFLAGS / CONSUMER_LDFLAGS: extra flags for every consumer build
# (for example the sanitizer flags of the library's build).
set -eu

build=$(cd "$1" && pwd)
consumer=$(cd "$2" && pwd)
cmake=${3:-cmake}
cc=${4:-cc}
config=${5:-}
[ -n "$config" ] || config=Release
cflags=${CONSUMER_CFLAGS:-}
ldflags=${CONSUMER_LDFLAGS:-}

# the shared libraries a program needs (its NEEDED entries)
needed() {
  if command -v readelf >/dev/null 2>&1; then
    readelf -d "$1" | grep NEEDED
  else
    objdump -p "$1" | grep NEEDED
  fi
}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/crpfb-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
prefix="$tmp/prefix"

echo "== install into $prefix"
"$cmake" --install "$build" --prefix "$prefix" --config "$config" >"$tmp/install.log"

for f in include/crpfb/crpfb.h include/crpfb/crpfb_detector.h; do
  [ -f "$prefix/$f" ] || { echo "missing $f"; exit 1; }
done
libdir=$(dirname "$(find "$prefix" -name libcrpfb.a | head -n 1)")
[ -f "$libdir/libcrpfb.a" ] || { echo "missing libcrpfb.a"; exit 1; }
ls "$libdir"/libcrpfb.so* >/dev/null 2>&1 || { echo "missing libcrpfb.so"; exit 1; }
[ -f "$libdir/cmake/crpfb/crpfbConfig.cmake" ] || { echo "missing crpfbConfig.cmake"; exit 1; }
[ -f "$libdir/cmake/crpfb/crpfbConfigVersion.cmake" ] || { echo "missing crpfbConfigVersion.cmake"; exit 1; }
[ -f "$libdir/pkgconfig/crpfb.pc" ] || { echo "missing crpfb.pc"; exit 1; }

echo "== find_package(crpfb)"
"$cmake" -S "$consumer" -B "$tmp/consumer-build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_FLAGS="$cflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" >"$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log"; exit 1; }
"$cmake" --build "$tmp/consumer-build" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; exit 1; }
"$tmp/consumer-build/consumer_static"
"$tmp/consumer-build/consumer_shared"

echo "== pkg-config"
PKG_CONFIG_PATH="$libdir/pkgconfig"
export PKG_CONFIG_PATH
pkg-config --exists crpfb
pkg-config --modversion crpfb
# static: Libs.private brings libm (and OpenMP)
# shellcheck disable=SC2046
"$cc" $cflags -std=c99 -Wall -Wextra -Wpedantic -Werror $(pkg-config --cflags crpfb) "$consumer/main.c" \
  -o "$tmp/pc_static" "$libdir/libcrpfb.a" $(pkg-config --libs-only-other --static crpfb) -lm $ldflags
"$tmp/pc_static"
# shared: crpfb.pc's own run path finds libcrpfb.so, with no LD_LIBRARY_PATH
# shellcheck disable=SC2046
"$cc" $cflags -std=c99 -Wall -Wextra -Wpedantic -Werror $(pkg-config --cflags crpfb) "$consumer/main.c" \
  -o "$tmp/pc_shared" $(pkg-config --libs crpfb) -lm $ldflags
needed "$tmp/pc_shared" | grep -q 'libcrpfb\.so' || { echo "pc_shared does not link libcrpfb.so"; exit 1; }
env -u LD_LIBRARY_PATH "$tmp/pc_shared"
# static: crpfb-static.pc links libcrpfb.a although libcrpfb.so is beside it
[ -f "$libdir/pkgconfig/crpfb-static.pc" ] || { echo "missing crpfb-static.pc"; exit 1; }
# shellcheck disable=SC2046
"$cc" $cflags -std=c99 -Wall -Wextra -Wpedantic -Werror $(pkg-config --cflags crpfb-static) \
  "$consumer/main.c" -o "$tmp/pc_static3" $(pkg-config --libs crpfb-static) $ldflags
if needed "$tmp/pc_static3" | grep -q 'libcrpfb'; then
  echo "pc_static3 (crpfb-static.pc) links the shared library"; exit 1
fi
env -u LD_LIBRARY_PATH "$tmp/pc_static3"
# the static link through pkg-config --static alone, with the shared library hidden
mkdir "$tmp/staticonly"
cp "$libdir/libcrpfb.a" "$tmp/staticonly/"
# shellcheck disable=SC2046
"$cc" $cflags -std=c99 $(pkg-config --cflags crpfb) "$consumer/main.c" -o "$tmp/pc_static2" \
  -L"$tmp/staticonly" $(pkg-config --libs --static crpfb) $ldflags
"$tmp/pc_static2"

echo "install check: OK"
