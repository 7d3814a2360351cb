#!/usr/bin/env python3
"""Fig. 4 (Pd vs SNR), Fig. 5 (ROC at -11 dB) and Fig. 7 (IF RMSE vs SNR) of the paper,
for sim1-sim3, CRPFB (M = 2000, N = 1) and CRPF-detector (one CRPF, N = 200/400/800).

    PYTHONPATH=tools/python python3 tools/paper/detection.py            # reduced scale
    PYTHONPATH=tools/python python3 tools/paper/detection.py --full     # the paper's

Thresholds: empirical (1 - Pfa) quantile of the H0 metrics, Pfa = 1e-3.
"""

import numpy as np

import common as C


def run(a):
    res = {"scale": a.scale, "h0": a.h0, "h1": a.h1, "snr": C.SNRS, "sims": {}}
    for sim in C.SIMS:
        res["sims"][sim] = {}
        for dname in C.DETECTORS:
            det = C.detector(sim, dname, threads=a.threads)
            h0 = C.cached_h0(f"{sim}_{dname}", det, a.h0, a.seed, a.quiet)
            thr = C.empirical_threshold(h0)
            pd, rm, roc_h1 = [], [], None
            prog = C.Progress(len(C.SNRS) * a.h1, f"H1 {sim} {dname}", a.quiet)
            for snr in C.SNRS:
                rng = np.random.default_rng([a.seed, 1, C.SNRS.index(snr), list(C.SIMS).index(sim)])
                m = np.empty(a.h1)
                se = np.empty(a.h1)
                for i in range(a.h1):
                    s, f = C.signal(sim, rng, snr)
                    r = det.process(s + C.noise(rng, s.size))
                    m[i] = r.metric
                    se[i] = np.mean((r.if_curve - f) ** 2)
                    prog.update()
                pd.append(float(np.mean(m > thr)))
                rm.append(float(np.sqrt(np.mean(se))))
                if snr == -11:
                    roc_h1 = m
            # ROC at -11 dB: Pd against Pfa from the H0 and H1 metrics
            pfas = np.logspace(-3, 0, 31)
            thr_roc = np.quantile(h0, 1 - pfas)
            roc = [float(np.mean(roc_h1 > t)) for t in thr_roc]
            res["sims"][sim][dname] = dict(threshold=thr, pd=pd, rmse=rm,
                                           roc_pfa=pfas.tolist(), roc_pd=roc,
                                           h0_mean=float(np.mean(h0)), h0_std=float(np.std(h0)))
    return res


def plot(res):
    plt = C.plt()
    titles = {"sim1": "(a) s1, T = 0.5 s, b = 0.6", "sim2": "(b) s1, T = 1 s, b = 0.6",
              "sim3": "(c) s2, T = 1 s"}
    style = {"CRPFB": "o-", "CRPF-detector": "s--"}
    for key, ylabel, fname, logy in [("pd", "detection probability", "fig4_pd_vs_snr", False),
                                     ("rmse", "IF RMSE (Hz)", "fig7_rmse_vs_snr", True)]:
        fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
        for ax, sim in zip(axs, C.SIMS):
            for d in C.DETECTORS:
                ax.plot(res["snr"], res["sims"][sim][d][key], style[d], label=d)
            ax.set_title(titles[sim])
            ax.set_xlabel("SNR (dB)")
            ax.set_ylabel(ylabel)
            if logy:
                ax.set_yscale("log")
            ax.grid(alpha=0.3)
            ax.legend()
        fig.suptitle(f"{'Fig. 4' if key == 'pd' else 'Fig. 7'} reproduction, Pfa = 1e-3, "
                     f"{res['h0']} H0 windows, {res['h1']} signals per point ({res['scale']})",
                     fontsize=9)
        fig.tight_layout()
        fig.savefig(C.RESULTS / f"{fname}.png", dpi=110)
        plt.close(fig)
    fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, sim in zip(axs, C.SIMS):
        for d in C.DETECTORS:
            r = res["sims"][sim][d]
            ax.semilogx(r["roc_pfa"], r["roc_pd"], style[d], label=d, ms=3)
        ax.set_title(titles[sim])
        ax.set_xlabel("Pfa")
        ax.set_ylabel("Pd")
        ax.grid(alpha=0.3)
        ax.legend()
    fig.suptitle(f"Fig. 5 reproduction: ROC at SNR = -11 dB ({res['scale']} scale)", fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig5_roc.png", dpi=110)
    plt.close(fig)


def write(res):
    lines = [f"scale: {res['scale']}: thresholds from {res['h0']} H0 windows (empirical "
             f"quantile, Pfa = 1e-3), {res['h1']} signals per SNR point",
             "noise: circular complex generalized Gaussian, shape 0.5, unit variance",
             "CRPFB: M = 2000, N = 1 (sim3: 4 blocks x 4); CRPF-detector: one CRPF, N = 200 / "
             "400 / 800, prior over the whole window (sim3: one block of 16), q = 5",
             "produced by `tools/paper/detection.py`"]
    body = ""
    for key, title in [("pd", "Detection probability (Fig. 4)"), ("rmse", "IF RMSE in Hz (Fig. 7)")]:
        body += f"\n## {title}\n\n"
        rows = []
        for sim in C.SIMS:
            for d in C.DETECTORS:
                v = res["sims"][sim][d][key]
                rows.append([sim, d] + [f"{x:.3f}" if key == "pd" else f"{x:.2f}" for x in v])
        body += C.md_table(["sim", "detector"] + [f"{s} dB" for s in res["snr"]], rows) + "\n"
    body += "\n## Thresholds and H0 statistics\n\n"
    rows = [[sim, d, f"{res['sims'][sim][d]['threshold']:.3f}",
             f"{res['sims'][sim][d]['h0_mean']:.3f}", f"{res['sims'][sim][d]['h0_std']:.3f}"]
            for sim in C.SIMS for d in C.DETECTORS]
    body += C.md_table(["sim", "detector", "V_T (Pfa 1e-3)", "H0 mean", "H0 std"], rows) + "\n"
    body += "\n## ROC at -11 dB (Fig. 5): Pd at Pfa = 1e-3, 1e-2, 1e-1\n\n"
    rows = []
    for sim in C.SIMS:
        for d in C.DETECTORS:
            r = res["sims"][sim][d]
            pf = np.array(r["roc_pfa"])
            pick = [int(np.argmin(np.abs(pf - p))) for p in (1e-3, 1e-2, 1e-1)]
            rows.append([sim, d] + [f"{r['roc_pd'][i]:.3f}" for i in pick])
        body += ""
    body += C.md_table(["sim", "detector", "Pfa 1e-3", "Pfa 1e-2", "Pfa 1e-1"], rows) + "\n"
    C.write_md("detection", "Detection (Fig. 4, Fig. 5) and IF accuracy (Fig. 7)", lines, body)
    C.save_json("detection", res)


def main():
    a = C.parse_args(__doc__, default_h0=20_000, default_h1=200)
    res = run(a)
    C.RESULTS.mkdir(parents=True, exist_ok=True)
    plot(res)
    write(res)
    print((C.RESULTS / "detection.md").read_text())


if __name__ == "__main__":
    main()
