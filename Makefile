# crpfb - build with GNU make.
#
#   make            libcrpfb.a and libcrpfb.so under build/
#   make demo       build and run the example (weak signal vs noise)
#   make test       CMocka unit tests, then the Python bench, then the
#                   firmware golden vectors when the cross tools are present
#   make bench      speed figures (-O3 -march=native), key=value lines
#   make clean
#
# Options: DOUBLE=1 (real type double), OPENMP=0 (no host threads),
#          CC=clang, BUILD=dir, OPT='-O2', CONFIG=tests/configs/<name>.h.

CC      ?= cc
BUILD   ?= build
OPT     ?= -O3
OPENMP  ?= 1
DOUBLE  ?= 0
PYTHON  ?= python3

# The one list of warning flags: the library's (every src/ file, host and
# firmware) and the programs' around it (tests, tools, benches, fuzzers).
WARN    := -std=c99 -Wall -Wextra -Wpedantic -Werror -Wshadow -Wstrict-prototypes
WARN_APP := -std=c99 -Wall -Wextra -Werror
# -ffp-contract=fast: let the compiler fuse multiply-adds in the kernel
# (ISO C mode turns contraction off by default).
CFLAGS_LIB := $(WARN) $(OPT) -fPIC -ffp-contract=fast -fno-math-errno -Iinclude -Isrc
DEFS    :=
LDLIBS  := -lm

ifeq ($(DOUBLE),1)
DEFS    += -DCRPFB_DOUBLE
endif
# CONFIG=file.h: a CRPFB_CONFIG_FILE for the library and everything built
# against it (tests/configs/ has samples)
CONFIG  ?=
ifneq ($(CONFIG),)
DEFS    += -DCRPFB_CONFIG_FILE='"$(abspath $(CONFIG))"'
endif
ifeq ($(OPENMP),1)
DEFS    += -DCRPFB_OPENMP
OMPFLAG := -fopenmp
else
OMPFLAG :=
endif

# Stack frames in src/ stay small (the firmware build holds them to 512 B);
# gcc checks it.
# (wide-vector builds spill vector registers, so the bench build allows more)
STACK_LIMIT ?= 1024
IS_GCC := $(shell $(CC) -v 2>&1 | grep -c '^gcc version')
ifneq ($(IS_GCC),0)
CFLAGS_LIB += -Wstack-usage=$(STACK_LIMIT)
CRPFB_WIDE_STACK := -Wstack-usage=4096
endif

CFLAGS_ALL := $(CFLAGS_LIB) $(DEFS) $(OMPFLAG) $(EXTRA_CFLAGS)

include mk/sources.mk
CRPFB_TARGET_ARCH ?= $(call crpfb_arch_of,$(CC))
LIB_SRC := $(call crpfb_sources_for,$(CRPFB_TARGET_ARCH))
LIB_OBJ := $(patsubst src/%.c,$(BUILD)/obj/%.o,$(LIB_SRC))
HEADERS := $(wildcard include/crpfb/*.h) $(wildcard src/*/*.h)

STATIC  := $(BUILD)/libcrpfb.a
SHARED  := $(BUILD)/libcrpfb.so

TEST_SRC  := $(wildcard tests/unit/test_*.c)
TEST_BIN  := $(patsubst tests/unit/%.c,$(BUILD)/tests/%,$(TEST_SRC))
TEST_CFLAGS := $(WARN_APP) -O2 -g -Iinclude -Itests/unit $(DEFS) $(OMPFLAG)

# A build folder remembers the flags it was built with: a change (DOUBLE=1,
# OPENMP=0, CC=clang, OPT=...) rebuilds everything instead of mixing objects
# of two configurations.
FLAGS_STAMP := $(BUILD)/flags.stamp
FLAGS_LINE  := $(CC) $(CFLAGS_ALL) | $(TEST_CFLAGS) | $(LDLIBS) | $(CRPFB_TARGET_ARCH)
ifneq ($(file <$(FLAGS_STAMP)),$(FLAGS_LINE))
$(shell mkdir -p $(BUILD))
$(file >$(FLAGS_STAMP),$(FLAGS_LINE))
endif

# Fragments for the firmware, robustness and threshold-table targets; they
# may add targets to TEST_EXTRA (run by make test after the Python bench).
.DEFAULT_GOAL := all
TEST_EXTRA :=
include $(filter-out mk/sources.mk,$(wildcard mk/*.mk))

.PHONY: all lib test unit unit-kernels unit-kernels-c demo bench clean python-test deps examples

all: $(STATIC) $(SHARED)
lib: all

$(BUILD)/obj/%.o: src/%.c $(HEADERS) $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(CRPFB_ISA_FLAGS_$<) -c $< -o $@

$(BUILD)/obj $(BUILD)/tests $(BUILD)/bin:
	mkdir -p $@

$(STATIC): $(LIB_OBJ)
	rm -f $@
	ar rcs $@ $^

$(SHARED): $(LIB_OBJ)
	$(CC) -shared $(OMPFLAG) -o $@ $^ $(LDLIBS)

# ---- unit tests (CMocka) ------------------------------------------------------

$(BUILD)/tests/%: tests/unit/%.c tests/unit/test_common.h $(STATIC) $(FLAGS_STAMP) | $(BUILD)/tests
	$(CC) $(TEST_CFLAGS) $< -o $@ $(STATIC) -lcmocka $(LDLIBS)

# TEST_RUNNER runs a test binary of another architecture (qemu-aarch64 ...).
TEST_RUNNER ?=
# make unit T=test_grid: one test binary (T names a file of tests/unit/)
UNIT_BIN := $(if $(T),$(BUILD)/tests/$(T),$(TEST_BIN))
unit: $(UNIT_BIN)
	@set -e; for t in $(UNIT_BIN); do echo "== $$t"; $(TEST_RUNNER) $$t; done

# The unit tests and the reference-model checks once per kernel this CPU
# runs besides the default one (test_kernels --list names them).
unit-kernels: unit-kernels-c $(SHARED)
	@set -e; for k in $$($(BUILD)/tests/test_kernels --list); do \
	  echo "== kernel $$k: reference model"; \
	  CRPFB_KERNEL=$$k CRPFB_LIB=$(abspath $(SHARED)) PYTHONPATH=tools/python $(PYTHON) -m pytest -q \
	    tests/python/test_reference_vs_c.py | tail -1; \
	done

unit-kernels-c: $(TEST_BIN)
	@set -e; for k in $$($(TEST_RUNNER) $(BUILD)/tests/test_kernels --list); do \
	  echo "== kernel $$k: unit tests"; \
	  for t in $(TEST_BIN); do CRPFB_KERNEL=$$k $(TEST_RUNNER) $$t > $(BUILD)/tests/kernel-$$k.log 2>&1 || \
	    { cat $(BUILD)/tests/kernel-$$k.log; echo "unit-kernels: $$t fails with kernel $$k"; exit 1; }; done; \
	done

python-test: $(SHARED)
	CRPFB_LIB=$(abspath $(SHARED)) PYTHONPATH=tools/python $(PYTHON) -m pytest -q tests/python

test: layers-check unit unit-kernels examples python-test $(TEST_EXTRA)

# the folders of src/ form layers (tools/lint/layers.py)
.PHONY: layers-check
layers-check:
	$(PYTHON) tools/lint/layers.py

# ---- demo -----------------------------------------------------------------------

$(BUILD)/bin/demo: tools/examples/demo.c $(STATIC) | $(BUILD)/bin
	$(CC) $(TEST_CFLAGS) $< -o $@ $(STATIC) $(LDLIBS)

demo: $(BUILD)/bin/demo
	$(BUILD)/bin/demo

# The README's minimal example, built and run by make test. Code using the
# library is compiled with the library's CRPFB_* options ($(DEFS)): they set
# the workspace size.
$(BUILD)/bin/minimal: tools/examples/minimal.c $(STATIC) | $(BUILD)/bin
	$(CC) $(TEST_CFLAGS) $< -o $@ $(STATIC) $(LDLIBS)

examples: $(BUILD)/bin/minimal $(BUILD)/bin/demo
	$(BUILD)/bin/minimal

# ---- benchmark (separate build at -O3 -march=native) ----------------------------------

BENCH_BUILD := $(BUILD)/bench
BENCH_CFLAGS := $(WARN_APP) -O3 -ffp-contract=fast -Iinclude -DCRPFB_OPENMP -fopenmp
bench: $(STATIC)
	$(MAKE) --no-print-directory BUILD=$(BENCH_BUILD) OPT='-O3 -march=native -mprefer-vector-width=512' OPENMP=1 STACK_LIMIT=4096 $(BENCH_BUILD)/libcrpfb.a
	mkdir -p $(BENCH_BUILD)/bin
	$(CC) $(BENCH_CFLAGS) -march=native tools/bench/bench.c -o $(BENCH_BUILD)/bin/bench $(BENCH_BUILD)/libcrpfb.a $(LDLIBS)
	$(CC) $(BENCH_CFLAGS) tools/bench/bench.c -o $(BENCH_BUILD)/bin/bench-default $(STATIC) $(LDLIBS)
	$(BENCH_BUILD)/bin/bench
	$(PYTHON) tools/bench/default_vs_native.py $(BENCH_BUILD)/bin/bench-default $(BENCH_BUILD)/bin/bench

deps:
	bash tools/install-deps.sh

clean:
	rm -rf $(BUILD)

