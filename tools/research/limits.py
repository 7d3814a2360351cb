"""The physical limit: Pd of detectors that know each signal's true phase
(bench.py's clairvoyant-coherent and clairvoyant-subinterval), on every
family and noise of the bench, with the exact law for the Gaussian as the
independent check.

    python3 tools/research/limits.py --h0 200000           # the run behind limits.md
    python3 tools/research/limits.py --h0 20000 --tag limits_h0_20k
    python3 tools/research/limits.py --rewrite             # limits.md/png from the json

The run is bench.run itself (same windows as every bench result at equal SNR
and signal count), SNRs -17..-10 dB; half the H0 windows calibrate the tail
threshold, the other half count its realised rate, and the table uses the
equal-P_fa view (the empirical 1e-3 quantile of all the H0 windows).
Writes docs/results/beyond/bench_<tag>.{json,md,png}, and for the tag
"limits" limits.{md,png} (which also read bench_limits_h0_20k.json, the run
with 20,000 H0 windows, and the bench results headline and adaptive).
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


def phase_moments(amps, shape=0.5, ng=2000, nt=1024):
    """For y = the phase of A + w (w circular CGG of this shape, unit power):
    m(A) = E[Re y] and E[(Re y)^2], by quadrature over |w| (ng quantiles of
    its law) and its phase (nt points). m(A) ~ sqrt(6/4) A for small A at
    shape 0.5: the front end's efficacy 6/4 over the Gaussian's."""
    u = (np.arange(ng) + 0.5) / ng
    g = stats.gamma.ppf(u, 1.0 / shape)
    r = np.sqrt(g ** (1.0 / shape) / (math.gamma(2.0 / shape) / math.gamma(1.0 / shape)))
    th = 2 * np.pi * (np.arange(nt) + 0.5) / nt
    m, c2 = [], []
    for a in np.atleast_1d(amps):
        w = a + r[:, None] * np.exp(1j * th[None, :])
        y = w.real / np.abs(w)
        m.append(y.mean())
        c2.append((y * y).mean())
    return np.array(m), np.array(c2)


def clt_phase(mode, snr_db, b, shape=0.5, pfa=bench.PFA, n=bench.N, sub=32):
    """Pd of the clairvoyant detectors behind the phase front end in CGG noise,
    by the central limit theorem: after dechirping, sample n has mean m(A_n)
    (phase_moments, A_n s1's amplitude profile) and variance (1 - m^2)/2 per
    component, so a sum over a span is Gaussian with those moments; the
    statistics are then noncentral chi-square, and the H0 thresholds those of
    unit phasors (n Exp(1), Gamma(K, 1)). An approximation independent of the
    simulation (it neglects the phasors' own non-Gaussianity in a 32-sample sum
    and the unequal variances of the two components)."""
    t = np.arange(n) / bench.FS
    amp = math.sqrt(10 ** (snr_db / 10) / (1 + b * b / 2)) * (1 + b * np.cos(12 * np.pi * t))
    grid = np.linspace(0.0, amp.max() * 1.001, 24)
    mg, _ = phase_moments(grid, shape)
    m = np.interp(amp, grid, mg)
    v = np.mean(1 - m * m) / 2
    if mode == "coherent":
        return float(stats.ncx2.sf(-math.log(pfa) / v, 2, m.sum() ** 2 / (v * n)))
    k = n // sub
    lam = np.sum(m.reshape(k, sub).sum(axis=1) ** 2) / (v * sub)
    return float(stats.ncx2.sf(stats.gamma.isf(pfa, k) / v, 2 * k, lam))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--h0", type=int, default=20000, help="H0 windows per noise (half calibrate)")
    ap.add_argument("--h1", type=int, default=1000)
    ap.add_argument("--noises", default="gauss,cgg0.5,cgg0.3,cgg0.7,impulsive")
    ap.add_argument("--families", default=",".join(bench.FAMILIES))
    ap.add_argument("--tag", default="limits", help="bench_TAG.{json,md,png}")
    ap.add_argument("--rewrite", action="store_true",
                    help="rewrite limits.md and limits.png from bench_TAG.json without running")
    a = ap.parse_args()
    if a.rewrite:
        out = json.loads((bench.OUT / f"bench_{a.tag}.json").read_text())
        write_md(out, a)
        plot(out)
        return
    noises, fams = a.noises.split(","), a.families.split(",")
    dets = {k: bench.make_detector(k) for k in DETS}
    t0, c0 = time.perf_counter(), time.process_time()
    out = bench.run(dets, fams, noises, SNRS, a.h0 // 2, a.h0 - a.h0 // 2, a.h1)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    out["run"] = dict(wall_s=wall, cpu_s=cpu, cpu=_cpu(), python=platform.python_version(),
                      numpy=np.__version__)
    bench.write(out, a.tag)
    if a.tag == "limits":  # the page and its plot come from the main run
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


def _row(vals, fmt="{:.3f}"):
    return " | ".join(fmt.format(v) for v in vals)


def _given_runs(out):
    """This run and, if present, the run with the H0 count given beforehand
    (bench_limits_h0_20k.json: 20,000 H0 windows)."""
    runs = [(f"{out['h0_cal'] + out['h0_check']:,} H0", out)]
    p = bench.OUT / "bench_limits_h0_20k.json"
    if p.exists():
        o = json.loads(p.read_text())
        if o["h0_cal"] + o["h0_check"] != out["h0_cal"] + out["h0_check"]:
            runs.append((f"{o['h0_cal'] + o['h0_check']:,} H0", o))
    return runs


def write_md(out, a):
    snrs, n0, h1 = out["snrs"], out["h0_cal"] + out["h0_check"], out["h1"]
    cols = " | ".join(f"{s:+d}" for s in snrs)
    sep = "|" + "---|" * (2 + len(snrs))
    runs = _given_runs(out)
    L = ["# The physical limit: detectors that know the true phase", "",
         "Pd at P_fa = 10^-3 of two clairvoyant detectors on sim2's window (T = 1 s, 512 Hz, "
         "K = 16 subintervals of L = 32 samples). Both know the true phase φ_n of the signal in "
         "each window (its IF, integrated; `np.angle` of the clean signal: the received "
         "waveform's, so for s1-fading the fading's phase too) but not its amplitude, and put "
         "the samples through the front end matched to the noise (the library's, modelled by "
         "`crpfb.reference.front_end`, which `tests/python/test_front_end.py` ties to the C "
         "library: the phase for CGG(0.5), CGG(0.3) and the impulsive noise, shape 0.7 for "
         "CGG(0.7), identity for the Gaussian), as the bench's best detector does:", "",
         "- **coherent over the window**: |Σ_n y_n e^{−jφ_n}|², the whole second integrated "
         "coherently;",
         "- **per subinterval**: Σ_k |Σ_{n∈k} y_n e^{−jφ_n}|² / L, the bank's statistic Ψ on "
         "the true track (what a CRPFB would score if its winner were the truth).", "",
         "These are `bench.py`'s detectors `clairvoyant-coherent` and `clairvoyant-subinterval` "
         "(class `Clairvoyant`), run by `bench.run` itself on the library's noise and signal "
         "generators (`crpfb.signals.cgg_noise`, `crpfb.signals.s1`, the bench's families), so the "
         "H1 windows are those of every bench result at the same SNR and signal count. "
         "Noise-only windows carry the phase of a random s1 signal each; for circular i.i.d. "
         "noise the H0 law does not depend on the phase (the rotation leaves each sample's law "
         "unchanged and the front end commutes with it), so one threshold per noise serves every "
         "family. Thresholds: the **empirical 10^-3 quantile of all the H0 windows** of a noise "
         "(the bench's equal-P_fa view); the tail-estimated thresholds and their realised rates "
         "are in `bench_limits.md`.", "",
         "## Commands, sizes, time", "",
         "```",
         "export CRPFB_LIB=$PWD/build/libcrpfb.so PYTHONPATH=tools/python",
         "nice -n 10 python3 tools/research/limits.py --h0 20000 --h1 1000 --tag limits_h0_20k"
         "   # the sizes given beforehand",
         f"nice -n 10 python3 tools/research/limits.py --h0 {n0} --h1 {h1}"
         "   # bench_limits.json, this page, limits.png",
         "nice -n 10 python3 tools/research/bench.py --replot main headline gauss_hard adaptive "
         "adaptive2 --limits docs/results/beyond/bench_limits.json",
         "nice -n 10 python3 tools/research/bench.py --replot single_level --png-only "
         "--limits docs/results/beyond/bench_limits.json",
         "python3 -m pytest -q tests/python/test_limits.py",
         "```", ""]
    for label, o in runs:
        r = o.get("run", {})
        L.append(f"- {label}: {len(o['noises'])} noises × ({o['h0_cal'] + o['h0_check']:,} H0 + "
                 f"{len(o['families'])} families × {len(o['snrs'])} SNRs × {o['h1']:,} signals) "
                 f"windows; {r.get('wall_s', float('nan')):.0f} s wall, "
                 f"{r.get('cpu_s', float('nan')):.0f} s CPU, one thread, {r.get('cpu', '?')} "
                 f"(2 cores shared with other jobs: load 5–8), Python {r.get('python', '?')}, "
                 f"numpy {r.get('numpy', '?')}.")
    L += [f"- {h1:,} signals per point: standard error of a Pd ≤ {0.5 / math.sqrt(h1):.3f}. "
          "The threshold's own sampling error moves every Pd of a row together: the empirical "
          "10^-3 quantile of 20,000 windows has a relative standard error of about 3 % for the "
          "coherent statistic (one exponential tail), which is 0.02–0.04 of Pd on the steep part "
          "of the curve; hence the 200,000-window run.", "",
          f"## s1 (sim2's signal, b = 0.6), thresholds from {n0:,} H0 windows", "",
          f"| noise (front end) | detector | {cols} dB |", sep]
    for nz in out["noises"]:
        for k in DETS:
            L.append(f"| {NOISE_NAMES.get(nz, nz)} ({FRONT.get(nz, '?')}) | {k.split('-')[1]} | "
                     + _row(_pooled(out, nz, k, "s1")) + " |")
    for label, o in runs[1:]:
        L += ["", f"The same with thresholds from {label} windows (a subset of the above's; "
              "the same H1 windows):", "", f"| noise | detector | {cols} dB |", sep]
        for nz in o["noises"]:
            for k in DETS:
                L.append(f"| {NOISE_NAMES.get(nz, nz)} | {k.split('-')[1]} | "
                         + _row(_pooled(o, nz, k, "s1")) + " |")
    L += ["", "## Independent checks", "",
          "**Gaussian noise: the exact law.** With the identity front end the dechirped signal "
          "is the real amplitude profile a(1 + b cos 12πt), so the coherent statistic / N is "
          "Rician and the per-subinterval one noncentral chi-square with 2K degrees of freedom, "
          "at the exact exponential and Gamma(16) quantiles (`exact_gauss`). "
          "**CGG(0.5) behind the phase front end: the central limit theorem** (`clt_phase`): "
          "after dechirping, sample n has mean m(A_n) (by quadrature over the CGG law; "
          "m(A) ≈ √(6/4)·A for small A, falling to 1.16·A at A = 0.2) and variance (1 − m²)/2 "
          "per component; the statistics are then noncentral chi-square at the unit phasors' "
          "thresholds.", "",
          f"| noise | family | detector | {cols} dB |", "|" + "---|" * (3 + len(snrs))]
    for nz, fn in (("gauss", exact_gauss), ("cgg0.5", clt_phase)):
        if nz not in out["noises"]:
            continue
        what = "exact" if nz == "gauss" else "CLT"
        for fam, b in (("s1", 0.6), ("s1-const", 0.0)):
            if fam not in out["families"]:
                continue
            for k in DETS:
                m = k.split("-")[1]
                for label, o in runs:
                    L.append(f"| {NOISE_NAMES[nz]} | {fam} | {m}, simulated ({label}) | "
                             + _row(_pooled(o, nz, k, fam)) + " |")
                L.append(f"| {NOISE_NAMES[nz]} | {fam} | {m}, {what} | "
                         + _row([fn(m, s, b) for s in snrs]) + " |")
    L += ["", "Thresholds against the exact H0 quantiles (Gaussian) and the unit phasors' "
          "CLT ones (the others): coherent N·ln 1000 = "
          f"{exact_threshold('coherent'):.1f}, per subinterval Gamma(16) quantile "
          f"{exact_threshold('subinterval'):.2f}.", "",
          "| noise | coherent: " + " / ".join(lb for lb, _ in runs) + " | per subinterval: "
          + " / ".join(lb for lb, _ in runs) + " |", "|---|---|---|"]
    for nz in out["noises"]:
        cells = []
        for k in DETS:
            cells.append(" / ".join(
                f"{o['detectors'][k]['noise'][nz]['threshold_pooled']:.{1 if 'coh' in k else 2}f}"
                for _, o in runs if nz in o["noises"]))
        L.append(f"| {NOISE_NAMES.get(nz, nz)} | {cells[0]} | {cells[1]} |")
    # the figures given beforehand, against these
    L += ["", "## Against the figures given beforehand (s1, −17 … −12 dB)", "",
          "| noise | detector | given | " + " | ".join(f"here, s1, {lb}" for lb, _ in runs)
          + f" | here, s1-const (b = 0), {runs[0][0]} | independent check, s1 / s1-const |",
          "|---|---|---|" + "---|" * (len(runs) + 2)]
    for (nz, k), given in GIVEN.items():
        if nz not in out["noises"]:
            continue
        m = k.split("-")[1]
        fn = exact_gauss if nz == "gauss" else clt_phase
        cells = [" / ".join(f"{v:.2f}" for v in given)]
        cells += [" / ".join(f"{v:.2f}" for v in _pooled(o, nz, k, "s1")[:6]) for _, o in runs]
        cells.append(" / ".join(f"{v:.2f}" for v in _pooled(out, nz, k, "s1-const")[:6])
                     if "s1-const" in out["families"] else "")
        cells.append(" / ".join(f"{fn(m, s, 0.6):.2f}" for s in snrs[:6]) + " ; "
                     + " / ".join(f"{fn(m, s, 0.0):.2f}" for s in snrs[:6]))
        L.append(f"| {NOISE_NAMES[nz]} | {m} | " + " | ".join(cells) + " |")
    L += ["", DIFFERENCE, ""]
    for nz in out["noises"]:
        L += [f"## Every family, {NOISE_NAMES.get(nz, nz)} ({FRONT.get(nz, '?')} front end)", "",
              f"| family | detector | {cols} dB |", sep]
        for fam in out["families"]:
            for k in DETS:
                L.append(f"| {fam} | {k.split('-')[1]} | " + _row(_pooled(out, nz, k, fam)) + " |")
        L.append("")
    L += gap_table(out)
    L += [READING, "", "![the limits on s1 against the bench's detectors](limits.png)", "",
          "Every bench figure (`bench_*.png`) now draws these limits dashed (black: coherent, "
          "grey: per subinterval) over −17 … −10 dB, and every bench md lists their Pd at its "
          "own SNRs (at the tail-estimated threshold, like the other rows, and in the equal-P_fa "
          "view).", ""]
    (bench.OUT / "limits.md").write_text("\n".join(L))


def crossing(snrs, pd, level):
    """The SNR where Pd first reaches level, by linear interpolation; None
    outside the measured range (with the side in the second value)."""
    for i, v in enumerate(pd):
        if v >= level:
            if i == 0:
                return None, "<"
            u = pd[i - 1]
            return snrs[i - 1] + (level - u) / (v - u) * (snrs[i] - snrs[i - 1]), ""
    return None, ">"


def gap_table(out, level=0.8):
    """For each bench result's family and noise: the SNR at Pd = level of the
    paper's CRPFB, of the best detector and of the two limits (equal-P_fa
    view), and the best detector's distance to each limit in dB."""
    L = [f"## How far the detectors are from the limit (SNR at Pd = {level})", "",
         "Equal-P_fa view for every row (each detector's empirical 10^-3 quantile of its own H0 "
         "windows); detectors from `bench_main.json` (300 signals per point), s1 from "
         "`bench_headline.json` (1,000); linear interpolation between the measured SNRs "
         "(\u201c<\u201d / \u201c>\u201d: outside them). Gap = best − limit in dB.", "",
         "| noise | family | CRPFB (paper) | best | coherent limit | per-subinterval limit "
         "| best − coherent limit | best − subinterval limit | CRPFB − subinterval limit |",
         "|---|---|---|---|---|---|---|---|---|"]
    res = {t: json.loads((bench.OUT / f"bench_{t}.json").read_text())
           for t in ("main", "headline") if (bench.OUT / f"bench_{t}.json").exists()}
    if not res:
        return []

    def cell(c, snrs):
        x, side = c
        return f"{x:.1f}" if x is not None else f"{side} {snrs[-1] if side == '>' else snrs[0]}"

    for nz in ("cgg0.5", "gauss"):
        for fam in bench.FAMILIES:
            r = res.get("headline") if fam == "s1" and "headline" in res else res.get("main")
            if r is None or fam not in r["families"] or nz not in r["noises"]:
                continue
            c = {k: crossing(r["snrs"], r["detectors"][k]["noise"][nz]["pd_pooled"][fam], level)
                 for k in ("crpfb", "beyond") if k in r["detectors"]}
            lim = {k: crossing(out["snrs"], _pooled(out, nz, k, fam), level) for k in DETS}
            if "beyond" not in c:
                continue
            gaps = []
            for det, k in (("beyond", DETS[0]), ("beyond", DETS[1]), ("crpfb", DETS[1])):
                b, li = c.get(det, (None, ""))[0], lim[k][0]
                gaps.append(f"{b - li:.1f}" if b is not None and li is not None else "–")
            L.append(f"| {NOISE_NAMES[nz]} | {fam} | {cell(c.get('crpfb', (None, '?')), r['snrs'])} | "
                     f"{cell(c['beyond'], r['snrs'])} | " + " | ".join(
                         cell(lim[k], out["snrs"]) for k in DETS) + " | " + " | ".join(gaps) + " |")
    from scipy.optimize import brentq
    notes = []
    for nz, fn, what in (("gauss", exact_gauss, "exact law"), ("cgg0.5", clt_phase, "CLT")):
        x = {m: brentq(lambda v: fn(m, v, 0.6) - level, -30.0, -5.0, xtol=1e-3)
             for m in ("coherent", "subinterval")}
        notes.append(f"{NOISE_NAMES[nz]} {x['coherent']:.1f} (coherent) and "
                     f"{x['subinterval']:.1f} dB (per subinterval) by the {what}")
    return L + ["", f"The laws on s1 (where the coherent limit leaves the simulated range): Pd = {level} at " + "; ".join(notes)
                + ".", ""]


DIFFERENCE = """**Where these numbers differ from the figures given, and why.**

1. *Amplitude modulation (the main difference).* These detectors know the phase, not the
   amplitude. sim2's s1 has b = 0.6: after dechirping, the coherent sum collects the mean
   amplitude, a·N, while the SNR counts the mean power a²(1 + b²/2), so a detector that knows only
   the phase gets 1/(1 + b²/2) = 0.85 of the signal's energy as deflection: −0.72 dB. The
   simulation is right for that definition: its Gaussian rows agree with the exact law within
   sampling error (largest deviation 0.03, −16 dB, s1-const per subinterval, 2 standard errors),
   and its CGG(0.5) rows with the independent CLT calculation within 0.035: coherent within 0.012
   either way; per subinterval the CLT is low by 0.01–0.035 because a sum of 32 unit phasors has
   a lighter tail than the Gaussian it assumes (the simulated per-subinterval thresholds behind
   the phase front end are 30.86–30.91 against the Gamma(16) quantile 31.24). The figures given
   lie 0.4–0.85 dB of SNR above the exact b = 0.6 law, about the modulation's 0.72 dB: they match
   the s1-const rows (b = 0, where amplitude and power coincide, i.e. what a filter that also
   knew the amplitude would give on s1) within 0.035 on the two CGG(0.5) rows, and the exact b = 0
   law on the Gaussian per-subinterval row within 0.015 except at −15 dB (0.48 given, 0.53), and
   the Gaussian coherent row (0.78 / 0.91 / 0.96) lies between the b = 0.6 law (0.72 / 0.86 /
   0.95) and the b = 0 one (0.82 / 0.93 / 0.98). So the given figures look like b = 0 (or an
   amplitude-aware matched filter); the rows here are for s1 as the bench draws it, b = 0.6, and
   the s1-const rows give the other reading.
2. *The threshold's sampling error.* With 20,000 H0 windows the empirical 10^-3 quantile of the
   coherent statistic (an exponential tail, 20 exceedances) has a relative standard error of
   about 3 %: the 20,000-window run drew a Gaussian threshold 4.5 % below the exact one (3378.7
   against 3536.8) and its coherent Pd are up to 0.04 high (−16 dB: 0.895 against 0.858 exact);
   with 200,000 windows the threshold is 0.5 % from the exact one and the row within 0.02 of the
   law. The per-subinterval statistic (a Gamma(16)-like tail) is less sensitive: its thresholds
   agree within 1.5 % between the two runs and its Pd within 0.02. The main table therefore uses
   200,000 H0 windows; the 20,000-window rows are shown beside it."""

READING = """**Reading.** The per-subinterval limit is the ceiling of the bank's own statistic: a CRPFB
whose winner were the true track would score it. At Pd = 0.8 the best detector (front end +
CRPFB + follow-up) is 0.7–1.3 dB from that ceiling on s1, s1-const, kink and s1-fading in both
noises, 1.7–1.9 dB on sfm and 2.8 dB on s2 (whose chirp leaves sim2's chirp range); the paper's
CRPFB is 2.9–4.7 dB from it in CGG(0.5) and 1.8–3.4 dB in Gaussian noise. At sim2's operating
point (s1, CGG(0.5), −12 dB) the best detector's 0.98 is at the ceiling (0.999). The coherent
limit, the whole second integrated with the true phase, is about 3–3.5 dB beyond the ceiling and
4.1–4.6 dB from the best detector: Pd = 0.8 at −17.9 dB on s1 in CGG(0.5) (CLT) and −16.4 dB in
Gaussian noise, against −13.6 and −12.4 dB for the best detector. That is the most that knowing
the IF could add; a detector that has to search for the IF pays a look-elsewhere cost on top, so
it is a bound, not a target. The gaps are horizontal distances between the curves in the plots."""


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
        if nz in ("gauss", "cgg0.5"):
            fn, what = (exact_gauss, "exact") if nz == "gauss" else (clt_phase, "CLT")
            for k, color in zip(DETS, ("tab:red", "tab:pink")):
                m = k.split("-")[1]
                ax.plot(out["snrs"], [fn(m, s, 0.6) for s in out["snrs"]], ls=":",
                        color=color, lw=1.2, label=f"{what} ({m})")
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
    axes[0][0].set_ylabel("Pd at P_fa 1e-3 (equal-P_fa view)")
    fig.suptitle(f"s1: the limits (dashed; true phase known, {out['h0_cal'] + out['h0_check']:,} "
                 f"H0 windows, {out['h1']:,} signals per point) against the bench's detectors",
                 fontsize=10)
    bench._legend_below(fig, axes, ncol=4)
    fig.savefig(bench.OUT / "limits.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
