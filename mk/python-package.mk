# python-package.mk - the pip-installable Python package. Included by the top Makefile.
#
#   make python-package-test   fresh virtual environment, pip install ./tools/python
#                              (builds libcrpfb.so with CMake through scikit-build-core),
#                              then tests/python against the installed package

.PHONY: python-package-test

python-package-test:
	PYTHON=$(PYTHON) bash tools/python/ci_venv_test.sh
