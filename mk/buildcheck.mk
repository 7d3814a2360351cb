# buildcheck.mk - the two build descriptions agree (in make test).
.PHONY: sources-check
sources-check:
	@sh tests/install/sources_match.sh
TEST_EXTRA += sources-check
