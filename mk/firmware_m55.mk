# firmware_m55.mk - the grid map's FFT beside CMSIS-DSP's on a Cortex-M55
# with Helium (MVE), QEMU mps3-an547 (port/qemu-mps3-an547/). Included by
# the top Makefile after firmware_cmsis.mk, whose CMSIS-DSP download and
# bench source it shares.
#
#   make m55-fft-compare  make fft-compare's keys for the M55 (m55.fft.*):
#                         the own FFT as gcc compiles it for the M55,
#                         CMSIS-DSP's Helium arm_cfft_f32; instructions from
#                         SysTick under QEMU -icount shift=0 (not cycles)
#   make m55-firmware-test, m55-firmware-test-cmsis
#                         the golden vectors on the M55, without and with
#                         CRPFB_WITH_CMSIS_FFT (both in make test), each
#                         with the MVE kernel (crpfb_init's choice) and the
#                         scalar one
#   make m55-firmware-test-anchor
#                         the same with CRPFB_ANCHOR 12: the correlation in
#                         blocks (in make test)
#   make m55-footprint-profile
#                         where the MVE kernel's sim2 window goes, per
#                         function, its MVE instructions, a cycle estimate
#   make m55-kernel-compare
#                         m55.sim2.{scalar,mve}.instructions_per_window and
#                         their ratio (in make footprint, via m55-fft-compare)

M55_PORT  := port/qemu-mps3-an547
M55_BUILD := $(BUILD)/m55
M55_ARCH  := -mcpu=cortex-m55 -mthumb -mfloat-abi=hard
QEMU_M55  := $(QEMU_ARM) -M mps3-an547 -nographic -semihosting-config enable=on,target=native
M55_CFLAGS_COMMON := $(M55_ARCH) -ffp-contract=fast -fno-math-errno -ffunction-sections -fdata-sections
# CMSIS-DSP picks its Helium code from __ARM_FEATURE_MVE (ARM_MATH_MVEF)
M55_CMSIS_SRC := Source/TransformFunctions/arm_cfft_f32.c Source/TransformFunctions/arm_cfft_init_f32.c \
                 Source/CommonTables/arm_common_tables.c Source/CommonTables/arm_mve_tables.c \
                 Source/CommonTables/arm_const_structs.c
M55_CMSIS_OBJ := $(patsubst Source/%.c,$(M55_BUILD)/cmsis/%.o,$(M55_CMSIS_SRC))

$(M55_BUILD)/cmsis/%.o: $(CMSIS_DSP_STAMP)
	@mkdir -p $(@D)
	$(M4_CC) $(M55_CFLAGS_COMMON) -O2 $(M4_KERNEL_CFLAGS) -D__GNUC_PYTHON__ $(CMSIS_INC) \
	  -c $(CMSIS_DSP_DIR)/Source/$*.c -o $@
$(M55_BUILD)/libcmsisfft.a: $(M55_CMSIS_OBJ)
	rm -f $@
	$(M4_AR) rcs $@ $^

$(M55_BUILD)/startup.o: $(M4_PORT)/startup.S
	@mkdir -p $(@D)
	$(M4_CC) $(M55_ARCH) -c $< -o $@
$(M55_BUILD)/semihost.o: $(M4_PORT)/semihost.c $(M4_PORT)/semihost.h
	@mkdir -p $(@D)
	$(M4_CC) $(M55_CFLAGS_COMMON) -O2 -std=c99 $(WARN_APP) -DCRPFB_PORT_SYSTICK -c $< -o $@
# the bench and the tables' source with the firmware library's flags
$(M55_BUILD)/%.o: src/kernels/%.c $(HEADERS)
	@mkdir -p $(@D)
	$(M4_CC) $(M55_CFLAGS_COMMON) -O2 $(WARN) -Iinclude -Isrc -DCRPFB_MAX_THREADS=1 -c $< -o $@
$(M55_BUILD)/fft_bench.o: $(M4_PORT)/fft_bench.c $(HEADERS) $(CMSIS_DSP_STAMP)
	@mkdir -p $(@D)
	$(M4_CC) $(M55_CFLAGS_COMMON) -O2 $(M4_KERNEL_CFLAGS) $(WARN) -Wno-unused-function -Iinclude -Isrc \
	  -I$(M4_PORT) $(CMSIS_INC) -D__GNUC_PYTHON__ -DCRPFB_MAX_THREADS=1 -DFFT_KEY='"m55"' -DCRPFB_PORT_SYSTICK -c $< -o $@
$(M55_BUILD)/fft_bench.elf: $(M55_BUILD)/startup.o $(M55_BUILD)/semihost.o $(M55_BUILD)/fft_bench.o \
                            $(M55_BUILD)/powermap.o $(M55_BUILD)/libcmsisfft.a $(M55_PORT)/mps3_an547.ld
	$(M4_CC) $(M55_ARCH) -nostartfiles -T$(M55_PORT)/mps3_an547.ld -Wl,--gc-sections -o $@ \
	  $(M55_BUILD)/startup.o $(M55_BUILD)/semihost.o $(M55_BUILD)/fft_bench.o $(M55_BUILD)/powermap.o \
	  $(M55_BUILD)/libcmsisfft.a $(M4_LDLIBS)

.PHONY: m55-fft-compare m55-fft-bench
m55-fft-compare:
	@$(MAKE) --no-print-directory -s m55-fft-bench
	@$(MAKE) --no-print-directory -s m55-fft-sizes
	@$(MAKE) --no-print-directory -s m55-grid-compare
m55-fft-bench: $(M55_BUILD)/fft_bench.elf
	@timeout $(QEMU_TIMEOUT) $(QEMU_M55) -icount shift=0,align=off,sleep=off \
	  -kernel $(M55_BUILD)/fft_bench.elf > $(M55_BUILD)/fft_bench.txt || \
	  { cat $(M55_BUILD)/fft_bench.txt; echo "m55-fft-compare: the bench failed"; exit 1; }
	@tr -d '\r' < $(M55_BUILD)/fft_bench.txt

# The whole firmware on the M55 (firmware.mk's build with this core, board
# and timer), the golden vectors under QEMU: the library's own FFT, and with
# CRPFB_WITH_CMSIS_FFT on CMSIS-DSP's Helium one (tests/configs/m4_cmsis.h).
M55_FW_ARGS = M4_ARCH="$(M55_ARCH)" QEMU_M4="$(QEMU_M55)" M4_APP_EXTRA=-DCRPFB_PORT_SYSTICK M4_SRC_ARCH=mve \
              M4_LDFLAGS="$(M55_ARCH) -nostartfiles -T$(M55_PORT)/mps3_an547.ld"
.PHONY: m55-firmware-test m55-firmware-test-cmsis m55-firmware-test-anchor m55-grid-compare m55-kernel-compare
m55-firmware-test:
	$(MAKE) --no-print-directory BUILD=$(BUILD)/configs/m55 $(M55_FW_ARGS) firmware-test
# sim2's subintervals (32 samples) in blocks of 12, 12 and 8: the kernels'
# re-anchoring (the MVE kernel's Horner sum rotates each block by its own h)
m55-firmware-test-anchor:
	$(MAKE) --no-print-directory BUILD=$(BUILD)/configs/m55_anchor $(M55_FW_ARGS) \
	  M4_EXTRA_CFLAGS=-DCRPFB_ANCHOR=12 firmware-test
m55-firmware-test-cmsis: $(M55_BUILD)/libcmsisfft.a
	$(MAKE) --no-print-directory BUILD=$(BUILD)/configs/m55_cmsis $(M55_FW_ARGS) M4_CONFIG=tests/configs/m4_cmsis.h \
	  M4_EXTRA_CFLAGS="-isystem $(abspath $(CMSIS_DSP_DIR))/Include -D__GNUC_PYTHON__" \
	  M4_LDLIBS="$(abspath $(M55_BUILD)/libcmsisfft.a) -lm -lc -lgcc" firmware-test
# the grid window (sim2, M = 2000) in both, from the golden vectors' runs,
# and the detector image's text
m55-grid-compare: $(M55_BUILD)/libcmsisfft.a
	@for v in own cmsis; do \
	  b=$$(if [ $$v = own ]; then echo $(BUILD)/configs/m55; else echo $(BUILD)/configs/m55_cmsis; fi); \
	  if [ $$v = own ]; then $(MAKE) --no-print-directory -s BUILD=$$b $(M55_FW_ARGS) $$b/m4/golden.elf \
	    $$b/m4/empty.elf $$b/m4/detector-O2.elf; \
	  else $(MAKE) --no-print-directory -s BUILD=$$b $(M55_FW_ARGS) M4_CONFIG=tests/configs/m4_cmsis.h \
	    M4_EXTRA_CFLAGS="-isystem $(abspath $(CMSIS_DSP_DIR))/Include -D__GNUC_PYTHON__" \
	    M4_LDLIBS="$(abspath $(M55_BUILD)/libcmsisfft.a) -lm -lc -lgcc" $$b/m4/golden.elf $$b/m4/empty.elf \
	    $$b/m4/detector-O2.elf; fi >/dev/null || exit 1; \
	  timeout $(QEMU_TIMEOUT) $(QEMU_M55) -icount shift=0,align=off,sleep=off -kernel $$b/m4/golden.elf \
	    > $(M55_BUILD)/golden-$$v.txt || { tail -5 $(M55_BUILD)/golden-$$v.txt; exit 1; }; \
	  grep -E '^m4\.grid_sim2_M2000_N1_[^.]*\.instructions=' $(M55_BUILD)/golden-$$v.txt | tr -d '\r' | \
	    cut -d= -f2 | sort -n | tail -1 | awk -v v=$$v '{ printf "m55.fft.%s.sim2.grid.instructions_per_window=%d\n", v, $$1 }'; \
	  e=$$($(M4_SIZE) $$b/m4/empty.elf | awk 'NR == 2 { print $$1 }'); \
	  d=$$($(M4_SIZE) $$b/m4/detector-O2.elf | awk 'NR == 2 { print $$1 }'); \
	  echo "m55.fft.$$v.detector_image_text_bytes.O2=$$((d - e))"; \
	done
	@$(MAKE) --no-print-directory -s m55-kernel-keys

# The exact bank's sim2 window (M = 2000) with each kernel, from the same
# golden run (the runner repeats the vectors with the scalar kernel: keys
# m4.scalar.*), and the grid's and the best detector's (the full build's
# golden vectors) with each. Instructions, not cycles: an MVE instruction is
# four floats in four beats, two per cycle on the M55.
m55-kernel-compare:
	@$(MAKE) --no-print-directory -s m55-grid-compare | grep -E '^m55\.(sim2|best)\.'
.PHONY: m55-kernel-keys
m55-kernel-keys:
	@f=$(M55_BUILD)/golden-own.txt; \
	w() { grep -E "^m4\.$$1sim2_M2000_N1_[^.]*\.instructions=" $$f | tr -d '\r' | cut -d= -f2 | sort -n | tail -1; }; \
	s=$$(w ''); c=$$(w 'scalar\.'); g=$$(w 'grid_'); gs=$$(w 'scalar\.grid_'); \
	test -n "$$s" && test -n "$$c" || { echo "m55-kernel-compare: no MVE or scalar figures in $$f"; exit 1; }; \
	echo "m55.sim2.kernel=$$(grep '^== kernel' $$f | head -1 | awk '{ print $$3 }')"; \
	echo "m55.sim2.scalar.instructions_per_window=$$c"; \
	echo "m55.sim2.mve.instructions_per_window=$$s"; \
	awk -v a=$$s -v b=$$c 'BEGIN { printf "m55.sim2.mve_vs_scalar.instructions=%.3f\n", a / b }'; \
	echo "m55.sim2.grid.instructions_per_window=$$g"; \
	echo "m55.sim2.grid.scalar.instructions_per_window=$$gs"; \
	echo "m55.best.sim2.instructions_per_window=$$(w 'best_')"; \
	echo "m55.best.sim2.scalar.instructions_per_window=$$(w 'scalar\.best_')"

# The exact sim2 windows with crpfb_init's kernel (MVE) under the TCG plugin:
# instructions per function, and how many are MVE instructions (mve_share.sh).
.PHONY: m55-footprint-profile
m55-footprint-profile:
	@$(MAKE) --no-print-directory -s BUILD=$(BUILD)/configs/m55 $(M55_FW_ARGS) \
	  $(BUILD)/configs/m55/m4/golden-measured.elf $(BUILD)/configs/m55/m4/insn_profile.so >/dev/null
	@b=$(abspath $(BUILD)/configs/m55/m4); timeout $(QEMU_TIMEOUT) $(QEMU_M55) \
	  -plugin $$b/insn_profile.so,out=$$b/insn_profile.txt -kernel $$b/golden-measured.elf > $$b/profile-run.txt || \
	  { cat $$b/profile-run.txt; exit 1; }
	@sh $(M4_PORT)/qemu-plugin/profile.sh $(M4_NM) $(BUILD)/configs/m55/m4/golden-measured.elf \
	  $(BUILD)/configs/m55/m4/insn_profile.txt 2 | head -12
	@sh $(M55_PORT)/mve_share.sh $(M4_PREFIX)objdump $(BUILD)/configs/m55/m4/golden-measured.elf \
	  $(BUILD)/configs/m55/m4/insn_profile.txt 2

# Code size on the M55: fft_size.c's three images (firmware_cmsis.mk), and
# the detector image of each firmware build.
$(M55_BUILD)/fft_size%.o: $(M4_PORT)/fft_size.c $(HEADERS) $(CMSIS_DSP_STAMP)
	@mkdir -p $(@D)
	$(M4_CC) $(M55_CFLAGS_COMMON) -O2 $(M4_KERNEL_CFLAGS) $(WARN) -Wno-unused-function -Iinclude -Isrc \
	  -I$(M4_PORT) $(CMSIS_INC) -D__GNUC_PYTHON__ -DCRPFB_MAX_THREADS=1 -DFFT_IMPL=$* -c $< -o $@
$(M55_BUILD)/fft_size%.elf: $(M55_BUILD)/startup.o $(M55_BUILD)/semihost.o $(M55_BUILD)/fft_size%.o $(M55_BUILD)/libcmsisfft.a $(M55_PORT)/mps3_an547.ld
	$(M4_CC) $(M55_ARCH) -nostartfiles -T$(M55_PORT)/mps3_an547.ld -Wl,--gc-sections -o $@ \
	  $(M55_BUILD)/startup.o $(M55_BUILD)/semihost.o $(M55_BUILD)/fft_size$*.o $(M55_BUILD)/libcmsisfft.a $(M4_LDLIBS)
.PHONY: m55-fft-sizes
m55-fft-sizes: $(M55_BUILD)/fft_size0.elf $(M55_BUILD)/fft_size1.elf $(M55_BUILD)/fft_size2.elf
	@t() { $(M4_SIZE) -A $$1 | awk '$$1 == ".text" || $$1 == ".isr_vector" { s += $$2 } END { print s }'; }; \
	e=$$(t $(M55_BUILD)/fft_size0.elf); o=$$(t $(M55_BUILD)/fft_size1.elf); c=$$(t $(M55_BUILD)/fft_size2.elf); \
	echo "m55.fft.own.text_bytes=$$((o - e))"; echo "m55.fft.cmsis.text_bytes=$$((c - e))"

# the golden vectors on the second board too
TEST_EXTRA += m55-firmware-test m55-firmware-test-cmsis m55-firmware-test-anchor
