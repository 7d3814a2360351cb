"""crpfb-detect's limits: every numeric option is a plain decimal checked
against its range before any conversion (nothing cut to 32 bits, no spaces or
signs that make no sense), a SigMF sample rate that is not a positive finite
number is malformed input, --mix stays within half the input's rate so the
samples stay finite, refused windows make the exit status 3, and a write
error is reported once."""

import json
import os
import signal
import subprocess

import numpy as np
import pytest

import crpfb

W = 512


def _noise(seed, n):
    rng = np.random.default_rng(seed)
    return ((rng.normal(size=n) + 1j * rng.normal(size=n)) / np.sqrt(2)).astype(np.complex64)


def _windows(r):
    return [x for x in map(json.loads, r.stdout.decode().splitlines()) if x["type"] == "window"]


@pytest.fixture
def ok(tmp_path):
    p = tmp_path / "ok.cf32"
    p.write_bytes(_noise(1, 3 * W).tobytes())
    return p


def _one_line(r, code, *words):
    assert r.returncode == code, (r.returncode, r.stderr)
    err = r.stderr.decode()
    assert len(err.splitlines()) == 1 and err.startswith("crpfb-detect: "), err
    for w in words:
        assert w in err, err
    assert r.stdout == b""


@pytest.mark.parametrize("opt, value, limit", [
    ("--filters", "4294969296", "--filters is 1..4294967295"),    # 2000 mod 2^32
    ("--filters", "4294967296", "--filters is 1..4294967295"),
    ("--filters", "18446744073709551617", "--filters is 1..4294967295"),
    ("--filters", "0", "--filters is 1..4294967295"),
    ("--threads", "4294967297", "--threads is 1.."),              # 1 mod 2^32
    ("--threads", "0", "--threads is 1.."),
    ("--channel", "4294967296", "--channel is 0..65535"),
    ("--channel", "65536", "--channel is 0..65535"),
    ("--hop", "4294967424", "--hop is 1..512"),                   # 128 mod 2^32
    ("--hop", "18446744073709551744", "--hop is 1..512"),         # 128 mod 2^64
    ("--calibrate", "4611686018427387904", "--calibrate is 200..10000000"),
    ("--calibrate", "10000001", "--calibrate is 200..10000000"),
    ("--calibrate", "99", "--calibrate is 200..10000000"),
    ("--calibrate", "199", "--calibrate is 200..10000000"),  # the tail needs 10 of the top 5 %
])
def test_integers_out_of_range(run, ok, opt, value, limit):
    _one_line(run(opt, value, "--threshold", 30, ok), 2, f"{opt} '{value}'", "out of range", limit)


@pytest.mark.parametrize("opt", ["--hop", "--filters", "--threads", "--channel", "--calibrate"])
@pytest.mark.parametrize("value", [" 5", "5 ", "+5", "-5", "-0", "5.0", "0x10", "5e2", "", "1 2",
                                   "\t5", "５"])
def test_integers_plain_digits_only(run, ok, opt, value):
    shown = value.replace("\t", "?")  # control characters shown as '?': one line
    _one_line(run(opt, value, "--threshold", 30, ok), 2, f"{opt} '{shown}'",
              "not a whole number", f"{opt} is ")


@pytest.mark.parametrize("opt, value", [
    (o, v) for o in ["--rate", "--pfa", "--noise-shape"]
    for v in [" 0.5", "0.5 ", "+0.5", "-0.5", "0x1p-1", "inf", "nan", "1e999", "-1e999", "", ".",
              "e5", "0.5x"]
] + [
    (o, v) for o in ["--mix", "--threshold"]
    for v in [" 5", "5 ", "+5", "--5", "0x10", "inf", "-inf", "nan", "1e999", "-1e999", "", "-",
              "5,0", "Inf", " inf"]
    if (o, v) != ("--threshold", "inf")  # never detect: accepted (test_threshold_inf)
])
def test_reals_plain_and_finite(run, ok, opt, value):
    _one_line(run(opt, value, ok), 2, f"{opt} '{value}'")


def test_threshold_inf(run, ok):
    """--threshold inf: every window's metric, none detected."""
    r = run("--filters", 64, "--threshold", "inf", ok)
    assert r.returncode == 0, r.stderr
    lines = _windows(r)
    assert lines and all(x["detected"] is False and np.isfinite(x["metric"]) for x in lines)


@pytest.mark.parametrize("args", [
    ["--hop", "000128"], ["--hop", "1"], ["--hop", "512"], ["--mix", "-5.5"], ["--mix", "256"],
    ["--threshold", "-1e3"], ["--rate", "512"], ["--rate", "5.12e2"], ["--pfa", ".01"],
    ["--threads", "1"], ["--channel", "0"], ["--filters", "64"], ["--threshold", "1e-999"],
])
def test_plain_numbers_accepted(run, ok, args):
    r = run(*args, "--filters", 64, "--threshold", 30, ok) if "--threshold" not in args else \
        run(*args, "--filters", 64, ok)
    assert r.returncode == 0, r.stderr
    assert r.stderr == b""


@pytest.mark.parametrize("shape", ["1e300", "1e-300", "0.09", "10.5"])
def test_noise_shape_beyond_the_generator_refused(run, ok, shape):
    # (the calibration's noise source refuses them: it used to fail with exit 1)
    _one_line(run("--noise-shape", shape, "--calibrate", 200, "--filters", 16, ok), 2,
              f"--noise-shape '{shape}'", "--noise-shape is 0.1..10")


def test_filters_the_preset_refuses(run, ok):
    # the beyond preset follows up 8 candidates: fewer filters are refused by name
    _one_line(run("--preset", "beyond", "--filters", 1, "--threshold", 30, ok), 2,
              "--filters 1", "beyond", "CRPFB_E_FOLLOWUP")


def test_rate_message_names_the_value_given(run, ok, tmp_path):
    _one_line(run("--rate", 1000, ok), 2, "--rate 1000", "512 Hz", "give --rate 512")
    meta = {"global": {"core:datatype": "cf32_le", "core:sample_rate": 512}, "captures": [],
            "annotations": []}
    (tmp_path / "r.sigmf-meta").write_text(json.dumps(meta))
    (tmp_path / "r.sigmf-data").write_bytes(ok.read_bytes())
    _one_line(run("--rate", "1000", tmp_path / "r.sigmf-meta"), 2, "--rate 1000")


@pytest.mark.parametrize("rate", ["1e999", "-1e999", "0", "-512", "-0", "\"512\"", "null", "true",
                                  "[512]", "{}"])
@pytest.mark.parametrize("given", [[], ["--rate", "512"]])
def test_sigmf_sample_rate_not_positive_finite(run, ok, tmp_path, rate, given):
    (tmp_path / "r.sigmf-meta").write_text(
        '{"global": {"core:datatype": "cf32_le", "core:sample_rate": %s}, "captures": []}' % rate)
    (tmp_path / "r.sigmf-data").write_bytes(ok.read_bytes())
    _one_line(run(*given, "--threshold", 30, tmp_path / "r.sigmf-meta"), 1,
              "r.sigmf-meta", "core:sample_rate is not a positive finite number")
    assert not (tmp_path / "a.sigmf-meta").exists()


def test_sigmf_sample_rate_nan_is_malformed(run, ok, tmp_path):
    (tmp_path / "r.sigmf-meta").write_text(
        '{"global": {"core:datatype": "cf32_le", "core:sample_rate": NaN}}')
    (tmp_path / "r.sigmf-data").write_bytes(ok.read_bytes())
    _one_line(run("--rate", 512, tmp_path / "r.sigmf-meta"), 1, "r.sigmf-meta")


@pytest.mark.parametrize("mix", ["1e308", "-1e308", "256.001", "-257", "1e20"])
def test_mix_beyond_half_the_rate_refused(run, ok, mix):
    _one_line(run("--mix", mix, "--threshold", 30, ok), 2, "--mix", "out of range",
              "-256..256 Hz")


def test_mix_at_the_edges_against_numpy(run, ok, lib):
    """The tool's mixing equals numpy's exp(-2 pi i mix n / rate) up to float rounding,
    with every window processed and finite, up to half the rate."""
    z = np.fromfile(ok, np.complex64)
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=64))
    n = np.arange(z.size)
    for mix in [256.0, -256.0, 100.25, 1e-300]:
        r = run("--mix", repr(mix), "--no-normalise", "--filters", 64, "--threshold", 30, ok)
        assert r.returncode == 0, r.stderr
        lines = _windows(r)
        y = (z * np.exp(-2j * np.pi * (mix / 512.0) * n)).astype(np.complex64)
        assert len(lines) == 9
        for g in lines:
            assert "error" not in g and np.isfinite(g["metric"])
            s = g["start"]
            assert g["metric"] == pytest.approx(det.metric(y[s:s + W]), rel=1e-4)


def _write_fails(tool, path, n, how):
    """crpfb-detect on n noise samples with its stdout unwritable: /dev/full, closed, or a
    pipe whose reader has gone while SIGPIPE is ignored."""
    path.write_bytes(_noise(2, n).tobytes())
    args = [str(tool), "--filters", "64", "--threshold", "30", str(path)]
    if how == "full":
        with open("/dev/full", "wb") as full:
            return subprocess.run(args, stdout=full, stderr=subprocess.PIPE, timeout=300)
    if how == "closed":
        return subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                              preexec_fn=lambda: os.close(1), timeout=300)
    rd, wr = os.pipe()
    os.close(rd)
    try:
        return subprocess.run(args, stdout=wr, stderr=subprocess.PIPE, timeout=300,
                              preexec_fn=lambda: signal.signal(signal.SIGPIPE, signal.SIG_IGN))
    finally:
        os.close(wr)


@pytest.mark.parametrize("how, why", [("full", "No space left on device"),
                                      ("closed", "Bad file descriptor"), ("pipe", "Broken pipe")])
@pytest.mark.parametrize("n", [3 * W, 200 * W])  # at the end; in the middle of the stream
def test_write_error_one_line(tool, tmp_path, how, why, n):
    r = _write_fails(tool, tmp_path / "z.cf32", n, how)
    assert r.returncode == 1
    assert r.stderr.decode() == f"crpfb-detect: cannot write the output: {why}\n"
