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
    """The tool with these arguments. Without a --preset of their own the
    tests run the paper's sim2 (what their references compute): the tool's
    own default, best-sim2, has tests of its own (test_default_preset_*)."""
    def run_(*args, stdin=None):
        args = [str(a) for a in args]
        if "--preset" not in args and not {"--help", "--version"} & set(args):
            args = ["--preset", "sim2", *args]
        return subprocess.run([str(tool), *args], input=stdin, capture_output=True,
                              timeout=300)
    return run_


@pytest.fixture(scope="session")
def lib():
    from crpfb import binding
    return binding.library()
