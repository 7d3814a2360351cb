# cross.mk - the library for AArch64 (NEON kernel), its unit tests run under
# qemu-aarch64. Included by the top Makefile.
#
#   make aarch64-test   build with aarch64-linux-gnu-gcc, run every unit test
#                       once per kernel (scalar, neon) under qemu-aarch64
#
# Needs gcc-aarch64-linux-gnu, qemu-user and libcmocka-dev:arm64
# (tools/install-deps.sh installs them). Options: AARCH64_PREFIX, QEMU_AARCH64.

AARCH64_PREFIX ?= aarch64-linux-gnu-
QEMU_AARCH64   ?= qemu-aarch64
AARCH64_SYSROOT ?= /usr/aarch64-linux-gnu

.PHONY: aarch64-test

aarch64-test:
	$(MAKE) --no-print-directory CC=$(AARCH64_PREFIX)gcc BUILD=$(BUILD)/aarch64 \
	  TEST_RUNNER='$(QEMU_AARCH64) -L $(AARCH64_SYSROOT)' unit unit-kernels-c
