# grid.mk - the grid evaluation's bench. Included by the top Makefile.
#
#   make bench-grid   speed of the grid evaluation against the exact one
#                     (sim1/2/3, side by side, one thread) in the bench build
#                     (-O3 -march=native) and in the default build, then the
#                     detection loss (sim2, -12 dB, 10^4 H0 + 2,000 signal
#                     windows); key=value lines. Part of make bench.

GRID_BENCH_BUILD := $(BUILD)/bench
GRID_BENCH_FLAGS := -std=c99 -Wall -Wextra -Werror -O3 -ffp-contract=fast -Iinclude -DCRPFB_OPENMP -fopenmp

.PHONY: bench-grid
bench: bench-grid

bench-grid: $(STATIC)
	$(MAKE) --no-print-directory BUILD=$(GRID_BENCH_BUILD) OPT='-O3 -march=native -mprefer-vector-width=512' OPENMP=1 STACK_LIMIT=4096 $(GRID_BENCH_BUILD)/libcrpfb.a
	mkdir -p $(GRID_BENCH_BUILD)/bin $(BUILD)/bin
	$(CC) $(GRID_BENCH_FLAGS) -march=native tools/bench/bench_grid.c -o $(GRID_BENCH_BUILD)/bin/bench_grid \
	  $(GRID_BENCH_BUILD)/libcrpfb.a $(LDLIBS)
	$(CC) $(GRID_BENCH_FLAGS) tools/bench/bench_grid.c -o $(BUILD)/bin/bench_grid_default $(STATIC) $(LDLIBS)
	$(GRID_BENCH_BUILD)/bin/bench_grid
	$(BUILD)/bin/bench_grid_default --label default --speed-only
