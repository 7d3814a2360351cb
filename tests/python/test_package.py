"""The package's version has one source (crpfb_types.h), and the library it loads
is the one the package was installed with (or the checkout's build)."""

import os
import re
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import crpfb


def header_version(repo):
    text = (repo / "include" / "crpfb" / "crpfb_types.h").read_text()
    parts = dict(re.findall(r"#define CRPFB_VERSION_(MAJOR|MINOR|PATCH) (\d+)", text))
    return tuple(int(parts[k]) for k in ("MAJOR", "MINOR", "PATCH"))


def test_version_matches_header_and_library(repo, lib):
    want = header_version(repo)
    assert crpfb.__version__ == "%d.%d.%d" % want
    v = lib.version()
    assert (v >> 16, (v >> 8) & 255, v & 255) == want


def test_installed_package_uses_its_own_library(repo, lib):
    if os.environ.get("CRPFB_TEST_INSTALLED") != "1":
        # a checkout: the Makefile's build, unless CRPFB_LIB says otherwise
        assert os.environ.get("CRPFB_LIB") or lib.path == repo / "build" / "libcrpfb.so"
        return
    pkg = Path(crpfb.__file__).resolve().parent
    assert not pkg.is_relative_to(repo)
    assert lib.path == pkg / "libcrpfb.so"
    try:
        dist = version("crpfb")
    except PackageNotFoundError:  # pragma: no cover - installed mode needs metadata
        raise AssertionError("CRPFB_TEST_INSTALLED=1 but no crpfb distribution is installed")
    assert dist == "%d.%d.%d" % header_version(repo)
