#!/usr/bin/env python3
"""Fig. 12 of the paper: IF RMSE of the CRPFB at SNR = -10 dB against the number of
CRPFs M, for several particle counts N per CRPF, for sim1-sim3.

    PYTHONPATH=tools/python python3 tools/paper/rmse_nm.py [--full]
"""

import numpy as np

import common as C

SNR = -10.0
NS = [1, 2, 5, 10]
MS = [100, 250, 500, 1000, 2000, 4000]


def run(a):
    out = {"scale": a.scale, "h1": a.h1, "N": NS, "M": MS, "sims": {}}
    prog = C.Progress(len(C.SIMS) * len(NS) * len(MS), "Fig. 12 (N, M) grid", a.quiet)
    for si, sim in enumerate(C.SIMS):
        grid = np.empty((len(NS), len(MS)))
        for ni, n in enumerate(NS):
            for mi, m in enumerate(MS):
                det = C.detector(sim, "CRPFB", threads=a.threads, filters=m, particles=n)
                # the same signals for every (N, M)
                rng = np.random.default_rng([a.seed, 12, si])
                se = np.empty(a.h1)
                for i in range(a.h1):
                    s, f = C.signal(sim, rng, SNR)
                    r = det.process(s + C.noise(rng, s.size))
                    se[i] = np.mean((r.if_curve - f) ** 2)
                grid[ni, mi] = float(np.sqrt(np.mean(se)))
                prog.update()
        out["sims"][sim] = grid.tolist()
    return out


def plot(r):
    plt = C.plt()
    fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
    titles = {"sim1": "(a) s1, T = 0.5 s", "sim2": "(b) s1, T = 1 s", "sim3": "(c) s2, T = 1 s"}
    for ax, sim in zip(axs, C.SIMS):
        g = np.array(r["sims"][sim])
        for ni, n in enumerate(r["N"]):
            ax.semilogx(r["M"], g[ni], "o-", label=f"N = {n}")
        ax.set_xlabel("number of CRPFs M")
        ax.set_ylabel("IF RMSE (Hz)")
        ax.set_title(titles[sim])
        ax.grid(alpha=0.3)
        ax.legend()
    fig.suptitle(f"Fig. 12 reproduction: CRPFB RMSE at SNR = -10 dB, {r['h1']} signals per "
                 f"point ({r['scale']})", fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig12_rmse_vs_N_M.png", dpi=110)
    plt.close(fig)


def write(r):
    lines = [f"scale: {r['scale']}: {r['h1']} signals per (N, M) point (the same signals for "
             "every point), SNR = -10 dB", "RMSE = sqrt(mean over signals and samples of "
             "(f - f_hat)^2), Hz", "produced by `tools/paper/rmse_nm.py`"]
    body = ""
    for sim in C.SIMS:
        body += f"\n## {sim}\n\n"
        g = np.array(r["sims"][sim])
        rows = [[f"N = {n}"] + [f"{v:.2f}" for v in g[ni]] for ni, n in enumerate(r["N"])]
        body += C.md_table(["", *[f"M = {m}" for m in r["M"]]], rows) + "\n"
    C.write_md("fig12_rmse_vs_N_M", "Fig. 12: CRPFB IF RMSE against N and M", lines, body)
    C.save_json("fig12_rmse_vs_N_M", r)


def main():
    a = C.parse_args(__doc__, default_h0=0, default_h1=60)
    r = run(a)
    plot(r)
    write(r)
    print((C.RESULTS / "fig12_rmse_vs_N_M.md").read_text())


if __name__ == "__main__":
    main()
