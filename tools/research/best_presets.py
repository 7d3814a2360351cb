"""The best presets (crpfb_config_best_sim1/2/3) against the paper's CRPFB on
each geometry's own signal (sim1: s1, T = 0.5 s; sim2: s1, T = 1 s; sim3:
s2, T = 1 s), in several noises, at P_fa = 1e-3.

Two thresholds per detector and noise: the tail estimate
(crpfb_threshold_tail) from --h0-cal noise-only windows of that noise (what
calibration on the data would give), and the table's (crpfb_threshold_lookup,
CRPFB_THRESHOLD_AUTO, as the tools take it) where the table has one; the realised P_fa of both is counted
on --h0-check other noise-only windows. Pd at the calibrated threshold on
--h1 signals per point; the same windows for every detector. "best-known" is
the best preset told the noise power (front_end_known_power=1; the windows
are at unit power, the power it is told, as a stream's floor would tell it),
at the scale-free entry (its linear windows mapped onto it). Pd at both
thresholds.

    python3 tools/research/best_presets.py --h1 1000
    python3 tools/research/best_presets.py --geometries sim2 --noises gauss --snrs sim2=-12

Results: docs/results/noise/best_presets.{json,md}.
"""

import argparse
import json
import math
import sys
import zlib
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))
sys.path.insert(0, str(REPO / "tools" / "research"))

import crpfb  # noqa: E402
from crpfb import signals  # noqa: E402
from bench import noise_samples, tail_threshold, NOISES  # noqa: E402

OUT = REPO / "docs" / "results" / "noise"
PFA = 1e-3
# (signal, T) and the SNRs around the paper's CRPFB's Pd = 0.5 in CGG(0.5) (docs/results/detection.md)
GEOMETRY = {"sim1": ("s1", 0.5, [-12, -11]), "sim2": ("s1", 1.0, [-14, -13, -12]),
            "sim3": ("s2", 1.0, [-14, -13])}


def seed_of(*parts):
    return [2027] + [zlib.crc32(p.encode()) if isinstance(p, str) else int(p) for p in parts]


def signal(geom, rng, snr):
    kind, T, _ = GEOMETRY[geom]
    if kind == "s1":
        return signals.s1(rng, T, snr, b=0.6)[0]
    return signals.s2(rng, T, snr)[0]


def windows(geom, n, count, seed, shape, snr=None):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        z = noise_samples(rng, n, shape)
        if snr is not None:
            z = z + signal(geom, rng, snr)
        yield z


def table(cfg):
    try:
        return crpfb.threshold_lookup(cfg, PFA, 1.0, method="auto")  # as the tools
    except crpfb.CrpfbError:
        return None


def run(geoms, noises, h0_cal, h0_check, h1, snrs, log=print):
    out = dict(pfa=PFA, h0_cal=h0_cal, h0_check=h0_check, h1=h1, rows=[])
    for geom in geoms:
        cfgs = {"paper": getattr(crpfb.Config, geom)(), "best": crpfb.Config.best(geom),
                "best-known": crpfb.Config.best(geom, front_end_known_power=1)}
        dets = {k: crpfb.Detector(c) for k, c in cfgs.items()}
        for d in dets.values():
            d.set_threads(1)
        n = cfgs["paper"].window_length
        for nz in noises:
            shape = NOISES[nz]
            h0 = {k: ([], []) for k in dets}
            for part, count in ((0, h0_cal), (1, h0_check)):
                for z in windows(geom, n, count, seed_of(geom, nz, part), shape):
                    for k, d in dets.items():
                        h0[k][part].append(d.metric(z))
            for k, d in dets.items():
                cal, chk = np.array(h0[k][0]), np.array(h0[k][1])
                thr, tab = tail_threshold(cal, PFA), table(cfgs[k])
                row = dict(geometry=geom, noise=nz, detector=k, threshold=thr,
                           realised_pfa=float(np.mean(chk > thr)), table_threshold=tab,
                           table_realised_pfa=None if tab is None else float(np.mean(chk > tab)),
                           pd={}, pd_table={})
                for snr in snrs[geom]:
                    v = [d.metric(z) for z in windows(geom, n, h1, seed_of(geom, nz, 100 + snr),
                                                      shape, snr)]
                    row["pd"][str(snr)] = float(np.mean(np.array(v) > thr))
                    if tab is not None:
                        row["pd_table"][str(snr)] = float(np.mean(np.array(v) > tab))
                out["rows"].append(row)
                log(f"{geom} {nz} {k}: threshold {thr:.2f} (P_fa {row['realised_pfa']:.1e}), "
                    f"table {tab if tab is None else round(tab, 2)} "
                    f"(P_fa {row['table_realised_pfa']}), Pd {row['pd']}")
    return out


def write(out):
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "best_presets.json").write_text(json.dumps(out, indent=1))
    se = 0.5 / math.sqrt(out["h1"])
    lines = ["# The best presets against the paper's CRPFB", "",
             f"P_fa = {PFA:g}. Threshold by the tail estimator on {out['h0_cal']} noise-only windows "
             f"of each noise; realised rates on {out['h0_check']} other ones (for the table's "
             f"threshold too, as the tools take it: the paper's Gaussian GEV entry, the best "
             f"presets' shape-family entry, best-known the same; the 10^5-window checks are table_pfa.md and "
             f"table_pfa_known.md); `best-known` is the best preset told the noise power "
             f"(`front_end_known_power=1`, unit-power windows, at the scale-free entry with its linear windows mapped onto it); Pd at the calibrated threshold and at the table's; {out['h1']} signals per point (standard "
             f"error of Pd at most {se:.3f}). sim1: s1, T = 0.5 s; sim2: s1, T = 1 s; sim3: s2, "
             "T = 1 s. Produced by `python3 tools/research/best_presets.py`.", "",
             "| geometry | noise | detector | realised P_fa | Pd | table threshold: realised P_fa "
             "| Pd at the table threshold |",
             "|---|---|---|---|---|---|---|"]
    for r in out["rows"]:
        tab = "no entry" if r["table_threshold"] is None else f"{r['table_realised_pfa']:.1e}"
        pd = ", ".join(f"{s} dB: {p:.3f}" for s, p in r["pd"].items())
        pdt = ", ".join(f"{s} dB: {p:.3f}" for s, p in r.get("pd_table", {}).items()) or "—"
        lines.append(f"| {r['geometry']} | {r['noise']} | {r['detector']} | "
                     f"{r['realised_pfa']:.1e} | {pd} | {tab} | {pdt} |")
    (OUT / "best_presets.md").write_text("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--geometries", default="sim1,sim2,sim3")
    ap.add_argument("--noises", default="gauss,cgg0.5")
    ap.add_argument("--snrs", default="", help="e.g. sim1=-12/-11,sim3=-13")
    ap.add_argument("--h0-cal", type=int, default=3000)
    ap.add_argument("--h0-check", type=int, default=3000)
    ap.add_argument("--h1", type=int, default=500)
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    snrs = {g: v[2] for g, v in GEOMETRY.items()}
    for part in filter(None, a.snrs.split(",")):
        g, v = part.split("=")
        snrs[g] = [int(x) for x in v.split("/")]
    out = run(a.geometries.split(","), a.noises.split(","), a.h0_cal, a.h0_check, a.h1, snrs)
    if not a.no_write:
        write(out)


if __name__ == "__main__":
    main()
