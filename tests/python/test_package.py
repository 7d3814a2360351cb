"""The package's version has one source (crpfb_types.h), the library it loads
is the one the package was installed with (or the checkout's build), and the
commands it installs: crpfb-detect prints what the build's C tool prints."""

import os
import re
import subprocess
import sys
from importlib.metadata import PackageNotFoundError, entry_points, metadata, version
from pathlib import Path

import numpy as np
import pytest

import crpfb
import crpfb.noise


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


def _cli_build(repo):
    """The Makefile's crpfb-detect ($CRPFB_DETECT, else build/bin of the checkout)."""
    return Path(os.environ.get("CRPFB_DETECT") or repo / "build" / "bin" / "crpfb-detect")


def _entry_point():
    """The console command crpfb-detect: the installed script beside this
    interpreter, else (a checkout) the function it runs."""
    script = Path(sys.executable).parent / "crpfb-detect"
    if os.environ.get("CRPFB_TEST_INSTALLED") == "1":
        assert script.is_file(), f"pip installed no crpfb-detect beside {sys.executable}"
        return [str(script)]
    return [sys.executable, "-c", "import sys; from crpfb.__main__ import detect; "
                                  "sys.exit(detect())"]


def _env():
    env = dict(os.environ)
    if os.environ.get("CRPFB_TEST_INSTALLED") != "1":
        env["PYTHONPATH"] = str(Path(crpfb.__file__).resolve().parents[1])
    return env


def test_console_crpfb_detect_prints_what_the_build_prints(repo, lib, tmp_path):
    cli = _cli_build(repo)
    if not cli.is_file():
        pytest.skip(f"no crpfb-detect at {cli} (make cli)")
    cfg = crpfb.Config.sim2(lib=lib, filters=64)
    W = cfg.window_length
    z = crpfb.noise.gaussian(11, 0, 3 * W, lib=lib).astype(np.complex64)
    t = np.arange(3 * W)
    z[W:2 * W] += 0.8 * np.exp(2j * np.pi * 0.1 * t[W:2 * W])
    path = tmp_path / "in.cf32"
    z.tofile(path)
    args = ["--preset", "sim2", "--filters", "64", "--threshold", "30", str(path)]
    want = subprocess.run([str(cli)] + args, capture_output=True, cwd=tmp_path)
    got = subprocess.run(_entry_point() + args, capture_output=True, cwd=tmp_path, env=_env())
    assert want.returncode == 0, want.stderr
    assert got.returncode == want.returncode, got.stderr
    assert got.stdout == want.stdout and len(got.stdout) > 0
    # the refusals too: same message, same status
    bad = subprocess.run(_entry_point() + ["--hop", "0", str(path)], capture_output=True,
                         env=_env())
    ref = subprocess.run([str(cli), "--hop", "0", str(path)], capture_output=True)
    assert (bad.returncode, bad.stderr) == (ref.returncode, ref.stderr) and bad.returncode != 0


def test_installed_package_carries_the_tool_and_the_license(repo):
    if os.environ.get("CRPFB_TEST_INSTALLED") != "1":
        pytest.skip("the checkout: the tool is build/bin/crpfb-detect")
    pkg = Path(crpfb.__file__).resolve().parent
    assert os.access(pkg / "bin" / "crpfb-detect", os.X_OK)
    assert (pkg / "LICENSE").read_text() == (repo / "LICENSE").read_text()
    meta = metadata("crpfb")
    assert "MIT" in (meta.get("License") or "") + " ".join(meta.get_all("Classifier") or [])
    scripts = {e.name: e.value for e in entry_points(group="console_scripts")
               if e.name.startswith("crpfb")}
    assert scripts == {"crpfb-detect": "crpfb.__main__:detect", "crpfb-plot": "crpfb.plot:main"}
    assert "matplotlib" in " ".join(meta.get_all("Requires-Dist") or [])
    assert any(r.split(";")[0].strip() == "tqdm" for r in meta.get_all("Requires-Dist") or [])


def test_python_m_crpfb_prints_version_and_commands(repo):
    out = subprocess.run([sys.executable, "-m", "crpfb"], capture_output=True, text=True,
                         env=_env(), cwd="/")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0] == "crpfb %d.%d.%d" % header_version(repo)
    for name in ("crpfb-detect", "crpfb-plot"):
        assert any(line.split()[:1] == [name] for line in lines), out.stdout


def test_license_is_mit(repo):
    assert (repo / "LICENSE").read_text().startswith("MIT License")
    last = (repo / "README.md").read_text().rstrip().splitlines()[-1]
    assert "MIT" in last and "LICENSE" in last


def test_error_messages_name_the_value_given(lib):
    """Refusals of the public API say what they were given."""
    from crpfb import archive, hull, signals
    rng = np.random.default_rng(1)
    with pytest.raises(ValueError, match=r"b = 1\.5"):
        signals.s1(rng, 1.0, 0.0, b=1.5)
    with pytest.raises(ValueError, match=r"shape = -0\.5"):
        signals.cgg_noise(rng, 4, shape=-0.5)
    x = np.arange(20.0)
    with pytest.raises(ValueError, match=r"pfa=None, peel=None"):
        hull.hull_learn(x, x ** 2, lib=lib)
    with pytest.raises(ValueError, match=r"peel=2"):
        hull.hull_learn(x, x ** 2, peel=2, holdout=(x, x), lib=lib)
    with pytest.raises(TypeError, match=r"int 7"):
        hull.hull_learn(x, x ** 2, pfa=0.1, holdout=7, lib=lib)
    with pytest.raises(ValueError, match=r"range_bytes=4096.*not 'floor'"):
        archive.detect(["x.cf32"], range_bytes=4096, client=object())
