"""Recordings on disk as complex baseband samples: SigMF, WAV and raw cf32.
The package's one reader of recordings (the archive and the paper's scripts
read through it).

    rec = open_recording("day1.sigmf-meta")      # or .wav, .cf32 / .raw
    rec.samples, rec.channels, rec.frame_bytes, rec.data_offset, rec.sample_rate
    z = rec.read(start, stop)                    # complex64, shape (stop - start, channels)
    z = mix_down(z.T, start, mix / rate)         # as crpfb-detect --mix
    z, rate = read_samples("day1.sigmf-meta")    # every frame: (n,) or (channels, n)

Formats, read as crpfb-detect reads them (tools/cli/input.c):
- SigMF: the `.sigmf-meta` (JSON) names in its "global" object a
  `core:datatype` of `cf32_le` or `ci16_le` (ci16 divided by 32768), a
  `core:sample_rate` (a positive finite number; absent: the file does not
  say) and a `core:num_channels` (a whole number in 1..65536, default 1);
  the `.sigmf-data` beside it holds whole frames, channels interleaved, from
  byte 0;
- audio (WAV, FLAC, ...; libsndfile through `soundfile`): real samples as
  libsndfile's floats, each channel its own, imaginary part 0;
- raw cf32: interleaved little-endian float32 pairs, one channel.

A SigMF recording's captures give its centre frequency (rec.frequency(n):
the core:frequency of the capture holding sample n, the global one where a
capture has none), which crpfb-detect adds to the frequencies it writes.

Every malformed, missing or unreadable file raises RecordingError (a
ValueError) whose message names the file, when it is opened and when a read
finds it changed (deleted, truncated, replaced). Only the frames asked for
are read, so a task can take a byte range of a large file. The byte offset of
frame i in the data file is data_offset + i * frame_bytes (used to split
files at byte boundaries).
"""

import json
import math
import numbers
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._checks import as_int

SIGMF_TYPES = {"cf32_le": 8, "ci16_le": 4}   # bytes per complex sample, per channel
MAX_CHANNELS = 65536                        # crpfb-detect's bound on core:num_channels
AUDIO_SUFFIXES = (".wav", ".flac", ".aif", ".aiff", ".ogg")
RAW_SUFFIXES = (".cf32", ".raw")


class RecordingError(ValueError):
    """An unreadable, malformed or unsupported recording (the message names the file)."""


@dataclass(frozen=True)
class Recording:
    path: str                 # the file the user named (the .sigmf-meta for SigMF)
    format: str               # "sigmf", "audio" or "cf32"
    samples: int              # frames (samples per channel)
    channels: int
    frame_bytes: int          # bytes of one frame in the data file
    data_offset: int = 0      # bytes before frame 0 in the data file
    sample_rate: float = math.nan   # NaN: the file does not say (raw cf32, SigMF without it)
    data_path: str = ""
    datatype: str = "cf32_le"
    # SigMF: (core:sample_start, core:frequency) of each capture (the global
    # core:frequency where a capture has none), by start; empty: 0 Hz
    captures: tuple = ()

    def frequency(self, n):
        """The centre frequency at sample n, as crpfb-detect takes it: the
        core:frequency of the last capture starting at or before n (the first
        when none does), else 0."""
        n = as_int(n, "n", 0, 2**64 - 1)
        caps = self.captures
        if not caps:
            return 0.0
        lo = 0
        for i, (start, _) in enumerate(caps):
            if start <= n:
                lo = i
            else:
                break
        return caps[lo][1]

    def read(self, start, stop):
        """Frames start..stop-1 (0 <= start <= stop <= samples) as complex64 of
        shape (stop - start, channels)."""
        start = as_int(start, "start", 0, self.samples)
        stop = as_int(stop, "stop", start, self.samples)
        if stop == start:
            return np.zeros((0, self.channels), np.complex64)
        try:
            if self.format == "audio":
                return _read_audio(self, start, stop)
            return _read_binary(self, start, stop)
        except OSError as e:
            raise RecordingError(f"{self.data_path}: cannot read: "
                                 f"{e.strerror or e}") from e


def open_recording(path):
    """A Recording for path, its format told by the name as crpfb-detect tells
    it (.sigmf-meta/.sigmf-data, .wav/.flac/..., .cf32/.raw). Raises
    RecordingError for a missing, malformed or unsupported file."""
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a str or os.PathLike, not {type(path).__name__} {path!r}")
    p = Path(path)
    name = p.name
    if name.endswith(".sigmf-meta") or name.endswith(".sigmf-data"):
        return _open_sigmf(p)
    _regular(p)
    if name.endswith(AUDIO_SUFFIXES) or name.endswith(tuple(x.upper() for x in AUDIO_SUFFIXES)):
        return _open_audio(p)
    if name.endswith(RAW_SUFFIXES):
        return _open_cf32(p)
    raise RecordingError(f"{path}: cannot tell the format from the name "
                         "(.sigmf-meta, .wav, .cf32, ...)")


def read_samples(path):
    """Every frame of a recording and its sample rate (NaN when the file does
    not say): (n,) complex64 for one channel, (channels, n) for more."""
    rec = open_recording(path)
    z = rec.read(0, rec.samples)
    z = z[:, 0].copy() if rec.channels == 1 else np.ascontiguousarray(z.T)
    return z, rec.sample_rate


def read_sigmf(path):
    """Samples and sample rate of a SigMF recording, read as crpfb-detect
    reads it (read_samples): (n,) complex64 for one channel, (channels, n)
    for more."""
    return read_samples(path)


def mix_down(z, start, step):
    """Shift z (frames start.. of a recording along its last axis: (n,) or
    (channels, n)) down by step cycles per sample, the phase taken from the
    absolute frame index, with crpfb-detect's arithmetic (double, then
    rounded to float32)."""
    start = as_int(start, "start", 0, 2**63 - 1)
    if step == 0:
        return z
    cyc = step * np.arange(start, start + z.shape[-1], dtype=np.float64)
    ph = -6.283185307179586 * (cyc - np.floor(cyc))
    cs, sn = np.cos(ph), np.sin(ph)
    re, im = z.real.astype(np.float64), z.imag.astype(np.float64)
    out = np.empty(z.shape, np.complex64)
    out.real = re * cs - im * sn
    out.imag = re * sn + im * cs
    return out


def _regular(p):
    """The size of p, a regular file; RecordingError naming it otherwise."""
    try:
        st = p.stat()
    except OSError as e:
        if isinstance(e, FileNotFoundError):
            raise RecordingError(f"{p}: no such file") from e
        raise RecordingError(f"{p}: cannot read: {e.strerror or e}") from e
    if not p.is_file():
        raise RecordingError(f"{p}: not a regular file")
    return st.st_size


def _whole_frames(p, frame_bytes):
    size = _regular(p)
    if size % frame_bytes:
        raise RecordingError(f"{p}: truncated: {size} bytes is not a whole number of frames")
    return size // frame_bytes


# -- raw cf32 and SigMF data: frames at data_offset + i * frame_bytes -----------
def _open_cf32(p):
    return Recording(path=str(p), format="cf32", samples=_whole_frames(p, 8), channels=1,
                     frame_bytes=8, data_path=str(p))


def _read_binary(rec, start, stop):
    n = stop - start
    values = n * rec.channels
    with open(rec.data_path, "rb") as f:
        f.seek(rec.data_offset + start * rec.frame_bytes)
        if rec.datatype == "cf32_le":
            z = np.fromfile(f, dtype="<c8", count=values).astype(np.complex64, copy=False)
            got = z.size
        else:
            iq = np.fromfile(f, dtype="<i2", count=2 * values).astype(np.float32)
            got = iq.size // 2
            iq *= np.float32(2.0 ** -15)
            z = iq[: 2 * got].view(np.complex64)
    if got != values:
        raise RecordingError(f"{rec.data_path}: short read: frames {start}..{stop - 1} "
                             f"asked, the file ends at frame {start + got // rec.channels} "
                             "(truncated since it was opened)")
    return z.reshape(n, rec.channels)


# -- SigMF ---------------------------------------------------------------------
def _meta_fields(meta):
    """The root and the "global" object of a .sigmf-meta file."""
    _regular(meta)
    try:
        root = json.loads(meta.read_bytes())
    except OSError as e:
        raise RecordingError(f"{meta}: cannot read: {e.strerror or e}") from e
    except ValueError as e:      # JSONDecodeError, UnicodeDecodeError
        raise RecordingError(f"{meta}: malformed JSON ({e})") from e
    glob = root.get("global") if isinstance(root, dict) else None
    if not isinstance(glob, dict):
        raise RecordingError(f'{meta}: no "global" object')
    return root, glob


def _real(v):
    """v as a float if it is a JSON number (not a bool), else None."""
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        return None
    try:
        return float(v)
    except OverflowError:        # an integer beyond the doubles
        return math.inf


def _sigmf_rate(meta, glob):
    if "core:sample_rate" not in glob:
        return math.nan
    v = glob["core:sample_rate"]
    rate = _real(v)
    if rate is None or not (0 < rate < math.inf):
        raise RecordingError(f"{meta}: core:sample_rate is {json.dumps(v)}, not a positive "
                             "finite number of Hz")
    return rate


def _sigmf_channels(meta, glob):
    if "core:num_channels" not in glob:
        return 1
    v = glob["core:num_channels"]
    n = _real(v)
    if n is None or not (1 <= n <= MAX_CHANNELS) or n != int(n):
        raise RecordingError(f"{meta}: core:num_channels is {json.dumps(v)}, not a whole "
                             f"number in 1..{MAX_CHANNELS}")
    return int(n)


def _frequency_of(meta, obj, default, what):
    if "core:frequency" not in obj:
        return default
    v = _real(obj["core:frequency"])
    if v is None or not math.isfinite(v):
        raise RecordingError(f"{meta}: core:frequency {what} is not a finite number")
    return v


def _sigmf_captures(meta, root, glob):
    """((core:sample_start, core:frequency), ...) as crpfb-detect reads them
    (tools/cli/input.c read_captures): the same refusals."""
    gf = _frequency_of(meta, glob, 0.0, 'in "global"')
    caps = root.get("captures")
    if caps is None:
        return ((0, gf),)
    if not isinstance(caps, list):
        raise RecordingError(f'{meta}: "captures" is not an array')
    out = []
    for cap in caps:
        start = _real(cap.get("core:sample_start")) if isinstance(cap, dict) else None
        if start is None or not 0 <= start < 2.0**63 or start != math.floor(start):
            raise RecordingError(f"{meta}: a capture without a whole core:sample_start")
        if out and int(start) <= out[-1][0]:
            raise RecordingError(f"{meta}: captures not in increasing core:sample_start")
        out.append((int(start), _frequency_of(meta, cap, gf, "of a capture")))
    return tuple(out) if out else ((0, gf),)


def _open_sigmf(p):
    stem = p.name[: -len(".sigmf-meta")]
    meta, data = p.with_name(stem + ".sigmf-meta"), p.with_name(stem + ".sigmf-data")
    root, glob = _meta_fields(meta)
    datatype = glob.get("core:datatype")
    if not isinstance(datatype, str):
        raise RecordingError(f'{meta}: no "core:datatype" in "global"')
    if datatype not in SIGMF_TYPES:
        raise RecordingError(f"{meta}: core:datatype {datatype!r} not supported "
                             "(cf32_le and ci16_le are read)")
    rate = _sigmf_rate(meta, glob)
    channels = _sigmf_channels(meta, glob)
    frame = SIGMF_TYPES[datatype] * channels
    captures = _sigmf_captures(meta, root, glob)
    return Recording(path=str(meta), format="sigmf", samples=_whole_frames(data, frame),
                     channels=channels, frame_bytes=frame, sample_rate=rate,
                     data_path=str(data), datatype=datatype, captures=captures)


# -- audio ---------------------------------------------------------------------
def _open_audio(p):
    import soundfile

    try:
        info = soundfile.info(str(p))
    except (RuntimeError, OSError) as e:   # soundfile.LibsndfileError is a RuntimeError
        raise RecordingError(f"{p}: not a readable audio file ({e})") from e
    if info.channels < 1 or info.samplerate <= 0:
        raise RecordingError(f"{p}: no channels or no sample rate")
    # frame_bytes: the PCM frame size (for splitting at byte offsets; the
    # header before the data is not counted)
    width = {"PCM_U8": 1, "PCM_S8": 1, "PCM_16": 2, "PCM_24": 3, "PCM_32": 4,
             "FLOAT": 4, "DOUBLE": 8}.get(info.subtype, 4)
    return Recording(path=str(p), format="audio", samples=int(info.frames),
                     channels=int(info.channels), frame_bytes=width * int(info.channels),
                     sample_rate=float(info.samplerate), data_path=str(p),
                     datatype=info.subtype)


def _read_audio(rec, start, stop):
    import soundfile

    # float32: libsndfile's own float conversion, as crpfb-detect reads it
    try:
        x = soundfile.read(rec.data_path, start=start, stop=stop, dtype="float32",
                           always_2d=True)[0]
    except RuntimeError as e:
        raise RecordingError(f"{rec.data_path}: cannot read: {e}") from e
    if x.shape != (stop - start, rec.channels):
        raise RecordingError(f"{rec.data_path}: short read: frames {start}..{stop - 1} asked, "
                             f"{x.shape[0]} read (changed since it was opened)")
    return x.astype(np.complex64)
