# buildcheck.mk - checks of the build itself (in make test): the two build
# descriptions agree, and a build folder follows its flags.
.PHONY: sources-check
sources-check:
	@sh tests/install/sources_match.sh
TEST_EXTRA += sources-check

# A build folder rebuilds when its flags change (DOUBLE, OPENMP, CC, CONFIG).
.PHONY: stale-build-check
stale-build-check:
	@sh tests/install/stale_build.sh
TEST_EXTRA += stale-build-check
