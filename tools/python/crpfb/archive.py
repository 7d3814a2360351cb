"""Detection over an archive of recordings on a Dask cluster.

    from dask.distributed import Client, LocalCluster
    from crpfb import archive
    client = Client(LocalCluster(n_workers=2, threads_per_worker=1))
    table = archive.detect(["a.sigmf-meta", "b.wav", "c.cf32"], preset="sim2",
                           threshold=37.2, client=client, range_bytes=64 << 20)
    archive.to_parquet(table, "detections.parquet")

One task per file, or per byte range of a large file (range_bytes, or
explicit cut offsets). A window belongs to the range that holds the byte of
its first sample, and a range reads from its first window's start to its
last window's end, one window beyond its own bytes: no window is lost or
counted twice at a boundary. The last window that crpfb-detect adds at the
end of a file (ending at the last sample) belongs to the file's last range.
The table has one row per window and channel, with crpfb-detect's JSON Lines
fields (start, channel, metric, threshold, detected, freq, error) and the
file.

The threshold is resolved once on the client (given, or from the table
for a false-alarm probability) and shipped to the workers with the rest of
the run's settings; each worker process keeps one detector per settings.
Workers read the files themselves: on a cluster the paths must name the
same files on every machine (a shared file system). Nothing here depends on
the kind of cluster: a Client of a LocalCluster, of dask-jobqueue's
SLURMCluster or of any scheduler address runs the same code.

Byte ranges need a normalisation without state ("energy" or "none"): the
running noise floor ("floor") carries state from window to window, so a
file normalised that way is one task.
"""

import math
import threading
from dataclasses import dataclass

import numpy as np

from .recordings import RecordingError, open_recording

NORMALISE = ("floor", "energy", "none")
COLUMNS = ["file", "start", "channel", "metric", "threshold", "detected", "freq", "error"]


@dataclass(frozen=True)
class Task:
    """Windows first..stop-1 (regular windows at start = j * hop) of one file,
    plus the file's end window when tail is set."""

    path: str
    mix: float
    first: int
    stop: int
    tail: bool


# -- planning --------------------------------------------------------------------
def window_starts(samples, window, hop):
    """(number of regular windows, start of the end window or None): windows
    start every hop samples while they fit; when samples remain after the
    last one, one more window ends at the last sample."""
    if samples < window:
        return 0, None
    count = (samples - window) // hop + 1
    last_end = (count - 1) * hop + window
    return count, (samples - window if last_end < samples else None)


def plan_file(rec, window, hop, cuts=()):
    """Tasks for one Recording: cuts are byte offsets in its data file where
    a new range starts (empty: one task for the whole file)."""
    count, end_start = window_starts(rec.samples, window, hop)
    if count == 0:
        return []
    bounds = {0, count}
    step = hop * rec.frame_bytes
    for cut in cuts:
        # first window whose first byte is at or after the cut
        j = -(-(int(cut) - rec.data_offset) // step) if step else 0
        bounds.add(min(max(j, 0), count))
    bounds = sorted(bounds)
    tasks = [Task(rec.path, rec.mix, a, b, False) for a, b in zip(bounds, bounds[1:]) if b > a]
    last = tasks[-1]
    tasks[-1] = Task(last.path, last.mix, last.first, last.stop, end_start is not None)
    return tasks


def plan(paths, window, hop, range_bytes=None, cuts=None, mix=0.0):
    """Tasks for every file. range_bytes: cut every range_bytes bytes of the
    data; cuts: {path: [byte offsets]} for explicit cuts."""
    if range_bytes is not None and int(range_bytes) < 1:
        raise ValueError(f"range_bytes must be >= 1, not {range_bytes}")
    tasks = []
    for path in paths:
        rec = open_recording(path, mix=mix)
        these = list((cuts or {}).get(str(path), ()))
        if range_bytes:
            size = rec.samples * rec.frame_bytes
            these += list(range(rec.data_offset + int(range_bytes),
                                rec.data_offset + size, int(range_bytes)))
        tasks += plan_file(rec, window, hop, these)
    return tasks


# -- the run's settings -----------------------------------------------------------
def settings(preset="sim2", hop=None, threshold=math.inf, normalise="floor", channel=None,
             threads=1, **config):
    """The settings every task runs with (a plain dict, shipped to the workers)."""
    from .binding import CONFIG_FIELDS, Config

    if preset not in ("sim1", "sim2", "sim3", "default"):
        raise ValueError(f"preset must be sim1, sim2, sim3 or default, not {preset!r}")
    if normalise not in NORMALISE:
        raise ValueError(f"normalise must be one of {NORMALISE}, not {normalise!r}")
    bad = set(config) - set(CONFIG_FIELDS)
    if bad:
        raise TypeError(f"crpfb_config has no field(s) {sorted(bad)}")
    cfg = getattr(Config, preset)(**config).check()
    window = cfg.window_length
    hop = window // 4 if hop is None else int(hop)
    if not 1 <= hop <= window:
        raise ValueError(f"hop must be in 1..{window} (the window length), not {hop}")
    threshold = float(threshold)
    if math.isnan(threshold):
        raise ValueError("threshold is NaN")
    if channel is not None and int(channel) < 0:
        raise ValueError(f"channel must be >= 0, not {channel}")
    return {"config": cfg.as_dict(), "window": window, "hop": hop, "threshold": threshold,
            "normalise": normalise, "channel": None if channel is None else int(channel),
            "threads": int(threads)}


# -- one task (runs on a worker) ----------------------------------------------------
# One detector per settings in each worker thread (a worker may run tasks
# on several threads; a detector serves one window at a time).
_local = threading.local()


def _detector(spec):
    from .binding import Config, Detector

    cache = _local.__dict__.setdefault("detectors", {})
    key = (tuple(sorted(spec["config"].items())), spec["threads"])
    det = cache.get(key)
    if det is None:
        det = Detector(Config.default(**spec["config"]), threads=spec["threads"])
        det.set_threshold(math.inf)  # decisions are made on the normalised metric below
        cache[key] = det
    return det


def _window_rows(det, spec, file, z, start, rows):
    """One window of every channel (z: samples x channels), as crpfb-detect reports it."""
    from .binding import CrpfbError

    channels = range(z.shape[1]) if spec["channel"] is None else [spec["channel"]]
    thr = spec["threshold"]
    for c in channels:
        w = z[:, c]
        try:
            res = det.process(w, if_curve=False)
        except CrpfbError as e:
            rows.append((file, start, c, math.nan, thr, False, None, e.name))
            continue
        power = 1.0
        if spec["normalise"] == "energy":
            power = float(np.vdot(w, w).real) / w.size
        metric = res.metric / power if power > 0 else math.inf
        rows.append((file, start, c, metric, thr, bool(metric > thr), res.freq.tolist(), None))


def run_task(task, spec):
    """The rows of one task as a pandas DataFrame (COLUMNS)."""
    import pandas as pd

    rec = open_recording(task.path, mix=task.mix)
    if spec["channel"] is not None and spec["channel"] >= rec.channels:
        raise RecordingError(f"{task.path}: channel {spec['channel']} of {rec.channels}")
    W, H = spec["window"], spec["hop"]
    det = _detector(spec)
    s0 = task.first * H
    z = rec.read(s0, (task.stop - 1) * H + W)
    rows = []
    for j in range(task.first, task.stop):
        a = j * H - s0
        _window_rows(det, spec, task.path, z[a:a + W], j * H, rows)
    if task.tail:
        _, end_start = window_starts(rec.samples, W, H)
        _window_rows(det, spec, task.path, rec.read(end_start, end_start + W), end_start, rows)
    return pd.DataFrame.from_records(rows, columns=COLUMNS)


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
                               dashboard_address=None)
        return Client(cluster), cluster


def detect(paths, preset="sim2", *, hop=None, threshold=math.inf, normalise="floor",
           channel=None, mix=0.0, range_bytes=None, cuts=None, client=None, workers=2,
           threads=1, **config):
    """Run the detector over every file; a pandas DataFrame of COLUMNS, rows in
    file order, then by start and channel."""
    import pandas as pd

    paths = [str(p) for p in paths]
    spec = settings(preset, hop=hop, threshold=threshold, normalise=normalise,
                    channel=channel, threads=threads, **config)
    if (range_bytes or cuts) and normalise == "floor":
        raise ValueError("byte ranges need normalise='energy' or 'none': the running noise "
                         "floor carries state across windows, so a file normalised with it "
                         "is one task")
    tasks = plan(paths, spec["window"], spec["hop"], range_bytes=range_bytes, cuts=cuts,
                 mix=mix)
    if not tasks:
        return pd.DataFrame({c: [] for c in COLUMNS})
    cl, own = _client(client, workers)
    try:
        # the settings travel once to every worker; tasks refer to them
        [shipped] = cl.scatter([spec], broadcast=True, hash=False)
        parts = cl.gather(cl.map(run_task, tasks, spec=shipped, pure=False))
    finally:
        if own is not None:
            cl.close()
            own.close()
    order = {p: i for i, p in enumerate(paths)}
    table = pd.concat(parts, ignore_index=True)
    table["_order"] = table["file"].map(order)
    table = table.sort_values(["_order", "start", "channel"], kind="stable")
    return table.drop(columns="_order").reset_index(drop=True)


def to_parquet(table, path):
    """Write the table with pyarrow (freq as a list column)."""
    table.to_parquet(path, engine="pyarrow", index=False)
