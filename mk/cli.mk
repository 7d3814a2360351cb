# cli.mk - crpfb-detect, the command-line detector (tools/cli/), and its tests.
#
#   make cli        build/bin/crpfb-detect (needs libcjson-dev, libsndfile1-dev)
#   make cli-test   the tool's tests: bad files, refused windows, the BM003
#                   recording (in make test)
#   make bench-stream  stream and channel throughput (key=value lines; in make bench)

CLI_SRC  := tools/cli/main.c tools/cli/options.c tools/cli/input.c tools/cli/output.c
CLI_HDR  := tools/cli/input.h tools/cli/options.h tools/cli/output.h
CLI_BIN  := $(BUILD)/bin/crpfb-detect
CLI_PKGS := libcjson sndfile
CLI_CFLAGS := $(WARN_APP) -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -O2 \
              -Iinclude $(DEFS) $(OMPFLAG) $(shell pkg-config --cflags $(CLI_PKGS) 2>/dev/null)
CLI_LIBS := $(shell pkg-config --libs $(CLI_PKGS) 2>/dev/null || echo -lcjson -lsndfile)

.PHONY: cli cli-test bench-stream

cli: $(CLI_BIN)

$(CLI_BIN): $(CLI_SRC) $(CLI_HDR) $(STATIC) | $(BUILD)/bin
	$(CC) $(CLI_CFLAGS) -Itools/cli $(CLI_SRC) -o $@ $(STATIC) $(CLI_LIBS) $(LDLIBS)

cli-test: $(CLI_BIN) $(SHARED)
	CRPFB_DETECT=$(abspath $(CLI_BIN)) CRPFB_LIB=$(abspath $(SHARED)) PYTHONPATH=tools/python \
	  $(PYTHON) -m pytest -q tests/cli

TEST_EXTRA += cli-test

BENCH_STREAM_BIN = $(BENCH_BUILD)/bin/bench_stream
bench-stream:
	$(MAKE) --no-print-directory BUILD=$(BENCH_BUILD) OPT='-O3 -march=native -mprefer-vector-width=512' OPENMP=1 STACK_LIMIT=4096 $(BENCH_BUILD)/libcrpfb.a
	mkdir -p $(BENCH_BUILD)/bin
	$(CC) $(WARN_APP) -D_POSIX_C_SOURCE=200809L -O3 -march=native -Iinclude -DCRPFB_OPENMP -fopenmp \
	  tools/bench/bench_stream.c -o $(BENCH_STREAM_BIN) $(BENCH_BUILD)/libcrpfb.a $(LDLIBS)
	$(BENCH_STREAM_BIN)

bench: bench-stream
