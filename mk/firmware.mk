# firmware.mk - Cortex-M4F (QEMU mps2-an386) build, symbol check, golden
# vectors under QEMU, footprint report. Included by the top Makefile.
#
#   make firmware        src/ for the M4F at -O2 and -Os (warnings are errors),
#                        the golden-vector image, and the symbol check
#   make firmware-test   golden vectors under qemu-system-arm (in make test
#                        when arm-none-eabi-gcc and qemu-system-arm are found)
#   make footprint       key=value lines: code size, workspace, stack,
#                        instructions per sim2 window (QEMU -icount shift=0),
#                        and the grid map's FFT beside CMSIS-DSP's
#                        (m4.fft.*, mk/firmware_cmsis.mk), and the grid in
#                        little memory (m4.sim2.grid.small.*, CRPFB_GRID_SMALL)
#
# Options: M4_PREFIX=arm-none-eabi-  QEMU_ARM=qemu-system-arm  QEMU_TIMEOUT=600

M4_PREFIX    ?= arm-none-eabi-
M4_CC        := $(M4_PREFIX)gcc
M4_AR        := $(M4_PREFIX)ar
M4_NM        := $(M4_PREFIX)nm
M4_SIZE      := $(M4_PREFIX)size
QEMU_ARM     ?= qemu-system-arm
QEMU_TIMEOUT ?= 600
QEMU_M4      := $(QEMU_ARM) -M mps2-an386 -nographic -semihosting-config enable=on,target=native

M4_PORT  := port/qemu-mps2-an386
M4_BUILD := $(BUILD)/m4
M4_ARCH  := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
# Float build, no OpenMP, one thread; same warnings as the host library.
# M4_CONFIG=file.h: a CRPFB_CONFIG_FILE for the firmware library and images
M4_CONFIG ?=
M4_CONFIG_DEF := $(if $(M4_CONFIG),-DCRPFB_CONFIG_FILE='"$(abspath $(M4_CONFIG))"')
# the M4 compiles only its own kernel (the scalar one); M4_SRC_ARCH=mve adds
# the Helium one (the M55 build, mk/firmware_m55.mk)
M4_SRC_ARCH   ?= other
M4_LIB_SRC    := $(call crpfb_sources_for,$(M4_SRC_ARCH))
M4_LIB_CFLAGS := $(M4_ARCH) $(WARN) -ffp-contract=fast -fno-math-errno \
                 -ffunction-sections -fdata-sections -fstack-usage -Wstack-usage=512 \
                 -Iinclude -Isrc -DCRPFB_MAX_THREADS=1 $(M4_CONFIG_DEF) $(M4_EXTRA_CFLAGS)
# M4_APP_EXTRA: for the port's and tests' files (another board's timer)
M4_APP_EXTRA  ?=
M4_APP_CFLAGS := $(M4_ARCH) $(WARN_APP) -Wpedantic -O2 -ffunction-sections \
                 -fdata-sections -Iinclude -I$(M4_PORT) -Itests/target $(M4_CONFIG_DEF) $(M4_APP_EXTRA)
M4_LDFLAGS    := $(M4_ARCH) -nostartfiles -T$(M4_PORT)/mps2_an386.ld
M4_LDLIBS     := -lm -lc -lgcc

# The LFM correlation kernel is about 90 % of the instructions of a window;
# unrolling its sample loop removes the register copies of the recurrence and
# the loop overhead (-24 % instructions for +0.1 KiB of code at -O2).
M4_KERNEL_SRC    ?= src/kernels/kernels_scalar.c $(filter %/kernels_mve.c,$(M4_LIB_SRC))
M4_KERNEL_CFLAGS ?= -funroll-loops

# Library variants, $(M4_BUILD)/<name>/libcrpfb.a:
#   O2       -O2, the kernel with $(M4_KERNEL_CFLAGS)  (the firmware library)
#   Os       -Os                                       (size)
#   O2plain  -O2 throughout                            (cost report only)
define M4_LIB_VARIANT
M4_OBJ_$(1) := $$(patsubst src/%.c,$(M4_BUILD)/$(1)/obj/%.o,$$(M4_LIB_SRC))
$(M4_BUILD)/$(1)/obj/%.o: src/%.c $$(HEADERS)
	@mkdir -p $$(@D)
	$$(M4_CC) $$(M4_LIB_CFLAGS) $(2) $$(M4_OBJ_FLAGS) -c $$< -o $$@
$(M4_BUILD)/$(1)/libcrpfb.a: $$(M4_OBJ_$(1))
	rm -f $$@
	$$(M4_AR) rcs $$@ $$^
$(patsubst src/%.c,$(M4_BUILD)/$(1)/obj/%.o,$(M4_KERNEL_SRC)): M4_OBJ_FLAGS := $(3)
endef
$(eval $(call M4_LIB_VARIANT,O2,-O2,$(M4_KERNEL_CFLAGS)))
$(eval $(call M4_LIB_VARIANT,Os,-Os,))
$(eval $(call M4_LIB_VARIANT,O2plain,-O2,))

M4_LIB    := $(M4_BUILD)/O2/libcrpfb.a
M4_PORT_OBJ := $(M4_BUILD)/port/startup.o $(M4_BUILD)/port/semihost.o

$(M4_BUILD)/port/startup.o: $(M4_PORT)/startup.S
	@mkdir -p $(@D)
	$(M4_CC) $(M4_ARCH) -c $< -o $@
$(M4_BUILD)/port/%.o: $(M4_PORT)/%.c $(M4_PORT)/semihost.h $(HEADERS)
	@mkdir -p $(@D)
	$(M4_CC) $(M4_APP_CFLAGS) -c $< -o $@

# Symbol check image: the whole archive linked against newlib.
$(M4_BUILD)/symcheck.elf: $(M4_PORT_OBJ) $(M4_BUILD)/port/symcheck_main.o $(M4_LIB) $(M4_PORT)/mps2_an386.ld
	$(M4_CC) $(M4_LDFLAGS) -o $@ $(M4_PORT_OBJ) $(M4_BUILD)/port/symcheck_main.o \
	  -Wl,--whole-archive $(M4_LIB) -Wl,--no-whole-archive $(M4_LDLIBS)

# Golden vectors: written by the host build, compiled into the image.
GOLDEN_GEN := $(BUILD)/bin/golden_gen
$(GOLDEN_GEN): tools/golden/golden_gen.c $(STATIC) $(HEADERS) | $(BUILD)/bin
	$(CC) $(TEST_CFLAGS) $< -o $@ $(STATIC) $(LDLIBS)
$(M4_BUILD)/golden/golden_data.c: $(GOLDEN_GEN)
	@mkdir -p $(@D)
	$(GOLDEN_GEN) $@.tmp && mv $@.tmp $@
$(M4_BUILD)/golden/golden_data.o: $(M4_BUILD)/golden/golden_data.c tests/target/golden.h $(HEADERS)
	$(M4_CC) $(M4_APP_CFLAGS) -c $< -o $@
$(M4_BUILD)/golden/golden_runner.o: tests/target/golden_runner.c tests/target/golden.h $(M4_PORT)/semihost.h $(HEADERS)
	@mkdir -p $(@D)
	$(M4_CC) $(M4_APP_CFLAGS) -c $< -o $@
$(M4_BUILD)/golden.elf: $(M4_PORT_OBJ) $(M4_BUILD)/golden/golden_runner.o $(M4_BUILD)/golden/golden_data.o $(M4_LIB) $(M4_PORT)/mps2_an386.ld
	$(M4_CC) $(M4_LDFLAGS) -Wl,--gc-sections -Wl,-Map=$(M4_BUILD)/golden.map -o $@ $(M4_PORT_OBJ) \
	  $(M4_BUILD)/golden/golden_runner.o $(M4_BUILD)/golden/golden_data.o $(M4_LIB) $(M4_LDLIBS)

# The same runner on the -Os library (tested too) and on the plain -O2
# library (cost report only).
$(M4_BUILD)/golden-%.elf: $(M4_PORT_OBJ) $(M4_BUILD)/golden/golden_runner.o $(M4_BUILD)/golden/golden_data.o $(M4_BUILD)/%/libcrpfb.a $(M4_PORT)/mps2_an386.ld
	$(M4_CC) $(M4_LDFLAGS) -Wl,--gc-sections -o $@ $(M4_PORT_OBJ) \
	  $(M4_BUILD)/golden/golden_runner.o $(M4_BUILD)/golden/golden_data.o $(M4_BUILD)/$*/libcrpfb.a $(M4_LDLIBS)

# Profile image: only the vectors marked `measure` $(PROFILE_MEASURE) (1: the
# exact sim2 windows, 2: the grid's, 3: the best detector's).
PROFILE_MEASURE ?= 1
$(M4_BUILD)/golden/golden_runner_measured.o: tests/target/golden_runner.c tests/target/golden.h $(M4_PORT)/semihost.h $(HEADERS) FORCE_MEASURE
	@mkdir -p $(@D)
	$(M4_CC) $(M4_APP_CFLAGS) -DGOLDEN_ONLY_MEASURED=$(PROFILE_MEASURE) -c $< -o $@
.PHONY: FORCE_MEASURE
$(M4_BUILD)/golden-measured.elf: $(M4_PORT_OBJ) $(M4_BUILD)/golden/golden_runner_measured.o $(M4_BUILD)/golden/golden_data.o $(M4_LIB) $(M4_PORT)/mps2_an386.ld
	$(M4_CC) $(M4_LDFLAGS) -Wl,--gc-sections -o $@ $(M4_PORT_OBJ) \
	  $(M4_BUILD)/golden/golden_runner_measured.o $(M4_BUILD)/golden/golden_data.o $(M4_LIB) $(M4_LDLIBS)
# TCG plugin counting instructions per translation block (host shared object).
$(M4_BUILD)/insn_profile.so: $(M4_PORT)/qemu-plugin/insn_profile.c
	@mkdir -p $(@D)
	$(CC) -shared -fPIC -O2 -Wall -Wextra -fvisibility=hidden $< -o $@

# Size of the detector path alone: detector.elf minus the empty image.
$(M4_BUILD)/empty.elf: $(M4_PORT_OBJ) $(M4_BUILD)/port/symcheck_main.o $(M4_PORT)/mps2_an386.ld
	$(M4_CC) $(M4_LDFLAGS) -Wl,--gc-sections -o $@ $(M4_PORT_OBJ) $(M4_BUILD)/port/symcheck_main.o $(M4_LDLIBS)
$(M4_BUILD)/detector-%.elf: $(M4_PORT_OBJ) $(M4_BUILD)/port/detector_main.o $(M4_BUILD)/%/libcrpfb.a $(M4_PORT)/mps2_an386.ld
	$(M4_CC) $(M4_LDFLAGS) -Wl,--gc-sections -o $@ $(M4_PORT_OBJ) $(M4_BUILD)/port/detector_main.o \
	  $(M4_BUILD)/$*/libcrpfb.a $(M4_LDLIBS)

.PHONY: firmware firmware-lib firmware-symcheck firmware-test footprint footprint-profile

firmware-lib: $(M4_BUILD)/O2/libcrpfb.a $(M4_BUILD)/Os/libcrpfb.a

# archives first (a clear message), then the image linked with the whole archive
firmware-symcheck: firmware-lib
	sh $(M4_PORT)/symcheck.sh $(M4_NM) $(M4_BUILD)/Os/libcrpfb.a
	sh $(M4_PORT)/symcheck.sh $(M4_NM) $(M4_LIB)
	$(MAKE) --no-print-directory $(M4_BUILD)/symcheck.elf
	sh $(M4_PORT)/symcheck.sh $(M4_NM) $(M4_LIB) $(M4_BUILD)/symcheck.elf

firmware: firmware-lib $(M4_BUILD)/golden.elf $(M4_BUILD)/golden-Os.elf firmware-symcheck

firmware-test: firmware
	timeout $(QEMU_TIMEOUT) $(QEMU_M4) -kernel $(M4_BUILD)/golden.elf
	@echo "== the same vectors on the -Os build"
	timeout $(QEMU_TIMEOUT) $(QEMU_M4) -kernel $(M4_BUILD)/golden-Os.elf

# The golden run doubles as the cost measurement: -icount shift=0 makes the
# virtual clock advance one ns per guest instruction (the runner checks it).
footprint: firmware $(M4_BUILD)/golden-O2plain.elf $(M4_BUILD)/empty.elf $(M4_BUILD)/detector-O2.elf $(M4_BUILD)/detector-Os.elf
	@timeout $(QEMU_TIMEOUT) $(QEMU_M4) -icount shift=0,align=off,sleep=off \
	  -kernel $(M4_BUILD)/golden.elf > $(M4_BUILD)/footprint-run.txt || \
	  { cat $(M4_BUILD)/footprint-run.txt; echo "footprint: the golden run failed"; exit 1; }
	@timeout $(QEMU_TIMEOUT) $(QEMU_M4) -icount shift=0,align=off,sleep=off \
	  -kernel $(M4_BUILD)/golden-O2plain.elf > $(M4_BUILD)/footprint-run-O2plain.txt || \
	  { cat $(M4_BUILD)/footprint-run-O2plain.txt; echo "footprint: the golden run (plain -O2) failed"; exit 1; }
	@sh $(M4_PORT)/footprint.sh $(M4_SIZE) $(M4_BUILD) $(M4_BUILD)/footprint-run.txt $(M4_BUILD)/footprint-run-O2plain.txt | \
	  grep -v '^m4.detector_image_text_bytes'
	@$(MAKE) --no-print-directory footprint-grid-small
	@$(MAKE) --no-print-directory footprint-images
	@$(MAKE) --no-print-directory -s fft-compare-keys
	@$(MAKE) --no-print-directory -s m55-fft-compare

# The grid in little memory (tests/configs/m4_grid_small.h: CRPFB_GRID_SMALL;
# the host's golden generator built with it too) in its own build folder:
# its sim2 workspace and the largest of its grid windows marked `measure`.
M4_GRID_SMALL_BUILD := $(BUILD)/configs/m4_grid_small
M4_GRID_SMALL_ARGS  := BUILD=$(M4_GRID_SMALL_BUILD) CONFIG=tests/configs/m4_grid_small.h \
                       M4_CONFIG=tests/configs/m4_grid_small.h
.PHONY: footprint-grid-small
footprint-grid-small:
	@$(MAKE) --no-print-directory -s $(M4_GRID_SMALL_ARGS) $(M4_GRID_SMALL_BUILD)/m4/golden.elf \
	  > $(M4_GRID_SMALL_BUILD)-build.log 2>&1 || \
	  { tail -20 $(M4_GRID_SMALL_BUILD)-build.log; echo "footprint: the small grid's build failed"; exit 1; }
	@timeout $(QEMU_TIMEOUT) $(QEMU_M4) -icount shift=0,align=off,sleep=off \
	  -kernel $(M4_GRID_SMALL_BUILD)/m4/golden.elf > $(M4_GRID_SMALL_BUILD)/footprint-run.txt || \
	  { cat $(M4_GRID_SMALL_BUILD)/footprint-run.txt; echo "footprint: the small grid's golden run failed"; exit 1; }
	@grep '^sim2.grid.workspace_bytes=' $(M4_GRID_SMALL_BUILD)/footprint-run.txt | tr -d '\r' | \
	  sed 's/^sim2\.grid\./m4.sim2.grid.small./'
	@grep -E '^m4\.grid_sim2_M2000_N1_[^.]*\.instructions=' $(M4_GRID_SMALL_BUILD)/footprint-run.txt | tr -d '\r' | \
	  cut -d= -f2 | sort -n | tail -1 | awk '{ printf "m4.sim2.grid.small.instructions_per_window=%d\n", $$1 }'

# The detector path's code in each feature set (CRPFB_WITH_*): the
# paper-only firmware, the best detector's, and this build with every
# feature (each in its own build folder).
M4_IMAGE_KEY ?= m4.full
.PHONY: m4-image-sizes footprint-images
m4-image-sizes: $(M4_BUILD)/empty.elf $(M4_BUILD)/detector-O2.elf $(M4_BUILD)/detector-Os.elf
	@for v in O2 Os; do \
	  e=$$($(M4_SIZE) $(M4_BUILD)/empty.elf | awk 'NR == 2 { print $$1 }'); \
	  d=$$($(M4_SIZE) $(M4_BUILD)/detector-$$v.elf | awk 'NR == 2 { print $$1 }'); \
	  echo "$(M4_IMAGE_KEY).detector_image_text_bytes.$$v=$$((d - e))"; \
	done
footprint-images:
	@$(MAKE) --no-print-directory -s BUILD=$(BUILD)/configs/m4_paper M4_CONFIG=tests/configs/m4_paper.h \
	  M4_IMAGE_KEY=m4 m4-image-sizes 2>/dev/null | grep detector_image
	@$(MAKE) --no-print-directory -s BUILD=$(BUILD)/configs/m4_best M4_CONFIG=tests/configs/m4_best.h \
	  M4_IMAGE_KEY=m4.best m4-image-sizes 2>/dev/null | grep detector_image
	@$(MAKE) --no-print-directory -s M4_IMAGE_KEY=m4.full m4-image-sizes 2>/dev/null | grep detector_image

# Where the instructions of a sim2 window go, per function (TCG plugin; the
# image processes the two `measure` windows, hence the divisor 2).
footprint-profile: $(M4_BUILD)/golden-measured.elf $(M4_BUILD)/insn_profile.so
	timeout $(QEMU_TIMEOUT) $(QEMU_M4) -plugin $(abspath $(M4_BUILD)/insn_profile.so),out=$(abspath $(M4_BUILD)/insn_profile.txt) \
	  -kernel $(M4_BUILD)/golden-measured.elf
	@sh $(M4_PORT)/qemu-plugin/profile.sh $(M4_NM) $(M4_BUILD)/golden-measured.elf $(M4_BUILD)/insn_profile.txt 2

ifneq ($(shell command -v $(M4_CC) 2>/dev/null),)
ifneq ($(shell command -v $(QEMU_ARM) 2>/dev/null),)
TEST_EXTRA += firmware-test
endif
endif
