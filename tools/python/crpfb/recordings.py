"""Recordings on disk as complex baseband samples: SigMF, WAV and raw cf32.

    rec = open_recording("day1.sigmf-meta")      # or .wav, .cf32 / .raw
    rec.samples, rec.channels, rec.frame_bytes, rec.data_offset, rec.sample_rate
    z = rec.read(start, stop)                    # complex64, shape (stop - start, channels)
    z = mix_down(z.T, start, mix / rate)         # as crpfb-detect --mix

Formats, read as crpfb-detect reads them:
- SigMF: the `.sigmf-meta` (parsed by the `sigmf` package) names a `cf32_le`
  or `ci16_le` data file (ci16 divided by 32768), channels interleaved;
- audio (WAV, FLAC, ...; libsndfile through `soundfile`): real samples as
  libsndfile's floats, each channel its own, imaginary part 0;
- raw cf32: interleaved little-endian float32 pairs, one channel.

Only the frames asked for are read, so a task can take a byte range of a
large file. The byte offset of frame i in the data file is
data_offset + i * frame_bytes (used to split files at byte boundaries).
"""

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

SIGMF_TYPES = {"cf32_le": 8, "ci16_le": 4}   # bytes per complex sample, per channel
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
    sample_rate: float = math.nan   # NaN: the file does not say (raw cf32)
    data_path: str = ""
    datatype: str = "cf32_le"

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
        return _read_audio(self, start, stop)


def open_recording(path):
    """A Recording for path, its format told by the name as crpfb-detect tells
    it (.sigmf-meta/.sigmf-data, .wav/.flac/..., .cf32/.raw). Raises
    RecordingError for a missing, malformed or unsupported file."""
    p = Path(path)
    if not p.is_file():
        raise RecordingError(f"{path}: no such file")
    name = p.name
    if name.endswith(".sigmf-meta") or name.endswith(".sigmf-data"):
        return _open_sigmf(p)
    if name.endswith(AUDIO_SUFFIXES) or name.endswith(tuple(x.upper() for x in AUDIO_SUFFIXES)):
        return _open_audio(p)
    if name.endswith(RAW_SUFFIXES):
        return _open_cf32(p)
    raise RecordingError(f"{path}: cannot tell the format from the name "
                         "(.sigmf-meta, .wav, .cf32, ...)")


def mix_down(z, start, step):
    """Shift z (frames start.. of a recording along its last axis: (n,) or
    (channels, n)) down by step cycles per sample, the phase taken from the
    absolute frame index, with crpfb-detect's arithmetic (double, then
    rounded to float32)."""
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


# -- raw cf32 ------------------------------------------------------------------
def _open_cf32(p):
    size = p.stat().st_size
    if size % 8:
        raise RecordingError(f"{p}: truncated: {size} bytes is not a whole number of frames")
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
    size = Path(sf.data_file).stat().st_size
    if size % (SIGMF_TYPES[datatype] * channels):
        raise RecordingError(f"{sf.data_file}: truncated: {size} bytes is not a whole number "
                             "of frames")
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


# -- audio ---------------------------------------------------------------------
def _open_audio(p):
    import soundfile

    try:
        info = soundfile.info(str(p))
    except RuntimeError as e:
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
    x = soundfile.read(rec.data_path, start=start, stop=stop, dtype="float32",
                       always_2d=True)[0]
    if x.shape[0] != stop - start:
        raise RecordingError(f"{rec.path}: short read at sample {start}")
    return x.astype(np.complex64)
