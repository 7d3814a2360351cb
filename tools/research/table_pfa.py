"""Realised false-alarm rates of the best presets at their table thresholds
(crpfb_threshold_lookup with CRPFB_THRESHOLD_AUTO, nominal 1e-2 and 1e-3) on fresh
noise-only windows of several noises at random powers: the thresholds are to
hold without calibration whatever the noise. The i.i.d. noises go window by
window through a Detector; the coloured and tonal backgrounds (AR(1) pole 0.9,
white noise plus a constant tone 10 dB above it) as one stream through
crpfb.Stream with whitening (order 8), as crpfb-detect --whiten 8 runs them.

    python3 tools/research/table_pfa.py --windows 100000 --jobs 2
    python3 tools/research/table_pfa.py --geometries sim2 --noises gauss --windows 2000 --no-write

--known: the presets told the noise power (front_end_known_power=1) and their
own entries; every noise then runs as a stream with the floor normaliser (the
power the front end is told is the floor).

Results: docs/results/noise/table_pfa.{json,md,png}, with --known
table_pfa_known.{json,md,png} (--from-json rewrites them from the JSON).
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
from whiten import TONE_F, ar1, tones, white  # noqa: E402

OUT = REPO / "docs" / "results" / "noise"
PFAS = (1e-2, 1e-3)


STREAMS = {"ar1-0.9": lambda rng, n: ar1(rng, n, 0.9),
           "tone10": lambda rng, n: white(rng, n) + tones(rng, n, (TONE_F,), 10.0)}
WHITEN_ORDER = 8
BAND = {1e-2: (0.8, 1.2), 1e-3: (0.7, 1.3)}


def preset(geom, known=False, **kw):
    return crpfb.Config.best(geom, **(dict(kw, front_end_known_power=1) if known else kw))


def cell(geom, nz, count, known=False):
    """Metrics of `count` noise-only windows of one geometry and noise."""
    rng = np.random.default_rng([2028, zlib.crc32(f"{geom}/{nz}".encode())])
    if nz in STREAMS or known:
        cfg = preset(geom, known, **(dict(whiten_order=WHITEN_ORDER) if nz in STREAMS else {}))
        W = cfg.window_length
        s = crpfb.Stream(cfg, hop=W, threshold=1e30)
        scale, m = 10 ** rng.uniform(-3, 3), []
        make = STREAMS.get(nz) or (lambda rng, n: noise_samples(rng, n, NOISES[nz]))
        for k in range(0, count, 5000):   # in pieces (the stream keeps its state between them)
            m += [w.metric for w in s.push(make(rng, min(5000, count - k) * W) * scale)]
        return np.array(m)
    cfg = crpfb.Config.best(geom)
    det = crpfb.Detector(cfg, threshold=1e30)
    det.set_threads(1)
    m = np.empty(count)
    for i in range(count):
        z = noise_samples(rng, cfg.window_length, NOISES[nz]) * 10 ** rng.uniform(-3, 3)
        m[i] = det.metric(z)
    return m


def run(geoms, noises, count, jobs=1, log=print, known=False):
    from concurrent.futures import ProcessPoolExecutor
    cells = [(g, nz) for g in geoms for nz in noises]
    with ProcessPoolExecutor(jobs) as ex:
        futs = [ex.submit(cell, g, nz, count, known) for g, nz in cells]
        rows = []
        for (geom, nz), f in zip(cells, futs):
            m = f.result()
            cfg = preset(geom, known)
            thr = {p: crpfb.threshold_lookup(cfg, p, 1.0, method="auto") for p in PFAS}
            row = dict(geometry=geom, noise=nz, windows=len(m),
                       threshold={str(p): thr[p] for p in PFAS},
                       realised={str(p): float(np.mean(m > thr[p])) for p in PFAS})
            rows.append(row)
            log(f"{geom} {nz}: " + ", ".join(
                f"nominal {p:g}: {row['realised'][str(p)]:.2e}" for p in PFAS), flush=True)
    return rows


KNOWN_TEXT = ("**Told the noise power** (`--known`): the presets with "
              "`front_end_known_power=1` at the scale-free entries (`best-simN/mix`: the windows "
              "that go linear have their metric mapped onto those entries' noise-only mean "
              "and sd, `front_end.h0_mean` and `h0_sd`), every "
              "noise as one stream through `crpfb.Stream` with the floor normaliser (hop = "
              "window), which tells the front end the floor; the coloured and tonal "
              "backgrounds with whitening as below; the i.i.d. noises too run as streams, not "
              "window by window as the next paragraph says of the scale-free run. ")


def name(known):
    return "table_pfa_known" if known else "table_pfa"


def write(rows, known=False):
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / f"{name(known)}.json").write_text(json.dumps(rows, indent=1))
    lines = ["# The best presets' table thresholds on fresh noise"
             + (", told the noise power" if known else ""), "",
             KNOWN_TEXT if known else "",
             "Realised false-alarm rate at the threshold the tools take from the table "
             "(`crpfb_threshold_lookup(cfg, 1.0, pfa, CRPFB_THRESHOLD_AUTO)`: for the adaptive "
             "front end the entry made on the shape family `crpfb_noise_cgg_mix`, empirical at "
             "1e-2 and 1e-3), on noise-only windows the table never saw, each noise at a random "
             "power (10^±3). The i.i.d. noises (`gauss`, `cgg0.7`, `cgg0.5`, `cgg0.3`, "
             "`impulsive`: 1 % of the samples 20 dB up) go window by window through a Detector; "
             f"`ar1-0.9` (AR(1) Gaussian, pole 0.9) and `tone10` (white noise plus a constant tone "
             f"{TONE_F} Hz, 10 dB above it) as one stream each through `crpfb.Stream` with "
             f"whitening of order {WHITEN_ORDER} (hop = window), as `crpfb-detect --whiten "
             f"{WHITEN_ORDER}` runs them. Band: 0.8–1.2 × nominal at 1e-2, 0.7–1.3 at 1e-3 (a "
             "star marks a cell outside). Standard error of a rate p on n windows: "
             "sqrt(p (1 - p) / n), 10 % of 1e-3 on 10^5. Produced by "
             f"`python3 tools/research/table_pfa.py{' --known' if known else ''}`.", "",
             f"![Realised over nominal rate per cell, with the bands]({name(known)}.png)", "",
             "| geometry | noise | windows | nominal 1e-2 | ratio | nominal 1e-3 | ratio |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        cells = []
        for p in PFAS:
            v = r["realised"][str(p)]
            lo, hi = BAND[p]
            cells += [f"{v:.2e}", f"{v / p:.2f}" + ("" if lo <= v / p <= hi else " *")]
        lines.append(f"| {r['geometry']} | {r['noise']} | {r['windows']} | " + " | ".join(cells) + " |")
    (OUT / f"{name(known)}.md").write_text("\n".join(lines) + "\n")


def plot(rows, known=False):
    """Realised / nominal per cell, both nominal rates, with the bands."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    geoms = list(dict.fromkeys(r["geometry"] for r in rows))
    noises = list(dict.fromkeys(r["noise"] for r in rows))
    width = 0.8 / len(geoms)
    for ax, p in zip(axes, PFAS):
        for g, geom in enumerate(geoms):
            x, y, e = [], [], []
            for k, nz in enumerate(noises):
                r = next((r for r in rows if r["geometry"] == geom and r["noise"] == nz), None)
                if r is None:
                    continue
                v = r["realised"][str(p)]
                x.append(k + (g - (len(geoms) - 1) / 2) * width)
                y.append(v / p)
                e.append((v * (1 - v) / r["windows"]) ** 0.5 / p)
            ax.bar(x, y, width, yerr=e, capsize=2, label=geom)
        lo, hi = BAND[p]
        ax.axhspan(lo, hi, color="0.9", zorder=0)
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_xticks(range(len(noises)))
        ax.set_xticklabels(noises, rotation=30)
        ax.set_title(f"nominal {p:g}: band {lo}-{hi} x")
    axes[0].set_ylabel("realised / nominal P_fa (± 1 s.e.)")
    axes[1].legend(loc="lower right")
    fig.suptitle("Best presets at their table thresholds (shape family's entry"
                 + (", told the floor" if known else "") + "), fresh noise-only windows")
    fig.tight_layout()
    fig.savefig(OUT / f"{name(known)}.png", dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--geometries", default="sim1,sim2,sim3")
    ap.add_argument("--noises", default="gauss,cgg0.7,cgg0.5,cgg0.3,impulsive,ar1-0.9,tone10")
    ap.add_argument("--windows", type=int, default=100000)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--known", action="store_true",
                    help="the presets told the noise power, every noise as a stream")
    ap.add_argument("--from-json", action="store_true",
                    help="write table_pfa.md and .png from table_pfa.json (no runs)")
    a = ap.parse_args()
    if a.from_json:
        rows = json.loads((OUT / f"{name(a.known)}.json").read_text())
        write(rows, a.known)
        return plot(rows, a.known)
    rows = run(a.geometries.split(","), a.noises.split(","), a.windows, a.jobs, known=a.known)
    if not a.no_write:
        write(rows, a.known)
        plot(rows, a.known)


if __name__ == "__main__":
    main()
