"""Realised false-alarm rates of best-sim2 on real noise mixed to baseband,
told so (front_end_real_input=1), against the table thresholds made on
circular noise (the tools' "auto" lookup for P_fa 1e-2 and 1e-3).

    python3 tools/research/real_input_pfa.py [WINDOWS]     (default 30000)

Each window: 512 real samples times exp(-2 pi i (w n + phi)), w and phi
uniform (a fresh mix per window). Prints one markdown row per noise.
"""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools" / "python"))
import crpfb  # noqa: E402

NOISES = {
    "real Gaussian": lambda rng: rng.standard_normal(512),
    "real Laplace": lambda rng: rng.laplace(size=512),
    "real Gaussian, 1 % impulses 20 dB up": lambda rng: rng.standard_normal(512) * np.where(
        rng.random(512) < 0.01, 10.0, 1.0),
}


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 30000
    best = crpfb.Config.best("sim2")
    t2 = crpfb.threshold_lookup(best, 1e-2, method="auto")
    t3 = crpfb.threshold_lookup(best, 1e-3, method="auto")
    det = crpfb.Detector(crpfb.Config.best("sim2", front_end_real_input=1), threshold=np.inf)
    print(f"{n} windows per noise; table thresholds {t2:.3f} (1e-2), {t3:.3f} (1e-3)\n")
    print("| noise | realised P_fa at 1e-2 | at 1e-3 | median estimated shape |")
    print("|---|---|---|---|")
    for name, gen in NOISES.items():
        rng = np.random.default_rng(5)
        m, s = np.empty(n), np.empty(n)
        for i in range(n):
            w = rng.uniform(-0.5, 0.5)
            z = gen(rng) * np.exp(-2j * np.pi * (w * np.arange(512) + rng.random()))
            r = det.process(z, if_curve=False)
            m[i], s[i] = r.metric, r.front_end_shape
        print(f"| {name} | {np.mean(m > t2):.4f} | {np.mean(m > t3):.5f} | {np.median(s):.2f} |",
              flush=True)


if __name__ == "__main__":
    main()
