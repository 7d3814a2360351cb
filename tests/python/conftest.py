"""pytest fixtures of the Python bench.

`lib`: the float (default) build, $CRPFB_LIB, the library inside the installed
package, or build/libcrpfb.so; tests that
need it fail (not skip) when it cannot be loaded, so a broken build cannot pass.
`lib_double`: the double build, made here with `make DOUBLE=1 BUILD=build-double`
(or $CRPFB_LIB_DOUBLE); skipped with the reason when it cannot be built.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
# CRPFB_TEST_INSTALLED=1: test the pip-installed package, not the checkout's.
INSTALLED = os.environ.get("CRPFB_TEST_INSTALLED") == "1"
if not INSTALLED:
    sys.path.insert(0, str(REPO / "tools" / "python"))

import crpfb  # noqa: E402
from crpfb import binding  # noqa: E402

if INSTALLED and Path(crpfb.__file__).resolve().is_relative_to(REPO / "tools"):
    raise ImportError(f"CRPFB_TEST_INSTALLED=1 but crpfb comes from the checkout: {crpfb.__file__}")


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def lib():
    try:
        return binding.library()
    except (OSError, ImportError) as e:
        pytest.fail(f"cannot load libcrpfb: {e}", pytrace=False)


_double = {}


def _load_double():
    if "lib" in _double or "reason" in _double:
        return _double
    path = os.environ.get("CRPFB_LIB_DOUBLE")
    if not path:
        build = REPO / "build-double"
        try:
            r = subprocess.run(["make", "-s", "DOUBLE=1", "BUILD=build-double",
                                "build-double/libcrpfb.so"], cwd=REPO,
                               capture_output=True, text=True, timeout=600)
        except (OSError, subprocess.TimeoutExpired) as e:
            _double["reason"] = f"double build failed to run: {e}"
            return _double
        if r.returncode != 0:
            _double["reason"] = ("`make DOUBLE=1 BUILD=build-double` failed: "
                                 + (r.stderr or r.stdout)[-400:])
            return _double
        path = build / "libcrpfb.so"
    try:
        lib_d = binding.load(path)
    except (OSError, ImportError) as e:
        _double["reason"] = f"cannot load the double build {path}: {e}"
        return _double
    if not lib_d.is_double:
        _double["reason"] = f"{path} is not a double build"
        return _double
    _double["lib"] = lib_d
    return _double


@pytest.fixture(scope="session")
def lib_double():
    d = _load_double()
    if "lib" not in d:
        pytest.skip(d["reason"])
    return d["lib"]


@pytest.fixture(params=["float", "double"], scope="session")
def any_lib(request, lib):
    if request.param == "float":
        return lib
    d = _load_double()
    if "lib" not in d:
        pytest.skip(d["reason"])
    return d["lib"]
