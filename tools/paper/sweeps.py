#!/usr/bin/env python3
"""Fig. 6 of the paper: Pd at SNR = -11 dB for sim2 (s1, T = 1 s) against the amplitude
fluctuation b, the subinterval length dT and the resampling exponent q, for CRPFB
(M = 2000, N = 1) and CRPF-detector (N = 400).

    PYTHONPATH=tools/python python3 tools/paper/sweeps.py [--full]

Each configuration gets its own empirical threshold (Pfa = 1e-3) from H0 windows,
except that b does not change H0 (the threshold of b = 0.6 is used for all b) and q
does not change the CRPFB at all (N = 1: no resampling). Within each sweep every point
sees the same signals and noise (paired comparison).
"""

import numpy as np

import common as C

SNR = -11.0
BS = [round(0.1 * i, 1) for i in range(1, 10)]
DTS = [1 / 128, 1 / 64, 1 / 32, 1 / 16, 1 / 8, 1 / 4]
QS = list(range(1, 11))


def pd_for(det, thr, a, rng_key, b=0.6):
    rng = np.random.default_rng([a.seed, 6] + list(rng_key))
    hits = 0
    for _ in range(a.h1):
        s, _f = C.signal("sim2", rng, SNR, b=b)
        hits += det.metric(s + C.noise(rng, s.size)) > thr
    return hits / a.h1


def run(a):
    out = {"scale": a.scale, "h0": a.h0, "h1": a.h1, "b": BS, "dT": DTS, "q": QS}
    n_cfg = 2 + 2 * len(DTS) + len(QS)
    prog = C.Progress(n_cfg, "Fig. 6 configurations", a.quiet)
    # (a) b
    for d in C.DETECTORS:
        det = C.detector("sim2", d, threads=a.threads)
        thr = C.empirical_threshold(C.cached_h0(f"sim2_{d}", det, a.h0, a.seed, True))
        out[f"b_{d}"] = [pd_for(det, thr, a, (1,), b=b) for i, b in enumerate(BS)]
        prog.update()
    # (b) dT: L = dT * 512 samples, K = 1 s / dT subintervals
    for d in C.DETECTORS:
        vals = []
        for i, dT in enumerate(DTS):
            L = int(round(dT * 512))
            det = C.detector("sim2", d, threads=a.threads, samples_per_sub=L,
                             subs_per_block=int(round(512 / L)))
            thr = C.empirical_threshold(C.cached_h0(f"sim2_{d}_L{L}", det, a.h0, a.seed, True))
            vals.append(pd_for(det, thr, a, (2,)))
            prog.update()
        out[f"dT_{d}"] = vals
    # (c) q: only the CRPF-detector resamples
    det = C.detector("sim2", "CRPFB", threads=a.threads)
    thr = C.empirical_threshold(C.cached_h0("sim2_CRPFB", det, a.h0, a.seed, True))
    out["q_CRPFB"] = [pd_for(C.detector("sim2", "CRPFB", threads=a.threads, q=q), thr, a, (3,))
                      for i, q in enumerate(QS)]
    vals = []
    for i, q in enumerate(QS):
        det = C.detector("sim2", "CRPF-detector", threads=a.threads, q=q)
        thr = C.empirical_threshold(C.cached_h0(f"sim2_CRPF_q{q}", det, a.h0, a.seed, True))
        vals.append(pd_for(det, thr, a, (3,)))
        prog.update()
    out["q_CRPF-detector"] = vals
    return out


def plot(r):
    plt = C.plt()
    fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
    style = {"CRPFB": "o-", "CRPF-detector": "s--"}
    for d in C.DETECTORS:
        axs[0].plot(r["b"], r[f"b_{d}"], style[d], label=d)
        axs[1].semilogx(r["dT"], r[f"dT_{d}"], style[d], label=d, base=2)
        axs[2].plot(r["q"], r[f"q_{d}"], style[d], label=d)
    for ax, xl, t in zip(axs, ["b", "subinterval dT (s)", "q"],
                         ["(a) Pd vs b, dT = 1/16 s, q = 5", "(b) Pd vs dT, b = 0.6, q = 5",
                          "(c) Pd vs q, b = 0.6, dT = 1/16 s"]):
        ax.set_xlabel(xl)
        ax.set_ylabel("Pd")
        ax.set_title(t)
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
        ax.legend()
    fig.suptitle(f"Fig. 6 reproduction: sim2, SNR = -11 dB, Pfa = 1e-3, {r['h0']} H0 windows per "
                 f"threshold, {r['h1']} signals per point ({r['scale']})", fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig6_sweeps.png", dpi=110)
    plt.close(fig)


def write(r):
    lines = [f"scale: {r['scale']}: {r['h0']} H0 windows per threshold (empirical, Pfa = 1e-3), "
             f"{r['h1']} signals per point", "sim2 (s1, T = 1 s), SNR = -11 dB, sigma_v = 5 Hz/s "
             "per subinterval for every dT", "produced by `tools/paper/sweeps.py`"]
    body = ""
    for key, label, xs in [("b", "b", r["b"]), ("dT", "dT (s)", [f"1/{round(1 / x)}" for x in r["dT"]]),
                           ("q", "q", r["q"])]:
        body += f"\n## Pd against {label}\n\n"
        rows = [[d] + [f"{v:.3f}" for v in r[f"{key}_{d}"]] for d in C.DETECTORS]
        body += C.md_table(["detector"] + [str(x) for x in xs], rows) + "\n"
    C.write_md("fig6_sweeps", "Fig. 6: Pd against b, dT and q (sim2, -11 dB)", lines, body)
    C.save_json("fig6_sweeps", r)


def main():
    a = C.parse_args(__doc__, default_h0=5000, default_h1=200)
    r = run(a)
    plot(r)
    write(r)
    print((C.RESULTS / "fig6_sweeps.md").read_text())


if __name__ == "__main__":
    main()
