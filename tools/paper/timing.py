#!/usr/bin/env python3
"""Tables I and II of the paper: execution time per window.

For each simulation: the whole CRPFB bank on 1 and 2 threads, the per-CRPF figure the
paper reports (bank time on 1 thread / M, as if the M CRPFs ran on M processors), the
CRPF-detector, and the estimation time (window processed plus the per-sample IF curve).
Times are medians of crpfb_process calls through the binding (ctypes overhead included,
a few microseconds).

    PYTHONPATH=tools/python python3 tools/paper/timing.py [--full]
"""

import os
import platform
import time

import numpy as np

import common as C

PAPER_T1 = {"CRPF-detector": (0.013, 0.052, 0.104), "FB-CRPF detector": (0.025, 0.102, 0.202),
            "Proposed (per CRPF)": (1.414e-4, 2.445e-4, 2.690e-4)}
PAPER_T2 = {"CRPF": (0.012, 0.050, 0.103), "FB-CRPF": (0.024, 0.10, 0.200),
            "CRPFB (per CRPF)": (1.412e-4, 2.440e-4, 2.680e-4)}


def time_det(det, z, reps, with_curve=False):
    ts = np.empty(reps)
    for i in range(reps):
        t0 = time.perf_counter()
        if with_curve:
            det.process(z)
        else:
            det.process_raw(z)
        ts[i] = time.perf_counter() - t0
    return float(np.median(ts))


def run(a):
    reps = 2000 if a.full else 200
    rng = np.random.default_rng(a.seed)
    out = {"scale": a.scale, "reps": reps, "sims": {}}
    prog = C.Progress(len(C.SIMS), "timing", a.quiet)
    for sim in C.SIMS:
        s, _ = C.signal(sim, rng, -11.0)
        z = s + C.noise(rng, s.size)
        r = {}
        bank = C.detector(sim, "CRPFB", threads=1)
        r["bank_1"] = time_det(bank, z, reps)
        r["bank_est_1"] = time_det(bank, z, reps, with_curve=True)
        try:
            bank.set_threads(2)
            r["bank_2"] = time_det(bank, z, reps)
        except Exception:
            r["bank_2"] = float("nan")
        r["per_crpf"] = r["bank_1"] / bank.M
        crpf = C.detector(sim, "CRPF-detector", threads=1)
        r["crpf_1"] = time_det(crpf, z, reps)
        r["crpf_est_1"] = time_det(crpf, z, reps, with_curve=True)
        r["M"], r["P"], r["N_crpf"] = bank.M, bank.P, crpf.N
        out["sims"][sim] = r
        prog.update()
    out["load"] = os.getloadavg()
    out["machine"] = f"{platform.machine()}, {platform.processor() or 'cpu'}, python {platform.python_version()}"
    return out


def fmt(t):
    return f"{t * 1e3:.3f} ms" if t == t else "n/a"


def write(out):
    lines = [f"scale: {out['scale']}: median of {out['reps']} windows per entry (SNR -11 dB "
             "signal plus noise), build/libcrpfb.so as built by `make` (-O3)",
             f"machine: {out['machine']} (2 cores, shared); load average at the end of the run "
             f"{out['load'][0]:.2f} / {out['load'][1]:.2f} / {out['load'][2]:.2f} (1 / 5 / 15 min): "
             "with another job on the second core the 2-thread times are not meaningful",
             "produced by `tools/paper/timing.py`"]
    sims = list(C.SIMS)
    body = "\n## Table I: detection time per window (this library)\n\n"
    rows = [
        ["CRPFB, whole bank, 1 thread"] + [fmt(out["sims"][s]["bank_1"]) for s in sims],
        ["CRPFB, whole bank, 2 threads"] + [fmt(out["sims"][s]["bank_2"]) for s in sims],
        ["CRPFB, per CRPF (bank / M, the paper's figure)"] +
        [f"{out['sims'][s]['per_crpf'] * 1e6:.3f} us" for s in sims],
        ["CRPF-detector (N = 200 / 400 / 800), 1 thread"] + [fmt(out["sims"][s]["crpf_1"]) for s in sims],
    ]
    body += C.md_table(["method", "sim1", "sim2", "sim3"], rows) + "\n"
    body += "\nThe paper's Table I (MATLAB, their machine):\n\n"
    body += C.md_table(["method", "sim1", "sim2", "sim3"],
                       [[k] + [f"{v:g} s" for v in vs] for k, vs in PAPER_T1.items()]) + "\n"
    body += "\n## Table II: estimation time per window (track and per-sample IF curve)\n\n"
    rows = [["CRPFB, whole bank, 1 thread"] + [fmt(out["sims"][s]["bank_est_1"]) for s in sims],
            ["CRPFB, per CRPF"] + [f"{out['sims'][s]['bank_est_1'] / out['sims'][s]['M'] * 1e6:.3f} us"
                                   for s in sims],
            ["CRPF (N = 200 / 400 / 800)"] + [fmt(out["sims"][s]["crpf_est_1"]) for s in sims]]
    body += C.md_table(["method", "sim1", "sim2", "sim3"], rows) + "\n"
    body += "\nThe paper's Table II:\n\n"
    body += C.md_table(["method", "sim1", "sim2", "sim3"],
                       [[k] + [f"{v:g} s" for v in vs] for k, vs in PAPER_T2.items()]) + "\n"
    ratio = [out["sims"][s]["crpf_1"] / out["sims"][s]["bank_1"] for s in sims]
    body += ("\nCRPF-detector time / whole-bank time (1 thread): " +
             ", ".join(f"{s} {r:.2f}" for s, r in zip(sims, ratio)) + ".\n")
    C.write_md("timing", "Tables I and II: execution time per window", lines, body)
    C.save_json("timing", out)


def main():
    a = C.parse_args(__doc__, default_h0=0, default_h1=0)
    out = run(a)
    write(out)
    print((C.RESULTS / "timing.md").read_text())


if __name__ == "__main__":
    main()
