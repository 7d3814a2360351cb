#!/bin/sh
# mve_share.sh OBJDUMP ELF PROFILE [DIVISOR] - of the instructions an
# insn_profile.so output counts, those that name a vector register (q0..q7:
# MVE), divided by DIVISOR (the windows the image processed).
#   m55.profile.instructions      the whole image's, startup and timer
#                                 calibration included
#   m55.profile.mve_instructions  the MVE ones (all inside crpfb_process)
# A dual-beat Cortex-M55 takes two cycles per MVE instruction (four beats)
# unless it overlaps a neighbour of another kind: a window's cycles are
# roughly its instructions plus its MVE instructions (QEMU models no
# pipeline; a rough bound only).
set -eu
OBJDUMP=$1
ELF=$2
PROF=$3
DIV=${4:-1}
"$OBJDUMP" -d --no-show-raw-insn -marmv8.1-m.main "$ELF" |
    awk '/^ *[0-9a-f]+:\t/ { a = $1; sub(/:$/, "", a); v = ($0 ~ /[^a-z0-9_]q[0-7]([^0-9]|$)/); print a, v }' \
    > "$PROF.vec"
awk -v div="$DIV" '
    function hex(s,    i, c, v) {
        v = 0; s = tolower(s); sub(/^0x/, "", s)
        for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; v = v * 16 + c }
        return v
    }
    NR == FNR { at[hex($1)] = NR; vec[NR] = $2; next }
    $1 == "total" { next }
    {
        i = at[hex($1)]; if (i == "") next
        for (k = 0; k < $2; k++) { all += $3; if (vec[i + k]) mve += $3 }
    }
    END {
        printf "m55.profile.instructions=%.0f\n", all / div
        printf "m55.profile.mve_instructions=%.0f\n", mve / div
    }' "$PROF.vec" "$PROF"
