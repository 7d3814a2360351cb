"""BM003.wav through the best preset's stages one at a time: which stage
gains and which loses on a real recording.

    python3 tools/research/recording_stages.py SNR_DB SEEDS   (e.g. -10 3)

The noisy files of tools/paper/recording.py (the same seeds), run through
crpfb.archive.detect as crpfb-detect runs them (--mix 72500 --rate 512, hop
128, noise floor), each variant with its own tail threshold for P_fa 1e-3
calibrated on 5,000 noise windows, so the variants compare at equal nominal
rates. Prints one markdown row per variant.
"""
import sys, tempfile, time
from pathlib import Path
REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "paper")); sys.path.insert(0, str(REPO / "tools" / "python"))
import numpy as np, scipy.io.wavfile as wavfile
import recording as r
from crpfb import archive
VARIANTS = {
  "sim2 (paper)": dict(preset="sim2"),
  "sim2 + adaptive front end": dict(preset="sim2", front_end_adaptive=1, front_end_shape=0.0),
  "best-sim2, linear front end": dict(preset="best-sim2", front_end_adaptive=0, front_end_shape=1.0),
  "best-sim2": dict(preset="best-sim2"),
}
from distributed import Client
CLIENT = Client(processes=False, n_workers=1, threads_per_worker=1)  # in-process: one worker
snr, seeds = int(sys.argv[1]), int(sys.argv[2])
fs, x = r.load(); segs = r.call_segments(x, fs); margin = int(2e-3 * fs)
d = tempfile.mkdtemp()
paths = []
for seed in range(seeds):
    y = r.noisy(x, fs, segs, snr, 1000 * (snr + 100) + seed)
    p = Path(d) / f"n{seed}.wav"; wavfile.write(p, int(fs), y.astype(np.float32)); paths.append(str(p))
for name, v in VARIANTS.items():
    t = time.time()
    tab = archive.detect(paths, mix=r.MIX, rate=r.RATE, hop=r.HOP, calibrate_windows=5000, pfa=1e-3, client=CLIENT, quiet=True, **v)
    tot = np.zeros(4, int)
    for p in paths:
        rows = tab[tab["path"] == p] if "path" in tab.columns else tab[tab["file"] == p]
        w = [dict(start=int(a), detected=bool(b)) for a, b in zip(rows["start"], rows["detected"])]
        tot += r.score(w, segs, x.size, margin)
    print(f"| {snr} dB | {name} | {tot[0]/tot[1]:.3f} ({tot[1]}) | {tot[2]} / {tot[3]} | {tot[2]/tot[3]:.2e} | {time.time()-t:.0f} s |", flush=True)
