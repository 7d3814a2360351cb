#!/bin/sh
# symcheck.sh NM ARCHIVE [IMAGE] - fail if the library needs the heap, stdio,
# process exit or other hosted services.
#   1. nm -u on the archive: undefined references of every object;
#   2. nm on an image linked with the whole archive against newlib: what the
#      references pulled in transitively (e.g. malloc behind a libm call).
set -eu
NM=$1
ARCHIVE=$2
IMAGE=${3:-}

FORBIDDEN='malloc|calloc|realloc|free|_malloc_r|_calloc_r|_realloc_r|_free_r|_sbrk|_sbrk_r|sbrk|printf|fprintf|sprintf|snprintf|vprintf|vfprintf|vsprintf|vsnprintf|_printf_r|_vfprintf_r|_svfprintf_r|_vfiprintf_r|iprintf|puts|fputs|putchar|fputc|fwrite|_fwrite_r|fflush|_fflush_r|fopen|stdout|stderr|exit|_exit|abort|atexit|__assert_func|__assert|rand|srand|_write|_write_r|time|clock'

status=0
undef=$("$NM" -u "$ARCHIVE" | awk '$1 == "U" { print $2 }' | sort -u)
own=$("$NM" --defined-only "$ARCHIVE" | awk 'NF == 3 { print $3 }' | sort -u)
external=$(echo "$undef" | grep -v -x -F "$own" || true)
echo "symcheck: $ARCHIVE needs from the toolchain: $(echo $external | tr '\n' ' ')"
bad=$(echo "$undef" | grep -E -x "($FORBIDDEN)" || true)
if [ -n "$bad" ]; then
    echo "symcheck: FAIL: the library references: $(echo $bad | tr '\n' ' ')"
    status=1
fi

if [ -n "$IMAGE" ]; then
    defined=$("$NM" "$IMAGE" | awk 'NF == 3 { print $3 }' | sort -u)
    bad=$(echo "$defined" | grep -E -x "($FORBIDDEN)" || true)
    if [ -n "$bad" ]; then
        echo "symcheck: FAIL: linking the library pulls in: $(echo $bad | tr '\n' ' ')"
        status=1
    fi
fi
if [ $status -eq 0 ]; then
    echo "symcheck: ok: no heap, stdio, exit or abort in $ARCHIVE${IMAGE:+ or in $IMAGE}"
fi
exit $status
