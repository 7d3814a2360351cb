# python-package.mk - the pip-installable Python package and the archive runs.
# Included by the top Makefile.
#
#   make python-package-test   fresh virtual environment, pip install ./tools/python
#                              (builds libcrpfb.so with CMake through scikit-build-core),
#                              then tests/python against the installed package
#   make bench-archive         archive runs on Dask: windows per second with 1 and 2
#                              workers, overhead over the stream (key=value lines;
#                              generates 200 MB of cf32 into build/archive-bench)

.PHONY: python-package-test bench-archive

# the archive tests in tests/python compare with crpfb-detect (mk/cli.mk)
python-test: $(BUILD)/bin/crpfb-detect
python-test: export CRPFB_DETECT = $(abspath $(BUILD)/bin/crpfb-detect)

python-package-test:
	PYTHON=$(PYTHON) bash tools/python/ci_venv_test.sh

bench-archive: $(SHARED)
	CRPFB_LIB=$(abspath $(SHARED)) PYTHONPATH=tools/python nice $(PYTHON) tools/bench/archive_bench.py $(ARCHIVE_BENCH_ARGS)
