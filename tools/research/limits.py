"""The physical limit: Pd of detectors that know each signal's true phase
(bench.py's clairvoyant-coherent and clairvoyant-subinterval), on every
family and noise of the bench, with the exact law for the Gaussian as the
independent check.

    python3 tools/research/limits.py                       # the run behind limits.md
    python3 tools/research/limits.py --h0 4000 --h1 300    # smaller

The run is bench.run itself (same windows as every bench result at equal SNR
and signal count), SNRs -17..-10 dB; half the H0 windows calibrate the tail
threshold, the other half count its realised rate, and the table uses the
equal-P_fa view (the empirical 1e-3 quantile of all the H0 windows).
Writes docs/results/beyond/bench_limits.{json,md,png} and limits.{md,png}.
"""

import argparse
import json
import math
import platform
import sys
import time
from pathlib import Path

import numpy as np
from scipy import stats

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench  # noqa: E402

SNRS = list(range(-17, -9))
DETS = ("clairvoyant-coherent", "clairvoyant-subinterval")
NOISE_NAMES = {"gauss": "Gaussian", "cgg0.5": "CGG(0.5)", "cgg0.3": "CGG(0.3)",
               "cgg0.7": "CGG(0.7)", "impulsive": "impulsive"}
FRONT = {"gauss": "identity", "cgg0.5": "phase", "cgg0.3": "phase", "cgg0.7": "shape 0.7",
         "impulsive": "phase"}
# The figures this reproduces (s1, P_fa 1e-3, 20,000 H0 windows, 1,000 signals), -17..-12 dB.
GIVEN = {("cgg0.5", "clairvoyant-coherent"): [0.96, 1.00, 1.00, 1.00, 1.00, 1.00],
         ("cgg0.5", "clairvoyant-subinterval"): [0.45, 0.66, 0.84, 0.94, 0.99, 1.00],
         ("gauss", "clairvoyant-coherent"): [0.78, 0.91, 0.96, 1.00, 1.00, 1.00],
         ("gauss", "clairvoyant-subinterval"): [0.21, 0.32, 0.48, 0.74, 0.90, 0.98]}


def exact_gauss(mode, snr_db, b, pfa=bench.PFA, n=bench.N, sub=32):
    """Exact Pd in complex Gaussian noise of unit power for s1 with modulation
    depth b (amplitude a (1 + b cos 12 pi t), a^2 (1 + b^2/2) = SNR): after
    dechirping by the true phase the signal is the real amplitude profile, so
    the coherent statistic / n is |mu + CN(0, 1)|^2 (Rician) and the
    subinterval one the sum of K such terms (noncentral chi-square, 2K
    degrees of freedom in units of 1/2); the threshold is the exact
    exponential / Gamma(K) quantile."""
    t = np.arange(n) / bench.FS
    amp = math.sqrt(10 ** (snr_db / 10) / (1 + b * b / 2)) * (1 + b * np.cos(12 * np.pi * t))
    if mode == "coherent":
        lam, dof, thr = amp.sum() ** 2 / n, 2, -math.log(pfa)
    else:
        k = n // sub
        lam, dof, thr = np.sum(amp.reshape(k, sub).sum(axis=1) ** 2) / sub, 2 * k, \
            stats.gamma.isf(pfa, k)
    return float(stats.ncx2.sf(2 * thr, dof, 2 * lam))


def exact_threshold(mode, pfa=bench.PFA, n=bench.N, sub=32):
    """The H0 quantile in Gaussian noise: n Exp(1) (coherent), Gamma(K, 1) (subinterval)."""
    return n * -math.log(pfa) if mode == "coherent" else float(stats.gamma.isf(pfa, n // sub))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--h0", type=int, default=20000, help="H0 windows per noise (half calibrate)")
    ap.add_argument("--h1", type=int, default=1000)
    ap.add_argument("--noises", default="gauss,cgg0.5,cgg0.3,cgg0.7,impulsive")
    ap.add_argument("--families", default=",".join(bench.FAMILIES))
    a = ap.parse_args()
    noises, fams = a.noises.split(","), a.families.split(",")
    dets = {k: bench.make_detector(k) for k in DETS}
    t0, c0 = time.perf_counter(), time.process_time()
    out = bench.run(dets, fams, noises, SNRS, a.h0 // 2, a.h0 - a.h0 // 2, a.h1)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    out["run"] = dict(wall_s=wall, cpu_s=cpu, cpu=_cpu(), python=platform.python_version(),
                      numpy=np.__version__)
    bench.write(out, "limits")
    write_md(out, a)
    plot(out)


def _cpu():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _pooled(out, nz, k, fam):
    return out["detectors"][k]["noise"][nz]["pd_pooled"][fam]


def write_md(out, a):
    snrs, n0, h1 = out["snrs"], out["h0_cal"] + out["h0_check"], out["h1"]
    cols = " | ".join(f"{s:+d}" for s in snrs)
    run = out["run"]
    L = ["# The physical limit: detectors that know the true phase", "",
         "Pd at P_fa = 10^-3 of two clairvoyant detectors on sim2's window (T = 1 s, 512 Hz, "
         "K = 16 subintervals of L = 32 samples). Both know the true phase φ_n of the signal in "
         "each window (its IF, integrated; `np.angle` of the clean signal, fading included) and "
         "put the samples through the front end matched to the noise (the library's, modelled "
         "by `crpfb.reference.front_end`: the phase for CGG(0.5), CGG(0.3) and the impulsive "
         "noise, shape 0.7 for CGG(0.7), identity for the Gaussian), as the bench's best "
         "detector does:", "",
         "- **coherent over the window**: |Σ_n y_n e^{−jφ_n}|², the whole second integrated "
         "coherently;",
         "- **per subinterval**: Σ_k |Σ_{n∈k} y_n e^{−jφ_n}|² / L, the bank's statistic Ψ on "
         "the true track (the best any CRPFB can do without the follow-up).", "",
         f"Thresholds: the empirical 10^-3 quantile of {n0:,} noise-only windows per noise "
         "(each with the phase of a random s1 signal; for circular i.i.d. noise the H0 law does "
         "not depend on the phase, so one threshold serves every family); "
         f"{h1:,} signals per point (standard error of a Pd ≤ {0.5 / math.sqrt(h1):.3f}). "
         "These are `bench.py`'s detectors `clairvoyant-coherent` and `clairvoyant-subinterval` "
         "run by `bench.run` itself, so the windows are those of every bench result at the same "
         "SNR and signal count.", "",
         "```",
         f"nice -n 10 python3 tools/research/limits.py --h0 {n0} --h1 {h1}",
         "nice -n 10 python3 tools/research/bench.py --replot main headline gauss_hard adaptive "
         "adaptive2 --limits docs/results/beyond/bench_limits.json",
         "nice -n 10 python3 tools/research/bench.py --replot single_level --png-only "
         "--limits docs/results/beyond/bench_limits.json",
         "```", "",
         f"Run time: {run['wall_s']:.0f} s wall, {run['cpu_s']:.0f} s CPU, one thread, on "
         f"{run['cpu']} (2 cores shared with other jobs), Python {run['python']}, numpy "
         f"{run['numpy']}; {len(out['noises'])} noises × ({n0:,} H0 + {len(out['families'])} "
         f"families × {len(snrs)} SNRs × {h1:,}) windows.", "",
         "## s1 (sim2's signal, b = 0.6)", "",
         f"| noise (front end) | detector | {cols} dB |", "|" + "---|" * (2 + len(snrs))]
    for nz in out["noises"]:
        for k in DETS:
            L.append(f"| {NOISE_NAMES.get(nz, nz)} ({FRONT.get(nz, '?')}) | "
                     f"{k.split('-')[1]} | " +
                     " | ".join(f"{v:.3f}" for v in _pooled(out, nz, k, "s1")) + " |")
    L += ["", "**Check against the exact law (Gaussian noise).** With the identity front end "
          "the dechirped signal is s1's real amplitude profile a(1 + b cos 12πt), so the "
          "coherent statistic / N is Rician and the per-subinterval one a noncentral "
          "chi-square with 2K degrees of freedom; the thresholds are the exponential and "
          "Gamma(16) quantiles (`exact_gauss` in `limits.py`). The simulation against it:", "",
          f"| family | detector | {cols} dB |", "|" + "---|" * (2 + len(snrs))]
    for fam, b in (("s1", 0.6), ("s1-const", 0.0)):
        if fam not in out["families"] or "gauss" not in out["noises"]:
            continue
        for k in DETS:
            m = k.split("-")[1]
            L.append(f"| {fam} | {m}, simulated | " +
                     " | ".join(f"{v:.3f}" for v in _pooled(out, "gauss", k, fam)) + " |")
            L.append(f"| {fam} | {m}, exact | " +
                     " | ".join(f"{exact_gauss(m, s, b):.3f}" for s in snrs) + " |")
    if "gauss" in out["noises"]:
        L += ["", "Thresholds (Gaussian): " + "; ".join(
            f"{k.split('-')[1]} {out['detectors'][k]['noise']['gauss']['threshold_pooled']:.2f} "
            f"empirical vs {exact_threshold(k.split('-')[1]):.2f} exact "
            f"(tail estimator on {out['h0_cal']:,}: "
            f"{out['detectors'][k]['noise']['gauss']['threshold']:.2f})" for k in DETS) + "."]
    # the figures given beforehand, against these
    L += ["", "## Against the figures given for s1 (−17 … −12 dB)", "",
          "| noise | detector | given | here (s1, b = 0.6) | here (s1-const, b = 0) |",
          "|---|---|---|---|---|"]
    for (nz, k), given in GIVEN.items():
        if nz not in out["noises"]:
            continue
        here = _pooled(out, nz, k, "s1")[:6]
        const = _pooled(out, nz, k, "s1-const")[:6] if "s1-const" in out["families"] else []
        L.append(f"| {NOISE_NAMES[nz]} | {k.split('-')[1]} | " + " / ".join(f"{v:.2f}" for v in given)
                 + " | " + " / ".join(f"{v:.2f}" for v in here) + " | "
                 + " / ".join(f"{v:.2f}" for v in const) + " |")
    L += ["", DIFFERENCE, ""]
    # every family
    for nz in out["noises"]:
        L += [f"## Every family, {NOISE_NAMES.get(nz, nz)} ({FRONT.get(nz, '?')} front end)", "",
              f"| family | detector | {cols} dB |", "|" + "---|" * (2 + len(snrs))]
        for fam in out["families"]:
            for k in DETS:
                L.append(f"| {fam} | {k.split('-')[1]} | " +
                         " | ".join(f"{v:.3f}" for v in _pooled(out, nz, k, fam)) + " |")
        L.append("")
    L += [READING, "", "![the limits on s1 against the bench's detectors](limits.png)", "",
          "The per-noise thresholds, realised false-alarm rates of the tail-estimated thresholds "
          "and the Pd at those thresholds are in `bench_limits.md`; every bench figure "
          "(`bench_*.png`) now draws these limits dashed (black: coherent, grey: per "
          "subinterval) over −17 … −10 dB, and every bench md lists them at its own SNRs.", ""]
    (bench.OUT / "limits.md").write_text("\n".join(L))


DIFFERENCE = """**Where the numbers differ, and why.** The Gaussian rows are checked against
the exact law above and agree within sampling error, so the simulation is right for the
definition used here: the detector knows the phase but not the amplitude, and sim2's s1 has
amplitude modulation b = 0.6, whose mean amplitude a carries 1/(1 + b²/2) = 0.85 of the mean
power (−0.72 dB of coherent gain lost against the signal's energy). The given figures are
higher than that exact law by 0.4–0.85 dB of SNR, i.e. about the 0.72 dB of the modulation: they
match s1-const (b = 0, where amplitude and energy coincide) within about 0.03 on the
per-subinterval rows, and sit between the two on the coherent rows (0.78 given at −17 dB against
0.72 exact for b = 0.6 and 0.82 for b = 0). So they appear to have been computed with the energy
N·SNR as the deflection (a matched filter that knows the amplitude too, or b = 0), and/or with a
noisier threshold. The CGG(0.5) rows behave alike: here they are about the Gaussian's shifted by
the phase front end's efficacy, 10·log10(6/4) = 1.76 dB (e.g. per subinterval at −17 dB,
CGG(0.5) ≈ Gaussian at −15.2 dB), and the given ones are higher by about the same 0.7 dB."""

READING = """**Reading.** At sim2's operating point (s1, CGG(0.5), −12 dB) the best detector's
Pd of 0.98 is at the per-subinterval limit (1.00): the bank's statistic cannot do better at
that SNR even knowing the track, and the follow-up's coherent spans are what take it there.
Where the detectors are at Pd ≈ 0.5 (best: about −15.5 dB on s1 in CGG(0.5), about −13.5 dB in
Gaussian noise, bench_headline), the per-subinterval limit is at about −16.5 and −15 dB and the
coherent limit below −17 dB in both: the gap to what knowing the IF would give is about 1–1.5 dB
to the subinterval limit and 3–4 dB to the coherent one. Without knowing the IF, a search over the
IF family pays a look-elsewhere cost on top, so the coherent limit is not reachable; the
subinterval limit is the bank's own ceiling. (Read the gaps from the plot: they are horizontal
distances between curves.)"""


def plot(out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    res = {}
    for tag in ("headline", "adaptive"):
        p = bench.OUT / f"bench_{tag}.json"
        if p.exists():
            res[tag] = json.loads(p.read_text())
    noises = out["noises"]
    fig, axes = plt.subplots(1, len(noises), figsize=(3.6 * len(noises), 3.4), squeeze=False,
                             sharey=True)
    for ax, nz in zip(axes[0], noises):
        for k, color in zip(DETS, ("k", "0.45")):
            ax.plot(out["snrs"], _pooled(out, nz, k, "s1"), ls="--", color=color, lw=1.5,
                    label=out["detectors"][k]["label"])
        if nz == "gauss":
            for k, color in zip(DETS, ("tab:red", "tab:pink")):
                m = k.split("-")[1]
                ax.plot(out["snrs"], [exact_gauss(m, s, 0.6) for s in out["snrs"]], ls=":",
                        color=color, lw=1.2, label=f"exact ({m})")
        seen = set()
        for tag in ("headline", "adaptive"):
            r = res.get(tag)
            if r is None or nz not in r["noises"] or "s1" not in r["families"]:
                continue
            for c, (k, d) in enumerate(r["detectors"].items()):
                if k in seen or k not in ("crpfb", "beyond", "crpfb-fe", "soap"):
                    continue
                seen.add(k)
                ax.plot(r["snrs"], d["noise"][nz]["pd_pooled"]["s1"], marker="o", ms=3,
                        color={"crpfb": "C0", "beyond": "C1", "crpfb-fe": "C3", "soap": "C2"}[k],
                        label=f"{d['label']} ({tag})")
        ax.set_title(f"s1, {NOISE_NAMES.get(nz, nz)}")
        ax.set_xlabel("SNR (dB)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    axes[0][0].set_ylabel("Pd at P_fa 1e-3 (equal-P_fa view)")
    fig.suptitle(f"Limits (dashed): true phase known; {out['h0_cal'] + out['h0_check']:,} H0 "
                 f"windows, {out['h1']:,} signals per point")
    fig.tight_layout()
    fig.savefig(bench.OUT / "limits.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
