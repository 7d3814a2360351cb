"""Cost per window of the paper's CRPFB and the exported best detector,
measured side by side (interleaved, the same windows; one thread, and the
best detector on two as well): prints key=value lines (medians over
--windows windows and their ratios).

    python3 tools/research/cost.py [--windows 400]
"""

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))

import crpfb  # noqa: E402
from crpfb import signals  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--windows", type=int, default=400)
    a = ap.parse_args()
    dets = {"crpfb_sim2": crpfb.Detector(crpfb.Config.sim2()),
            "crpfb_front_end": crpfb.Detector(crpfb.Config.sim2(front_end_shape=0.5)),
            "beyond_paper": crpfb.Detector(crpfb.Config.sim2(**crpfb.BEYOND_PAPER))}
    for d in dets.values():
        d.set_threads(1)
    try:  # the follow-up's candidates on two threads (OpenMP builds)
        two = crpfb.Detector(crpfb.Config.sim2(**crpfb.BEYOND_PAPER))
        two.set_threads(2)
        dets["beyond_paper_t2"] = two
    except crpfb.CrpfbError:
        pass
    rng = np.random.default_rng(1)
    t = {k: [] for k in dets}
    for _ in range(a.windows):
        z = signals.cgg_noise(rng, 512, 0.5)
        for k, d in dets.items():
            t0 = time.perf_counter()
            d.metric(z)
            t[k].append(time.perf_counter() - t0)
    med = {k: float(np.median(v)) for k, v in t.items()}
    for k, v in med.items():
        print(f"{k}_ms_per_window={1e3 * v:.3f}")
    print(f"front_end_over_crpfb={med['crpfb_front_end'] / med['crpfb_sim2']:.3f}")
    print(f"beyond_over_crpfb={med['beyond_paper'] / med['crpfb_sim2']:.2f}")
    if "beyond_paper_t2" in med:
        print(f"beyond_paper_speedup_t2={med['beyond_paper'] / med['beyond_paper_t2']:.2f}")
    print(f"windows={a.windows} threads=1 load={os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
