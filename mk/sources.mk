# sources.mk - the library's sources, one line per layer of src/.
# CMakeLists.txt lists the same files (CRPFB_SOURCES); keep the two equal
# (tests/install/check.sh compares them).

CRPFB_SRC_CORE    := src/core/config.c src/core/detector.c src/core/status.c
CRPFB_SRC_ALGO    := src/algo/bank.c src/algo/crpf.c
CRPFB_SRC_MODEL   := src/model/prior.c src/model/dynamics.c
CRPFB_SRC_KERNELS := src/kernels/lfm.c
CRPFB_SRC_RNG     := src/rng/rng.c
CRPFB_SRC_STATS   := src/stats/gev.c src/stats/threshold.c src/stats/threshold_table.c \
                     src/stats/calibrate.c
CRPFB_SRC_EVAL    := src/eval/noise.c
CRPFB_SRC_STREAM  := src/stream/stream.c src/stream/channels.c src/stream/normalise.c

CRPFB_SOURCES := $(CRPFB_SRC_CORE) $(CRPFB_SRC_ALGO) $(CRPFB_SRC_MODEL) $(CRPFB_SRC_KERNELS) \
                 $(CRPFB_SRC_RNG) $(CRPFB_SRC_STATS) $(CRPFB_SRC_EVAL) $(CRPFB_SRC_STREAM)
