"""Detection over an archive of recordings on a Dask cluster.

    from dask.distributed import Client, LocalCluster
    from crpfb import archive
    client = Client(LocalCluster(n_workers=2, threads_per_worker=1))
    table = archive.detect(["a.sigmf-meta", "b.sigmf-meta"], preset="sim2", pfa=1e-3,
                           client=client)                       # one task per file
    archive.to_parquet(table, "detections.parquet")
    table = archive.detect(["long.cf32"], normalise="energy", threshold=41.0,
                           range_bytes=64 << 20, client=client)  # 64 MB ranges

One task per file, or per byte range of a large file (range_bytes, or
explicit cut offsets). A window belongs to the range that holds the byte of
its first sample, and a range reads from its first window's start to its
last window's end, one window beyond its own bytes: no window is lost or
counted twice at a boundary. The last window that crpfb-detect adds at the
end of a file (ending at the last sample) belongs to the file's last range.
Each task runs its samples through the library's stream layer
(crpfb.Stream), with crpfb-detect's options (the same names; preset one of
--preset's sim1, sim2, sim3, best, best-sim1..3, beyond) and arithmetic (reading through
crpfb.recordings, --mix, --rate), so the table holds what crpfb-detect prints: one row per window
and channel with its JSON Lines fields (start, time, channel, metric, psi,
noise_power, threshold, detected, freq, chirp, error) and the file.

The threshold is resolved once on the client (given, from the table for a
false-alarm probability, or calibrated on noise-only windows as
crpfb-detect --calibrate does) and shipped to the workers with the rest of
the run's settings; each worker thread keeps one stream per settings.
Workers read the files themselves: on a cluster the paths must name the
same files on every machine (a shared file system). Nothing here depends on
the kind of cluster: a Client of a LocalCluster, of dask-jobqueue's
SLURMCluster or of any scheduler address runs the same code.

The detected windows of each file and channel merge into events, by the C
merger crpfb-detect uses (crpfb.Events, crpfb_events.h), on the client once
the windows are in (an event may span ranges): table.attrs["events"] lists
them as crpfb-detect's event lines (dicts: channel, start, end, time_start,
time_end, freq_low, freq_high, peak_metric, peak_start, windows, track) plus
the file, in file order, then by start and channel; times and frequencies
in the file's own frame (--rate stretched back, the mix and the SigMF
core:frequency of the event's capture added), as crpfb-detect writes them.

Byte ranges need a normalisation without state ("energy" or "none"): the
running noise floor ("floor") carries state from window to window, so a
file normalised that way is one task.

Faults: a worker that dies in a task (killed, out of memory) costs only the
task, which the scheduler runs again elsewhere (the settings travel inside
each task, so nothing is lost with the worker); a task is a pure function
of its file, so the table holds every window once. A file that cannot be
read (missing, malformed, or deleted, truncated or replaced after the run
was planned) stops the run with a RecordingError naming it, or with
on_error="skip" is left out whole and reported in the table's
attrs["failures"].
"""

import math
import os
import threading
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ._checks import as_int, as_real
from .recordings import Recording, RecordingError, mix_down, open_recording

NORMALISE = ("floor", "energy", "none")
COLUMNS = ["file", "start", "time", "channel", "metric", "psi", "noise_power", "threshold",
           "detected", "freq", "chirp", "error"]
CALIBRATION_SEED = 0x5EEDC0DE   # crpfb-detect --calibrate's noise (crpfb.calibration.SEED)
READ_FRAMES = 1 << 18           # frames per read inside a task (bounds its memory)
PRESETS = ("sim1", "sim2", "sim3", "best", "best-sim1", "best-sim2", "best-sim3",
           "beyond")   # crpfb-detect --preset
ON_ERROR = ("raise", "skip")
OFFSET = (0, 2**63 - 1)         # byte offsets and sizes (off_t)
MAX_WORKERS = 4096              # processes of the LocalCluster detect starts itself
MAX_CALIBRATE = 2**32 - 1       # calibration windows


@dataclass(frozen=True)
class Task:
    """Windows first..stop-1 (regular windows at start = j * hop) of one file,
    plus the file's end window when tail is set. recording: the file as it
    was planned (a task refuses a file that changed since)."""

    path: str
    first: int
    stop: int
    tail: bool
    recording: Recording = None


@dataclass(frozen=True)
class Failure:
    """A file left out of a run (on_error="skip"): the path and why."""

    file: str
    error: str


# -- planning --------------------------------------------------------------------
def window_starts(samples, window, hop):
    """(number of regular windows, start of the end window or None): windows
    start every hop samples while they fit; when samples remain after the
    last one, one more window ends at the last sample (the stream's flush)."""
    samples = as_int(samples, "samples", *OFFSET)
    window = as_int(window, "window", 1, OFFSET[1])
    hop = as_int(hop, "hop", 1, window)
    if samples < window:
        return 0, None
    count = (samples - window) // hop + 1
    last_end = (count - 1) * hop + window
    return count, (samples - window if last_end < samples else None)


def plan_file(rec, window, hop, cuts=()):
    """Tasks for one Recording: cuts are byte offsets in its data file where
    a new range starts (empty: one task for the whole file). A window
    belongs to the range that holds its first byte."""
    count, end_start = window_starts(rec.samples, window, hop)
    cuts = [as_int(c, "cuts", *OFFSET) for c in cuts]
    if count == 0:
        return []
    bounds = {0, count}
    step = hop * rec.frame_bytes
    for cut in cuts:
        # first window whose first byte is at or after the cut
        j = -(-(cut - rec.data_offset) // step) if step else 0
        bounds.add(min(max(j, 0), count))
    bounds = sorted(bounds)
    own = rec if isinstance(rec, Recording) else None
    tasks = [Task(rec.path, a, b, False, own) for a, b in zip(bounds, bounds[1:]) if b > a]
    tasks[-1] = replace(tasks[-1], tail=end_start is not None)
    return tasks


def plan(recordings, window, hop, range_bytes=None, cuts=None):
    """Tasks for every Recording. range_bytes: cut every range_bytes bytes of
    the data; cuts: {path: [byte offsets]} for explicit cuts."""
    if range_bytes is not None:
        range_bytes = as_int(range_bytes, "range_bytes", 1, OFFSET[1])
    tasks = []
    for rec in recordings:
        these = list((cuts or {}).get(rec.path, ()))
        if range_bytes:
            size = rec.samples * rec.frame_bytes
            these += list(range(rec.data_offset + range_bytes, rec.data_offset + size,
                                range_bytes))
        tasks += plan_file(rec, window, hop, these)
    return tasks


# -- the run's settings -----------------------------------------------------------
def _config(preset, filters=None, **fields):
    """crpfb-detect's configuration: the preset by its --preset name, then the
    fields given (filters as --filters)."""
    from .binding import CONFIG_FIELDS, Config

    if not isinstance(preset, str) or preset not in PRESETS:
        raise ValueError(f"preset must be one of {', '.join(PRESETS)}, not {preset!r}")
    bad = set(fields) - set(CONFIG_FIELDS)
    if bad:
        raise TypeError(f"crpfb_config has no field(s) {sorted(bad)}")
    if filters is not None:
        fields["filters"] = as_int(filters, "filters", 0, 2**32 - 1)   # 0: the library says why
    if preset == "beyond":
        return Config.beyond_paper(**fields).check()
    if preset.startswith("best"):   # best == best-sim2, as in crpfb-detect
        return Config.best(preset[5:] or "sim2", **fields).check()
    return getattr(Config, preset)(**fields).check()


def calibrate(cfg, windows, pfa=1e-3, noise_shape=1.0, quiet=False):
    """The threshold of crpfb-detect --calibrate N: crpfb.calibrate, the tail
    threshold of crpfb_calibrate on Psi of windows 0..N-1 of
    crpfb_noise_cgg(0x5eedc0de, w, noise_shape), at pfa."""
    from .calibration import calibrate as _calibrate

    windows = as_int(windows, "windows", 100, MAX_CALIBRATE)
    return _calibrate(cfg, windows, pfa, noise_shape, quiet=quiet)


def settings(preset="best-sim2", *, hop=None, threshold=None, pfa=1e-3, noise_shape=1.0,
             calibrate_windows=None, normalise="floor", channel=None, rate=None, mix=0.0,
             threads=1, filters=None, quiet=False, **fields):
    """The settings every task runs with, as crpfb-detect's options: a plain
    dict, shipped to the workers. The threshold is resolved here, once:
    threshold, else calibrated on calibrate_windows noise windows, else the
    table's for (pfa, noise_shape). preset: crpfb-detect's --preset names
    (sim1, sim2, sim3, best, best-sim1..3, beyond; beyond has no table entry: give threshold or
    calibrate_windows). Integers: hop 1..window, channel 0..65535, threads
    1..the library's CRPFB_MAX_THREADS, filters 0..2**32-1, calibrate_windows
    100..2**32-1 (the tail threshold needs 200). quiet: no progress bar for the
    calibration."""
    from .binding import library
    from .stream import threshold_lookup

    cfg = _config(preset, filters, **fields)
    window = cfg.window_length
    hop = window // 4 if hop is None else as_int(hop, "hop", 1, window)
    if normalise not in NORMALISE:
        raise ValueError(f"normalise must be one of {NORMALISE}, not {normalise!r}")
    if channel is not None:
        channel = as_int(channel, "channel", 0, 65535)
    threads = as_int(threads, "threads", 1, library().max_threads)
    if calibrate_windows is not None:
        calibrate_windows = as_int(calibrate_windows, "calibrate_windows", 100, MAX_CALIBRATE)
    if rate is not None and not (0 < as_real(rate, "rate") < math.inf):
        raise ValueError(f"rate must be a positive rate in Hz, not {rate}")
    if not math.isfinite(as_real(mix, "mix")):
        raise ValueError(f"mix must be a finite frequency in Hz, not {mix}")
    if not 0 < as_real(pfa, "pfa") < 1:
        raise ValueError(f"pfa must be in (0, 1), not {pfa}")
    if not 0 < as_real(noise_shape, "noise_shape") < math.inf:
        raise ValueError(f"noise_shape must be a positive shape, not {noise_shape}")
    if threshold is not None:
        threshold = as_real(threshold, "threshold")
        if math.isnan(threshold):
            raise ValueError("threshold is NaN")
    elif calibrate_windows is not None:
        threshold = calibrate(cfg, calibrate_windows, pfa, noise_shape, quiet=quiet)
    else:
        threshold = threshold_lookup(cfg, pfa, noise_shape, method="auto")  # as crpfb-detect
    return {"config": cfg.as_dict(), "window": window, "hop": hop, "threshold": threshold,
            "normalise": normalise, "channel": channel,
            "rate": None if rate is None else float(rate), "mix": float(mix),
            "threads": threads}


def file_rate(rec, spec):
    """The rate of the file's own time (crpfb-detect: the file's, else --rate,
    else the preset's); refuses a file the detector would read at another rate."""
    det_rate = spec["config"]["sample_rate"]
    own = rec.sample_rate if rec.sample_rate > 0 else (spec["rate"] or det_rate)
    if (spec["rate"] or own) != det_rate:
        raise RecordingError(f"{rec.path} is at {own:g} Hz and the detector at {det_rate:g} Hz: "
                             f"give rate={det_rate:g} to read the samples as taken at "
                             f"{det_rate:g} Hz")
    if spec["channel"] is not None and spec["channel"] >= rec.channels:
        raise RecordingError(f"{rec.path}: channel {spec['channel']}: the file has "
                             f"{rec.channels} channel(s)")
    return own


# -- one task (runs on a worker) ----------------------------------------------------
# One stream per settings and channel count in each worker thread (a worker
# may run tasks on several threads; a stream serves one task at a time).
_local = threading.local()


def _stream(spec, channels, real_input=False):
    """real_input: the file holds real samples (audio), whose amplitudes the
    adaptive front end reads as a real variate's (as crpfb-detect does)."""
    from .binding import Config
    from .stream import Stream

    cache = _local.__dict__.setdefault("streams", {})
    config = dict(spec["config"], front_end_real_input=int(real_input))
    key = (tuple(sorted(config.items())), spec["hop"], spec["normalise"],
           spec["threshold"], spec["threads"], channels)
    s = cache.get(key)
    if s is None:
        s = Stream(Config.default(**config), channels=channels, hop=spec["hop"],
                   normalise=spec["normalise"], threshold=spec["threshold"],
                   threads=spec["threads"])
        cache[key] = s
    return s


def _table(windows, file, offset, rate, channels, track_len):
    """The windows as a DataFrame of COLUMNS; freq and chirp as Arrow list
    columns (null for a refused window), cheap to ship and to write."""
    import pandas as pd
    import pyarrow as pa

    n = len(windows)
    ok = np.array([w.error is None for w in windows], dtype=bool)
    nan = math.nan
    start = np.array([w.start for w in windows], dtype=np.int64) + offset
    offsets = np.zeros(n + 1, dtype=np.int32)
    np.cumsum(np.where(ok, track_len, 0), out=offsets[1:])

    def track(name):
        parts = [getattr(w, name) for w in windows if w.error is None]
        values = np.concatenate(parts) if parts else np.zeros(0, np.float32)
        return pd.arrays.ArrowExtensionArray(pa.ListArray.from_arrays(
            pa.array(offsets), pa.array(values), mask=pa.array(~ok)))

    return pd.DataFrame({
        "file": [file] * n,
        "start": start,
        "time": start / rate,
        "channel": np.array([channels[w.channel] for w in windows], dtype=np.int64),
        "metric": np.array([w.metric if w.error is None else nan for w in windows]),
        "psi": np.array([w.psi if w.error is None else nan for w in windows]),
        "noise_power": np.array([w.noise_power if w.error is None else nan for w in windows]),
        "threshold": np.array([w.threshold for w in windows]),
        "detected": np.array([w.detected for w in windows], dtype=bool),
        "freq": track("freq"),
        "chirp": track("chirp"),
        "error": pd.array([w.error for w in windows], dtype=object),
    }, columns=COLUMNS)


def _layout(rec):
    """A Recording but for its length (repr: NaN equals NaN for a rate the
    file does not give)."""
    return (rec.path, rec.format, rec.channels, rec.frame_bytes, rec.data_offset,
            rec.data_path, rec.datatype, repr(rec.sample_rate))


def _reopen(task):
    """The task's file, checked against the file as planned: it may have grown
    (the task reads the planned frames), not shrunk or changed its layout."""
    rec = open_recording(task.path)
    was = task.recording
    if was is None:
        return rec
    if _layout(rec) != _layout(was) or rec.samples < was.samples:
        raise RecordingError(f"{rec.data_path}: changed since the run was planned "
                             f"({was.samples} frames of {was.frame_bytes} bytes then, "
                             f"{rec.samples} of {rec.frame_bytes} now)")
    return was


def run_task(task, spec):
    """The rows of one task as a pandas DataFrame (COLUMNS)."""
    rec = _reopen(task)
    rate = file_rate(rec, spec)
    step = spec["mix"] / rate
    channels = list(range(rec.channels)) if spec["channel"] is None else [spec["channel"]]
    W, H = spec["window"], spec["hop"]
    s = _stream(spec, len(channels), rec.format == "audio")
    s0 = task.first * H
    end = rec.samples if task.tail else (task.stop - 1) * H + W
    windows = []
    try:
        for a in range(s0, end, READ_FRAMES):
            z = rec.read(a, min(a + READ_FRAMES, end))
            z = z[:, channels[0]] if len(channels) == 1 else z[:, channels].T
            windows += s.push(mix_down(z, a, step))
    finally:
        # the end window of the file (tail), or nothing: the range ends with
        # its last window; the stream starts again at 0 for the next task
        windows += s.flush()
        s.pop_events()          # the events are merged on the client, across ranges
    track_len = spec["config"]["subs_per_block"] * spec["config"]["blocks"]
    return _table(windows, task.path, s0, rate, channels, track_len)


def _call(job, fn, spec, skip):
    """fn(job, spec) on a worker; with skip, a file that cannot be read gives
    its Failure instead of stopping the run."""
    try:
        return fn(job, spec)
    except RecordingError as e:
        if not skip:
            raise
        task = job[0] if isinstance(job, tuple) else job
        return Failure(task.path, str(e))


# -- events (on the client) ----------------------------------------------------------
class _Row:
    """A detected window of the table, as crpfb.Events takes it."""

    __slots__ = ("start", "channel", "detected", "metric", "freq", "status")

    def __init__(self, start, channel, metric, freq):
        self.start, self.channel, self.metric, self.freq = start, channel, metric, freq
        self.detected, self.status = True, 0


def file_events(table, rec, spec):
    """The events of one file's rows of a detect table (rec: its Recording,
    spec: the run's settings) as crpfb-detect's event lines plus "file", by
    start and channel."""
    from .binding import Config
    from .events import Events, Frame

    cfg = Config.default(**spec["config"])
    channels = list(range(rec.channels)) if spec["channel"] is None else [spec["channel"]]
    index = {c: i for i, c in enumerate(channels)}
    merger = Events(cfg, len(channels), Frame(rate=file_rate(rec, spec), mix=spec["mix"],
                                              frequency=rec.frequency))
    rows = table[(table["file"] == rec.path) & table["detected"].astype(bool)]
    events = []
    # only detected windows join events: pushing those alone gives the same events
    for start, channel, metric, freq in zip(rows["start"], rows["channel"], rows["metric"],
                                            rows["freq"]):
        events += merger.push(_Row(int(start), index[int(channel)], float(metric), freq))
    events += merger.flush()
    out = []
    for e in sorted(events, key=lambda e: (e.start, e.channel)):
        d = e.as_dict()
        d["channel"] = channels[e.channel]
        d["file"] = rec.path
        out.append(d)
    return out


# -- the run -----------------------------------------------------------------------
def _client(client, workers):
    """The given client, the current default client, or a new LocalCluster's."""
    from dask.distributed import Client, LocalCluster, default_client

    if client is not None:
        return client, None
    try:
        return default_client(), None
    except ValueError:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=":0")
        return Client(cluster), cluster


def _paths(paths):
    if isinstance(paths, (str, bytes, os.PathLike)):
        raise TypeError(f"paths must be a list of paths, not one path {paths!r}")
    return list(paths)


def _prepare(paths, range_bytes, cuts, options, skip):
    """Settings (threshold resolved), tasks and the files in order, each its
    Recording or (with skip; else the first refusal is raised) its Failure:
    every file checked here, before any task runs."""
    if (range_bytes or cuts) and options.get("normalise", "floor") == "floor":
        raise ValueError(f"byte ranges (range_bytes={range_bytes!r}, cuts={cuts!r:.60}) need "
                         "normalise='energy' or 'none', not 'floor': the running noise "
                         "floor carries state across windows, so a file normalised with it "
                         "is one task")
    spec = settings(**options)
    files = []
    for p in _paths(paths):
        try:
            rec = open_recording(p)
            file_rate(rec, spec)
            if rec.samples < spec["window"]:
                raise RecordingError(f"{rec.path}: {rec.samples} samples, fewer than one "
                                     f"window ({spec['window']})")
        except RecordingError as e:
            if not skip:
                raise
            rec = Failure(str(p), str(e))
        files.append(rec)
    recs = [f for f in files if isinstance(f, Recording)]
    by_name = {}
    for p, c in (cuts or {}).items():
        try:
            by_name[open_recording(p).path] = c
        except RecordingError:
            if not skip:
                raise                 # a skipped file is reported above
    return spec, plan(recs, spec["window"], spec["hop"], range_bytes=range_bytes,
                      cuts=by_name), files


def _run(fn, jobs, spec, client, workers, skip, quiet=False):
    from dask.distributed import as_completed

    from .calibration import progress_bar

    cl, own = _client(client, workers)
    try:
        # the settings travel inside each task (a few hundred bytes): a task
        # that a dying worker takes with it runs again anywhere
        futures = cl.map(_call, jobs, fn=fn, spec=spec, skip=skip, pure=False)
        with progress_bar(len(futures), "archive tasks", quiet) as bar:
            if bar is not None:
                for _ in as_completed(futures):
                    bar.update(1)
            return cl.gather(futures)
    finally:
        if own is not None:
            cl.close()
            own.close()


def _on_error(on_error):
    if on_error not in ON_ERROR:
        raise ValueError(f"on_error must be one of {ON_ERROR}, not {on_error!r}")
    return on_error == "skip"


def _failed(files, results):
    """Every file refused, when planned or read, once, in the order given."""
    read = {}
    for r in results:
        if isinstance(r, Failure):
            read.setdefault(r.file, r)
    out, seen = [], set()
    for f in files:
        f = f if isinstance(f, Failure) else read.get(f.path)
        if f is not None and f.file not in seen:
            seen.add(f.file)
            out.append(f)
    return out


def detect(paths, preset="best-sim2", *, range_bytes=None, cuts=None, client=None, workers=2,
           on_error="raise", quiet=False, **options):
    """Run the detector over every file; a pandas DataFrame of COLUMNS, rows in
    file order, then by start and channel (the order of crpfb-detect's lines).

    preset and options are crpfb-detect's, by name and default: preset ("sim1",
    "sim2", "sim3", "best", "best-sim1", "best-sim2" (the default), "best-sim3",
    "beyond"), hop,
    threshold, pfa, noise_shape, calibrate_windows,
    normalise ("floor", "energy", "none"), channel, rate, mix, threads,
    filters (and other crpfb_config fields). range_bytes or cuts ({path:
    [byte offsets]}) split files into ranges (needs normalise "energy" or
    "none"). client: a dask.distributed Client (default: the current one,
    else a LocalCluster of `workers` processes, 1..4096, for this call).

    on_error: what a file that cannot be read does (missing, malformed, at
    another rate, shorter than a window, or deleted, truncated or replaced
    between planning and reading). "raise" (default): the run stops with its
    RecordingError, which names the file. "skip": the file is left out
    whole (no rows, even of ranges read before the fault) and the run goes
    on; table.attrs["failures"] lists the files left out, as Failure(file,
    error) in file order (empty when none). Bad arguments always raise.

    table.attrs["events"]: the events of every file and channel (the
    module's docstring), as crpfb-detect's event lines plus "file".

    Progress: tqdm bars on stderr (the calibration's windows, the run's
    tasks, each with its total) when stderr is a terminal and not quiet."""
    import pandas as pd

    skip = _on_error(on_error)
    as_int(workers, "workers", 1, MAX_WORKERS)
    spec, tasks, files = _prepare(paths, range_bytes, cuts,
                                  dict(options, preset=preset, quiet=quiet), skip)
    results = _run(run_task, tasks, spec, client, workers, skip, quiet) if tasks else []
    failures = _failed(files, results)
    bad = {f.file for f in failures}
    # tasks are in file order and each holds its windows in order
    parts = [r for r, t in zip(results, tasks) if t.path not in bad]
    if parts:
        table = pd.concat(parts, ignore_index=True)
        table["error"] = table["error"].astype(object).where(table["error"].notna(), None)
    else:
        table = pd.DataFrame({c: [] for c in COLUMNS})
    table.attrs["failures"] = failures
    table.attrs["events"] = [e for f in files if isinstance(f, Recording) and f.path not in bad
                             for e in file_events(table, f, spec)] if len(table) else []
    return table


class Parts(list):
    """The part files of detect_to_parquet, in order; .failures: the files
    left out with on_error="skip"."""

    failures = ()


def _part_to_parquet(job, spec):
    """One task whose rows go to a Parquet file on the worker: job is
    (task, out_dir, index). Written beside and renamed, so a part is whole
    or absent."""
    task, out_dir, index = job
    path = Path(out_dir) / f"part-{index:06d}.parquet"
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    to_parquet(run_task(task, spec), str(tmp))
    os.replace(tmp, path)
    return str(path)


def detect_to_parquet(paths, out_dir, preset="best-sim2", *, range_bytes=None, cuts=None,
                      client=None, workers=2, on_error="raise", quiet=False, **options):
    """As detect, but each task writes its rows to out_dir/part-NNNNNN.parquet
    on the worker (out_dir on a file system every worker and the client see),
    so no table gathers on the client; returns the part files in order (a
    list, with .failures as detect's attrs["failures"]; with on_error="skip"
    the parts a left-out file had written are removed).
    pandas.read_parquet(out_dir) reads them as one table."""
    skip = _on_error(on_error)
    as_int(workers, "workers", 1, MAX_WORKERS)
    spec, tasks, files = _prepare(paths, range_bytes, cuts,
                                  dict(options, preset=preset, quiet=quiet), skip)
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    jobs = [(t, str(out_dir), i) for i, t in enumerate(tasks)]
    results = _run(_part_to_parquet, jobs, spec, client, workers, skip, quiet) if jobs else []
    out = Parts()
    out.failures = _failed(files, results)
    bad = {f.file for f in out.failures}
    for r, t in zip(results, tasks):
        if t.path not in bad:
            out.append(r)
        elif not isinstance(r, Failure):
            Path(r).unlink(missing_ok=True)
    return out


def to_parquet(table, path):
    """Write the table with pyarrow (freq and chirp as list columns). Plain
    Arrow schema: pandas.read_parquet gives the tracks back as arrays."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    arrow = pa.Table.from_pandas(table, preserve_index=False)
    pq.write_table(arrow.replace_schema_metadata(None), path)
