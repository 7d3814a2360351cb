# sources.mk - the library's sources, one line per layer of src/.
# CMakeLists.txt lists the same files (CRPFB_SRC_*); `make sources-check`
# (in make test) holds the two lists and the tree equal.
#
# The kernels are one file per instruction set. A host build for x86-64
# compiles every x86 file, each with its own flags (the CPU is probed at
# crpfb_init); AArch64 builds the NEON file; every other target (Cortex-M)
# only the scalar one, and a Cortex-M with Helium (the M55 firmware:
# mk/firmware_m55.mk) the MVE file too. CRPFB_TARGET_ARCH picks the list
# (from $(CC)).

CRPFB_SRC_CORE    := src/core/status.c src/core/workspace.c
CRPFB_SRC_DETECTOR := src/detector/check.c src/detector/detector.c src/detector/fields.c \
                      src/detector/kernel_select.c src/detector/presets.c src/detector/registry.c \
                      src/detector/background.c
CRPFB_SRC_ALGO    := src/algo/bank.c src/algo/bank_grid.c src/algo/crpf.c src/algo/followup.c src/algo/followup_search.c \
                     src/algo/resample.c src/algo/crpf_fb.c src/algo/chirplet_chain.c src/algo/track_tv.c
CRPFB_SRC_MODEL   := src/model/prior.c src/model/dynamics.c src/model/bounds.c src/model/front_end.c \
                     src/model/whiten.c src/model/lines.c
CRPFB_SRC_KERNELS := src/kernels/dispatch.c src/kernels/kernels_scalar.c src/kernels/powermap.c
CRPFB_SRC_KERNELS_X86   := src/kernels/cpu_x86.c src/kernels/kernels_sse2.c \
                           src/kernels/kernels_avx2.c src/kernels/kernels_avx512.c
CRPFB_SRC_KERNELS_NEON  := src/kernels/kernels_neon.c
CRPFB_SRC_KERNELS_MVE   := src/kernels/kernels_mve.c
CRPFB_SRC_RNG     := src/rng/rng.c
CRPFB_SRC_STATS   := src/stats/gev.c src/stats/threshold.c src/stats/threshold_table.c \
                     src/stats/calibrate.c src/stats/hull.c
CRPFB_SRC_EVAL    := src/eval/noise.c
CRPFB_SRC_STREAM  := src/stream/stream.c src/stream/channels.c src/stream/normalise.c \
                     src/stream/events.c

# Per-file instruction-set flags (x86-64). The wide kernels spill vector
# registers: their frames may exceed the host's 1024 B (gcc's check only;
# CRPFB_WIDE_STACK is set by the including build).
CRPFB_ISA_FLAGS_src/kernels/kernels_sse2.c   := -msse2
CRPFB_ISA_FLAGS_src/kernels/kernels_avx2.c   := -mavx2 -mfma $(CRPFB_WIDE_STACK)
CRPFB_ISA_FLAGS_src/kernels/kernels_avx512.c := -mavx512f -mfma $(CRPFB_WIDE_STACK)

# The portable part (every target) and the kernels of one target:
#   crpfb_sources_for = $(call crpfb_sources_for,x86_64|aarch64|mve|other)
CRPFB_SOURCES_PORTABLE := $(CRPFB_SRC_CORE) $(CRPFB_SRC_DETECTOR) $(CRPFB_SRC_ALGO) $(CRPFB_SRC_MODEL) \
                          $(CRPFB_SRC_KERNELS) $(CRPFB_SRC_RNG) $(CRPFB_SRC_STATS) $(CRPFB_SRC_EVAL) \
                          $(CRPFB_SRC_STREAM)
crpfb_sources_for = $(CRPFB_SOURCES_PORTABLE) \
                    $(if $(filter x86_64,$(1)),$(CRPFB_SRC_KERNELS_X86)) \
                    $(if $(filter aarch64,$(1)),$(CRPFB_SRC_KERNELS_NEON)) \
                    $(if $(filter mve,$(1)),$(CRPFB_SRC_KERNELS_MVE))
# the target architecture of a compiler: x86_64, aarch64 or other
crpfb_arch_of = $(or $(filter x86_64 aarch64,$(firstword $(subst -, ,$(shell $(1) -dumpmachine 2>/dev/null)))),other)
