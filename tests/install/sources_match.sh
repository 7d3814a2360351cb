#!/bin/sh
# sources_match.sh - the two builds compile the same library sources:
# every src/*.c named in mk/sources.mk is named in CMakeLists.txt and back,
# and every .c under src/ is in both.
set -eu
cd "$(dirname "$0")/../.."
mk=$(grep -o 'src/[a-z0-9_/]*\.c' mk/sources.mk | sort -u)
cm=$(grep -o 'src/[a-z0-9_/]*\.c' CMakeLists.txt | sort -u)
tree=$(find src -name '*.c' | sort -u)
status=0

# same WHAT A B: report the lines of lists A and B that differ
same() {
    [ "$2" = "$3" ] && return 0
    echo "$1:"
    printf '%s\n' "$2" > "${TMPDIR:-/tmp}/crpfb-a.$$"
    printf '%s\n' "$3" > "${TMPDIR:-/tmp}/crpfb-b.$$"
    diff "${TMPDIR:-/tmp}/crpfb-a.$$" "${TMPDIR:-/tmp}/crpfb-b.$$" || true
    rm -f "${TMPDIR:-/tmp}/crpfb-a.$$" "${TMPDIR:-/tmp}/crpfb-b.$$"
    status=1
}
same "sources differ between mk/sources.mk (<) and CMakeLists.txt (>)" "$mk" "$cm"
same "mk/sources.mk (<) does not list exactly the .c files under src/ (>)" "$mk" "$tree"
[ "$status" = 0 ] && echo "sources: make and CMake list the same $(echo "$mk" | wc -l) files"
exit "$status"
