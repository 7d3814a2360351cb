"""Archive runs on Dask: windows per second with 1 and 2 workers, and the
overhead of the archive path over the bare stream on one process.

    make bench-archive          (python3 tools/bench/archive_bench.py [--mb 200]
                                 [--files 16] [--filters 2000] [--hop 128] [--repeat 1])

Generates --mb MB of cf32 noise (--files files, into --dir, kept for the
next run; never in the repository's tracked files), then runs side by side,
--repeat times in turn:
  stream   one process, each file read in chunks and pushed through crpfb.Stream;
  w1, w2   crpfb.archive.detect on a LocalCluster of 1 and 2 worker
           processes of one thread each (one task per file).
Prints key=value lines: archive.windows_per_s.w1 (median), archive.speedup.w2
(median of the paired w1/w2 ratios), archive.overhead_vs_stream (median of
the paired w1/stream ratios of wall time; .cpu: of CPU seconds, this
process's and the workers'), with the sizes and the machine's load (the
ratios need otherwise idle cores).
"""

import argparse
import logging
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools" / "python"))

import crpfb  # noqa: E402
from crpfb import archive  # noqa: E402
from crpfb.recordings import open_recording  # noqa: E402

CHUNK = archive.READ_FRAMES   # samples per read, as in an archive task


def generate(directory, mb, files):
    """files cf32 files of white Gaussian noise, mb MB in all (reused when present)."""
    directory.mkdir(parents=True, exist_ok=True)
    per = (mb * 1_000_000 // files) // 8 // 512 * 512   # whole windows: no end window
    paths = []
    rng = np.random.default_rng(2024)
    for i in range(files):
        p = directory / f"rec{i:03d}.cf32"
        if not p.exists() or p.stat().st_size != per * 8:
            z = rng.standard_normal(2 * per, dtype=np.float32) * np.float32(np.sqrt(0.5))
            z.tofile(p)
        paths.append(str(p))
    return paths


def run_stream(paths, spec):
    """The bare stream API in this process: each file read in chunks and pushed
    through one crpfb.Stream, its windows collected."""
    cfg = crpfb.Config.default(**spec["config"])
    stream = crpfb.Stream(cfg, channels=1, hop=spec["hop"], normalise=spec["normalise"],
                          threshold=spec["threshold"], threads=1)
    windows = 0
    for p in paths:
        rec = open_recording(p)
        for a in range(0, rec.samples, CHUNK):
            windows += len(stream.push(rec.read(a, min(a + CHUNK, rec.samples))[:, 0]))
        windows += len(stream.flush())
    return windows


def run_archive(paths, spec_kw, client):
    table = archive.detect(paths, client=client, **spec_kw)
    return len(table)


def cpu_seconds(client=None):
    """CPU seconds used so far by this process, plus the workers' if client."""
    own = time.process_time()
    if client is None:
        return own
    return own + sum(client.run(time.process_time).values())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mb", type=int, default=200)
    ap.add_argument("--files", type=int, default=16)
    ap.add_argument("--filters", type=int, default=2000)
    ap.add_argument("--hop", type=int, default=128)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--dir", default=str(Path(__file__).resolve().parents[2] / "build"
                                         / "archive-bench"))
    a = ap.parse_args()

    import dask
    from dask.distributed import Client, LocalCluster

    # the workers' sampling profiler costs CPU for nothing here
    dask.config.set({"distributed.worker.profile.enabled": False})

    paths = generate(Path(a.dir), a.mb, a.files)
    spec_kw = dict(preset="sim2", filters=a.filters, hop=a.hop, threshold=40.0,
                   normalise="floor", rate=512.0)
    spec = archive.settings(**spec_kw)
    clusters = {}
    for w in (1, 2):
        cluster = LocalCluster(n_workers=w, threads_per_worker=1, processes=True,
                               dashboard_address=":0", silence_logs=logging.WARNING)
        clusters[w] = (cluster, Client(cluster))
    # warm the workers (import, library, detector) outside the timings
    for _, c in clusters.values():
        run_archive(paths[:1], dict(spec_kw), c)

    t = {"stream": [], "w1": [], "w2": []}
    cpu = {"stream": [], "w1": [], "w2": []}
    windows = None
    for _ in range(a.repeat):
        t0, c0 = time.perf_counter(), cpu_seconds()
        n_stream = run_stream(paths, spec)
        t["stream"].append(time.perf_counter() - t0)
        cpu["stream"].append(cpu_seconds() - c0)
        for w in (1, 2):
            client = clusters[w][1]
            c0 = cpu_seconds(client)
            t0 = time.perf_counter()
            n = run_archive(paths, dict(spec_kw), client)
            t[f"w{w}"].append(time.perf_counter() - t0)
            cpu[f"w{w}"].append(cpu_seconds(client) - c0)
            if n != n_stream:
                raise SystemExit(f"archive gave {n} windows, the stream {n_stream}")
        windows = n_stream
    for cluster, c in clusters.values():
        c.close()
        cluster.close()

    med = {k: statistics.median(v) for k, v in t.items()}
    print(f"archive.mb={a.mb}")
    print(f"archive.files={a.files}")
    print(f"archive.windows={windows}")
    print(f"archive.config=sim2,M={a.filters},hop={a.hop},normalise=floor,one_task_per_file")
    print(f"archive.windows_per_s.stream={windows / med['stream']:.1f}")
    print(f"archive.windows_per_s.w1={windows / med['w1']:.1f}")
    print(f"archive.windows_per_s.w2={windows / med['w2']:.1f}")
    print(f"archive.speedup.w2={statistics.median(x / y for x, y in zip(t['w1'], t['w2'])):.3f}")
    print(f"archive.overhead_vs_stream="
          f"{statistics.median(x / y for x, y in zip(t['w1'], t['stream'])):.3f}")
    # CPU seconds (this process and the workers): the overhead where other
    # processes share the cores
    print(f"archive.overhead_vs_stream.cpu="
          f"{statistics.median(x / y for x, y in zip(cpu['w1'], cpu['stream'])):.3f}")
    # cores the run got: CPU seconds per wall second (2 workers on 2 free
    # cores: close to 2; less when other processes hold the cores)
    for w in ("w1", "w2"):
        print(f"archive.cores_used.{w}="
              f"{statistics.median(c / x for c, x in zip(cpu[w], t[w])):.2f}")
    print(f"archive.loadavg={os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
