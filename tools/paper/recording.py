"""A real recording through crpfb-detect: BM003.wav (mouse ultrasonic calls).

tests/data/BM003.wav (300 kHz, 0.4 s, three calls between 60 and 85 kHz;
CC0, see BM003.wav.description.txt) is labelled from the clean recording
(spectrogram energy in 50-95 kHz), then white Gaussian noise is added so that
the calls sit at -7, -10 and -13 dB per complex sample, and each noisy file
goes through

    crpfb-detect --preset sim2 --mix 72500 --rate 512 NOISY.wav

(the paper's sim2; --presets compares others on the same files; mixed from 72.5 kHz to complex baseband, the samples read as taken at
512 Hz: the calls land within +-25 Hz of sim2's band centre). A window is a
call window when at least 90 % of it lies inside a labelled call, call-free
when it is at least 2 ms from every call; Pd is the fraction of call windows
detected, the false-alarm rate that of the call-free windows.

SNR: the call's power is the in-band (50-95 kHz) power of the recording
during the calls less that outside them; after mixing, the call's component
in the detector's band carries half of a real signal's power, so
SNR = (P_call / 2) / sigma^2 with sigma^2 the variance of the added noise
(the complex noise power per sample after mixing).

    python3 tools/paper/recording.py [--seeds 10]   -> docs/results/recording.{json,md,png}
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import scipy.io.wavfile as wavfile
import scipy.signal as ss

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))

from crpfb.recordings import read_samples  # noqa: E402

WAV = REPO / "tests" / "data" / "BM003.wav"
RESULTS = REPO / "docs" / "results"
MIX = 72500.0
RATE = 512.0
BAND = (50e3, 95e3)
SNRS = (-7, -10, -13)
WINDOW = 512
HOP = 128


def load():
    """The clean recording as crpfb-detect reads it (libsndfile's floats:
    the 16-bit integers over 32768)."""
    z, fs = read_samples(WAV)
    return fs, z.real.astype(np.float64)


def _band_energy(x, fs, nperseg=512):
    f, t, S = ss.spectrogram(x, fs=fs, nperseg=nperseg, noverlap=nperseg // 2)
    band = (f >= BAND[0]) & (f <= BAND[1])
    return t, S[band].sum(0)


def call_segments(x, fs, rise_db=2.0, min_ms=5.0):
    """Calls as (first sample, end sample) from the clean recording: frames
    whose in-band energy is rise_db above the median, merged, at least min_ms."""
    t, e = _band_energy(x, fs)
    on = 10 * np.log10(e / np.median(e)) > rise_db
    segs, start = [], None
    for i, v in enumerate(np.append(on, False)):
        if v and start is None:
            start = i
        if not v and start is not None:
            a, b = t[start] - 256 / fs, t[i - 1] + 256 / fs
            if b - a >= min_ms * 1e-3:
                segs.append((int(a * fs), int(b * fs)))
            start = None
    return segs


def call_power(x, fs, segs):
    """In-band power of the calls: in-band power inside the calls less outside."""
    sos = ss.butter(8, BAND, btype="bandpass", fs=fs, output="sos")
    y = ss.sosfiltfilt(sos, x) ** 2
    inside = np.zeros(x.size, bool)
    for a, b in segs:
        inside[a:b] = True
    return float(y[inside].mean() - y[~inside].mean())


def noisy(x, fs, segs, snr_db, seed):
    """x plus real white Gaussian noise putting the calls at snr_db."""
    sigma2 = call_power(x, fs, segs) / 2 / 10 ** (snr_db / 10)
    rng = np.random.default_rng(seed)
    return x + rng.normal(0.0, np.sqrt(sigma2), x.size)


def detector_binary():
    return os.environ.get("CRPFB_DETECT", str(REPO / "build" / "bin" / "crpfb-detect"))


def detect(y, fs, extra=()):
    """Run crpfb-detect on y (written as a float WAV); the JSON objects."""
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "noisy.wav"
        wavfile.write(path, int(fs), y.astype(np.float32))
        r = subprocess.run([detector_binary(), "--mix", str(MIX), "--rate", str(RATE), *extra,
                            str(path)], capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise RuntimeError(f"crpfb-detect failed ({r.returncode}): {r.stderr.strip()}")
    lines = [json.loads(line) for line in r.stdout.splitlines()]
    return [x for x in lines if x.get("type") == "window"]


def score(windows, segs, n, margin):
    """(call windows detected, call windows, call-free detected, call-free)."""
    inside = np.zeros(n + 1, np.int64)
    near = np.zeros(n, bool)
    for a, b in segs:
        inside[a + 1:b + 1] += 1
        near[max(0, a - margin):b + margin] = True
    cum = np.cumsum(inside > 0)
    near_cum = np.concatenate([[0], np.cumsum(near)])
    hit = calls = fa = free = 0
    for w in windows:
        if "error" in w:
            continue
        s = w["start"]
        covered = cum[s + WINDOW] - cum[s]
        if covered >= 0.9 * WINDOW:
            calls += 1
            hit += w["detected"]
        elif near_cum[s + WINDOW] - near_cum[s] == 0:
            free += 1
            fa += w["detected"]
    return hit, calls, fa, free


def evaluate(seeds, extra=()):
    fs, x = load()
    segs = call_segments(x, fs)
    margin = int(2e-3 * fs)
    rows = []
    for snr in SNRS:
        tot = np.zeros(4, np.int64)
        for seed in range(seeds):
            w = detect(noisy(x, fs, segs, snr, 1000 * (snr + 100) + seed), fs, extra)
            tot += score(w, segs, x.size, margin)
        rows.append(dict(snr_db=snr, pd=tot[0] / tot[1], call_windows=int(tot[1]),
                         false_alarms=int(tot[2]), call_free_windows=int(tot[3]),
                         pfa=tot[2] / tot[3]))
    return fs, x, segs, rows


def plot(fs, x, segs, snr, seed, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    y = noisy(x, fs, segs, snr, seed)
    windows = detect(y, fs)
    f, t, S = ss.spectrogram(y, fs=fs, nperseg=512, noverlap=384)
    fig, ax = plt.subplots(figsize=(10, 4.5))
    ax.pcolormesh(t * 1e3, f / 1e3, 10 * np.log10(S + 1e-20), shading="auto", cmap="Greys",
                  rasterized=True)
    first = True
    for w in windows:
        if "error" in w or not w["detected"]:
            continue
        k = np.arange(len(w["freq"]))
        tt = (w["start"] + (k + 0.5) * WINDOW / len(k)) / fs * 1e3
        ax.plot(tt, np.array(w["freq"]) / 1e3, "-", color="tab:red", lw=0.8,  # absolute Hz
                label="tracks of detected windows" if first else None)
        first = False
    for i, (a, b) in enumerate(segs):
        ax.axvspan(a / fs * 1e3, b / fs * 1e3, ymin=0.97, ymax=1.0, color="tab:blue",
                   label="calls (labels from the clean recording)" if i == 0 else None)
    ax.set_ylim(20, 130)
    ax.set_xlabel("time (ms)")
    ax.set_ylabel("frequency (kHz)")
    ax.set_title(f"BM003.wav with white noise, calls at {snr} dB: crpfb-detect --mix 72500 "
                 f"--rate 512 (sim2, P_fa 1e-3)")
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def compare(presets, seeds):
    """The same noisy recordings through several presets: one markdown table."""
    print(f"`python3 tools/paper/recording.py --presets '{','.join(presets)}' --seeds {seeds}`")
    print()
    print("| calls at | preset | Pd (call windows) | false alarms / call-free windows | rate |")
    print("|---|---|---|---|---|")
    # an entry may carry options of its own after the preset ("best-sim2 --whiten 4")
    results = {name: evaluate(seeds, ("--preset", *name.split()))[3] for name in presets}
    for i, snr in enumerate(SNRS):
        for name in presets:
            r = results[name][i]
            print(f"| {snr} dB | {name} | {r['pd']:.3f} ({r['call_windows']}) | "
                  f"{r['false_alarms']} / {r['call_free_windows']} | {r['pfa']:.2e} |")
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--seeds", type=int, default=10, help="noise realisations per SNR")
    p.add_argument("--presets", help="comma-separated crpfb-detect presets, each optionally "
                   "with options of its own ('sim2,best-sim2 --whiten 4'): print their table "
                   "side by side on the same noisy files (nothing written)")
    a = p.parse_args()
    if a.presets:
        return compare(a.presets.split(","), a.seeds)
    fs, x, segs, rows = evaluate(a.seeds, ("--preset", "sim2"))  # the paper's (not the default)
    RESULTS.mkdir(parents=True, exist_ok=True)
    out = dict(recording="tests/data/BM003.wav", sample_rate=fs, segments=segs, seeds=a.seeds,
               command=f"crpfb-detect --preset sim2 --mix {MIX:g} --rate {RATE:g} NOISY.wav", rows=rows)
    (RESULTS / "recording.json").write_text(json.dumps(out, indent=1) + "\n")
    lines = ["# BM003.wav through crpfb-detect", "",
             f"`python3 tools/paper/recording.py --seeds {a.seeds}` ({a.seeds} noise realisations "
             "per SNR; sim2, P_fa 1e-3 from the table, noise floor normalisation, hop 128).", "",
             "| calls at | Pd (call windows) | false alarms / call-free windows | rate |",
             "|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['snr_db']} dB | {r['pd']:.3f} ({r['call_windows']}) | "
                     f"{r['false_alarms']} / {r['call_free_windows']} | {r['pfa']:.2e} |")
    # the sections after the table (events, presets, stages) are kept as they are
    md = RESULTS / "recording.md"
    old = md.read_text() if md.exists() else ""
    rest = old[old.find("\n## "):] if "\n## " in old else ""
    md.write_text("\n".join(lines) + "\n" + rest)
    print("\n".join(lines))
    plot(fs, x, segs, -10, 1, RESULTS / "recording_bm003.png")


if __name__ == "__main__":
    sys.exit(main())
