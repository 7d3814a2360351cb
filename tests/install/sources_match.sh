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
if [ "$mk" != "$cm" ]; then
    echo "sources differ between mk/sources.mk and CMakeLists.txt:"
    printf '%s\n' "$mk" > /tmp/crpfb-mk.$$; printf '%s\n' "$cm" > /tmp/crpfb-cm.$$
    diff /tmp/crpfb-mk.$$ /tmp/crpfb-cm.$$ || true
    rm -f /tmp/crpfb-mk.$$ /tmp/crpfb-cm.$$
    status=1
fi
if [ "$mk" != "$tree" ]; then
    echo "mk/sources.mk does not list exactly the .c files under src/:"
    printf '%s\n' "$mk" > /tmp/crpfb-mk.$$; printf '%s\n' "$tree" > /tmp/crpfb-tr.$$
    diff /tmp/crpfb-mk.$$ /tmp/crpfb-tr.$$ || true
    rm -f /tmp/crpfb-mk.$$ /tmp/crpfb-tr.$$
    status=1
fi
[ "$status" = 0 ] && echo "sources: make and CMake list the same $(echo "$mk" | wc -l) files"
exit "$status"
