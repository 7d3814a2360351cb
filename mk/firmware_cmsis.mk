# firmware_cmsis.mk - CMSIS-DSP's arm_cfft_f32 beside the library's own FFT
# on the Cortex-M4F (QEMU mps2-an386). Included by the top Makefile after
# firmware.mk. CMSIS-DSP (Apache-2.0) is not kept in the repository:
# tools/firmware/get-cmsis-dsp.sh fetches its sdist from PyPI into
# $(CMSIS_DSP_DIR) the first time a target needs it.
#
#   make fft-compare   instructions per sim2 window's maps (QEMU -icount
#                      shift=0: instructions, not cycles), image text bytes
#                      (--gc-sections, each FFT minus the same image without
#                      one), and the outputs' agreement; key=value lines
#                      (also printed by make footprint)

CMSIS_DSP_DIR ?= build/cmsis-dsp
CMSIS_DSP_STAMP := $(CMSIS_DSP_DIR)/.version
CMSIS_M4_BUILD  := $(M4_BUILD)/cmsis
# arm_cfft_f32 and what it calls; the tables come from the two table files,
# each table in its own section, so --gc-sections keeps only the 32-point ones
CMSIS_FFT_SRC := Source/TransformFunctions/arm_cfft_f32.c \
                 Source/TransformFunctions/arm_cfft_radix8_f32.c \
                 Source/TransformFunctions/arm_bitreversal2.c \
                 Source/CommonTables/arm_common_tables.c \
                 Source/CommonTables/arm_const_structs.c
CMSIS_FFT_OBJ := $(patsubst Source/%.c,$(CMSIS_M4_BUILD)/obj/%.o,$(CMSIS_FFT_SRC))
# -D__GNUC_PYTHON__: CMSIS-DSP without CMSIS-Core (not in the sdist); the
# same optimisation flags as the library's kernel file
CMSIS_INC    := -I$(CMSIS_DSP_DIR)/Include -I$(CMSIS_DSP_DIR)/PrivateInclude
CMSIS_CFLAGS := $(M4_ARCH) -O2 $(M4_KERNEL_CFLAGS) -ffp-contract=fast -fno-math-errno \
                -ffunction-sections -fdata-sections -D__GNUC_PYTHON__ $(CMSIS_INC)

$(CMSIS_DSP_STAMP):
	sh tools/firmware/get-cmsis-dsp.sh $(CMSIS_DSP_DIR)

$(CMSIS_M4_BUILD)/obj/%.o: $(CMSIS_DSP_STAMP)
	@mkdir -p $(@D)
	$(M4_CC) $(CMSIS_CFLAGS) -c $(CMSIS_DSP_DIR)/Source/$*.c -o $@
$(CMSIS_M4_BUILD)/libcmsisfft.a: $(CMSIS_FFT_OBJ)
	rm -f $@
	$(M4_AR) rcs $@ $^

# The bench: the same flags as the library's kernel file (fft_rows is
# compiled from kernels/powermap_body.h into it).
FFT_BENCH_CFLAGS := $(M4_LIB_CFLAGS) -O2 $(M4_KERNEL_CFLAGS) -Wno-unused-function \
                    -I$(M4_PORT) $(CMSIS_INC) -D__GNUC_PYTHON__
$(CMSIS_M4_BUILD)/fft_bench.o: $(M4_PORT)/fft_bench.c $(HEADERS) $(CMSIS_DSP_STAMP)
	@mkdir -p $(@D)
	$(M4_CC) $(FFT_BENCH_CFLAGS) -c $< -o $@
$(CMSIS_M4_BUILD)/fft_bench.elf: $(M4_PORT_OBJ) $(CMSIS_M4_BUILD)/fft_bench.o $(CMSIS_M4_BUILD)/libcmsisfft.a $(M4_LIB) $(M4_PORT)/mps2_an386.ld
	$(M4_CC) $(M4_LDFLAGS) -Wl,--gc-sections -o $@ $(M4_PORT_OBJ) $(CMSIS_M4_BUILD)/fft_bench.o \
	  $(CMSIS_M4_BUILD)/libcmsisfft.a $(M4_LIB) $(M4_LDLIBS)

# Code size: one image per FFT (0: none, 1: own, 2: CMSIS), the same caller.
$(CMSIS_M4_BUILD)/fft_size%.o: $(M4_PORT)/fft_size.c $(HEADERS) $(CMSIS_DSP_STAMP)
	@mkdir -p $(@D)
	$(M4_CC) $(FFT_BENCH_CFLAGS) -DFFT_IMPL=$* -c $< -o $@
$(CMSIS_M4_BUILD)/fft_size%.elf: $(M4_PORT_OBJ) $(CMSIS_M4_BUILD)/fft_size%.o $(CMSIS_M4_BUILD)/libcmsisfft.a $(M4_PORT)/mps2_an386.ld
	$(M4_CC) $(M4_LDFLAGS) -Wl,--gc-sections -Wl,-Map=$(@:.elf=.map) -o $@ $(M4_PORT_OBJ) \
	  $(CMSIS_M4_BUILD)/fft_size$*.o $(CMSIS_M4_BUILD)/libcmsisfft.a $(M4_LDLIBS)

.PHONY: fft-compare
fft-compare: $(CMSIS_M4_BUILD)/fft_bench.elf $(CMSIS_M4_BUILD)/fft_size0.elf $(CMSIS_M4_BUILD)/fft_size1.elf $(CMSIS_M4_BUILD)/fft_size2.elf \
             $(M4_BUILD)/golden.elf $(M4_BUILD)/empty.elf $(M4_BUILD)/detector-O2.elf fft-compare-images
	@timeout $(QEMU_TIMEOUT) $(QEMU_M4) -icount shift=0,align=off,sleep=off \
	  -kernel $(CMSIS_M4_BUILD)/fft_bench.elf > $(CMSIS_M4_BUILD)/fft_bench.txt || \
	  { cat $(CMSIS_M4_BUILD)/fft_bench.txt; echo "fft-compare: the bench failed"; exit 1; }
	@tr -d '\r' < $(CMSIS_M4_BUILD)/fft_bench.txt
	@e=$$($(M4_SIZE) $(CMSIS_M4_BUILD)/fft_size0.elf | awk 'NR == 2 { print $$1 }'); \
	o=$$($(M4_SIZE) $(CMSIS_M4_BUILD)/fft_size1.elf | awk 'NR == 2 { print $$1 }'); \
	c=$$($(M4_SIZE) $(CMSIS_M4_BUILD)/fft_size2.elf | awk 'NR == 2 { print $$1 }'); \
	echo "m4.fft.own.text_bytes=$$((o - e))"; echo "m4.fft.cmsis.text_bytes=$$((c - e))"
	@# the whole grid window (sim2, M = 2000: the larger of the two measured
	@# windows) and the detector image, this build against CRPFB_WITH_CMSIS_FFT
	@for v in own cmsis; do \
	  b=$$(if [ $$v = own ]; then echo $(M4_BUILD); else echo $(CMSIS_CFG_BUILD)/m4; fi); \
	  timeout $(QEMU_TIMEOUT) $(QEMU_M4) -icount shift=0,align=off,sleep=off -kernel $$b/golden.elf \
	    > $(CMSIS_M4_BUILD)/golden-$$v.txt || { tail -5 $(CMSIS_M4_BUILD)/golden-$$v.txt; \
	    echo "fft-compare: the golden run ($$v) failed"; exit 1; }; \
	  grep -E '^m4\.grid_sim2_M2000_N1_[^.]*\.instructions=' $(CMSIS_M4_BUILD)/golden-$$v.txt | tr -d '\r' | \
	    cut -d= -f2 | sort -n | tail -1 | awk -v v=$$v '{ printf "m4.fft.%s.sim2.grid.instructions_per_window=%d\n", v, $$1 }'; \
	  e=$$($(M4_SIZE) $$b/empty.elf | awk 'NR == 2 { print $$1 }'); \
	  d=$$($(M4_SIZE) $$b/detector-O2.elf | awk 'NR == 2 { print $$1 }'); \
	  echo "m4.fft.$$v.detector_image_text_bytes.O2=$$((d - e))"; \
	done

# make footprint's part: the keys alone; without CMSIS-DSP (no network, no
# pip) a note instead of a failure
.PHONY: fft-compare-keys
fft-compare-keys:
	@if $(MAKE) --no-print-directory -s fft-compare > $(M4_BUILD)/fft-compare.txt 2>&1; then \
	  grep -E '^(#|m4\.fft\.)' $(M4_BUILD)/fft-compare.txt; \
	else \
	  tail -5 $(M4_BUILD)/fft-compare.txt >&2; echo "m4.fft.compare=unavailable (make fft-compare failed)"; \
	fi

# The firmware with CRPFB_WITH_CMSIS_FFT (tests/configs/m4_cmsis.h) in its own
# build folder: the golden vectors under QEMU, then its grid window's
# instructions and detector image text beside this build's.
CMSIS_CFG_BUILD := $(BUILD)/configs/m4_cmsis
CMSIS_CFG_ARGS  = BUILD=$(CMSIS_CFG_BUILD) M4_CONFIG=tests/configs/m4_cmsis.h \
                  M4_EXTRA_CFLAGS="-isystem $(abspath $(CMSIS_DSP_DIR))/Include -D__GNUC_PYTHON__" \
                  M4_LDLIBS="$(abspath $(CMSIS_M4_BUILD)/libcmsisfft.a) -lm -lc -lgcc"
.PHONY: firmware-test-cmsis
firmware-test-cmsis: $(CMSIS_M4_BUILD)/libcmsisfft.a
	$(MAKE) --no-print-directory $(CMSIS_CFG_ARGS) firmware-test

# that build's images for fft-compare (golden vectors, detector path)
.PHONY: fft-compare-images
fft-compare-images: $(CMSIS_M4_BUILD)/libcmsisfft.a
	@$(MAKE) --no-print-directory -s $(CMSIS_CFG_ARGS) $(CMSIS_CFG_BUILD)/m4/golden.elf \
	  $(CMSIS_CFG_BUILD)/m4/empty.elf $(CMSIS_CFG_BUILD)/m4/detector-O2.elf

# make test: the CRPFB_WITH_CMSIS_FFT firmware's golden vectors too (fetches
# CMSIS-DSP with pip the first time)
ifneq ($(shell command -v $(M4_CC) 2>/dev/null),)
ifneq ($(shell command -v $(QEMU_ARM) 2>/dev/null),)
TEST_EXTRA += firmware-test-cmsis
endif
endif
