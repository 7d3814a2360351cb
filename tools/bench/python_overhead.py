"""Per-call overhead of the Python binding over a bare ctypes call.

The same Detector and the same window are run through a bare ctypes call of
crpfb_process (arguments prepared once) and through Detector.process,
Detector.metric and Detector.process_many, in interleaved rounds; each
figure is the median per-call time of the binding minus the median of the
bare call. A small bank (M = 8, sim2's K and L) keeps the C time short, so
that the difference is resolved.

    PYTHONPATH=tools/python python3 tools/bench/python_overhead.py [--rounds 40] [--calls 250]

prints key=value lines:
    python.bare_call_us                  median of the bare ctypes call (C work included)
    python.process_overhead_us           Detector.process minus the bare call
    python.process_arrays_overhead_us    the same, reading every result array
    python.metric_overhead_us            Detector.metric minus the bare call
    python.process_many_overhead_us      Detector.process_many of 10 windows, per window, minus the bare call
"""

import argparse
import ctypes
import time

import numpy as np

import crpfb


def per_call_times(fn, calls):
    """Per-call times (us) of calls calls of fn, each timed alone."""
    out = np.empty(calls)
    clock = time.perf_counter_ns
    for i in range(calls):
        t0 = clock()
        fn()
        out[i] = clock() - t0
    return out * 1e-3


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=40)
    ap.add_argument("--calls", type=int, default=250)
    ap.add_argument("--filters", type=int, default=8)
    a = ap.parse_args()

    lib = crpfb.library()
    det = crpfb.Detector(crpfb.Config.sim2(filters=a.filters), threshold=40.0)
    n = det.window_length
    rng = np.random.default_rng(1)
    z = ((rng.standard_normal(n) + 1j * rng.standard_normal(n)) / np.sqrt(2)).astype(lib.cdtype)
    batch = 10
    Z = np.stack([z] * batch)

    # the bare call: crpfb_process on the Detector's C state, everything prepared once
    fn = lib.dll.crpfb_process
    zbuf = np.ascontiguousarray(z)
    zaddr = ctypes.c_void_p(zbuf.ctypes.data)
    detp = ctypes.c_void_p(det._det)
    res = lib.ResultStruct()
    resref = ctypes.byref(res)
    size = ctypes.c_size_t(n)

    def bare():
        fn(detp, zaddr, size, resref)

    def process():
        det.process(z)

    def process_arrays():
        r = det.process(z)
        r.winner, r.freq, r.chirp, r.local, r.dcost, r.if_curve  # noqa: B018

    def metric():
        det.metric(z)

    def many():
        det.process_many(Z)

    times = {k: [] for k in ("bare", "process", "process_arrays", "metric", "many")}
    for _ in range(3):  # warm up
        bare(), process(), process_arrays(), metric()
    for _ in range(a.rounds):
        times["bare"].append(per_call_times(bare, a.calls))
        times["process"].append(per_call_times(process, a.calls))
        times["process_arrays"].append(per_call_times(process_arrays, a.calls))
        times["metric"].append(per_call_times(metric, a.calls))
        times["many"].append(per_call_times(many, max(a.calls // batch, 1)) / batch)
    med = {k: float(np.median(np.concatenate(v))) for k, v in times.items()}
    print(f"python.bare_call_us={med['bare']:.2f}")
    print(f"python.process_overhead_us={med['process'] - med['bare']:.2f}")
    print(f"python.process_arrays_overhead_us={med['process_arrays'] - med['bare']:.2f}")
    print(f"python.metric_overhead_us={med['metric'] - med['bare']:.2f}")
    print(f"python.process_many_overhead_us={med['many'] - med['bare']:.2f}")
    print(f"python.bench_filters={a.filters}")
    print(f"python.bench_calls={a.rounds * a.calls}")


if __name__ == "__main__":
    main()
