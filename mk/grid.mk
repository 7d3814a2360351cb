# grid.mk - the grid evaluation's bench. Included by the top Makefile.
#
#   make bench-grid   speed of the grid evaluation against the exact one
#                     (sim1/2/3, side by side, one thread) in the bench build
#                     (-O3 -march=native) and in the default build, then the
#                     detection loss (sim2, -12 dB, 10^4 H0 + 2,000 signal
#                     windows); key=value lines. Part of make bench.
#   make bench-grid-small  the same bench on the grid in little memory
#                     (CRPFB_GRID_SMALL, bench flags), keys labelled `small`
#   make grid-small-test  the grid tests on CRPFB_GRID_SMALL builds, and its
#                     decisions against the default build's (part of make test)
#   make grid-small-python  the Python reference's 16-bit states against a
#                     CRPFB_GRID_SMALL shared library (part of make test)
#   make grid-notable-test  the grid tests on a build without the index table
#                     and without SIMD kernels (part of make test)

GRID_BENCH_BUILD := $(BUILD)/bench
GRID_BENCH_FLAGS := $(WARN_APP) -O3 -ffp-contract=fast -Iinclude -DCRPFB_OPENMP -fopenmp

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

GRID_SMALL_BENCH_BUILD := $(BUILD)/bench-grid-small

.PHONY: bench-grid-small
bench-grid-small:
	$(MAKE) --no-print-directory BUILD=$(GRID_SMALL_BENCH_BUILD) OPT='-O3 -march=native -mprefer-vector-width=512' \
	  OPENMP=1 STACK_LIMIT=4096 EXTRA_CFLAGS='-DCRPFB_GRID_SMALL=1' $(GRID_SMALL_BENCH_BUILD)/libcrpfb.a
	mkdir -p $(GRID_SMALL_BENCH_BUILD)/bin
	$(CC) $(GRID_BENCH_FLAGS) -DCRPFB_GRID_SMALL=1 -march=native tools/bench/bench_grid.c \
	  -o $(GRID_SMALL_BENCH_BUILD)/bin/bench_grid $(GRID_SMALL_BENCH_BUILD)/libcrpfb.a $(LDLIBS)
	$(GRID_SMALL_BENCH_BUILD)/bin/bench_grid --label small

# The grid without the index table (CRPFB_GRID_TABLE=0: trajectories drawn
# per window) and with one chirp row per batch (no SIMD kernels, the
# Cortex-M layout), through the grid's unit tests; in make test.
GRID_NT_BUILD := $(BUILD)/grid-notable
GRID_NT_DEFS  := -DCRPFB_NO_SIMD -DCRPFB_GRID_TABLE=0

.PHONY: grid-notable-test
grid-notable-test:
	$(MAKE) --no-print-directory BUILD=$(GRID_NT_BUILD) OPENMP=0 EXTRA_CFLAGS='$(GRID_NT_DEFS)' $(GRID_NT_BUILD)/libcrpfb.a
	$(CC) $(WARN_APP) -O2 -Iinclude -Itests/unit $(GRID_NT_DEFS) tests/unit/test_grid.c \
	  -o $(GRID_NT_BUILD)/test_grid $(GRID_NT_BUILD)/libcrpfb.a -lcmocka $(LDLIBS)
	$(GRID_NT_BUILD)/test_grid

TEST_EXTRA += grid-notable-test

# The grid in little memory (CRPFB_GRID_SMALL: 16-bit states, trajectories
# drawn per window, fewer map rows at once), through the grid's unit tests
# with the one-row layout of the Cortex-M and the host's batched one, then
# its decisions against the default build's (tests/unit/grid_agree.c); in
# make test.
GRID_SM_BUILD := $(BUILD)/grid-small
GRID_SM_DEFS  := -DCRPFB_GRID_SMALL=1

.PHONY: grid-small-test
grid-small-test: $(STATIC)
	$(MAKE) --no-print-directory BUILD=$(GRID_SM_BUILD) OPENMP=0 EXTRA_CFLAGS='$(GRID_SM_DEFS)' $(GRID_SM_BUILD)/libcrpfb.a
	$(MAKE) --no-print-directory BUILD=$(GRID_SM_BUILD)/scalar OPENMP=0 EXTRA_CFLAGS='$(GRID_SM_DEFS) -DCRPFB_NO_SIMD' \
	  $(GRID_SM_BUILD)/scalar/libcrpfb.a
	for v in . scalar; do \
	  x=$$(test $$v = scalar && echo -DCRPFB_NO_SIMD); \
	  $(CC) $(WARN_APP) -O2 -Iinclude -Itests/unit $(GRID_SM_DEFS) $$x tests/unit/test_grid.c \
	    -o $(GRID_SM_BUILD)/$$v/test_grid $(GRID_SM_BUILD)/$$v/libcrpfb.a -lcmocka $(LDLIBS) && \
	  $(CC) $(WARN_APP) -O2 -Iinclude -Itests/unit $(GRID_SM_DEFS) $$x tests/unit/test_grid_workspace.c \
	    -o $(GRID_SM_BUILD)/$$v/test_grid_workspace $(GRID_SM_BUILD)/$$v/libcrpfb.a -lcmocka $(LDLIBS) && \
	  $(GRID_SM_BUILD)/$$v/test_grid && $(GRID_SM_BUILD)/$$v/test_grid_workspace || exit 1; \
	done
	$(CC) $(WARN_APP) -O2 -Iinclude -Itests/unit $(DEFS) $(OMPFLAG) tests/unit/grid_agree.c -o $(GRID_SM_BUILD)/grid_agree_default \
	  $(STATIC) -lcmocka $(LDLIBS)
	$(CC) $(WARN_APP) -O2 -Iinclude -Itests/unit $(GRID_SM_DEFS) tests/unit/grid_agree.c -o $(GRID_SM_BUILD)/grid_agree \
	  $(GRID_SM_BUILD)/libcrpfb.a -lcmocka $(LDLIBS)
	$(GRID_SM_BUILD)/grid_agree_default write $(GRID_SM_BUILD)/grid_agree.bin
	$(GRID_SM_BUILD)/grid_agree compare $(GRID_SM_BUILD)/grid_agree.bin

TEST_EXTRA += grid-small-test

# The Python reference (tools/python/crpfb/reference.py, small_grid_states)
# against a CRPFB_GRID_SMALL shared library: tests/python/test_grid_reference.py.
.PHONY: grid-small-python
grid-small-python:
	$(MAKE) --no-print-directory BUILD=$(GRID_SM_BUILD)/shared OPENMP=0 EXTRA_CFLAGS='$(GRID_SM_DEFS)' \
	  $(GRID_SM_BUILD)/shared/libcrpfb.so
	CRPFB_GRID_SMALL=1 CRPFB_LIB=$(abspath $(GRID_SM_BUILD)/shared/libcrpfb.so) PYTHONPATH=tools/python \
	  $(PYTHON) -m pytest -q tests/python/test_grid_reference.py

TEST_EXTRA += grid-small-python
