# configs.mk - build and test the sample configurations of tests/configs/.
# Included by the top Makefile.
#
#   make configs    each host configuration: library, unit tests once per
#                   kernel, examples
#                   in $(BUILD)/configs/<name>; the M4F one: firmware library
#                   and golden vectors under QEMU (when the cross tools exist)

CONFIG_NAMES := host_default host_double host_scalar host_no_openmp
CONFIG_ARGS_host_no_openmp := OPENMP=0

.PHONY: configs

configs:
	@set -e; for c in $(CONFIG_NAMES); do \
	  echo "== configuration $$c"; \
	  args=$$(case $$c in host_no_openmp) echo "$(CONFIG_ARGS_host_no_openmp)";; esac); \
	  $(MAKE) --no-print-directory BUILD=$(BUILD)/configs/$$c CONFIG=tests/configs/$$c.h $$args unit unit-kernels-c examples \
	    > $(BUILD)/configs-$$c.log 2>&1 || { tail -30 $(BUILD)/configs-$$c.log; echo "configs: $$c failed"; exit 1; }; \
	  grep -c '^\[  PASSED  \]' $(BUILD)/configs-$$c.log | sed "s/^/   test binaries passed: /"; \
	done
	@if command -v $(M4_CC) >/dev/null 2>&1 && command -v $(QEMU_ARM) >/dev/null 2>&1; then \
	  echo "== configuration m4f"; \
	  $(MAKE) --no-print-directory BUILD=$(BUILD)/configs/m4f M4_CONFIG=tests/configs/m4f.h firmware-test \
	    > $(BUILD)/configs-m4f.log 2>&1 || { tail -30 $(BUILD)/configs-m4f.log; echo "configs: m4f failed"; exit 1; }; \
	  grep 'PASSED' $(BUILD)/configs-m4f.log; \
	else echo "== configuration m4f: skipped (no $(M4_CC) or $(QEMU_ARM))"; fi
