#!/bin/sh
# footprint.sh SIZE M4_BUILD RUN_LOG [RUN_LOG_O2PLAIN] - key=value footprint of the M4F build.
#   m4.{text,data,bss}_bytes.{O2,Os}  arm-none-eabi-size totals of libcrpfb.a (O2: the
#                                      firmware library, kernel file with -funroll-loops)
#   m4.detector_image_text_bytes.{O2,Os}  code of init + process in a --gc-sections image
#   sim{1,2,3}.workspace_bytes         crpfb_workspace_size on the target
#   max_stack_bytes                    largest frame in src/ (-fstack-usage, O2 and Os)
#   m4.sim2.instructions_per_window    guest instructions of one crpfb_process
#                                      on the sim2 configuration (M = 2000),
#                                      QEMU -icount shift=0 + CMSDK timer 0
#   m4.sim2.grid.instructions_per_window  the same with evaluation = CRPFB_EVAL_GRID
#   m4.best.sim2.instructions_per_window  the best detector's preset (crpfb_config_beyond_paper)
#   m4.sim2.grid.small.{workspace_bytes,instructions_per_window}  (make footprint-grid-small,
#                                      after this script: CRPFB_GRID_SMALL, tests/configs/m4_grid_small.h)
#   m4.detector_image_text_bytes.{O2,Os}, m4.best..., m4.full...  (make footprint-images:
#                                      the paper-only, best-detector and full builds)
set -eu
SIZE=$1
B=$2
LOG=$3
LOG_U=${4:-}

for v in O2 Os; do
    "$SIZE" -t "$B/$v/libcrpfb.a" | awk -v v=$v '/\(TOTALS\)/ {
        printf "m4.text_bytes.%s=%d\nm4.data_bytes.%s=%d\nm4.bss_bytes.%s=%d\n", v, $1, v, $2, v, $3 }'
done
# the detector path alone in a --gc-sections image (no GEV, thresholds, noise)
for v in O2 Os; do
    if [ -f "$B/detector-$v.elf" ] && [ -f "$B/empty.elf" ]; then
        e=$("$SIZE" "$B/empty.elf" | awk 'NR == 2 { print $1 }')
        d=$("$SIZE" "$B/detector-$v.elf" | awk 'NR == 2 { print $1 }')
        echo "m4.detector_image_text_bytes.$v=$((d - e))"
    fi
done
for s in sim1 sim2 sim3; do
    grep "^$s.workspace_bytes=" "$LOG" | tr -d '\r'
done
# .su lines: file:line:col:function<TAB>bytes<TAB>static|dynamic[,bounded]
cat "$B"/O2/obj/*/*.su "$B"/Os/obj/*/*.su | sort -t '	' -k2,2n | tail -1 | awk -F '	' '{
    n = split($1, a, ":"); printf "max_stack_bytes=%d\nmax_stack_function=%s (%s)\n", $2, a[n], $3 }'
if grep -q '[	 ]dynamic' "$B"/O2/obj/*/*.su "$B"/Os/obj/*/*.su; then
    echo "max_stack_dynamic_frames=$(grep -h '[	 ]dynamic' "$B"/O2/obj/*/*.su "$B"/Os/obj/*/*.su | cut -f1 | tr '\n' ' ')"
fi
ipt=$(grep '^m4.timer_instructions_per_tick=' "$LOG" | cut -d= -f2 | tr -d '\r')
echo "# instructions: QEMU -icount shift=0 (1 ns per guest instruction), CMSDK timer 0 at 25 MHz around crpfb_process"
echo "m4.instructions_method=qemu-icount-shift0-timer"
echo "m4.timer_instructions_per_tick=$ipt"
# the sim2 vectors marked `measure` (noise only and -10 dB); report the largest
grep -E '^m4\.sim2_M2000_N1_[^.]*\.instructions=' "$LOG" | tr -d '\r' | cut -d= -f2 | sort -n | tail -1 |
    awk '{ printf "m4.sim2.instructions_per_window=%d\n", $1 }'
# the same windows with the grid evaluation (CRPFB_EVAL_GRID)
grep -E '^m4\.grid_sim2_M2000_N1_[^.]*\.instructions=' "$LOG" | tr -d '\r' | cut -d= -f2 | sort -n | tail -1 |
    awk '{ printf "m4.sim2.grid.instructions_per_window=%d\n", $1 }'
grep "^sim2.grid.workspace_bytes=" "$LOG" | tr -d '\r'
# the best detector's windows (front end, bank, follow-up)
grep -E '^m4\.best_sim2_M2000_N1_[^.]*\.instructions=' "$LOG" | tr -d '\r' | cut -d= -f2 | sort -n | tail -1 |
    awk '{ printf "m4.best.sim2.instructions_per_window=%d\n", $1 }'
grep -E '^m4\.sim2_M2000_N1_[^.]*\.stack_used_bytes=' "$LOG" | tr -d '\r' | cut -d= -f2 | sort -n | tail -1 |
    awk '{ printf "m4.sim2.stack_used_bytes=%d\n", $1 }'
grep -E '^m4\.sizeof_detector=' "$LOG" | tr -d '\r'
# the same window with plain -O2 everywhere (no unrolled kernel), for comparison
if [ -n "$LOG_U" ]; then
    "$SIZE" -t "$B/O2plain/libcrpfb.a" | awk '/\(TOTALS\)/ { printf "m4.text_bytes.O2plain=%d\n", $1 }'
    grep -E '^m4\.sim2_M2000_N1_[^.]*\.instructions=' "$LOG_U" | tr -d '\r' | cut -d= -f2 | sort -n | tail -1 |
        awk '{ printf "m4.sim2.instructions_per_window.O2plain=%d\n", $1 }'
fi
