#!/bin/sh
# profile.sh NM ELF PROFILE [DIVISOR] - instructions per function from an
# insn_profile.so output, largest first, divided by DIVISOR (e.g. the number
# of windows the image processed).
set -eu
NM=$1
ELF=$2
PROF=$3
DIV=${4:-1}
"$NM" -n --defined-only "$ELF" | awk '$2 ~ /^[tTwW]$/ { print $1, $3 }' > "$PROF.syms"
awk -v div="$DIV" '
    function hex(s,    i, c, v) {
        v = 0; s = tolower(s); sub(/^0x/, "", s)
        for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; v = v * 16 + c }
        return v
    }
    NR == FNR { addr[NR] = hex($1); name[NR] = $2; n = NR; next }
    $1 == "total" { total = $2; next }
    {
        a = hex($1); lo = 1; hi = n;
        while (lo < hi) { mid = int((lo + hi + 1) / 2); if (addr[mid] <= a) lo = mid; else hi = mid - 1 }
        f = (addr[lo] <= a) ? name[lo] : "?";
        cnt[f] += $2 * $3
    }
    END {
        for (f in cnt) printf "%14.0f %6.2f%% %s\n", cnt[f] / div, 100 * cnt[f] / total, f
        printf "%14.0f %6.2f%% %s\n", total / div, 100, "(total)"
    }' "$PROF.syms" "$PROF" | sort -rn | head -25
