"""Noise normalisation of the stream layer: Pd cost and realised false alarms.

sim2 (M = 2000) in CGG(0.5) noise, thresholds of the table's sim2/cgg0.5
entry (made on unit-power noise), streams at the default hop (a quarter
window) through crpfb.Stream, for the three normalisers of crpfb_stream.h:
none, energy (Psi over the window's energy per sample) and floor (a running
per-channel noise floor that windows with detections do not move).

- Pd: a stream in which every 4 s (16 windows) a 1 s s1 chirp (SPEC section 7)
  starts; the window aligned with the chirp is the H1 window. Threshold for
  P_fa 1e-3. At -11 and -12 dB per sample, unit noise power.
- Realised P_fa: noise-only streams of WINDOWS windows with the noise power
  scaled by 10^-3, 1, 10^3, and one drifting by 10 dB (1 -> 10) across the
  stream; the rate of metrics above the table's thresholds for 1e-2 and
  1e-3 (the floor run with the 1e-3 threshold).

    python3 tools/paper/normalise.py [--windows 10000] [--signals 500]
        -> docs/results/normalise.{json,md,png}
"""

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))

import crpfb  # noqa: E402
from crpfb import signals  # noqa: E402

RESULTS = REPO / "docs" / "results"
MODES = ("none", "energy", "floor")
SHAPE = 0.5
W, HOP, PERIOD = 512, 128, 16 * 128  # a chirp every 16 windows


def _run(cfg, mode, threshold, chunks):
    s = crpfb.Stream(cfg, hop=HOP, normalise=mode, threshold=threshold)
    out = []
    for c in chunks:
        out.extend(s.push(c))
    return out


def noise_stream(rng, windows, db_start, db_end):
    """Chunks of CGG noise whose power goes from db_start to db_end dB."""
    n = W + (windows - 1) * HOP
    done = 0
    while done < n:
        m = min(65536, n - done)
        db = db_start + (db_end - db_start) * (done + np.arange(m)) / max(n - 1, 1)
        yield signals.cgg_noise(rng, m, SHAPE) * 10 ** (db / 20)
        done += m


def pfa_row(cfg, mode, thr2, thr3, windows, db_start, db_end, seed):
    rng = np.random.default_rng(seed)
    got = _run(cfg, mode, thr3, noise_stream(rng, windows, db_start, db_end))
    m = np.array([w.metric for w in got])
    return dict(mode=mode, power_db=[db_start, db_end], windows=int(m.size),
                pfa_1e2=float(np.mean(m > thr2)), pfa_1e3=float(np.mean(m > thr3)))


def pd_row(cfg, mode, thr3, snr, signals_n, seed):
    rng = np.random.default_rng(seed)

    def chunks():
        for _ in range(signals_n):
            z = signals.cgg_noise(rng, PERIOD, SHAPE)
            s, _ = signals.s1(rng, 1.0, snr)
            z[:W] += s
            yield z
        yield signals.cgg_noise(rng, W, SHAPE)

    got = _run(cfg, mode, thr3, chunks())
    h1 = [w for w in got if w.start % PERIOD == 0]
    h0 = [w for w in got if W <= w.start % PERIOD <= PERIOD - W]
    return dict(mode=mode, snr_db=snr, signals=len(h1), pd=float(np.mean([w.detected for w in h1])),
                h0_windows=len(h0), pfa=float(np.mean([w.detected for w in h0])))


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    labels = ["power 1e-3", "power 1", "power 1e3", "drift 0 -> 10 dB"]
    x = np.arange(len(labels))
    for i, mode in enumerate(MODES):
        v = [r["pfa_1e2"] for r in rows if r["mode"] == mode]
        ax.bar(x + (i - 1) * 0.27, np.maximum(v, 1e-5), 0.27, label=mode)
    ax.axhline(1e-2, color="k", lw=0.8, ls="--", label="nominal 1e-2")
    ax.set_yscale("log")
    ax.set_ylim(1e-5, 1.5)
    ax.set_xticks(x, labels)
    ax.set_ylabel("realised false-alarm rate")
    ax.set_title("sim2, CGG(0.5) noise, table threshold for P_fa 1e-2")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--windows", type=int, default=10000, help="noise-only windows per stream")
    p.add_argument("--signals", type=int, default=500, help="chirps per SNR and normaliser")
    a = p.parse_args()
    t0 = time.time()
    cfg = crpfb.Config.sim2()
    thr2 = crpfb.threshold_lookup(cfg, 1e-2, SHAPE)
    thr3 = crpfb.threshold_lookup(cfg, 1e-3, SHAPE)
    pfa_rows, pd_rows = [], []
    for mode in MODES:
        for k, (d0, d1) in enumerate([(-30, -30), (0, 0), (30, 30), (0, 10)]):
            pfa_rows.append(pfa_row(cfg, mode, thr2, thr3, a.windows, d0, d1, 10 + k))
        for snr in (-11, -12):
            pd_rows.append(pd_row(cfg, mode, thr3, snr, a.signals, 100 + snr))
        print(mode, pfa_rows[-4:], pd_rows[-2:], file=sys.stderr)
    out = dict(config="sim2", noise="cgg0.5", hop=HOP, thresholds={"1e-2": thr2, "1e-3": thr3},
               windows=a.windows, signals=a.signals, pfa=pfa_rows, pd=pd_rows,
               seconds=round(time.time() - t0))
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "normalise.json").write_text(json.dumps(out, indent=1) + "\n")
    lines = ["# Noise normalisation of the stream layer", "",
             f"`python3 tools/paper/normalise.py --windows {a.windows} --signals {a.signals}`: "
             f"sim2, CGG(0.5) noise, hop {HOP}, table thresholds {thr2:.3f} (P_fa 1e-2) and "
             f"{thr3:.3f} (1e-3).", "",
             "Realised false-alarm rate (noise only, " + f"{a.windows} windows per cell):", "",
             "| normaliser | power 1e-3 | power 1 | power 1e3 | drift 0 -> 10 dB |", "|---|---|---|---|---|"]
    for mode in MODES:
        r = [x for x in pfa_rows if x["mode"] == mode]
        lines.append(f"| {mode} | " + " | ".join(f"{x['pfa_1e2']:.2e} / {x['pfa_1e3']:.1e}"
                                                   for x in r) + " |")
    lines += ["", "(each cell: rate at the 1e-2 threshold / at the 1e-3 threshold)", "",
              f"Pd at the 1e-3 threshold, unit noise power ({a.signals} s1 chirps per cell):", "",
              "| normaliser | -11 dB | -12 dB |", "|---|---|---|"]
    for mode in MODES:
        r = {x["snr_db"]: x for x in pd_rows if x["mode"] == mode}
        lines.append(f"| {mode} | {r[-11]['pd']:.3f} | {r[-12]['pd']:.3f} |")
    (RESULTS / "normalise.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    plot(pfa_rows, RESULTS / "normalise_pfa.png")


if __name__ == "__main__":
    sys.exit(main())
