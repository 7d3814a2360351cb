"""crpfb.recordings, the one reader of recordings: samples as numpy, scipy and
the sigmf package read them, the metadata checked as crpfb-detect checks it,
and a file that breaks after it was opened refused with its name."""

import json
import math
import os
import re
import subprocess

import numpy as np
import pytest

from crpfb.recordings import RecordingError, mix_down, open_recording, read_samples

META = {"core:datatype": "cf32_le", "core:version": "1.2.0", "core:sample_rate": 512}


@pytest.fixture(scope="module")
def cli(repo):
    """crpfb-detect: $CRPFB_DETECT, else build/bin/crpfb-detect (make cli)."""
    path = os.environ.get("CRPFB_DETECT") or str(repo / "build" / "bin" / "crpfb-detect")
    if not os.access(path, os.X_OK):
        pytest.fail(f"crpfb-detect not found at {path} (run `make cli`, or set CRPFB_DETECT)",
                    pytrace=False)
    return path


def cli_refuses(cli, path):
    r = subprocess.run([cli, "--filters", "64", "--rate", "512", "--threshold", "20", str(path)],
                       capture_output=True, text=True, timeout=60)
    return r.returncode == 1 and str(path) in r.stderr


def sigmf(d, name, data, meta_text=None, **fields):
    """name.sigmf-meta (fields over META, or meta_text verbatim) beside data."""
    (d / f"{name}.sigmf-data").write_bytes(data)
    meta = d / f"{name}.sigmf-meta"
    meta.write_text(meta_text if meta_text is not None else json.dumps(
        {"global": {**META, **fields}, "captures": [{"core:sample_start": 0}],
         "annotations": []}))
    return meta


def cnoise(rng, shape):
    return (rng.standard_normal(shape) + 1j * rng.standard_normal(shape)).astype(np.complex64)


def test_cf32_ranges_equal_numpy(tmp_path):
    z = cnoise(np.random.default_rng(1), 1001)
    z.tofile(tmp_path / "a.cf32")
    rec = open_recording(tmp_path / "a.cf32")
    assert (rec.format, rec.samples, rec.channels, rec.frame_bytes) == ("cf32", 1001, 1, 8)
    assert math.isnan(rec.sample_rate)
    for a, b in [(0, 1001), (0, 0), (3, 4), (500, 1001), (1000, 1001)]:
        got = rec.read(a, b)
        assert got.dtype == np.complex64 and got.shape == (b - a, 1)
        np.testing.assert_array_equal(got[:, 0], z[a:b])
    got, rate = read_samples(tmp_path / "a.cf32")
    np.testing.assert_array_equal(got, z)
    assert got.shape == (1001,) and math.isnan(rate)


@pytest.mark.parametrize("channels", [1, 3])
def test_sigmf_equals_the_sigmf_package(tmp_path, channels):
    """cf32 and ci16 (divided by 32768), channels interleaved: as numpy
    decodes the bytes and as the sigmf package reads them."""
    from sigmf import sigmffile

    rng = np.random.default_rng(channels)
    z = cnoise(rng, (700, channels))
    iq = rng.integers(-32768, 32768, size=(700, channels, 2)).astype("<i2")
    for name, datatype, data, want in [
            ("f", "cf32_le", z.tobytes(), z),
            ("i", "ci16_le", iq.tobytes(),
             (iq[..., 0] + 1j * iq[..., 1]).astype(np.complex64) / 32768)]:
        meta = sigmf(tmp_path, name, data, **{"core:datatype": datatype,
                                              "core:num_channels": channels})
        for p in (meta, tmp_path / f"{name}.sigmf-data"):
            rec = open_recording(p)
            assert rec.path == str(meta) and rec.samples == 700 and rec.channels == channels
            assert rec.sample_rate == 512.0
            np.testing.assert_array_equal(rec.read(0, 700), want)
            np.testing.assert_array_equal(rec.read(123, 456), want[123:456])
        got, rate = read_samples(meta)
        ref = np.asarray(sigmffile.fromfile(str(meta), skip_checksum=True).read_samples())
        ref = ref.reshape(700, channels)
        np.testing.assert_allclose(got.T if channels > 1 else got[:, None], ref, rtol=0, atol=0)
        assert got.shape == ((700,) if channels == 1 else (channels, 700)) and rate == 512.0


def test_wav_equals_scipy(tmp_path):
    """PCM_16 as libsndfile's floats: the integers over 32768, as scipy reads them."""
    import scipy.io.wavfile as wavfile
    import soundfile

    rng = np.random.default_rng(4)
    x = rng.integers(-32768, 32768, size=(900, 2)).astype(np.int16)
    wavfile.write(tmp_path / "s.wav", 8000, x)
    rec = open_recording(tmp_path / "s.wav")
    assert (rec.format, rec.samples, rec.channels, rec.sample_rate) == ("audio", 900, 2, 8000.0)
    got = rec.read(100, 900)
    np.testing.assert_array_equal(got.real, x[100:].astype(np.float64) / 32768)
    assert not got.imag.any()
    y = rng.standard_normal(500).astype(np.float32)
    soundfile.write(str(tmp_path / "f.wav"), y, 300000, subtype="FLOAT")
    got, rate = read_samples(tmp_path / "f.wav")
    np.testing.assert_array_equal(got.real, y)
    assert rate == 300000.0


def test_same_reading_as_the_stream_module(tmp_path):
    """read_samples has the contract of crpfb.read_sigmf (the sigmf package's
    reading), so the one can stand for the other."""
    import crpfb

    z = cnoise(np.random.default_rng(7), (400, 2))
    meta = sigmf(tmp_path, "r", z.tobytes(), **{"core:num_channels": 2})
    a, ra = read_samples(meta)
    b, rb = crpfb.read_sigmf(meta)
    np.testing.assert_array_equal(a, b)
    assert a.shape == b.shape == (2, 400) and ra == rb == 512


@pytest.mark.parametrize("text,shown", [("0", "0"), ("-512", "-512"), ("1e999", "Infinity"),
                                        ("Infinity", "Infinity"), ("-Infinity", "-Infinity"),
                                        ("NaN", "NaN"), ('"512"', '"512"'), ("null", "null"),
                                        ("false", "false"), ("{}", "{}"),
                                        ("1" + "0" * 400, "1" + "0" * 400)])
def test_bad_rate_named(tmp_path, text, shown):
    meta = sigmf(tmp_path, "r", b"\0" * 64, meta_text='{"global": {"core:datatype": "cf32_le", '
                 f'"core:sample_rate": {text}}}}}')
    with pytest.raises(RecordingError, match=re.escape(f"{meta}: core:sample_rate is {shown}, "
                                                       "not a positive finite number")):
        open_recording(meta)


def test_rates_taken(tmp_path):
    for text, want in [("512", 512.0), ("512.5", 512.5), ("3e5", 3e5), ("1e-300", 1e-300)]:
        meta = sigmf(tmp_path, "r", b"\0" * 64, meta_text='{"global": {"core:datatype": '
                     f'"cf32_le", "core:sample_rate": {text}}}}}')
        assert open_recording(meta).sample_rate == want
    meta = sigmf(tmp_path, "r", b"\0" * 64, meta_text='{"global": {"core:datatype": "cf32_le"}}')
    assert math.isnan(open_recording(meta).sample_rate)


@pytest.mark.parametrize("value", [0, -1, 1.5, '"2"', "true", 65537, "null", 2**64 + 1])
def test_bad_channels_named(cli, tmp_path, value):
    meta = sigmf(tmp_path, "r", b"\0" * 64, meta_text='{"global": {"core:datatype": "cf32_le", '
                 f'"core:num_channels": {value}}}}}')
    with pytest.raises(RecordingError, match=re.escape(f"{meta}: core:num_channels is {value}, "
                                                       "not a whole number in 1..65536")):
        open_recording(meta)
    assert cli_refuses(cli, meta)


def test_whole_channel_count_taken(tmp_path):
    """2.0 is the whole number 2 in JSON, as crpfb-detect reads it."""
    meta = sigmf(tmp_path, "r", b"\0" * 64, **{"core:num_channels": 2.0})
    rec = open_recording(meta)
    assert (rec.channels, rec.samples) == (2, 4)


def test_malformed_files_named(cli, tmp_path):
    cases = {
        "json": "{not json",
        "noglobal": json.dumps({"captures": []}),
        "globallist": json.dumps({"global": [1]}),
        "notype": json.dumps({"global": {"core:sample_rate": 512}}),
        "ri8": json.dumps({"global": {"core:datatype": "ri8"}}),
        "typenum": json.dumps({"global": {"core:datatype": 8}}),
    }
    for name, text in cases.items():
        meta = sigmf(tmp_path, name, b"\0" * 64, meta_text=text)
        with pytest.raises(RecordingError, match=re.escape(str(meta))):
            open_recording(meta)
        assert cli_refuses(cli, meta), name
    meta = sigmf(tmp_path, "nodata", b"", **{})
    os.remove(tmp_path / "nodata.sigmf-data")
    with pytest.raises(RecordingError, match=re.escape(f"{tmp_path / 'nodata.sigmf-data'}: no "
                                                       "such file")):
        open_recording(meta)
    meta = sigmf(tmp_path, "odd", b"\0" * 20, **{"core:num_channels": 2})
    with pytest.raises(RecordingError, match="odd.sigmf-data: truncated: 20 bytes"):
        open_recording(meta)
    os.mkdir(tmp_path / "dir.cf32")
    with pytest.raises(RecordingError, match="dir.cf32: not a regular file"):
        open_recording(tmp_path / "dir.cf32")
    (tmp_path / "bad.wav").write_bytes(b"RIFF nonsense")
    with pytest.raises(RecordingError, match="bad.wav: not a readable audio file"):
        open_recording(tmp_path / "bad.wav")
    with pytest.raises(TypeError, match="path"):
        open_recording(3)


@pytest.mark.parametrize("kind", ["cf32", "sigmf", "wav"])
@pytest.mark.parametrize("damage", ["delete", "truncate", "directory"])
def test_broken_after_opening_named(tmp_path, kind, damage):
    """The file changes between open_recording and read: a RecordingError
    naming the data file, never short or stale samples."""
    import soundfile

    z = cnoise(np.random.default_rng(2), 3000)
    if kind == "cf32":
        p = data = tmp_path / "a.cf32"
        z.tofile(p)
    elif kind == "sigmf":
        p = sigmf(tmp_path, "a", z.tobytes())
        data = tmp_path / "a.sigmf-data"
    else:
        p = data = tmp_path / "a.wav"
        soundfile.write(str(p), z.real, 8000, subtype="FLOAT")
    rec = open_recording(p)
    if damage == "delete":
        os.remove(data)
    elif damage == "truncate":
        with open(data, "r+b") as f:
            f.truncate(4000)
    else:
        os.remove(data)
        os.mkdir(data)
    with pytest.raises(RecordingError, match=re.escape(str(data))):
        rec.read(0, 3000)
    if damage == "truncate" and kind != "wav":
        np.testing.assert_array_equal(rec.read(0, 100)[:, 0], z[:100])  # what is still there


@pytest.mark.parametrize("value", [2**32 + 1, 2**64 + 1, -1, 1.5, True])
def test_integer_arguments(tmp_path, value):
    cnoise(np.random.default_rng(0), 100).tofile(tmp_path / "a.cf32")
    rec = open_recording(tmp_path / "a.cf32")
    kind = TypeError if isinstance(value, (bool, float)) else ValueError
    with pytest.raises(kind, match=r"start.* 0 \.\. 100"):
        rec.read(value, 100)
    with pytest.raises(kind, match=r"stop.* 0 \.\. 100"):
        rec.read(0, value)
    with pytest.raises(kind, match=r"stop.* 50 \.\. 100"):
        rec.read(50, 49 if value == -1 else value)
    z = np.ones(4, np.complex64)
    if value == 2**32 + 1:
        # the phase of a frame past 2**32: the absolute index, in double
        got = mix_down(z, value, 0.25)
        want = np.exp(-2j * np.pi * ((0.25 * (value + np.arange(4))) % 1))
        np.testing.assert_allclose(got, want, atol=1e-7)
    else:
        with pytest.raises(kind, match=r"start.* 0 \.\. "):
            mix_down(z, value, 0.25)
