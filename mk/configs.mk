# configs.mk - build and test the sample configurations of tests/configs/.
# Included by the top Makefile.
#
#   make configs    each host configuration: library, unit tests once per
#                   kernel, examples
#                   in $(BUILD)/configs/<name>; the M4F one: firmware library
#                   and golden vectors under QEMU (when the cross tools exist)

CONFIG_NAMES := host_default host_double host_scalar host_no_openmp
CONFIG_ARGS_host_no_openmp := OPENMP=0
# firmware: all features, the paper's detector only, the best detector, the
# grid in little memory (its golden vectors from a host build with it too)
M4_CONFIG_NAMES := m4f m4_paper m4_best m4_grid_small

.PHONY: configs

configs:
	@set -e; for c in $(CONFIG_NAMES); do \
	  echo "== configuration $$c"; \
	  args=$$(case $$c in host_no_openmp) echo "$(CONFIG_ARGS_host_no_openmp)";; esac); \
	  $(MAKE) --no-print-directory BUILD=$(BUILD)/configs/$$c CONFIG=tests/configs/$$c.h $$args unit unit-kernels-c examples \
	    > $(BUILD)/configs-$$c.log 2>&1 || { tail -30 $(BUILD)/configs-$$c.log; echo "configs: $$c failed"; exit 1; }; \
	  grep -c '^\[  PASSED  \]' $(BUILD)/configs-$$c.log | sed "s/^/   test binaries passed: /"; \
	done
	@echo "== configuration host_minimal (every optional feature left out)"
	@$(MAKE) --no-print-directory BUILD=$(BUILD)/configs/host_minimal CONFIG=tests/configs/host_minimal.h \
	  unit T=test_features > $(BUILD)/configs-host_minimal.log 2>&1 || \
	  { tail -30 $(BUILD)/configs-host_minimal.log; echo "configs: host_minimal failed"; exit 1; }
	@grep '^\[  PASSED  \]' $(BUILD)/configs-host_minimal.log
	@if command -v $(M4_CC) >/dev/null 2>&1 && command -v $(QEMU_ARM) >/dev/null 2>&1; then \
	  for c in $(M4_CONFIG_NAMES); do \
	    echo "== configuration $$c"; \
	    host=$$(case $$c in m4_grid_small) echo CONFIG=tests/configs/$$c.h;; esac); \
	    $(MAKE) --no-print-directory BUILD=$(BUILD)/configs/$$c M4_CONFIG=tests/configs/$$c.h $$host firmware-test \
	      > $(BUILD)/configs-$$c.log 2>&1 || { tail -30 $(BUILD)/configs-$$c.log; echo "configs: $$c failed"; exit 1; }; \
	    grep 'PASSED' $(BUILD)/configs-$$c.log; \
	  done; \
	else echo "== configurations $(M4_CONFIG_NAMES): skipped (no $(M4_CC) or $(QEMU_ARM))"; fi
