# best.mk - the best detector's cost bench. Included by the top Makefile.
#
#   make bench-best   the best detector (crpfb_config_best_sim2) against the
#                     paper's bank on the grid evaluation, side by side on one
#                     thread (best.sim2.vs_grid_bank: the median ratio of
#                     thread CPU time), then its Pd at -12 and -14 dB on a
#                     small fixed sample (CGG(0.5) and Gaussian noise, 4,000
#                     H0 and 400 signal windows per point), in the bench build
#                     (-O3 -march=native); key=value lines. Part of make bench.

BEST_BENCH_BUILD := $(BUILD)/bench
BEST_BENCH_FLAGS := $(WARN_APP) -O3 -ffp-contract=fast -Iinclude -DCRPFB_OPENMP -fopenmp

.PHONY: bench-best
bench: bench-best

bench-best: $(STATIC)
	$(MAKE) --no-print-directory BUILD=$(BEST_BENCH_BUILD) OPT='-O3 -march=native -mprefer-vector-width=512' OPENMP=1 STACK_LIMIT=4096 $(BEST_BENCH_BUILD)/libcrpfb.a
	mkdir -p $(BEST_BENCH_BUILD)/bin
	$(CC) $(BEST_BENCH_FLAGS) -march=native tools/bench/bench_best.c -o $(BEST_BENCH_BUILD)/bin/bench_best \
	  $(BEST_BENCH_BUILD)/libcrpfb.a $(LDLIBS)
	$(BEST_BENCH_BUILD)/bin/bench_best
