"""Realised false-alarm rates of the best presets at their table thresholds
(crpfb_threshold_lookup with CRPFB_THRESHOLD_AUTO, nominal 1e-2 and 1e-3) on fresh
noise-only windows of several noises at random powers: the thresholds are to
hold without calibration whatever the noise.

    python3 tools/research/table_pfa.py --windows 20000
    python3 tools/research/table_pfa.py --geometries sim2 --noises gauss --windows 2000 --no-write

Results: docs/results/noise/table_pfa.{json,md}.
"""

import argparse
import json
import sys
import zlib
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))
sys.path.insert(0, str(REPO / "tools" / "research"))

import crpfb  # noqa: E402
from bench import NOISES, noise_samples  # noqa: E402

OUT = REPO / "docs" / "results" / "noise"
PFAS = (1e-2, 1e-3)


def run(geoms, noises, count, log=print):
    rows = []
    for geom in geoms:
        cfg = crpfb.Config.best(geom)
        thr = {p: crpfb.threshold_lookup(cfg, p, 1.0, method="auto") for p in PFAS}
        det = crpfb.Detector(cfg, threshold=thr[PFAS[0]])
        det.set_threads(1)
        for nz in noises:
            rng = np.random.default_rng([2028, zlib.crc32(f"{geom}/{nz}".encode())])
            m = np.empty(count)
            for i in range(count):
                z = noise_samples(rng, cfg.window_length, NOISES[nz]) * 10 ** rng.uniform(-3, 3)
                m[i] = det.metric(z)
            row = dict(geometry=geom, noise=nz, windows=count,
                       threshold={str(p): thr[p] for p in PFAS},
                       realised={str(p): float(np.mean(m > thr[p])) for p in PFAS})
            rows.append(row)
            log(f"{geom} {nz}: " + ", ".join(
                f"nominal {p:g}: {row['realised'][str(p)]:.2e}" for p in PFAS))
    return rows


def write(rows):
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "table_pfa.json").write_text(json.dumps(rows, indent=1))
    lines = ["# The best presets' table thresholds on fresh noise", "",
             "Realised false-alarm rate at the threshold the tools take from the table "
             "(`crpfb_threshold_lookup(cfg, 1.0, pfa, CRPFB_THRESHOLD_AUTO)`: for the adaptive front end "
             "the largest of the Gaussian and CGG(0.5) entries, empirical at 1e-2 and 1e-3), "
             "on noise-only windows the table never saw, "
             "each at a random power (10^±3). Standard error of a rate p on n windows: "
             "sqrt(p (1 - p) / n). Produced by `python3 tools/research/table_pfa.py`.", "",
             "| geometry | noise | windows | nominal 1e-2 | ratio | nominal 1e-3 | ratio |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        a, b = r["realised"]["0.01"], r["realised"]["0.001"]
        lines.append(f"| {r['geometry']} | {r['noise']} | {r['windows']} | {a:.2e} | {a / 1e-2:.2f} | "
                     f"{b:.2e} | {b / 1e-3:.2f} |")
    (OUT / "table_pfa.md").write_text("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--geometries", default="sim1,sim2,sim3")
    ap.add_argument("--noises", default="gauss,cgg0.7,cgg0.5,cgg0.3,impulsive")
    ap.add_argument("--windows", type=int, default=20000)
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    rows = run(a.geometries.split(","), a.noises.split(","), a.windows)
    if not a.no_write:
        write(rows)


if __name__ == "__main__":
    main()
