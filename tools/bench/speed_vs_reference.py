#!/usr/bin/env python3
"""Time sim2 windows (M = 2000, N = 1, K = 16, L = 32) through the C library (binding)
and through the numpy reference model in the same run, on the same windows.

    CRPFB_LIB=build/libcrpfb.so PYTHONPATH=tools/python python3 tools/bench/speed_vs_reference.py

Prints key=value lines: the medians (seconds per window) and
sim2.speedup_vs_reference=<reference median / library median>. The library runs
on one thread unless --threads is given.
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools" / "python"))

import crpfb  # noqa: E402
from crpfb import reference, signals  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--windows", type=int, default=30)
    p.add_argument("--threads", type=int, default=1)
    a = p.parse_args()
    cfg = crpfb.Config.sim2(seed=11)
    det = crpfb.Detector(cfg, threshold=float("inf"))  # metrics only
    det.set_threads(a.threads)
    rcfg = reference.RefConfig.from_any(cfg)
    rng = np.random.default_rng(5)
    t_c, t_r, agree = [], [], 0
    for _ in range(a.windows):
        s, _f = signals.s1(rng, 1.0, -11.0)
        z = (s + signals.cgg_noise(rng, s.size)).astype(det.lib.cdtype)
        t0 = time.perf_counter()
        res = det.process(z)
        t_c.append(time.perf_counter() - t0)
        zr = z.astype(np.complex128)
        t0 = time.perf_counter()
        ref = reference.run(rcfg, zr)
        t_r.append(time.perf_counter() - t0)
        agree += abs(res.metric - ref.metric) <= 1e-4 * abs(ref.metric)
    mc, mr = float(np.median(t_c)), float(np.median(t_r))
    print(f"sim2.windows={a.windows}")
    print(f"sim2.threads={a.threads}")
    print(f"sim2.library_median_s={mc:.6g}")
    print(f"sim2.reference_median_s={mr:.6g}")
    print(f"sim2.metric_agreement={agree}/{a.windows}")
    print(f"sim2.speedup_vs_reference={mr / mc:.2f}")


if __name__ == "__main__":
    main()
