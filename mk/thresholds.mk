# thresholds.mk - precomputed threshold table. Included by the top Makefile.
#
#   make threshold-table        regenerate src/stats/threshold_table.c (all entries,
#                               10^5 noise-only windows each: about half an
#                               hour per core; TT_THREADS=2 to use two)
#   make threshold-table-check  regenerate the small entry and compare it bit
#                               for bit with the committed table (in make test)
#
# Options: TT_THREADS=1  TT_ARGS='--scale 100' (quick trial, writes to TT_OUT)
#          TT_OUT=src/stats/threshold_table.c

TT_THREADS ?= 1
TT_ARGS    ?=
TT_OUT     ?= src/stats/threshold_table.c
TT_GEN     := $(BUILD)/bin/gen_threshold_table
TT_CHECK_ENTRY := sim2-m64/gauss

$(TT_GEN): tools/threshold_table/gen_threshold_table.c $(STATIC) | $(BUILD)/bin
	$(CC) $(TEST_CFLAGS) $< -o $@ $(STATIC) $(LDLIBS)

.PHONY: threshold-table threshold-table-check

threshold-table: $(TT_GEN)
	nice $(TT_GEN) --threads $(TT_THREADS) --fig14 --log $(BUILD)/threshold_table.log $(TT_ARGS) --out $(TT_OUT)

threshold-table-check: $(TT_GEN)
	$(TT_GEN) --check $(TT_CHECK_ENTRY)

TEST_EXTRA += threshold-table-check
