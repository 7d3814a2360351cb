# cross.mk - the library for AArch64 (NEON kernel), its unit tests run under
# qemu-aarch64. Included by the top Makefile.
#
#   make aarch64-test   build with aarch64-linux-gnu-gcc, run the unit tests of
#                       the detector's path once per kernel (neon, scalar)
#                       under qemu-aarch64
#
# The statistics tests (GEV, calibration, thresholds) are left to the native
# run: they do not touch the kernels and take minutes under emulation.
# Needs gcc-aarch64-linux-gnu, qemu-user and libcmocka-dev:arm64
# (tools/install-deps.sh installs them). Options: AARCH64_PREFIX, QEMU_AARCH64.

AARCH64_PREFIX  ?= aarch64-linux-gnu-
QEMU_AARCH64    ?= qemu-aarch64
AARCH64_SYSROOT ?= /usr/aarch64-linux-gnu
AARCH64_BUILD   := $(BUILD)/aarch64
AARCH64_TESTS   := test_kernels test_lfm test_bank test_grid test_rng test_config test_workspace test_input

.PHONY: aarch64-test

aarch64-test:
	$(MAKE) --no-print-directory CC=$(AARCH64_PREFIX)gcc BUILD=$(AARCH64_BUILD) OPENMP=0 \
	  $(addprefix $(AARCH64_BUILD)/tests/,$(AARCH64_TESTS))
	@set -e; for k in $$($(QEMU_AARCH64) -L $(AARCH64_SYSROOT) $(AARCH64_BUILD)/tests/test_kernels --list); do \
	  for t in $(AARCH64_TESTS); do \
	    echo "== aarch64 kernel $$k: $$t"; \
	    CRPFB_KERNEL=$$k $(QEMU_AARCH64) -L $(AARCH64_SYSROOT) $(AARCH64_BUILD)/tests/$$t > $(AARCH64_BUILD)/$$t-$$k.log 2>&1 || \
	      { cat $(AARCH64_BUILD)/$$t-$$k.log; echo "aarch64-test: $$t fails with kernel $$k"; exit 1; }; \
	    grep -E '^\[  PASSED  \]|kernels run' $(AARCH64_BUILD)/$$t-$$k.log; \
	  done; \
	done
