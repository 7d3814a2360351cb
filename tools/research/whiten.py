#!/usr/bin/env python3
"""whiten.py - the whitening stage (crpfb_config.whiten) on coloured and tonal
backgrounds: realised false-alarm rates and Pd, with and without it.

The paper's sim2 detector (crpfb.Config.sim2()), the table threshold for
Gaussian noise at a nominal P_fa (default 1e-2), run through crpfb.Stream as
crpfb-detect runs it: the running noise floor, one window every W samples
(hop = window, so windows are disjoint), and with whitening the background
learned by the stream from its own windows (docs/whiten.md). Every
background has unit power in its white or coloured part; a tone of x dB has
power 10^(x/10) on top of unit white noise.

    nice -n 10 python3 tools/research/whiten.py                  # the tables of docs/results/noise/whiten.md
    nice -n 10 python3 tools/research/whiten.py --windows 500 --signals 100   # quick

Prints markdown tables: realised P_fa per background (off / on), Pd of s1
chirps (crpfb.signals.s1) at -10 dB in white noise and on the tone's
background (with the subset whose IF crosses the tone), Pd at -12 dB in white
noise, and P_fa per prediction order.
"""
import argparse
import math
import os
import platform
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import crpfb  # noqa: E402
from crpfb import signals  # noqa: E402

FS = 512.0
TONE_F = 23.4              # Hz, the single tone (inside the field of view, +-80 Hz)
TWO_TONES = (-31.7, 47.3)  # Hz
TONE_AT_EDGE = 70.0        # Hz


def white(rng, n):
    return (rng.standard_normal(n) + 1j * rng.standard_normal(n)) / math.sqrt(2.0)


def ar1(rng, n, pole):
    """Stationary complex AR(1) of unit power: x[k] = pole x[k-1] + sqrt(1 - pole^2) w[k]."""
    from scipy.signal import lfilter
    w = white(rng, n) * math.sqrt(1.0 - pole * pole)
    x0 = white(rng, 1)[0]
    x, _ = lfilter([1.0], [1.0, -pole], w, zi=[pole * x0])
    return x


def pink(rng, n):
    """Complex 1/|f| noise of unit power (shaped in one FFT over the whole stream)."""
    f = np.fft.fftfreq(n, 1.0 / FS)
    f0 = FS / n
    shape = 1.0 / np.sqrt(np.maximum(np.abs(f), f0))
    x = np.fft.ifft(np.fft.fft(white(rng, n)) * shape)
    return x / math.sqrt(np.mean(np.abs(x) ** 2))


def tones(rng, n, freqs, db):
    t = np.arange(n) / FS
    a = math.sqrt(10.0 ** (db / 10.0))
    return sum(a * np.exp(1j * (2 * math.pi * f * t + rng.uniform(0, 2 * math.pi))) for f in freqs)


BACKGROUNDS = {
    "white Gaussian": lambda rng, n: white(rng, n),
    "AR(1) pole 0.5": lambda rng, n: ar1(rng, n, 0.5),
    "AR(1) pole 0.9": lambda rng, n: ar1(rng, n, 0.9),
    "AR(1) pole 0.95": lambda rng, n: ar1(rng, n, 0.95),
    "pink (1/f)": lambda rng, n: pink(rng, n),
    "white + tone 0 dB": lambda rng, n: white(rng, n) + tones(rng, n, (TONE_F,), 0.0),
    "white + tone 10 dB": lambda rng, n: white(rng, n) + tones(rng, n, (TONE_F,), 10.0),
    "white + two tones 10 dB": lambda rng, n: white(rng, n) + tones(rng, n, TWO_TONES, 10.0),
}
# for the Pd table only: the tone far from where most s1 chirps' IF lies
PD_ONLY = {"white + tone 10 dB at 70 Hz":
           lambda rng, n: white(rng, n) + tones(rng, n, (TONE_AT_EDGE,), 10.0)}


def run_stream(order, z, thr, W):
    """Decisions of every window of z (disjoint windows) through crpfb.Stream."""
    s = crpfb.Stream(crpfb.Config.sim2(whiten_order=order), hop=W, threshold=thr)
    ws = s.push(z)
    return np.array([w.detected for w in ws])


def pfa_table(args, thr, W):
    rows = []
    for i, (name, gen) in enumerate(BACKGROUNDS.items()):
        rng = np.random.default_rng(1000 + i)
        z = gen(rng, args.windows * W)
        row = [name]
        for order in (0, args.order):
            d = run_stream(order, z, thr, W)
            row.append(d.mean())
        rows.append(row)
        print(f"  {name}: {row[1]:.4f} / {row[2]:.4f}", file=sys.stderr)
    return rows


def pd_run(args, thr, W, background, snr_db, order, seed):
    """Pd of s1 chirps in every 4th window of a stream of `background`; the
    three others are noise only. Returns (Pd, Pd of chirps crossing the tone,
    their count, P_fa of the noise windows)."""
    rng = np.random.default_rng(seed)
    nsig = args.signals
    z = {**BACKGROUNDS, **PD_ONLY}[background](rng, 4 * nsig * W)
    ftone = TONE_AT_EDGE if "70 Hz" in background else TONE_F
    cross = np.zeros(nsig, dtype=bool)
    for j in range(nsig):
        s, f = signals.s1(rng, T=W / FS, snr_db=snr_db)
        cross[j] = f.min() < ftone < f.max()
        a = (4 * j + 3) * W
        z[a:a + W] += s
    d = run_stream(order, z, thr, W).reshape(nsig, 4)
    hit = d[:, 3]
    pd_cross = hit[cross].mean() if cross.any() else float("nan")
    return hit.mean(), pd_cross, int(cross.sum()), d[:, :3].mean()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--windows", type=int, default=3000, help="H0 windows per background")
    ap.add_argument("--signals", type=int, default=500, help="signals per Pd point")
    ap.add_argument("--order", type=int, default=8, help="prediction order with whitening on")
    ap.add_argument("--pfa", type=float, default=1e-2)
    ap.add_argument("--orders", default="2,4,8,16",
                    help="orders of the order sweep ('' skips it)")
    ap.add_argument("--sweep-windows", type=int, default=1000)
    ap.add_argument("--recording", type=int, default=0, metavar="SEEDS",
                    help="also BM003.wav through crpfb-detect (tools/paper/recording.py) with "
                         "this many noise realisations per SNR, --whiten 0 and ORDER")
    args = ap.parse_args()
    cfg = crpfb.Config.sim2()
    W = cfg.window_length
    thr = crpfb.threshold_lookup(cfg, args.pfa)
    t0 = time.time()
    print(f"sim2 (M = {cfg.filters}), table threshold {thr:.4g} at nominal P_fa {args.pfa:g}, "
          f"crpfb.Stream (noise floor, hop = window = {W}), whitening order "
          f"{args.order}, memory 64 (the stream learns the windows without a detection more "
          f"than 4 window lengths after the last one, any for the first 16; in a run of "
          f"detections that has lasted 64 window lengths, those without one, and those with one "
          f"after 64 window lengths of nothing else)\n")

    print(f"### Realised P_fa, {args.windows} H0 windows each\n")
    print("| background | whitening off | whitening on |")
    print("|---|---|---|")
    for name, off, on in pfa_table(args, thr, W):
        print(f"| {name} | {off:.4f} | {on:.4f} |")

    print(f"\n### Pd of s1 chirps, {args.signals} signals per point "
          "(every 4th window; the others give the P_fa column)\n")
    print("| background | SNR | whitening | Pd | Pd, IF crossing the tone (n) | P_fa |")
    print("|---|---|---|---|---|---|")
    points = [("white Gaussian", -10.0), ("white + tone 10 dB", -10.0),
              ("white + tone 10 dB at 70 Hz", -10.0), ("white Gaussian", -12.0),
              ("white + tone 10 dB", -12.0)]
    for k, (bg, snr) in enumerate(points):
        for order in (0, args.order):
            pd, pdc, nc, pf = pd_run(args, thr, W, bg, snr, order, seed=2000 + k)
            cross = f"{pdc:.3f} ({nc})" if "tone" in bg else "-"
            print(f"| {bg} | {snr:g} dB | {'on' if order else 'off'} | {pd:.3f} | {cross} | "
                  f"{pf:.4f} |")
            print(f"  {bg} {snr} {order}: {pd:.3f}", file=sys.stderr)

    orders = [int(x) for x in args.orders.split(",") if x]
    if orders:
        names = ["white Gaussian", "AR(1) pole 0.95", "pink (1/f)", "white + tone 10 dB",
                 "white + two tones 10 dB"]
        print(f"\n### Realised P_fa per prediction order, {args.sweep_windows} H0 windows each\n")
        print("| background | " + " | ".join(f"p = {p}" for p in orders) + " |")
        print("|---|" + "---|" * len(orders))
        for i, name in enumerate(names):
            rng = np.random.default_rng(3000 + i)
            z = BACKGROUNDS[name](rng, args.sweep_windows * W)
            vals = [run_stream(p, z, thr, W).mean() for p in orders]
            print(f"| {name} | " + " | ".join(f"{v:.4f}" for v in vals) + " |")

    # a tone that appears in the middle of a stream: windows until it is background
    print("\n### A tone 10 dB above white noise that appears after 200 windows\n")
    print("| windows after the onset | share of windows detected (20 streams) |")
    print("|---|---|")
    counts = np.zeros(120)
    for k in range(20):
        rng = np.random.default_rng(4000 + k)
        z = white(rng, 320 * W)
        z[200 * W:] += tones(rng, 120 * W, (TONE_F,), 10.0)
        counts += run_stream(args.order, z, thr, W)[200:]
    for a, b in ((0, 10), (10, 30), (30, 40), (40, 50), (50, 80), (80, 120)):
        print(f"| {a}..{b - 1} | {counts[a:b].sum() / (20 * (b - a)):.3f} |")

    if args.recording:
        sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "paper"))
        import recording  # noqa: E402
        print(f"\n### BM003.wav through crpfb-detect (P_fa 1e-3 from the table, noise floor, hop "
              f"128; {args.recording} noise realisations per SNR)\n")
        print("| calls at | whitening | Pd (call windows) | false alarms / call-free windows | rate |")
        print("|---|---|---|---|---|")
        for order in (0, args.order):
            _, _, _, rows = recording.evaluate(args.recording, ("--whiten", str(order)))
            for r in rows:
                print(f"| {r['snr_db']} dB | {'on' if order else 'off'} | {r['pd']:.3f} "
                      f"({r['call_windows']}) | {r['false_alarms']} / {r['call_free_windows']} | "
                      f"{r['pfa']:.2e} |")

    rng = np.random.default_rng(9)
    z = white(rng, 400 * W)
    for order in (0, args.order):
        s = crpfb.Stream(crpfb.Config.sim2(whiten_order=order), hop=W, threshold=thr)
        t1 = time.perf_counter()
        s.push(z)
        dt = (time.perf_counter() - t1) / 400
        print(f"\nwhitening {'on' if order else 'off'}: {dt * 1e3:.2f} ms per window "
              "(stream, one channel, white noise, including Python's push)")
    print(f"\n{time.time() - t0:.0f} s on {platform.processor() or platform.machine()} "
          f"({os.cpu_count()} cores), {crpfb.library().path.name}")


if __name__ == "__main__":
    main()
