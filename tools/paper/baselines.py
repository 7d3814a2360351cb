#!/usr/bin/env python3
"""The paper's comparison detectors: Figs. 4, 5, 7 with the FB-CRPF and the chirplet
chain beside the CRPFB and the CRPF-detector, Fig. 6 for the FB-CRPF, Figs. 8-11 for the
parallel-resampling CRPFs, Tables I and II with every row.

    PYTHONPATH=tools/python python3 tools/paper/baselines.py detect   [--h0 N --h1 N | --full]
    PYTHONPATH=tools/python python3 tools/paper/baselines.py sweeps   [--h0 N --h1 N]
    PYTHONPATH=tools/python python3 tools/paper/baselines.py parallel [--h1 N]
    PYTHONPATH=tools/python python3 tools/paper/baselines.py timing
    PYTHONPATH=tools/python python3 tools/paper/baselines.py equal-pfa [--h0 N --h1 N --sims sim2]

`detect` draws the CRPFB and CRPF-detector rows from docs/results/detection.json
(tools/paper/detection.py) and computes the FB-CRPF and chain rows; `sweeps` adds the
FB-CRPF to docs/results/fig6_sweeps.json. The FB-CRPF decides by the convex hull of its H0
(Psi, TV) points (greedy area peeling, R = floor(Pfa n), crpfb.hull_learn); the other
detectors by the empirical (1 - Pfa) quantile of their H0 metrics.

`equal-pfa` compares the FB-CRPF with the CRPF-detector at equal *realised* false-alarm
rates, each measured on fresh H0 windows: the FB-CRPF's hull with its peel depth chosen on
held-out H0 windows (crpfb.hull_learn(..., holdout=)) beside the floor(Pfa n) hull, the
CRPF-detector's threshold at the same nominal Pfa and at the hull's realised one. It adds
"equal_pfa" to docs/results/baselines_detection.json and rewrites baselines_detection.md.

"CCM" is not defined in the paper; the chain is our reading of it and is labelled
"CCM (assumed: chirplet chain)" everywhere.
"""

import json
import os
import platform
import sys
import time

import numpy as np

import common as C

crpfb = C.crpfb
CCM = "CCM (assumed: chirplet chain)"
FB = "FB-CRPF"
FB_GLR = "FB-CRPF (Psi only)"
PARALLEL = ("CRPF", "CRPF-LR", "CRPF-RNA", "CRPF-IMH", "CRPFB")
TITLES = {"sim1": "(a) s1, T = 0.5 s, b = 0.6", "sim2": "(b) s1, T = 1 s, b = 0.6",
          "sim3": "(c) s2, T = 1 s"}
STYLE = {"CRPFB": "o-", "CRPF-detector": "s--", FB: "^-", FB_GLR: "^:", CCM: "d-.",
         "CRPF": "s--", "CRPF-LR": "v-", "CRPF-RNA": "<-", "CRPF-IMH": ">-"}


def config(sim, name, **kw):
    """Configurations of every method (paper's particle, group and sampler counts)."""
    s = C.SIMS[sim]
    make = getattr(crpfb.Config, s["preset"])
    if name == "CRPFB":
        return make(**kw)
    base = dict(filters=1, particles=s["crpf_particles"], prior=crpfb.PRIOR_FULL)
    if sim == "sim3":
        base.update(blocks=1, subs_per_block=16)
    base.update({FB: dict(algorithm=crpfb.ALGO_FB_CRPF),
                 CCM: dict(algorithm=crpfb.ALGO_CHIRPLET_CHAIN),
                 "CRPF-LR": dict(resampler=crpfb.RESAMPLE_LOCAL),
                 "CRPF-RNA": dict(resampler=crpfb.RESAMPLE_RNA),
                 "CRPF-IMH": dict(resampler=crpfb.RESAMPLE_IMH)}.get(name, {}))
    base.update(kw)
    return make(**base)


def groups(sim, name):
    """Parallel units of a method (the divisor of the paper's timing convention)."""
    N = C.SIMS[sim]["crpf_particles"]
    return {"CRPFB": 2000, "CRPF-LR": N, "CRPF-RNA": N // 4, "CRPF-IMH": N // 2}.get(name, 1)


def noise_batch(rng, count, L):
    return C.noise(rng, count * L).reshape(count, L)


def cached(key, det, n, seed, fn, quiet):
    """fn(det, noise window) over n H0 windows, cached under build/paper-cache."""
    import hashlib
    C.CACHE.mkdir(parents=True, exist_ok=True)
    cfg = det.cfg.as_dict()
    tag = "_".join(f"{k}={cfg[k]}" for k in sorted(cfg)) + f"_n={n}_seed={seed}_{key}"
    h = hashlib.sha1(tag.encode()).hexdigest()[:16]
    path = C.CACHE / f"h0b_{key}_{h}.npy"
    if path.exists():
        return np.load(path)
    rng = np.random.default_rng([seed, int(h, 16) % (2 ** 32)])
    prog = C.Progress(n, f"H0 {key}", quiet)
    out = []
    L = det.window_length
    for start in range(0, n, 1000):
        for z in noise_batch(rng, min(1000, n - start), L):
            out.append(fn(det, z))
            prog.update()
    out = np.asarray(out, dtype=np.float64)
    np.save(path, out)
    return out


def features(det, z):
    return det.features(z)


def metric(det, z):
    return det.metric(z)


def hull_roc(h0, h1, pfas):
    """Pd of the hull detector at each Pfa (hulls of up to 10^4 H0 points for Pfa > 5e-3)."""
    pd = []
    for pfa in pfas:
        pts = h0 if pfa <= 5e-3 else h0[:10_000]
        hull = crpfb.hull_learn(pts[:, 0], pts[:, 1], pfa=pfa)
        pd.append(float(np.mean(hull.detect(h1[:, 0], h1[:, 1]))))
    return pd


# ---- Figs. 4, 5, 7 ----------------------------------------------------------------

def run_detect(a):
    prev = json.loads((C.RESULTS / "detection.json").read_text())
    out = {"scale": a.scale, "h0": a.h0, "h1": a.h1, "snr": C.SNRS, "sims": {},
           "previous": {"h0": prev["h0"], "h1": prev["h1"], "scale": prev["scale"]}}
    pfas_hull = [1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 1e-1]
    old = C.RESULTS / "baselines_detection.json"
    if old.exists() and "equal_pfa" in json.loads(old.read_text()):
        out["equal_pfa"] = json.loads(old.read_text())["equal_pfa"]  # an independent run
    for sim in C.SIMS:
        res = {d: prev["sims"][sim][d] for d in ("CRPFB", "CRPF-detector")}
        fb = crpfb.Detector(config(sim, FB), threshold=C.METRICS_ONLY)
        ch = crpfb.Detector(config(sim, CCM), threshold=C.METRICS_ONLY)
        h0_fb = cached(f"{sim}_fb", fb, a.h0, a.seed, features, a.quiet)
        h0_ch = cached(f"{sim}_chain", ch, a.h0, a.seed, metric, a.quiet)
        hull = crpfb.hull_learn(h0_fb[:, 0], h0_fb[:, 1], pfa=C.PFA)
        thr_glr = C.empirical_threshold(h0_fb[:, 0])
        thr_ch = C.empirical_threshold(h0_ch)
        # an independent H0 set checks the hull's false-alarm rate
        check = cached(f"{sim}_fb_check", fb, min(a.h0, 20_000), a.seed + 1, features, a.quiet)
        pfa_check = float(np.mean(hull.detect(check[:, 0], check[:, 1])))
        rows = {FB: dict(pd=[], rmse=[]), FB_GLR: dict(pd=[], rmse=[]), CCM: dict(pd=[], rmse=[])}
        prog = C.Progress(len(C.SNRS) * a.h1, f"H1 {sim} FB + chain", a.quiet)
        for j, snr in enumerate(C.SNRS):
            rng = np.random.default_rng([a.seed, 41, j, list(C.SIMS).index(sim)])
            f1 = np.empty((a.h1, 2))
            m_ch = np.empty(a.h1)
            se_fb = np.empty(a.h1)
            se_ch = np.empty(a.h1)
            for i in range(a.h1):
                s, f = C.signal(sim, rng, snr)
                z = s + C.noise(rng, s.size)
                r = fb.process(z)
                f1[i] = r.metric, r.tv
                se_fb[i] = np.mean((r.if_curve - f) ** 2)
                r = ch.process(z)
                m_ch[i] = r.metric
                se_ch[i] = np.mean((r.if_curve - f) ** 2)
                prog.update()
            rows[FB]["pd"].append(float(np.mean(hull.detect(f1[:, 0], f1[:, 1]))))
            rows[FB_GLR]["pd"].append(float(np.mean(f1[:, 0] > thr_glr)))
            rows[CCM]["pd"].append(float(np.mean(m_ch > thr_ch)))
            for k, se in ((FB, se_fb), (FB_GLR, se_fb), (CCM, se_ch)):
                rows[k]["rmse"].append(float(np.sqrt(np.mean(se))))
            if snr == -11:
                rows[FB]["roc_pfa"] = pfas_hull
                rows[FB]["roc_pd"] = hull_roc(h0_fb, f1, pfas_hull)
                pf = np.logspace(-3, 0, 31)
                rows[FB_GLR]["roc_pfa"] = pf.tolist()
                rows[FB_GLR]["roc_pd"] = [float(np.mean(f1[:, 0] > t))
                                          for t in np.quantile(h0_fb[:, 0], 1 - pf)]
                rows[CCM]["roc_pfa"] = pf.tolist()
                rows[CCM]["roc_pd"] = [float(np.mean(m_ch > t)) for t in np.quantile(h0_ch, 1 - pf)]
        rows[FB].update(hull_vertices=len(hull.x), peeled=hull.peeled, pfa_check=pfa_check,
                        pfa_check_n=len(check), h0_glr_mean=float(h0_fb[:, 0].mean()),
                        h0_tv_mean=float(h0_fb[:, 1].mean()))
        rows[FB_GLR]["threshold"] = thr_glr
        rows[CCM].update(threshold=thr_ch, h0_mean=float(h0_ch.mean()), h0_std=float(h0_ch.std()),
                         grid=list(crpfb_grid(config(sim, CCM))))
        res.update(rows)
        out["sims"][sim] = res
        C.save_json("baselines_detection", out)
    return out


def crpfb_grid(cfg):
    import ctypes
    lib = cfg._lib
    nf, nc = ctypes.c_uint32(), ctypes.c_uint32()
    lib.check(lib.dll.crpfb_chain_grid(ctypes.byref(cfg.struct), ctypes.byref(nf),
                                       ctypes.byref(nc)), "crpfb_chain_grid")
    return nf.value, nc.value


DETECT_ORDER = ("CRPF-detector", FB, FB_GLR, CCM, "CRPFB")


def plot_detect(out):
    plt = C.plt()
    sc = (f"new rows: {out['h0']} H0 windows, {out['h1']} signals per point; CRPFB and "
          f"CRPF-detector rows: {out['previous']['h0']} / {out['previous']['h1']}")
    for key, ylabel, fname, logy, title in [
            ("pd", "detection probability", "fig4_comparison", False, "Fig. 4"),
            ("rmse", "IF RMSE (Hz)", "fig7_comparison", True, "Fig. 7")]:
        fig, axs = plt.subplots(1, 3, figsize=(14, 4))
        for ax, sim in zip(axs, out["sims"]):
            for d in DETECT_ORDER:
                if key == "rmse" and d == FB_GLR:
                    continue
                ax.plot(out["snr"], out["sims"][sim][d][key], STYLE[d], label=d, ms=4)
            ax.set_title(TITLES[sim])
            ax.set_xlabel("SNR (dB)")
            ax.set_ylabel(ylabel)
            if logy:
                ax.set_yscale("log")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        fig.suptitle(f"{title} reproduction, Pfa = 1e-3 ({sc})", fontsize=9)
        fig.tight_layout()
        fig.savefig(C.RESULTS / f"{fname}.png", dpi=110)
        plt.close(fig)
    fig, axs = plt.subplots(1, 3, figsize=(14, 4))
    for ax, sim in zip(axs, out["sims"]):
        for d in DETECT_ORDER:
            r = out["sims"][sim][d]
            ax.semilogx(r["roc_pfa"], r["roc_pd"], STYLE[d], label=d, ms=3)
        ax.set_title(TITLES[sim])
        ax.set_xlabel("Pfa")
        ax.set_ylabel("Pd")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Fig. 5 reproduction: ROC at SNR = -11 dB ({sc})", fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig5_comparison.png", dpi=110)
    plt.close(fig)


def write_detect(out):
    lines = [f"FB-CRPF and chain rows: {out['h0']} H0 windows per detector and simulation, "
             f"{out['h1']} signals per SNR point ({out['scale']}); CRPFB and CRPF-detector rows "
             f"from `detection.md` ({out['previous']['h0']} H0 windows, {out['previous']['h1']} "
             "signals per point)",
             "FB-CRPF: one forward and one backward CRPF of N = 200 / 400 / 800 particles, "
             "multinomial resampling (as the CRPF-detector), q = 5, backward pass started from "
             "the forward cloud with costs reset; features Psi and TV (whole-curve total "
             "variation of the backward IF); decision: outside the convex hull of the H0 "
             "(Psi, TV) points after greedy area peeling of floor(Pfa n) points. That depth is "
             "nominal only: on fresh H0 windows the hull's realised Pfa is 2.5-3.3 x Pfa (the "
             "hull table below), so the FB-CRPF rows of the Pd tables run at a higher false-alarm "
             "rate than the CRPF-detector's; the last section compares the two at equal realised "
             "rates",
             "FB-CRPF (Psi only): the same backward track with an empirical Psi threshold (not the "
             "paper's detector; shows what the TV feature adds)",
             f"{CCM}: best chain on an (f, c) grid per subinterval, steps 1/(2 dT) = 8 Hz and "
             "1/(2 dT^2) = 128 Hz/s over the prior box, continuity |f_k+1 - f_k - c_k dT| <= 2 "
             "frequency steps and |c_k+1 - c_k| <= 2 chirp steps; metric the chain's Psi",
             "produced by `tools/paper/baselines.py detect`"]
    body = ""
    for key, title in [("pd", "Detection probability (Fig. 4)"), ("rmse", "IF RMSE in Hz (Fig. 7)")]:
        body += f"\n## {title}\n\n"
        rows = []
        for sim in out["sims"]:
            for d in DETECT_ORDER:
                if key == "rmse" and d == FB_GLR:
                    continue
                v = out["sims"][sim][d][key]
                rows.append([sim, d] + [f"{x:.3f}" if key == "pd" else f"{x:.2f}" for x in v])
        body += C.md_table(["sim", "detector"] + [f"{s} dB" for s in out["snr"]], rows) + "\n"
    body += "\n## ROC at -11 dB (Fig. 5): Pd at Pfa = 1e-3, 1e-2, 1e-1\n\n"
    rows = []
    for sim in out["sims"]:
        for d in DETECT_ORDER:
            r = out["sims"][sim][d]
            pf = np.array(r["roc_pfa"])
            pick = [int(np.argmin(np.abs(pf - p))) for p in (1e-3, 1e-2, 1e-1)]
            rows.append([sim, d] + [f"{r['roc_pd'][i]:.3f}" for i in pick])
    body += C.md_table(["sim", "detector", "Pfa 1e-3", "Pfa 1e-2", "Pfa 1e-1"], rows) + "\n"
    body += ("\nThe FB-CRPF's ROC points above Pfa = 5e-3 use hulls of the first 10,000 H0 "
             "points (the peel depth grows with Pfa).\n")
    body += "\n## The FB-CRPF's H0 hull and the chain's threshold\n\n"
    rows = []
    for sim in out["sims"]:
        r = out["sims"][sim][FB]
        rows.append([sim, r["peeled"], r["hull_vertices"], f"{r['pfa_check']:.2e}",
                     r["pfa_check_n"], f"{r['h0_glr_mean']:.2f}", f"{r['h0_tv_mean']:.1f}",
                     f"{out['sims'][sim][CCM]['threshold']:.2f}",
                     "x".join(str(v) for v in out["sims"][sim][CCM]["grid"])])
    body += C.md_table(["sim", "points peeled", "hull vertices", "Pfa on fresh H0",
                        "fresh H0 windows", "H0 mean Psi", "H0 mean TV (Hz)",
                        "chain V_T", "chain grid f x c"], rows) + "\n"
    if "equal_pfa" in out:
        body += write_equal_pfa(out["equal_pfa"])
    C.write_md("baselines_detection", "Figs. 4, 5, 7 with every detector", lines, body)
    C.save_json("baselines_detection", out)


# ---- FB-CRPF and CRPF-detector at equal realised false-alarm rates ---------------

EQ_PFAS = (1e-3, 1e-2)


def paired(a, b):
    """Mean of a - b over the same signals and its 95% half-width."""
    d = np.asarray(a, float) - np.asarray(b, float)
    return float(d.mean()), float(1.96 * d.std(ddof=1) / np.sqrt(d.size))


def run_equal_pfa(a):
    """Per simulation: three disjoint sets of a.h0 FB-CRPF H0 windows (training,
    held-out, check), 2 a.h0 CRPF-detector H0 windows for its threshold and a.h0
    for its check, a.h1 signals per SNR processed by both detectors."""
    path = C.RESULTS / "baselines_detection.json"
    out = json.loads(path.read_text())
    snrs = [int(v) for v in a.snrs.split(",")]
    sizes = sorted({int(v) for v in a.train_sizes.split(",") if v} | {a.h0})
    if sizes[0] < 1 or sizes[-1] > a.h0:
        raise SystemExit(f"--train-sizes must lie in 1 .. --h0 ({a.h0})")
    eq = {"h0": a.h0, "h1": a.h1, "snr": snrs, "seed": a.seed, "pfas": list(EQ_PFAS),
          "train_sizes": sizes, "sims": {}}
    for sim in a.sims.split(","):
        fb = crpfb.Detector(config(sim, FB))
        cr = crpfb.Detector(C.config(sim, "CRPF-detector"))
        t0 = time.time()
        train = cached(f"{sim}_fb", fb, a.h0, a.seed, features, a.quiet)
        held = cached(f"{sim}_fb_holdout", fb, a.h0, a.seed + 2, features, a.quiet)
        check = cached(f"{sim}_fb_check", fb, a.h0, a.seed + 1, features, a.quiet)
        m_thr = cached(f"{sim}_crpf_thr", cr, 2 * a.h0, a.seed + 3, metric, a.quiet)
        m_check = cached(f"{sim}_crpf_check", cr, a.h0, a.seed + 4, metric, a.quiet)
        t_h0 = time.time() - t0
        f1, m1 = {}, {}
        prog = C.Progress(len(snrs) * a.h1, f"H1 {sim} FB-CRPF + CRPF-detector", a.quiet)
        t0 = time.time()
        for j, snr in enumerate(snrs):
            rng = np.random.default_rng([a.seed, 43, j, list(C.SIMS).index(sim)])
            f1[snr] = np.empty((a.h1, 2))
            m1[snr] = np.empty(a.h1)
            for i in range(a.h1):
                s, _ = C.signal(sim, rng, snr)
                z = s + C.noise(rng, s.size)
                f1[snr][i] = fb.features(z)
                m1[snr][i] = cr.metric(z)
                prog.update()
        t_h1 = time.time() - t0
        res = {"h0": a.h0, "seconds_h0": t_h0, "seconds_h1": t_h1, "rows": []}
        print(f"{sim}: H0 windows {t_h0:.0f} s, signals {t_h1:.0f} s", file=sys.stderr)
        for nt in sizes:
            # the first nt windows of each set: the FB-CRPF learns on nt and chooses the
            # depth on nt held-out ones; the CRPF-detector's threshold comes from 2 nt
            tr, ho, mt = train[:nt], held[:nt], m_thr[:2 * nt]
            for pfa in EQ_PFAS:
                hulls = {"floor(Pfa n)": crpfb.hull_learn(tr[:, 0], tr[:, 1], pfa=pfa)}
                try:
                    hulls["held-out"] = crpfb.hull_learn(tr[:, 0], tr[:, 1], pfa=pfa,
                                                         holdout=(ho[:, 0], ho[:, 1]))
                except (crpfb.CrpfbError, ValueError) as e:  # too few windows for this Pfa
                    res.setdefault("refused", []).append(f"{nt} windows, Pfa {pfa:g}: {e}")
                for how, hull in hulls.items():
                    realised = float(np.mean(hull.detect(check[:, 0], check[:, 1])))
                    d_fb = {v: hull.detect(f1[v][:, 0], f1[v][:, 1]) for v in snrs}
                    for target, label in ((pfa, "nominal Pfa"), (realised, "hull's realised Pfa")):
                        thr = C.empirical_threshold(mt, target)
                        d_cr = {v: m1[v] > thr for v in snrs}
                        res["rows"].append(dict(
                            train=nt, pfa=pfa, hull=how, peeled=hull.peeled, vertices=len(hull.x),
                            holdout_pfa=hull.holdout_pfa, fb_realised=realised,
                            crpf_target=label, crpf_threshold=thr,
                            crpf_realised=float(np.mean(m_check > thr)),
                            fb_pd=[float(d_fb[v].mean()) for v in snrs],
                            crpf_pd=[float(d_cr[v].mean()) for v in snrs],
                            diff=[paired(d_fb[v], d_cr[v]) for v in snrs]))
        # the spread over training draws: disjoint sets of the smallest n, floor(Pfa n) hull
        nt = sizes[0]
        for pfa in EQ_PFAS:
            draws = []
            for j in range(a.h0 // nt):
                tr = train[j * nt:(j + 1) * nt]
                try:
                    hull = crpfb.hull_learn(tr[:, 0], tr[:, 1], pfa=pfa)
                except crpfb.CrpfbError:
                    continue
                realised = float(np.mean(hull.detect(check[:, 0], check[:, 1])))
                thr = C.empirical_threshold(m_thr, realised)
                draws.append(dict(fb_realised=realised,
                                  crpf_realised=float(np.mean(m_check > thr)),
                                  diff=[paired(hull.detect(f1[v][:, 0], f1[v][:, 1]),
                                               m1[v] > thr) for v in snrs]))
            res.setdefault("draws", []).append(dict(train=nt, pfa=pfa, runs=draws))
        eq["sims"][sim] = res
        # merge with the simulations another run of the same sizes saved meanwhile
        out = json.loads(path.read_text())
        prev = out.get("equal_pfa", {})
        if all(prev.get(k) == eq[k] for k in ("h1", "snr", "seed")):
            eq["sims"] = {**prev["sims"], **eq["sims"]}
        out["equal_pfa"] = eq
        C.save_json("baselines_detection", out)
    return out


def write_equal_pfa(eq):
    """The section of baselines_detection.md on equal realised false-alarm rates."""
    h0, h1 = eq["h0"], eq["h1"]
    sizes = ", ".join(f"{r.get('h0', h0)} for {sim}" for sim, r in eq["sims"].items())
    body = ("\n## FB-CRPF and CRPF-detector at equal realised false-alarm rates\n\n"
            f"Per simulation three disjoint sets of N FB-CRPF H0 windows (N = {sizes}): n of the "
            "first learn the hull, n of the second (held out) choose its peel depth, all N of the "
            "third measure its realised Pfa; the CRPF-detector's threshold is the empirical "
            "quantile of 2 n of its H0 metrics, its realised Pfa measured on N fresh ones; "
            f"{h1} signals per SNR, "
            "the same signals for both detectors. Hull \"floor(Pfa n)\" peels floor(Pfa n) points "
            "(the tables above); \"held-out\" has its depth chosen on the held-out windows "
            "(`crpfb.hull_learn(..., holdout=)`, crpfb_hull_calibrate). The CRPF-detector runs at "
            "the nominal Pfa and at the hull's realised one. Each SNR cell: Pd of the FB-CRPF / "
            "Pd of the CRPF-detector, and their difference on the same signals with its 95% "
            "half-width (`tools/paper/baselines.py equal-pfa`).\n\n")
    rows = []
    for sim, res in eq["sims"].items():
        for r in res["rows"]:
            cells = [f"{r['fb_pd'][k]:.3f} / {r['crpf_pd'][k]:.3f} ({d:+.3f} +- {w:.3f})"
                     for k, (d, w) in enumerate(r["diff"])]
            rows.append([sim, r.get("train", h0), f"{r['pfa']:.0e}",
                         f"{r['hull']} ({r['peeled']})", f"{r['fb_realised']:.2e}",
                         r["crpf_target"], f"{r['crpf_realised']:.2e}"] + cells)
        rows += [[sim, "", "", "refused", "", note, ""] + [""] * len(eq["snr"])
                 for note in res.get("refused", [])]
    body += C.md_table(["sim", "n", "nominal Pfa", "hull (peeled)", "FB-CRPF realised Pfa",
                        "CRPF-detector at", "CRPF-detector realised Pfa"]
                       + [f"{v} dB" for v in eq["snr"]], rows) + "\n"
    # the verdict, read off the rows: both detectors at the same realised rate
    body += ("\n**Which holds.** With both detectors at the same realised false-alarm rate (the "
             "CRPF-detector's threshold set to the hull's realised rate; its own realised rate on "
             "fresh windows is listed), the FB-CRPF's Pd minus the CRPF-detector's:\n\n")
    for sim, res in eq["sims"].items():
        for r in res["rows"]:
            if r["crpf_target"] != "hull's realised Pfa":
                continue
            cells = []
            for k, v in enumerate(eq["snr"]):
                d, w = r["diff"][k]
                verdict = ("FB-CRPF better" if d - w > 0 else
                           "CRPF-detector better" if d + w < 0 else "no significant difference")
                cells.append(f"{v} dB {d:+.3f} +- {w:.3f} ({verdict})")
            body += (f"- {sim}, n = {r.get('train', h0)}, {r['hull']} hull at nominal "
                     f"{r['pfa']:.0e} (realised {r['fb_realised']:.2e}): " + "; ".join(cells)
                     + "\n")
    for sim, res in eq["sims"].items():
        for dr in res.get("draws", []):
            runs = dr["runs"]
            if not runs or -11 not in eq["snr"]:
                continue
            k = eq["snr"].index(-11)
            rr = [r["fb_realised"] for r in runs]
            dd = [r["diff"][k] for r in runs]
            body += (f"- {sim}, {len(runs)} disjoint training draws of n = {dr['train']}, "
                     f"floor(Pfa n) hull at nominal {dr['pfa']:.0e}: realised {min(rr):.2e} .. "
                     f"{max(rr):.2e}; at -11 dB the difference ranges {min(d for d, _ in dd):+.3f}"
                     f" .. {max(d for d, _ in dd):+.3f} (mean {np.mean([d for d, _ in dd]):+.3f});"
                     f" FB-CRPF better in {sum(d - w > 0 for d, w in dd)}, CRPF-detector better "
                     f"in {sum(d + w < 0 for d, w in dd)}, no significant difference in "
                     f"{sum(abs(d) <= w for d, w in dd)}\n")
    if -11 in eq["snr"]:
        k = eq["snr"].index(-11)
        for sim, res in eq["sims"].items():
            ds = [r["diff"][k] for r in res["rows"] if r["crpf_target"] == "hull's realised Pfa"]
            ds += [r["diff"][k] for dr in res.get("draws", []) for r in dr["runs"]]
            lo, hi = min(d for d, _ in ds), max(d for d, _ in ds)
            fb = sum(d - w > 0 for d, w in ds)
            cr = sum(d + w < 0 for d, w in ds)
            span = (f"{lo:+.3f} to {hi:+.3f}; {fb} of {len(ds)} significantly for the FB-CRPF, "
                    f"{cr} for the CRPF-detector")
            if cr == 0 and fb > 0:
                say = ("the FB-CRPF detects better than the CRPF-detector at equal realised "
                       f"false-alarm rates ({span}): the claim holds")
            elif fb == 0 and cr > 0:
                say = f"the CRPF-detector detects better ({span}): the claim does not hold"
            elif fb > 0 and cr > 0:
                say = (f"the comparison is mixed ({span}): which detector wins depends on the "
                       "training draw and the rate, and the claim does not hold in general")
            else:
                say = f"no significant difference ({span})"
            body += f"\nAt -11 dB on {sim}, {say}.\n"
        body += ("\nThe table uses one training set per n; a hull learned on another draw has "
                 "another realised rate (the smaller n, the more so): the draws lines give that "
                 "spread for the smallest n.\n")
    return body


# ---- Fig. 6 for the FB-CRPF -------------------------------------------------------

def run_sweeps(a):
    from sweeps import BS, DTS, QS, SNR
    path = C.RESULTS / "fig6_sweeps.json"
    out = json.loads(path.read_text())
    fb_scale = {"h0": a.h0, "h1": a.h1, "scale": a.scale}
    prog = C.Progress(1 + len(DTS) + len(QS), "Fig. 6 FB-CRPF configurations", a.quiet)

    def pd(det, hull, key, b=0.6):
        rng = np.random.default_rng([a.seed, 66] + list(key))
        x = np.empty((a.h1, 2))
        for i in range(a.h1):
            s, _f = C.signal("sim2", rng, SNR, b=b)
            x[i] = det.features(s + C.noise(rng, s.size))
        return float(np.mean(hull.detect(x[:, 0], x[:, 1])))

    def hull_of(det, key):
        h0 = cached(key, det, a.h0, a.seed, features, True)
        return crpfb.hull_learn(h0[:, 0], h0[:, 1], pfa=C.PFA)

    det = crpfb.Detector(config("sim2", FB), threshold=C.METRICS_ONLY)
    hull = hull_of(det, "sim2_fb")
    out[f"b_{FB}"] = [pd(det, hull, (1, i), b=b) for i, b in enumerate(BS)]
    prog.update()
    vals = []
    for i, dT in enumerate(DTS):
        L = int(round(dT * 512))
        det = crpfb.Detector(config("sim2", FB, samples_per_sub=L, subs_per_block=int(round(512 / L))),
                             threshold=C.METRICS_ONLY)
        vals.append(pd(det, hull_of(det, f"sim2_fb_L{L}"), (2,)))
        prog.update()
    out[f"dT_{FB}"] = vals
    vals = []
    for i, q in enumerate(QS):
        det = crpfb.Detector(config("sim2", FB, q=q), threshold=C.METRICS_ONLY)
        vals.append(pd(det, hull_of(det, f"sim2_fb_q{q}"), (3,)))
        prog.update()
    out[f"q_{FB}"] = vals
    out["fb_scale"] = fb_scale
    with open(path, "w") as f:
        json.dump(out, f, indent=1, default=float)
    return out


def plot_sweeps(out):
    from sweeps import BS, DTS, QS
    plt = C.plt()
    fig, axs = plt.subplots(1, 3, figsize=(14, 4))
    xs = {"b": BS, "dT": [f"1/{round(1 / d)}" for d in DTS], "q": QS}
    for ax, key, xl in zip(axs, ("b", "dT", "q"), ("b", "dT (s)", "q")):
        for d in ("CRPFB", "CRPF-detector", FB):
            k = f"{key}_{d}"
            if k in out:
                ax.plot(range(len(xs[key])), out[k], STYLE[d], label=d, ms=4)
        ax.set_xticks(range(len(xs[key])))
        ax.set_xticklabels([str(x) for x in xs[key]])
        ax.set_xlabel(xl)
        ax.set_ylabel("Pd")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    s = out.get("fb_scale", {})
    fig.suptitle(f"Fig. 6 reproduction, sim2, SNR = -11 dB, Pfa = 1e-3 (CRPFB / CRPF-detector: "
                 f"{out['h0']} H0, {out['h1']} signals; FB-CRPF: {s.get('h0')} H0, "
                 f"{s.get('h1')} signals)", fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig6_comparison.png", dpi=110)
    plt.close(fig)


def write_sweeps(out):
    from sweeps import BS, DTS, QS
    s = out["fb_scale"]
    lines = [f"FB-CRPF rows: {s['h0']} H0 windows per configuration (hull at Pfa = 1e-3: "
             f"{int(s['h0'] * 1e-3)} points peeled), {s['h1']} signals per point ({s['scale']}); "
             f"CRPFB and CRPF-detector rows from `fig6_sweeps.md` ({out['h0']} H0, {out['h1']} "
             "signals)",
             "sim2 (s1, T = 1 s), SNR -11 dB; the FB-CRPF's b sweep uses the hull of b-free H0 "
             "windows (b does not change H0); dT and q each learn their own hull",
             "produced by `tools/paper/baselines.py sweeps`"]
    body = ""
    for key, xs, name in (("b", BS, "b"), ("dT", [f"1/{round(1 / d)}" for d in DTS], "dT (s)"),
                          ("q", QS, "q")):
        rows = [[d] + [f"{v:.3f}" for v in out[f"{key}_{d}"]]
                for d in ("CRPFB", "CRPF-detector", FB) if f"{key}_{d}" in out]
        body += f"\n## Pd against {name}\n\n" + C.md_table(["detector"] + [str(x) for x in xs], rows) + "\n"
    C.write_md("fig6_comparison", "Fig. 6 with the FB-CRPF", lines, body)


# ---- Figs. 8-10: the parallel-resampling CRPFs -------------------------------------

FIG9_SNR = -10


def run_parallel(a):
    out = {"h1": a.h1, "scale": a.scale, "snr": C.SNRS, "fig9_snr": FIG9_SNR, "sims": {}}
    for sim in C.SIMS:
        dets = {n: crpfb.Detector(config(sim, n), threshold=C.METRICS_ONLY) for n in PARALLEL}
        r = {n: dict(rmse=[]) for n in PARALLEL}
        prog = C.Progress(len(C.SNRS) * a.h1, f"RMSE {sim}", a.quiet)
        for j, snr in enumerate(C.SNRS):
            rng = np.random.default_rng([a.seed, 8, j, list(C.SIMS).index(sim)])
            se = {n: [] for n in PARALLEL}
            for i in range(a.h1):
                s, f = C.signal(sim, rng, snr)
                z = s + C.noise(rng, s.size)
                for n in PARALLEL:
                    e = dets[n].process(z).if_curve - f
                    se[n].append(e ** 2)
                    if snr == FIG9_SNR and i == 0:
                        r[n]["overlay"] = (f + e).tolist()
                        r.setdefault("overlay_true", f.tolist())
                prog.update()
            for n in PARALLEL:
                E = np.asarray(se[n])
                r[n]["rmse"].append(float(np.sqrt(E.mean())))
                if snr == FIG9_SNR:
                    r[n]["rmse_t"] = np.sqrt(E.mean(axis=0)).tolist()
        out["sims"][sim] = r
        C.save_json("fig8_10_parallel", out)
    return out


def plot_parallel(out):
    plt = C.plt()
    sims = list(out["sims"])
    fig, axs = plt.subplots(1, 3, figsize=(14, 4))
    for ax, sim in zip(axs, sims):
        for n in PARALLEL:
            ax.semilogy(out["snr"], out["sims"][sim][n]["rmse"], STYLE[n], label=n, ms=4)
        ax.set_title(TITLES[sim])
        ax.set_xlabel("SNR (dB)")
        ax.set_ylabel("IF RMSE (Hz)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Fig. 8 reproduction: RMSE against SNR ({out['h1']} signals per point)", fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig8_rmse_vs_snr.png", dpi=110)
    plt.close(fig)
    fig, axs = plt.subplots(1, 3, figsize=(14, 4))
    for ax, sim in zip(axs, sims):
        for n in PARALLEL:
            y = np.asarray(out["sims"][sim][n]["rmse_t"])
            ax.semilogy(np.arange(y.size) / 512.0, y, "-", label=n, lw=1)
        ax.set_title(TITLES[sim])
        ax.set_xlabel("t (s)")
        ax.set_ylabel("IF RMSE (Hz)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Fig. 9 reproduction: RMSE against time at {out['fig9_snr']} dB "
                 f"({out['h1']} signals)", fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig9_rmse_vs_time.png", dpi=110)
    plt.close(fig)
    fig, axs = plt.subplots(1, 3, figsize=(14, 4))
    for ax, sim in zip(axs, sims):
        f = np.asarray(out["sims"][sim]["overlay_true"])
        t = np.arange(f.size) / 512.0
        ax.plot(t, f, "k-", lw=2, label="true IF")
        for n in PARALLEL:
            ax.plot(t, out["sims"][sim][n]["overlay"], "-", label=n, lw=0.9)
        ax.set_title(TITLES[sim])
        ax.set_xlabel("t (s)")
        ax.set_ylabel("f (Hz)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Fig. 10 reproduction: IF estimates of one signal at {out['fig9_snr']} dB",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig10_if_overlays.png", dpi=110)
    plt.close(fig)


def write_parallel(out):
    lines = [f"{out['h1']} signals per SNR point ({out['scale']}; the paper gives no count), "
             "the same signals for every method",
             "CRPF: N = 200 / 400 / 800, multinomial resampling; CRPF-LR: local systematic "
             "resampling in N groups of 1 (the paper's PEs), CRPF-RNA: N/4 groups of 4, "
             "systematic inside, ring exchange of 1 particle per group per step; CRPF-IMH: N/2 "
             "samplers of 2 outputs, B = 10 burn-in steps; all with q = 5, the prior over the "
             "whole window, the global least-cost particle as the estimate; CRPFB: M = 2000, N = 1",
             f"Fig. 9: per-sample RMSE over the signals at {out['fig9_snr']} dB; Fig. 10: the "
             "first of those signals",
             "produced by `tools/paper/baselines.py parallel`"]
    rows = [[sim, n] + [f"{x:.2f}" for x in out["sims"][sim][n]["rmse"]]
            for sim in out["sims"] for n in PARALLEL]
    body = "\n## IF RMSE in Hz against SNR (Fig. 8)\n\n"
    body += C.md_table(["sim", "method"] + [f"{s} dB" for s in out["snr"]], rows) + "\n"
    body += f"\n## RMSE over the first and the last quarter of the window at {out['fig9_snr']} dB (Fig. 9)\n\n"
    rows = []
    for sim in out["sims"]:
        for n in PARALLEL:
            y = np.asarray(out["sims"][sim][n]["rmse_t"])
            q = y.size // 4
            rows.append([sim, n, f"{np.sqrt(np.mean(y[:q] ** 2)):.2f}",
                         f"{np.sqrt(np.mean(y[-q:] ** 2)):.2f}"])
    body += C.md_table(["sim", "method", "first quarter", "last quarter"], rows) + "\n"
    C.write_md("fig8_10_parallel", "Figs. 8-10: the parallel-resampling CRPFs", lines, body)


# ---- Fig. 11 and Tables I, II ------------------------------------------------------

PAPER_T1 = {"CRPF-detector": (0.013, 0.052, 0.104), "FB-CRPF detector": (0.025, 0.102, 0.202),
            "Proposed (CRPFB)": (1.414e-4, 2.445e-4, 2.690e-4)}
PAPER_T2 = {"CRPF": (0.012, 0.050, 0.103), "FB-CRPF": (0.024, 0.10, 0.200),
            "CRPFB": (1.412e-4, 2.440e-4, 2.680e-4)}
TIMED = ("CRPF", FB, CCM, "CRPF-LR", "CRPF-RNA", "CRPF-IMH", "CRPFB")


def run_timing(a):
    reps = a.reps
    rng = np.random.default_rng(a.seed)
    out = {"reps": reps, "sims": {}}
    for sim in C.SIMS:
        s, _ = C.signal(sim, rng, -11.0)
        z = (s + C.noise(rng, s.size)).astype(np.complex64)
        dets = {n: crpfb.Detector(config(sim, n), threshold=C.METRICS_ONLY) for n in TIMED}
        t_det = {n: [] for n in TIMED}
        t_est = {n: [] for n in TIMED}
        wall = {n: [] for n in TIMED}
        for rep in range(reps):   # interleaved: every method sees the same load
            for n in TIMED:
                # CPU time of this thread: on a loaded machine a call longer than a
                # scheduler slice waits for the CPU, which the wall clock would count
                w0 = time.perf_counter()
                t0 = time.thread_time()
                dets[n].process_raw(z)
                t1 = time.thread_time()
                w1 = time.perf_counter()
                dets[n].process(z)
                t2 = time.thread_time()
                t_det[n].append(t1 - t0)
                t_est[n].append(t2 - t1)
                wall[n].append(w1 - w0)
        out["sims"][sim] = {n: dict(detect=float(np.median(t_det[n])),
                                    estimate=float(np.median(t_est[n])),
                                    detect_wall=float(np.median(wall[n])),
                                    units=groups(sim, n)) for n in TIMED}
    out["load"] = os.getloadavg()
    out["machine"] = f"{platform.machine()}, python {platform.python_version()}"
    C.save_json("tables_timing", out)
    return out


def fmt(t):
    return f"{t * 1e3:.3f} ms" if t >= 1e-4 else f"{t * 1e6:.2f} us"


def write_timing(out):
    sims = list(out["sims"])
    lines = [f"medians of {out['reps']} windows per entry of the calling thread's CPU time "
             "(time.thread_time: a wall clock on this loaded machine counts the waits for a CPU, "
             "which grow with the call's length), methods interleaved window by window "
             "(SNR -11 dB signal plus noise), one thread, build/libcrpfb.so (-O3, float)",
             f"machine: {out['machine']}, 2 cores shared with other jobs; load average at the end "
             f"{out['load'][0]:.2f} / {out['load'][1]:.2f} / {out['load'][2]:.2f}",
             "per parallel unit: the whole time divided by the method's parallel units (the "
             "paper's convention: CRPFB M = 2000 CRPFs, CRPF-LR N PEs, CRPF-RNA N/4 PEs, CRPF-IMH "
             "N/2 samplers; the CRPF, FB-CRPF and chain count as one unit)",
             "detection = crpfb_process (track and metric, ctypes call included); estimation = "
             "crpfb_process plus the per-sample IF curve, copied out to numpy",
             "produced by `tools/paper/baselines.py timing`"]

    def table(kind, names):
        rows = []
        for n in names:
            r = [out["sims"][s][n] for s in sims]
            rows.append([n] + [fmt(x[kind]) for x in r] + [fmt(x[kind] / x["units"]) for x in r])
        return C.md_table(["method"] + [f"{s} whole" for s in sims] +
                          [f"{s} per unit" for s in sims], rows) + "\n"
    body = "\n## Table I: detection time per window\n\n" + table("detect", ("CRPF", FB, CCM, "CRPFB"))
    body += "\nThe paper's Table I (their MATLAB, their machine):\n\n"
    body += C.md_table(["method", "sim1", "sim2", "sim3"],
                       [[k] + [f"{v:g} s" for v in vs] for k, vs in PAPER_T1.items()]) + "\n"
    body += "\n## Table II: estimation time per window\n\n" + table("estimate", ("CRPF", FB, CCM, "CRPFB"))
    body += "\nThe paper's Table II:\n\n"
    body += C.md_table(["method", "sim1", "sim2", "sim3"],
                       [[k] + [f"{v:g} s" for v in vs] for k, vs in PAPER_T2.items()]) + "\n"
    body += "\n## Fig. 11: estimation time of the parallel-resampling CRPFs\n\n"
    body += table("estimate", ("CRPF", "CRPF-LR", "CRPF-RNA", "CRPF-IMH", "CRPFB"))
    body += "\n## Wall-clock medians of the detection (for reference)\n\n"
    body += C.md_table(["method"] + sims, [[n] + [fmt(out["sims"][s][n]["detect_wall"]) for s in sims]
                                           for n in TIMED]) + "\n"
    ratio = [out["sims"][s][FB]["detect"] / out["sims"][s]["CRPF"]["detect"] for s in sims]
    body += ("\nFB-CRPF / CRPF detection time: " + ", ".join(f"{s} {r:.2f}" for s, r in zip(sims, ratio))
             + " (paper: 1.9-2.0).\n")
    C.write_md("tables_timing", "Tables I and II with every row, and Fig. 11", lines, body)
    plt = C.plt()
    fig, axs = plt.subplots(1, 2, figsize=(12, 4))
    names = ("CRPF", "CRPF-LR", "CRPF-RNA", "CRPF-IMH", "CRPFB")
    w = 0.15
    for ax, per_unit in zip(axs, (False, True)):
        for i, n in enumerate(names):
            y = [out["sims"][s][n]["estimate"] / (out["sims"][s][n]["units"] if per_unit else 1)
                 for s in sims]
            ax.bar(np.arange(3) + (i - 2) * w, y, w, label=n)
        ax.set_xticks(range(3))
        ax.set_xticklabels(sims)
        ax.set_yscale("log")
        ax.set_ylabel("s per window")
        ax.set_title("per parallel unit (the paper's convention)" if per_unit else "whole, one core")
        ax.grid(alpha=0.3, axis="y")
        ax.legend(fontsize=7)
    fig.suptitle(f"Fig. 11 reproduction: estimation time (medians of {out['reps']} windows)", fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig11_time.png", dpi=110)
    plt.close(fig)


def main():
    what = sys.argv.pop(1) if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else "detect"

    def extra(p):
        p.add_argument("--reps", type=int, default=200, help="timing: windows per entry")
        p.add_argument("--sims", default="sim2", help="equal-pfa: simulations, comma-separated")
        p.add_argument("--snrs", default="-13,-11,-9", help="equal-pfa: SNRs (dB)")
        p.add_argument("--train-sizes", default="3000,10000",
                       help="equal-pfa: smaller training sets (first windows of each set)")
    a = C.parse_args(__doc__, default_h0={"detect": 20_000, "sweeps": 20_000,
                                          "equal-pfa": 40_000}.get(what, 0),
                     default_h1={"detect": 200, "sweeps": 500, "parallel": 200,
                                 "equal-pfa": 1000}.get(what, 0),
                     extra=extra)
    C.RESULTS.mkdir(parents=True, exist_ok=True)
    if what == "detect":
        out = run_detect(a)
        plot_detect(out)
        write_detect(out)
        print((C.RESULTS / "baselines_detection.md").read_text())
    elif what == "sweeps":
        out = run_sweeps(a)
        plot_sweeps(out)
        write_sweeps(out)
        print((C.RESULTS / "fig6_comparison.md").read_text())
    elif what == "parallel":
        out = run_parallel(a)
        plot_parallel(out)
        write_parallel(out)
        print((C.RESULTS / "fig8_10_parallel.md").read_text())
    elif what == "equal-pfa":
        write_detect(run_equal_pfa(a))
        print((C.RESULTS / "baselines_detection.md").read_text())
    elif what == "timing":
        write_timing(run_timing(a))
        print((C.RESULTS / "tables_timing.md").read_text())
    else:
        raise SystemExit(f"unknown part {what!r}: detect, sweeps, parallel, timing, equal-pfa")


if __name__ == "__main__":
    main()
