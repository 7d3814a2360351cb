"""The GNU Radio block (crpfb.gnuradio.detector) on a headless flowgraph
(vector_source_c -> detector -> vector_sink_c, its "events" port to a
message_debug, tb.run()): the samples come through unchanged and its
events -- messages, stream tags, and those closed at the end of the input --
equal crpfb-detect's event lines for the same samples. GNU Radio Companion's
loader takes the block's YAML and its make line builds the block.

The flowgraph runs in a separate interpreter (gr_flowgraph.py): this one if
it imports GNU Radio, else Debian's python3 -S with Debian's packages first
(Debian's GNU Radio is built for Debian's numpy, not the pip numpy of the
test environment). Without GNU Radio the tests are skipped, or fail when
CRPFB_REQUIRE_GNURADIO=1 (CI, which installs it: tools/install-deps.sh)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import crpfb

from test_events import _all, _calls, _noise, _of, _recording

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
PACKAGE_PARENT = str(Path(crpfb.__file__).resolve().parents[1])
DEBIAN = "/usr/lib/python3/dist-packages"


def _candidates():
    own = os.environ.get("CRPFB_GR_PYTHON")
    if own:
        yield [own], [PACKAGE_PARENT]
    yield [sys.executable], [PACKAGE_PARENT]
    yield ["/usr/bin/python3", "-S"], [DEBIAN, PACKAGE_PARENT]


@pytest.fixture(scope="module")
def gr_python(lib):
    """(argv, env) of an interpreter that imports GNU Radio and crpfb.gnuradio."""
    reasons = []
    for argv, path in _candidates():
        if not os.path.exists(argv[0]):
            reasons.append(f"{argv[0]}: absent")
            continue
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(path), CRPFB_LIB=str(lib.path))
        r = subprocess.run(argv + ["-c", "import crpfb.gnuradio as g; from gnuradio import gr; "
                                         "assert g.gr is not None, g._MISSING"],
                           env=env, capture_output=True, text=True, timeout=120)
        if r.returncode == 0:
            return argv, env
        last = (r.stderr.strip().splitlines() or ["?"])[-1]
        reasons.append(f"{' '.join(argv)}: {last}")
    why = "GNU Radio 3.10 cannot be imported (apt-get install gnuradio): " + "; ".join(reasons)
    if os.environ.get("CRPFB_REQUIRE_GNURADIO") == "1":
        pytest.fail(why, pytrace=False)
    pytest.skip(why)


def _flowgraph(gr_python, samples, **params):
    argv, env = gr_python
    r = subprocess.run(argv + [str(HERE / "gr_flowgraph.py"), str(samples), json.dumps(params)],
                       env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def _same(got, want):
    assert got.keys() - {"type"} == want.keys() - {"type"}
    for key in ("channel", "start", "end", "windows", "peak_start"):
        assert got[key] == want[key], key
    for key in ("time_start", "time_end", "freq_low", "freq_high"):
        assert f"{got[key]:.12g}" == f"{want[key]:.12g}", key
    assert f"{got['peak_metric']:.9g}" == f"{want['peak_metric']:.9g}"
    assert [[f"{t:.12g}", f"{f:.12g}"] for t, f in got["track"]] == \
        [[f"{t:.12g}", f"{f:.12g}"] for t, f in want["track"]]


def _check(out, want):
    assert out["unchanged"]
    assert len(out["events"]) == len(want) >= 2
    for g, w in zip(out["events"], want):
        _same(g, w)
    # messages: every event that closed while samples flowed, in order (those
    # closed by stop() may come too late for the message_debug)
    closed = len(want) - out["at_stop"]
    assert out["at_stop"] >= 1 and closed <= len(out["messages"]) <= len(want)
    for g, w in zip(out["messages"], want):
        _same(g, w)
    # tags: the same dicts, on the event's last sample or later
    assert len(out["tags"]) == closed
    for t, w in zip(out["tags"], want):
        _same(t["value"], w)
        assert t["offset"] >= w["end"] - 1


def test_flowgraph_events_equal_cli(tmp_path, run, gr_python):
    z = _calls(_noise(21, 9000) * np.float32(2.0), 512.0, [(1500, 3000), (6000, 6900),
                                                         (8500, 9000)], f0=30.0)
    src = tmp_path / "z.cf32"
    src.write_bytes(z.tobytes())
    r = run("--filters", 64, "--threshold", 30, "--events-only", src)
    assert r.returncode == 0, r.stderr
    want = _of(_all(r), "event")
    out = _flowgraph(gr_python, src, preset="sim2", filters=64, threshold=30.0)
    _check(out, want)


def test_flowgraph_default_preset_equals_cli_default(tmp_path, tool, gr_python):
    """Neither told a preset: the block and crpfb-detect both run best-sim2."""
    z = _calls(_noise(22, 7000) * np.float32(2.0), 512.0, [(1500, 3000), (5000, 7000)], f0=30.0)
    src = tmp_path / "z.cf32"
    src.write_bytes(z.tobytes())
    r = subprocess.run([str(tool), "--filters", "64", "--threshold", "120", "--events-only",
                        str(src)], capture_output=True, timeout=300)
    assert r.returncode == 0, r.stderr
    want = _of(_all(r), "event")
    assert want and _all(r)[0]["settings"]["preset"] == "best-sim2"
    _check(_flowgraph(gr_python, src, filters=64, threshold=120.0), want)


def test_flowgraph_at_another_rate_and_centre(tmp_path, run, gr_python):
    """A SigMF recording at 1024 Hz around 1 MHz, read by crpfb-detect with
    --rate 512; the block told samp_rate 1024 and center_freq 1e6, the
    threshold from the table (pfa), hop 100."""
    path, z, _ = _recording(tmp_path, spans=((1500, 3000), (6000, 8800)))
    r = run("--rate", 512, "--filters", 64, "--pfa", 1e-3, "--hop", 100, "--events-only", path)
    assert r.returncode == 0, r.stderr
    want = _of(_all(r), "event")
    assert all(abs(e["freq_low"] - 1e6) < 1100 for e in want)
    out = _flowgraph(gr_python, tmp_path / "rec.sigmf-data", preset="sim2", filters=64,
                     pfa=1e-3, hop=100, samp_rate=1024.0, center_freq=1e6)
    _check(out, want)


def test_companion_loads_the_yaml(gr_python):
    argv, env = gr_python
    r = subprocess.run(argv + [str(HERE / "gr_flowgraph.py"), "--grc",
                               str(REPO / "tools" / "gnuradio")],
                       env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["valid"], out["errors"]
    assert out["built"] == "detector"
    assert (out["threshold"], out["rate"], out["filters"]) == (30.0, 512.0, 64)
