# double.mk - tests that must pass in the double build too. Included by the
# top Makefile; make test runs them (TEST_EXTRA).
#
#   make test-double   build the library with DOUBLE=1 in $(BUILD)/double and
#                      run the unit tests of DOUBLE_TESTS against it

DOUBLE_BUILD := $(BUILD)/double
DOUBLE_TESTS := test_real_range test_limits

.PHONY: test-double

test-double:
	@$(MAKE) --no-print-directory DOUBLE=1 BUILD=$(DOUBLE_BUILD) $(addprefix $(DOUBLE_BUILD)/tests/,$(DOUBLE_TESTS))
	@set -e; for t in $(DOUBLE_TESTS); do echo "== $(DOUBLE_BUILD)/tests/$$t (double)"; $(DOUBLE_BUILD)/tests/$$t; done

TEST_EXTRA += test-double
