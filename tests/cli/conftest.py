"""Fixtures of the crpfb-detect tests: the tool ($CRPFB_DETECT or
build/bin/crpfb-detect, built by `make cli`) and the library's binding."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))
sys.path.insert(0, str(REPO / "tools" / "paper"))


@pytest.fixture(scope="session")
def tool():
    path = Path(os.environ.get("CRPFB_DETECT", REPO / "build" / "bin" / "crpfb-detect"))
    assert path.exists(), f"{path} missing: run `make cli`"
    return path


@pytest.fixture(scope="session")
def run(tool):
    def run_(*args, stdin=None):
        return subprocess.run([str(tool), *map(str, args)], input=stdin, capture_output=True,
                              timeout=300)
    return run_


@pytest.fixture(scope="session")
def lib():
    from crpfb import binding
    return binding.library()
