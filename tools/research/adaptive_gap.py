"""The adaptive best detector against the same detector told the noise: Pd of
s1 chirps at -12 and -14 dB (sim2), each detector at its own empirical 1e-3
threshold of noise-only windows of that noise, realised P_fa counted on other
noise-only windows; the adaptive one also at its table threshold (the shape
family's entry, as the tools take it). "Told" is crpfb.Config.best("sim2")
with the adaptive front end replaced by the fixed shape of the noise (0, the
linear front end, for the Gaussian; 0.5, the phase, for CGG(0.5), heavier
tails and impulses), the rest of the preset unchanged. The same windows for
both detectors. "Known" is the adaptive preset told the noise power
(front_end_known_power=1, power 1: what a stream's floor tells it), at its
own thresholds and at its table entry (the scale-free one, its linear windows mapped onto it).

    python3 tools/research/adaptive_gap.py --h0 30000 --signals 1000

Results: docs/results/noise/adaptive_gap.md.
"""

import argparse
import sys
import time
import zlib
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))
sys.path.insert(0, str(REPO / "tools" / "research"))

import crpfb  # noqa: E402
from bench import NOISES, fam_s1, noise_samples  # noqa: E402

PFA = 1e-3
# the noise, and the fixed front-end shape of the detector told it
TOLD = {"gauss": 0.0, "cgg0.7": 0.7, "cgg0.5": 0.5, "cgg0.3": 0.5, "impulsive": 0.5}
OUT = REPO / "docs" / "results" / "noise" / "adaptive_gap.md"


def metrics(det, rng, nz, count, snr=None, batch=500):
    n = det.cfg.window_length
    out = []
    for k in range(0, count, batch):
        b = min(batch, count - k)
        z = np.stack([noise_samples(rng, n, NOISES[nz]) for _ in range(b)])
        if snr is not None:
            z = z + np.stack([fam_s1(rng, snr) for _ in range(b)])
        out.append(det.process_many(z).metric)
    return np.concatenate(out)


def run(noises, h0, signals, snrs, log=print):
    rows = []
    table = {"adaptive": crpfb.threshold_lookup(crpfb.Config.best("sim2"), PFA, 1.0, method="auto"),
             "known": crpfb.threshold_lookup(crpfb.Config.best("sim2", front_end_known_power=1),
                                             PFA, 1.0, method="auto")}
    for nz in noises:
        cfgs = {"adaptive": crpfb.Config.best("sim2"),
                "known": crpfb.Config.best("sim2", front_end_known_power=1),
                "told": crpfb.Config.best("sim2", front_end_adaptive=0,
                                          front_end_shape=TOLD[nz])}
        res = {}
        for name, cfg in cfgs.items():
            det = crpfb.Detector(cfg, threshold=1e30)
            det.set_threads(1)
            t0 = time.time()
            seed = zlib.crc32(nz.encode())   # the same windows for both detectors
            cal = metrics(det, np.random.default_rng([seed, 1]), nz, h0)
            chk = metrics(det, np.random.default_rng([seed, 2]), nz, h0)
            thr = float(np.quantile(cal, 1 - PFA))
            r = dict(threshold=thr, pfa=float(np.mean(chk > thr)), pd={}, pd_table={})
            if name in table:
                r["pfa_table"] = float(np.mean(chk > table[name]))
            for snr in snrs:
                m = metrics(det, np.random.default_rng([seed, 3, int(-snr)]), nz, signals, snr)
                r["pd"][snr] = float(np.mean(m > thr))
                if name in table:
                    r["pd_table"][snr] = float(np.mean(m > table[name]))
            res[name] = r
            log(f"{nz} {name}: thr {thr:.2f} pfa {r['pfa']:.1e} " +
                " ".join(f"{s:g} dB {r['pd'][s]:.3f}" for s in snrs) + f" ({time.time() - t0:.0f} s)",
                flush=True)
        rows.append((nz, res))
    return rows, table


def write(rows, table, h0, signals, snrs):
    lines = ["# The adaptive front end against the detector told the noise", "",
             __doc__.split("\n\n")[0].replace("\n", " "), "",
             f"{h0} noise-only windows for each threshold and {h0} others for the realised "
             f"P_fa; {signals} signals per point (standard error of a Pd near 0.85: 0.011; of "
             "the difference, smaller: the windows are the same). Noises of unit power (the "
             "told detector's linear front end is not scale-free). Table thresholds (1e-3, "
             f"auto): adaptive {table['adaptive']:.3f}, known {table['known']:.3f}. Gaps are "
             "told minus the other. Produced by `python3 tools/research/adaptive_gap.py`.", "",
             "| noise | told shape | " + " | ".join(
                 f"told {s:g} dB | adaptive {s:g} dB | gap | adaptive, table thr. | "
                 f"known {s:g} dB | gap | known, table thr."
                 for s in snrs) + " | realised P_fa told / adaptive / known; at table: adaptive / known |",
             "|---|---|" + "---|" * (7 * len(snrs)) + "---|"]
    for nz, r in rows:
        cells = []
        for s in snrs:
            a, k, t = r["adaptive"]["pd"][s], r["known"]["pd"][s], r["told"]["pd"][s]
            cells += [f"{t:.3f}", f"{a:.3f}", f"{t - a:+.3f}", f"{r['adaptive']['pd_table'][s]:.3f}",
                      f"{k:.3f}", f"{t - k:+.3f}", f"{r['known']['pd_table'][s]:.3f}"]
        lines.append(f"| {nz} | {TOLD[nz]:g} | " + " | ".join(cells) +
                     f" | {r['told']['pfa']:.1e} / {r['adaptive']['pfa']:.1e} / "
                     f"{r['known']['pfa']:.1e}; {r['adaptive']['pfa_table']:.1e} / "
                     f"{r['known']['pfa_table']:.1e} |")
    OUT.write_text("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--noises", default="gauss,cgg0.7,cgg0.5,cgg0.3,impulsive")
    ap.add_argument("--h0", type=int, default=30000)
    ap.add_argument("--signals", type=int, default=1000)
    ap.add_argument("--snrs", default="-12,-14")
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    snrs = [float(s) for s in a.snrs.split(",")]
    rows, table = run(a.noises.split(","), a.h0, a.signals, snrs)
    if not a.no_write:
        write(rows, table, a.h0, a.signals, snrs)


if __name__ == "__main__":
    main()
