"""Recordings on disk as complex baseband samples: SigMF, WAV and raw cf32.

    rec = open_recording("day1.sigmf-meta")      # or .wav, .cf32 / .raw / .bin
    rec.samples, rec.channels, rec.frame_bytes, rec.data_offset
    z = rec.read(start, stop)                    # complex64, shape (stop - start, channels)

Formats, as crpfb-detect reads them:
- SigMF: the `.sigmf-meta` (parsed by the `sigmf` package) names a `cf32_le`
  or `ci16_le` data file (ci16 scaled by 2^-15), channels interleaved;
- WAV (libsndfile through `soundfile`): real audio, channels mixed down to
  one by the mean, shifted down by `mix` Hz to complex baseband;
- raw cf32: interleaved little-endian float32 pairs, one channel.

Only the frames asked for are read, so a task can take a byte range of a
large file. The byte offset of frame i in the data file is
data_offset + i * frame_bytes (used to split files at byte boundaries).
"""

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

SIGMF_TYPES = {"cf32_le": 8, "ci16_le": 4}   # bytes per complex sample, per channel
RAW_SUFFIXES = {".cf32", ".raw", ".bin", ".iq"}


class RecordingError(ValueError):
    """An unreadable, malformed or unsupported recording (the message names the file)."""


@dataclass(frozen=True)
class Recording:
    path: str                 # the file the user named (the .sigmf-meta for SigMF)
    format: str               # "sigmf", "wav" or "cf32"
    samples: int              # frames (samples per channel)
    channels: int
    frame_bytes: int          # bytes of one frame in the data file
    data_offset: int = 0      # bytes before frame 0 in the data file
    sample_rate: float = math.nan
    data_path: str = ""
    datatype: str = "cf32_le"
    mix: float = 0.0          # WAV: Hz shifted down to baseband
    _extra: dict = field(default_factory=dict, compare=False, repr=False)

    def read(self, start, stop):
        """Frames start..stop-1 as complex64 of shape (stop - start, channels)."""
        start, stop = int(start), int(stop)
        if not 0 <= start <= stop <= self.samples:
            raise RecordingError(f"{self.path}: frames {start}..{stop} outside 0..{self.samples}")
        if stop == start:
            return np.zeros((0, self.channels), np.complex64)
        if self.format == "cf32":
            return _read_cf32(self, start, stop)
        if self.format == "sigmf":
            return _read_sigmf(self, start, stop)
        return _read_wav(self, start, stop)


def open_recording(path, mix=0.0):
    """A Recording for path (format from the name: .sigmf-meta/.sigmf-data,
    .wav, else raw cf32). Raises RecordingError for a bad file."""
    p = Path(path)
    if not p.is_file():
        raise RecordingError(f"{path}: no such file")
    name = p.name.lower()
    if name.endswith(".sigmf-meta") or name.endswith(".sigmf-data"):
        return _open_sigmf(p)
    if name.endswith(".wav"):
        return _open_wav(p, mix)
    return _open_cf32(p)


# -- raw cf32 ------------------------------------------------------------------
def _open_cf32(p):
    size = p.stat().st_size
    if size % 8:
        raise RecordingError(f"{p}: {size} bytes is not a whole number of cf32 samples")
    return Recording(path=str(p), format="cf32", samples=size // 8, channels=1,
                     frame_bytes=8, data_path=str(p))


def _read_cf32(rec, start, stop):
    with open(rec.data_path, "rb") as f:
        f.seek(rec.data_offset + start * 8)
        z = np.fromfile(f, dtype="<c8", count=stop - start)
    if z.size != stop - start:
        raise RecordingError(f"{rec.path}: short read at sample {start}")
    return z.astype(np.complex64, copy=False).reshape(-1, 1)


# -- SigMF ---------------------------------------------------------------------
def _open_sigmf(p):
    from sigmf import sigmffile

    meta = p.with_name(p.name[: -len(".sigmf-data")] + ".sigmf-meta") \
        if p.name.lower().endswith(".sigmf-data") else p
    try:
        sf = sigmffile.fromfile(str(meta), skip_checksum=True)
    except Exception as e:  # sigmf raises several types for bad metadata
        raise RecordingError(f"{meta}: not a readable SigMF recording ({e})") from e
    datatype = sf.get_global_field("core:datatype")
    if datatype not in SIGMF_TYPES:
        raise RecordingError(f"{meta}: datatype {datatype!r} not supported (cf32_le, ci16_le)")
    if sf.data_file is None:
        raise RecordingError(f"{meta}: no data file beside the metadata")
    channels = int(sf.get_global_field("core:num_channels", 1))
    rate = sf.get_global_field("core:sample_rate")
    return Recording(path=str(meta), format="sigmf", samples=int(sf.sample_count),
                     channels=channels, frame_bytes=SIGMF_TYPES[datatype] * channels,
                     data_offset=int(getattr(sf, "data_offset", 0) or 0),
                     sample_rate=float(rate) if rate else math.nan,
                     data_path=str(sf.data_file), datatype=datatype)


def _read_sigmf(rec, start, stop):
    n = stop - start
    width = rec.frame_bytes // rec.channels
    with open(rec.data_path, "rb") as f:
        f.seek(rec.data_offset + start * rec.frame_bytes)
        if rec.datatype == "cf32_le":
            z = np.fromfile(f, dtype="<c8", count=n * rec.channels).astype(np.complex64)
        else:
            iq = np.fromfile(f, dtype="<i2", count=2 * n * rec.channels).astype(np.float32)
            iq *= np.float32(2.0 ** -15)
            z = iq.view(np.complex64)
    if z.size != n * rec.channels or width not in (4, 8):
        raise RecordingError(f"{rec.path}: short read at sample {start}")
    return z.reshape(n, rec.channels)


# -- WAV -----------------------------------------------------------------------
def _open_wav(p, mix):
    import soundfile

    try:
        info = soundfile.info(str(p))
    except RuntimeError as e:
        raise RecordingError(f"{p}: not a readable WAV file ({e})") from e
    # frame_bytes: the PCM frame size (for splitting at byte offsets; the
    # header before the data is not counted)
    width = {"PCM_U8": 1, "PCM_S8": 1, "PCM_16": 2, "PCM_24": 3, "PCM_32": 4,
             "FLOAT": 4, "DOUBLE": 8}.get(info.subtype, 4)
    return Recording(path=str(p), format="wav", samples=int(info.frames), channels=1,
                     frame_bytes=width * int(info.channels), sample_rate=float(info.samplerate), data_path=str(p),
                     datatype=info.subtype, mix=float(mix),
                     _extra={"wav_channels": int(info.channels)})


def _read_wav(rec, start, stop):
    import soundfile

    x = soundfile.read(rec.data_path, start=start, stop=stop, dtype="float64",
                       always_2d=True)[0].mean(axis=1)
    n = np.arange(start, stop, dtype=np.float64)
    # mixing phase from the absolute sample index, so a range reads the same
    # samples as the whole file
    z = x * np.exp(-2j * np.pi * (rec.mix / rec.sample_rate) * n) if rec.mix else x + 0j
    return z.astype(np.complex64).reshape(-1, 1)
