"""Is stage 1 the bottleneck of the follow-up? The one-level follow-up
statistic (S = 2, cells 4 x 4) centred on the *true* IF of s1 at -12 dB
against the detector's own (centred on its candidates), at the same
threshold; prints key=value lines.

    python3 tools/research/oracle.py [--signals 150] [--threshold 22.7]

The default threshold is the one-level statistic's 1e-3 tail threshold from
5,000 CGG(0.5) H0 windows (docs/results/beyond/bench_single_level.md).
"""

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))

import crpfb  # noqa: E402
from crpfb import reference as ref  # noqa: E402
from crpfb import signals  # noqa: E402

FS, N = 512.0, 512


def centred_score(z, ifreq, S=2, nf=4, nc=4):
    """The follow-up's span score around a given per-sample IF."""
    Ls = N // S
    Ts = Ls / FS
    dc, df = np.meshgrid(np.arange(-nc, nc + 1) / Ts ** 2, np.arange(-nf, nf + 1) * 0.5 / Ts,
                         indexing="ij")
    fa, ca = (df - 0.5 * dc * Ts).ravel(), dc.ravel()
    u = np.arange(Ls) / FS - 0.5 * (Ls - 1) / FS
    design = np.stack([np.ones(Ls), u, u * u], axis=1)
    total = 0.0
    for s in range(S):
        anti = np.polynomial.Polynomial(
            np.linalg.lstsq(design, ifreq[s * Ls:(s + 1) * Ls], rcond=None)[0]).integ()
        y = z[s * Ls:(s + 1) * Ls] * np.exp(-2j * np.pi * (anti(u) - anti(u[0])))
        total += float(ref.correlate(y, fa, ca, FS).max())
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--signals", type=int, default=150)
    ap.add_argument("--threshold", type=float, default=22.7)
    a = ap.parse_args()
    det = crpfb.Detector(crpfb.Config.sim2(**dict(crpfb.BEYOND_PAPER, followup_levels=1, front_end_shape=0,
                                                  followup_whole=0, followup_bank_weight=0.0)))
    rng = np.random.default_rng(5)
    orc, got = [], []
    for _ in range(a.signals):
        s, f = signals.s1(rng, 1.0, -12.0, b=0.6)
        z = s + signals.cgg_noise(rng, N, 0.5)
        orc.append(centred_score(z, f))
        got.append(det.metric(z))
    orc, got = np.array(orc), np.array(got)
    print(f"pd_true_if_centred={np.mean(orc > a.threshold):.3f}")
    print(f"pd_candidates={np.mean(got > a.threshold):.3f}")
    print(f"median_true_if_centred={np.median(orc):.2f} median_candidates={np.median(got):.2f}")
    print(f"signals={a.signals} threshold={a.threshold}")


if __name__ == "__main__":
    main()
