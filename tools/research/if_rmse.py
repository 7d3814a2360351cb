"""IF RMSE of the best detector (crpfb_config_best_sim2, whose track is the
follow-up's refined model) against the paper's CRPFB (crpfb_config_sim2) on
sim2's s1 chirps (T = 1 s, b = 0.6) in CGG(0.5) noise, the same windows for
both. The bank winner inside the best detector (its least-cost filter, the
track the best detector output before the follow-up gave it) is a third
column.

RMSE = sqrt(mean over signals and samples of (f - f_hat)^2), Hz (as
docs/results/fig12_rmse_vs_N_M.md). The windows of SNR s are drawn from the
seed (--seed, s), so every detector and every run sees the same ones.

    nice -n 10 python3 tools/research/if_rmse.py --signals 500
    nice -n 10 python3 tools/research/if_rmse.py --signals 50 --snrs -10 --no-write

Results: docs/results/best/if_rmse.{json,md,png}.
"""

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))

import crpfb  # noqa: E402
from crpfb import signals  # noqa: E402

OUT = REPO / "docs" / "results" / "best"
NOISE_SHAPE = 0.5  # the paper's CGG(0.5)


def cpu_name():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def rmse_row(det, bank_det, snr, n, seed):
    """Squared errors summed per signal for the best detector, its bank
    winner and the paper's CRPFB, on n windows of SNR snr."""
    rng = np.random.default_rng([seed, int(round(10 * (snr + 100)))])
    out = {"best": np.empty(n), "bank_winner": np.empty(n), "paper": np.empty(n)}
    L = 32
    tau = np.arange(L) / 512.0
    for i in range(n):
        s, f = signals.s1(rng, 1.0, snr, b=0.6)
        z = s + signals.cgg_noise(rng, s.size, shape=NOISE_SHAPE)
        rb = det.process(z)
        rp = bank_det.process(z)
        costs = det.filter_costs(0)
        fk, ck = det.filter_trajectory(0, int(np.argmin(costs)))  # lowest index on ties
        bank = (fk.astype(float)[:, None] + ck.astype(float)[:, None] * tau).ravel()
        out["best"][i] = np.mean((rb.if_curve.astype(float) - f) ** 2)
        out["bank_winner"][i] = np.mean((bank - f) ** 2)
        out["paper"][i] = np.mean((rp.if_curve.astype(float) - f) ** 2)
    return out


def summarise(mse):
    per = np.sqrt(mse)
    return {"rmse": float(np.sqrt(np.mean(mse))), "median": float(np.median(per)),
            "p90": float(np.quantile(per, 0.9))}


def bootstrap_ratio(a, b, seed, reps=2000):
    """95 % interval of RMSE(a) / RMSE(b) over paired resamples of the signals."""
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, a.size, size=(reps, a.size))
    r = np.sqrt(a[idx].mean(axis=1) / b[idx].mean(axis=1))
    return [float(np.quantile(r, 0.025)), float(np.quantile(r, 0.975))]


def write(results, args, seconds):
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "if_rmse.json").write_text(json.dumps(results, indent=1) + "\n")
    rows = []
    for r in results["points"]:
        b, w, p = r["best"], r["bank_winner"], r["paper"]
        lo, hi = r["best_over_paper_95"]
        rows.append(f"| {r['snr']:g} | {b['rmse']:.2f} | {w['rmse']:.2f} | {p['rmse']:.2f} | "
                    f"{b['rmse'] / p['rmse']:.2f} [{lo:.2f}, {hi:.2f}] | {b['median']:.2f} | "
                    f"{p['median']:.2f} | {r['best_better']:.2f} | "
                    f"{'yes' if b['rmse'] <= p['rmse'] else '**no**'} |")
    met = all(r["best"]["rmse"] <= r["paper"]["rmse"] for r in results["points"])
    md = f"""# IF RMSE: the best detector against the paper's CRPFB

sim2 geometry, s1 chirps (T = 1 s, b = 0.6, a1..a4 ~ U[-20, 20]) in CGG(0.5) noise (the paper's),
{args.signals} signals per SNR, the same windows for every detector. RMSE = sqrt(mean over signals
and samples of (f - f_hat)^2), Hz; f_hat is the result's IF curve (`crpfb_track_ifreq`).

- **best**: `crpfb_config_best_sim2()` (`crpfb.Config.best("sim2")`): adaptive front end, the
  paper's bank, the coherent follow-up; its track is the winning candidate's refined model
  (docs/algorithm.md, "Coherent follow-up", **Track**).
- **bank winner**: the least-cost filter of the same detector's bank (the track the best
  detector returned before the follow-up gave it the refined model).
- **paper**: `crpfb_config_sim2()` (`crpfb.Config.sim2()`), the paper's CRPFB (M = 2000, N = 1).

| SNR (dB) | best | bank winner | paper | best / paper [95 %] | best median | paper median | P(best < paper) | best ≤ paper |
|---|---|---|---|---|---|---|---|---|
{chr(10).join(rows)}

Median: of the per-signal RMSE. P(best < paper): the fraction of signals whose per-signal RMSE is
smaller with the best detector. The interval is a paired bootstrap over signals (2,000 resamples).

**Target** (best ≤ paper at every SNR): {'met' if met else '**not met**'}.

Reading: at the low SNRs the RMSE is carried by the few windows whose candidates follow noise
(compare the medians); at the high ones the refined track levels off near 0.3 Hz (median), the
resolution of the follow-up's grid: the cubic's curvature comes from the half-second spans'
slopes, in steps of 4 Hz/s (0.59 Hz RMS on a noiseless chirp, `tests/unit/test_followup.c`).
The track changes nothing in the statistic: Ψ, thresholds and Pd are those of the best detector.

![IF RMSE against SNR](if_rmse.png)

Command: `nice -n 10 python3 tools/research/if_rmse.py --signals {args.signals}` (seed {args.seed});
{seconds:.0f} s on {results['cpu']} ({os.cpu_count()} cores, shared with other jobs), one thread
per detector.
"""
    (OUT / "if_rmse.md").write_text(md)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    snr = [r["snr"] for r in results["points"]]
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, label, st in (("paper", "paper's CRPFB (sim2)", "o-"),
                           ("bank_winner", "best: bank winner", "s--"),
                           ("best", "best: refined track", "^-")):
        ax.semilogy(snr, [r[key]["rmse"] for r in results["points"]], st, label=label)
    ax.set_xlabel("SNR (dB)")
    ax.set_ylabel("IF RMSE (Hz)")
    ax.set_title(f"sim2, s1 in CGG(0.5) noise, {args.signals} signals per point")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(OUT / "if_rmse.png", dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--signals", type=int, default=500, help="signals per SNR")
    ap.add_argument("--snrs", type=float, nargs="+", default=[-12, -11, -10, -9, -8, -7])
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--no-write", action="store_true", help="print only")
    args = ap.parse_args()
    try:
        os.nice(10)
    except OSError:
        pass
    best = crpfb.Detector(crpfb.Config.best("sim2"), threshold=np.inf)
    paper = crpfb.Detector(crpfb.Config.sim2(), threshold=np.inf)
    t0 = time.time()
    points = []
    for snr in args.snrs:
        mse = rmse_row(best, paper, snr, args.signals, args.seed)
        pt = {"snr": snr, "signals": args.signals}
        for k in mse:
            pt[k] = summarise(mse[k])
        pt["best_over_paper_95"] = bootstrap_ratio(mse["best"], mse["paper"], args.seed)
        pt["best_better"] = float(np.mean(mse["best"] < mse["paper"]))
        points.append(pt)
        print(f"SNR {snr:6.1f} dB: best {pt['best']['rmse']:.3f}  bank winner "
              f"{pt['bank_winner']['rmse']:.3f}  paper {pt['paper']['rmse']:.3f} Hz  "
              f"(medians {pt['best']['median']:.3f} / {pt['paper']['median']:.3f}; "
              f"{time.time() - t0:.0f} s)", flush=True)
    seconds = time.time() - t0
    results = {"signals": args.signals, "seed": args.seed, "noise": f"cgg({NOISE_SHAPE})",
               "cpu": cpu_name(), "seconds": seconds, "library": str(crpfb.library().path),
               "points": points}
    if not args.no_write:
        write(results, args, seconds)


if __name__ == "__main__":
    main()
