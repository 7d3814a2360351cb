"""Research bench: Pd against SNR at a realised false-alarm rate, for any
detector configuration, over several signal families and noises.

Every detector is a function of a batch of windows (complex [B, n]) that
returns one statistic per window. Its threshold for P_fa comes from
--h0-cal noise-only windows by the tail estimator crpfb_calibrate gives
(crpfb_threshold_tail: exponential tail over the top 5 %), and its realised
false-alarm rate is counted on --h0-check *other* noise-only windows. All
detectors see the same windows (paired comparison). Time per window is the
median over the batches of (batch time / batch size), 1 thread.

    python3 tools/research/bench.py --detectors crpfb,beyond,followup,soap,soap-fe --h1 300
    python3 tools/research/bench.py --families s1 --noises cgg0.5 --snrs=-12 --no-write \
        --detectors "crpfb,lib:followup_candidates=8/followup_spans=2/followup_freq_cells=4"

The limit: "clairvoyant-coherent" and "clairvoyant-subinterval" know the
true phase of each window's signal (class Clairvoyant); their run at SNRs
-17..-10 is bench_limits.json, and --limits adds its rows (dashed) to any
result, --replot redraws existing ones with them:

    python3 tools/research/limits.py        # the limits run + limits.md
    python3 tools/research/bench.py --replot main headline --limits docs/results/beyond/bench_limits.json

Results: docs/results/beyond/bench_<tag>.{json,md,png}.
"""

import argparse
import json
import math
import sys
import time
import zlib
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))

import crpfb  # noqa: E402
from crpfb import signals  # noqa: E402

OUT = REPO / "docs" / "results" / "beyond"
FS = 512.0
T = 1.0
N = int(FS * T)
PFA = 1e-3

# ---- signal families (T = 1 s, inside sim2's field of view |f| <= 80 Hz, |c| <= 120 Hz/s) ----


def _unit_power(s, snr_db):
    return s * math.sqrt(10 ** (snr_db / 10) / np.mean(np.abs(s) ** 2))


def _from_if(f):
    return np.exp(2j * np.pi * np.cumsum(f) / FS)


def fam_s1(rng, snr):
    return signals.s1(rng, T, snr, b=0.6)[0]


def fam_s1_const(rng, snr):
    return signals.s1(rng, T, snr, b=0.0)[0]


def fam_s2(rng, snr):
    return signals.s2(rng, T, snr)[0]


def fam_sfm(rng, snr):
    """Sinusoidal FM of random period 0.7..2 s and phase, |c| <= 100 Hz/s."""
    t = np.arange(N) / FS
    tp = rng.uniform(0.7, 2.0)
    A = rng.uniform(5.0, min(30.0, 100.0 * tp / (2 * np.pi)))
    f0 = rng.uniform(-(70.0 - A), 70.0 - A)
    f = f0 + A * np.sin(2 * np.pi * t / tp + rng.uniform(0, 2 * np.pi))
    return _unit_power(_from_if(f), snr)


def fam_kink(rng, snr):
    """IF of two straight pieces (chirps in [-80, 80] Hz/s) meeting at 0.3..0.7 s."""
    t = np.arange(N) / FS
    t0 = rng.uniform(0.3, 0.7)
    c1, c2 = rng.uniform(-80.0, 80.0, 2)
    f = np.where(t < t0, c1 * (t - t0), c2 * (t - t0))
    f = f - 0.5 * (f.max() + f.min()) + rng.uniform(-20.0, 20.0)
    return _unit_power(_from_if(f), snr)


def fam_fading(rng, snr):
    """s1's phase with a Rayleigh-fading gain (complex Gaussian, 1 Hz Doppler)."""
    s = signals.s1(rng, T, 0.0, b=0.0)[0]
    k = 6
    g = (rng.normal(size=k) + 1j * rng.normal(size=k)) / math.sqrt(2 * k)
    t = np.arange(N) / FS
    gain = sum(g[i] * np.exp(2j * np.pi * rng.uniform(-1, 1) * t) for i in range(k))
    s = s * gain
    return s * math.sqrt(10 ** (snr / 10) / 1.0)  # mean power over the ensemble


FAMILIES = {"s1": fam_s1, "s1-const": fam_s1_const, "s2": fam_s2, "sfm": fam_sfm,
            "kink": fam_kink, "s1-fading": fam_fading}
NOISES = {"cgg0.5": 0.5, "gauss": 1.0, "cgg0.3": 0.3, "cgg0.7": 0.7,
          "impulsive": "impulsive"}


def noise_samples(rng, n, shape):
    """n noise samples of unit power: CGG of this shape, or "impulsive" (complex
    Gaussian with 1 % of the samples 20 dB stronger, then scaled to unit power)."""
    if shape == "impulsive":
        w = (rng.standard_normal(n) + 1j * rng.standard_normal(n)) / math.sqrt(2)
        w[rng.random(n) < 0.01] *= 10.0
        return w / math.sqrt(1 + 0.01 * 99)
    return signals.cgg_noise(rng, n, shape=shape)

# ---- detectors ------------------------------------------------------------------


class LibraryDetector:
    """A configuration of the library (any Config overrides)."""

    def __init__(self, **overrides):
        self.cfg = crpfb.Config.sim2(**overrides)
        self.det = crpfb.Detector(self.cfg)
        self.det.set_threads(1)

    def __call__(self, z):
        return np.array([self.det.metric(w) for w in z])


class SoapPeer:
    """Spectrogram plus Viterbi (SOAP-like): |FFT|^2 of segments of seg
    samples zero-padded to nfft, normalised to unit mean under white noise;
    the statistic is the largest sum of powers along a path through the
    segments that moves at most `jump` bins per segment (Viterbi), over the
    bins inside sim2's field of view."""

    def __init__(self, seg=64, nfft=128, jump=1, fmax=80.0):
        self.seg, self.nfft, self.jump = seg, nfft, jump
        freqs = np.fft.fftfreq(nfft, 1 / FS)
        self.bins = np.flatnonzero(np.abs(freqs) <= fmax + FS / nfft / 2)

    def __call__(self, z):
        B = z.shape[0]
        x = z.reshape(B, -1, self.seg)
        P = np.abs(np.fft.fft(x, self.nfft, axis=2)) ** 2 / self.seg
        P = P[:, :, self.bins]
        dp = P[:, 0]
        for t in range(1, P.shape[1]):
            m = dp.copy()
            for j in range(1, self.jump + 1):
                m[:, j:] = np.maximum(m[:, j:], dp[:, :-j])
                m[:, :-j] = np.maximum(m[:, :-j], dp[:, j:])
            dp = m + P[:, t]
        return dp.max(axis=1)


class NoiseMatched:
    """A detector whose front end is matched to the noise of the rows it
    runs on (front_end_shape = the CGG shape, 1 = linear for the Gaussian):
    run() calls set_noise(shape) before each noise. `inner(shape)` makes the
    detector for a shape; the front end is applied to the samples unless
    `inner` takes it itself (library configurations do)."""

    def __init__(self, inner, in_library=False):
        self.inner, self.in_library, self.made, self.shape = inner, in_library, {}, None

    def set_noise(self, shape):
        self.shape = shape
        if shape not in self.made:
            self.made[shape] = self.inner(shape if self.in_library else None)

    def __call__(self, z):
        det = self.made[self.shape]
        shape = _matched_shape(self.shape)
        if self.in_library or shape >= 1.0:
            return det(z)
        return det(np.stack([crpfb.reference.front_end(w, shape) for w in z]))


class Clairvoyant:
    """The physical limit of a detector that knows the signal's true phase phi
    (its IF, integrated; a constant per span does not matter): the samples go
    through the front end matched to the noise (the library's, modelled by
    crpfb.reference.front_end: the phase for CGG(0.5), identity for the
    Gaussian), are dechirped by exp(-j phi) and summed coherently.

    coherent:    |sum_n y_n exp(-j phi_n)|^2 over the whole window
                 (= N^2 A^2 on a noiseless tone of amplitude A, linear front end);
    subinterval: sum_k |sum_{n in k} y_n exp(-j phi_n)|^2 / L over the K
                 subintervals of L samples: the bank's Psi on the true track.

    Called as det(z, phi) (needs_phase): on noise-only windows phi is the
    phase of a random s1 signal. For circular i.i.d. noise the H0 law does not
    depend on phi (each sample's rotation leaves its law unchanged and the
    front end commutes with it), so one threshold per noise serves every family."""

    needs_phase = True

    def __init__(self, mode, sub=32):
        if mode not in ("coherent", "subinterval"):
            raise ValueError(mode)
        self.mode, self.sub, self.shape = mode, sub, 1.0

    def set_noise(self, shape):
        self.shape = _matched_shape(shape)

    def __call__(self, z, phi):
        d = front_end_batch(z, self.shape) * np.exp(-1j * np.asarray(phi))
        return clairvoyant_statistic(d, self.mode, self.sub)


def clairvoyant_statistic(d, mode, sub=32):
    """d: dechirped windows [B, n]. coherent: |sum d|^2; subinterval: the sum
    over subintervals of sub samples of |sum d|^2 / sub."""
    if mode == "coherent":
        return np.abs(d.sum(axis=1)) ** 2
    B, n = d.shape
    return (np.abs(d.reshape(B, n // sub, sub).sum(axis=2)) ** 2).sum(axis=1) / sub


def front_end_batch(z, shape):
    """crpfb.reference.front_end (non-adaptive) on every row of z [B, n]:
    z |z|^(2 shape - 2) (0 where z = 0), each row scaled to unit mean power;
    z itself for shape 0 or 1."""
    z = np.asarray(z, dtype=np.complex128)
    if not 0.0 < shape < 1.0:
        return z
    a = np.abs(z)
    safe = np.where(a > 0, a, 1.0)
    g = np.where(a > 0, z * safe ** (2.0 * shape - 2.0), 0.0)
    power = np.sum(np.abs(g) ** 2, axis=1, keepdims=True)
    return g * np.sqrt(z.shape[1] / np.where(power > 0, power, z.shape[1]))


def _matched_shape(shape):
    """The front end's shape for a noise: the CGG shape clamped to [0.5, 1]
    (below 0.5 the phase is as good at these SNRs: docs/robustness.md); the
    impulsive noise's tails are heavy, so the phase."""
    return 0.5 if shape == "impulsive" else min(max(shape, 0.5), 1.0)


def _matched_library(**overrides):
    return NoiseMatched(lambda shape: LibraryDetector(
        **dict(overrides, front_end_shape=_matched_shape(shape))), in_library=True)


def make_detector(name):
    if name == "crpfb":
        return "CRPFB (paper)", LibraryDetector()
    if name == "beyond":  # crpfb.BEYOND_PAPER with its front end matched to the noise
        return "best: front end + CRPFB + follow-up", _matched_library(**crpfb.BEYOND_PAPER)
    if name == "adaptive":  # the best detector whose front end estimates the shape per window
        return "best, adaptive front end", LibraryDetector(
            **dict(crpfb.BEYOND_PAPER, front_end_shape=0.0, front_end_adaptive=1))
    if name == "beyond-energy":  # the best detector, linear, each window scaled to unit power
        inner = LibraryDetector(**dict(crpfb.BEYOND_PAPER, front_end_shape=0.0))
        return "best, linear, unit-power windows", lambda z: inner(
            z / np.sqrt(np.mean(np.abs(z) ** 2, axis=1, keepdims=True)))
    if name.startswith("adaptive-clip"):  # adaptive shape, |z| clipped at sqrt(K) robust rms
        K = float(name.split(":")[1]) if ":" in name else 16.0
        inner = LibraryDetector(**dict(crpfb.BEYOND_PAPER, front_end_shape=0.0))

        def run_clip(z):
            out = []
            for w in z:
                s = crpfb.reference.shape_estimate(w)
                a = np.abs(w)
                scale2 = np.exp(np.mean(np.log(a[a > 0] ** 2)) + np.euler_gamma)
                ac = np.minimum(a, np.sqrt(K * scale2))
                g = np.where(a > 0, w / np.where(a > 0, a, 1) * ac ** (2 * s - 1), 0)
                out.append(g / np.sqrt(np.mean(np.abs(g) ** 2)))
            return inner(np.stack(out))
        return f"best, adaptive, clipped at {K:g} x robust power", run_clip
    if name.startswith("adaptive-spec"):  # adaptive shape, power from a trimmed spectrum
        keep = int(name.split(":")[1]) if ":" in name else 28
        inner = LibraryDetector(**dict(crpfb.BEYOND_PAPER, front_end_shape=0.0))
        rng = np.random.default_rng(0)
        e = np.sort(rng.exponential(size=(20000, 32)), axis=1)[:, :keep].mean()

        def run_spec(z):
            out = []
            for w in z:
                s = crpfb.reference.shape_estimate(w)
                a = np.abs(w)
                g = np.where(a > 0, w * np.where(a > 0, a, 1) ** (2 * s - 2), 0)
                cells = np.sort(np.abs(np.fft.fft(g.reshape(-1, 32), axis=1)) ** 2 / 32, axis=1)
                out.append(g / np.sqrt(cells[:, :keep].mean() / e))
            return inner(np.stack(out))
        return f"best, adaptive, trimmed-spectrum power ({keep}/32)", run_spec
    if name == "followup":  # the follow-up alone (linear front end)
        return "CRPFB + follow-up", LibraryDetector(**dict(crpfb.BEYOND_PAPER, front_end_shape=0))
    if name == "crpfb-fe":  # the paper's CRPFB behind the matched front end
        return "front end + CRPFB", _matched_library()
    if name == "soap-fe":  # the peer behind the same front end
        return "front end + spectrogram-Viterbi", NoiseMatched(lambda _: SoapPeer())
    if name == "clairvoyant-coherent":
        return "clairvoyant, coherent over the window (limit)", Clairvoyant("coherent")
    if name == "clairvoyant-subinterval":
        return "clairvoyant, per subinterval (limit)", Clairvoyant("subinterval")
    if name == "soap":
        return "spectrogram-Viterbi", SoapPeer()
    if name.startswith("soap:"):  # soap:seg/nfft/jump
        seg, nfft, jump = (int(v) for v in name[5:].split("/"))
        return f"spectrogram-Viterbi {seg}/{nfft}/{jump}", SoapPeer(seg, nfft, jump)
    if name.startswith("best:"):  # best:field=value/...: BEYOND_PAPER overrides, front end matched
        kw = {k: float(v) if "." in v else int(v)
              for k, v in (p.split("=") for p in name[5:].split("/"))}
        return "best + " + name[5:], _matched_library(**dict(crpfb.BEYOND_PAPER, **kw))
    if name.startswith("lib:"):   # lib:field=value/field=value
        kw = {k: float(v) if "." in v else int(v)
              for k, v in (p.split("=") for p in name[4:].split("/"))}
        return "library " + name[4:], LibraryDetector(**kw)
    raise SystemExit(f"unknown detector {name}")


# ---- thresholds -------------------------------------------------------------------


def tail_threshold(x, pfa, frac=0.05):
    """crpfb_threshold_tail: u = x_(n-k), V = u + mean excess * ln((k/n) / pfa)."""
    x = np.sort(np.asarray(x, dtype=np.float64))
    n = x.size
    k = int(n * frac)
    if pfa >= k / n:
        return float(x[n - int(n * pfa * (1 + 1e-12)) - 1])
    u = x[n - k - 1]
    return float(u + np.mean(x[n - k:] - u) * math.log((k / n) / pfa))


# ---- the run ------------------------------------------------------------------------


def windows(seed, count, shape, family=None, snr=None, batch=250, phases=False):
    """Batches (z, phi) of windows: noise (shape) plus, if family is given, a
    signal; phi (if phases) the true phase of each window's signal (its angle:
    the received waveform's, fading included), or on noise-only windows the
    phase of a random s1 signal from a generator of its own, so that the
    windows are the same whether phases are asked for or not."""
    rng = np.random.default_rng(seed)
    prng = np.random.default_rng(list(seed) + [zlib.crc32(b"h0-phase")]) if phases else None
    left = count
    while left > 0:
        b = min(batch, left)
        z = noise_samples(rng, b * N, shape).reshape(b, N)
        phi = None
        if family is not None:
            s = np.stack([FAMILIES[family](rng, snr) for _ in range(b)])
            z = z + s
            phi = np.angle(s) if phases else None
        elif phases:
            phi = np.stack([np.angle(signals.s1(prng, T, 0.0, b=0.6)[0]) for _ in range(b)])
        left -= b
        yield z, phi


def timed(det, z, phi, times):
    t0 = time.perf_counter()
    v = det(z, phi) if getattr(det, "needs_phase", False) else det(z)
    times.append((time.perf_counter() - t0) / z.shape[0])
    return v


def seed_of(*parts):
    """A reproducible seed sequence (str hashes are salted per process, crc32 is not)."""
    return [2026] + [zlib.crc32(p.encode()) if isinstance(p, str) else int(p) for p in parts]


def run(dets, families, noises, snrs, h0_cal, h0_check, h1, log=print):
    out = dict(pfa=PFA, h0_cal=h0_cal, h0_check=h0_check, h1=h1, snrs=snrs, families=families,
               noises=noises, detectors={})
    for key, (label, det) in dets.items():
        out["detectors"][key] = dict(label=label, noise={})
    phases = any(getattr(det, "needs_phase", False) for _, det in dets.values())
    for nz in noises:
        shape = NOISES[nz]
        stat = {k: dict(cal=[], chk=[], times=[]) for k in dets}
        for _, det in dets.values():
            if hasattr(det, "set_noise"):
                det.set_noise(shape)
        for part, count, sd in (("cal", h0_cal, 1), ("chk", h0_check, 2)):
            for z, phi in windows(seed_of(nz, sd), count, shape, phases=phases):
                for k, (_, det) in dets.items():
                    stat[k][part].append(timed(det, z, phi, stat[k]["times"]))
        for k in dets:
            cal, chk = np.concatenate(stat[k]["cal"]), np.concatenate(stat[k]["chk"])
            thr = tail_threshold(cal, PFA)
            pooled = np.sort(np.concatenate([cal, chk]))
            # equal-P_fa view: the empirical 1e-3 quantile of every H0 window of this detector
            thr_pool = float(pooled[pooled.size - int(pooled.size * PFA * (1 + 1e-12)) - 1])
            rec = dict(threshold=thr, realised_pfa=float(np.mean(chk > thr)),
                       check_exceed=int(np.sum(chk > thr)), threshold_pooled=thr_pool, pd={},
                       pd_pooled={})
            out["detectors"][k]["noise"][nz] = rec
            log(f"{nz} {k}: threshold {thr:.3f}, realised P_fa {rec['realised_pfa']:.2e} "
                f"({rec['check_exceed']} of {chk.size})")
        for fam in families:
            for snr in snrs:
                vals = {k: [] for k in dets}
                for z, phi in windows(seed_of(nz, fam, 1000 + snr), h1, shape, fam, snr,
                                      phases=phases):
                    for k, (_, det) in dets.items():
                        vals[k].append(timed(det, z, phi, stat[k]["times"]))
                for k in dets:
                    rec = out["detectors"][k]["noise"][nz]
                    v = np.concatenate(vals[k])
                    rec["pd"].setdefault(fam, []).append(float(np.mean(v > rec["threshold"])))
                    rec["pd_pooled"].setdefault(fam, []).append(
                        float(np.mean(v > rec["threshold_pooled"])))
                log(f"{nz} {fam} {snr:+d} dB: " + "  ".join(
                    f"{k} {out['detectors'][k]['noise'][nz]['pd'][fam][-1]:.3f}" for k in dets))
        for k in dets:
            out["detectors"][k]["noise"][nz]["ms_per_window"] = 1e3 * float(np.median(stat[k]["times"]))
    return out


def is_limit(key):
    return key.startswith("clairvoyant")


def merge_limits(out, lim, source):
    """A copy of the result `out` with the clairvoyant rows of the result
    `lim` added (the noises and families both have, each row keeping lim's
    own SNR grid in "snrs"). Both runs draw their windows from the same seeds
    (seed_of), so at equal SNRs and signal counts they see the same windows."""
    out = dict(out, detectors=dict(out["detectors"]), limits_from=dict(
        source=source, h0_cal=lim["h0_cal"], h0_check=lim["h0_check"], h1=lim["h1"]))
    for k, d in lim["detectors"].items():
        if not is_limit(k) or k in out["detectors"]:
            continue
        noise = {nz: r for nz, r in d["noise"].items() if nz in out["noises"]}
        if noise:
            out["detectors"][k] = dict(label=d["label"], snrs=lim["snrs"], noise=noise)
    return out


def _row(d, nz, fam, snrs, key="pd"):
    """A detector's values at the SNRs snrs (nan where it has none)."""
    own = d.get("snrs", snrs)
    vals = d["noise"].get(nz, {}).get(key, {}).get(fam)
    if vals is None:
        return None
    return [vals[own.index(s)] if s in own else float("nan") for s in snrs]


def _fmt(v):
    return "–" if v != v else f"{v:.3f}"


def write(out, tag, json_too=True):
    OUT.mkdir(parents=True, exist_ok=True)
    if json_too:
        with open(OUT / f"bench_{tag}.json", "w") as f:
            json.dump(out, f, indent=1)
    lines = [f"# Bench {tag}: Pd against SNR at realised P_fa <= {PFA:g}", "",
             f"- thresholds: tail estimator (crpfb_threshold_tail) on {out['h0_cal']} H0 windows "
             f"per detector and noise; realised P_fa counted on {out['h0_check']} other H0 windows",
             f"- {out['h1']} signals per point (standard error of Pd at most "
             f"{0.5 / math.sqrt(out['h1']):.3f}); T = 1 s, fs = 512 Hz; the same windows for every detector",
             "- produced by `python3 tools/research/bench.py` (see its --help)"]
    if "limits_from" in out:
        lf = out["limits_from"]
        lines.append(f"- clairvoyant rows (the limit: the true phase known) from `{lf['source']}` "
                     f"({lf['h0_cal']} + {lf['h0_check']} H0 windows, {lf['h1']} signals per point, "
                     "the same window seeds; docs/results/beyond/limits.md)")
    lines.append("")
    pooled = all("pd_pooled" in d["noise"].get(nz, {"pd_pooled": 1})
                 for d in out["detectors"].values() for nz in out["noises"])
    for nz in out["noises"]:
        dets = {k: d for k, d in out["detectors"].items() if nz in d["noise"]}
        lines += [f"## Noise {nz}", "", "| detector | threshold | realised P_fa | ms / window |",
                  "|---|---|---|---|"]
        for k, d in dets.items():
            r = d["noise"][nz]
            lines.append(f"| {d['label']} | {r['threshold']:.3f} | {r['realised_pfa']:.1e} "
                         f"({r['check_exceed']}) | {r['ms_per_window']:.2f} |")
        lines.append("")
        head = "| family | detector | " + " | ".join(f"{s:+d} dB" for s in out["snrs"]) + " |"
        lines += [head, "|" + "---|" * (2 + len(out["snrs"]))]
        for fam in out["families"]:
            for k, d in dets.items():
                row = _row(d, nz, fam, out["snrs"])
                if row is not None:
                    lines.append(f"| {fam} | {d['label']} | " + " | ".join(map(_fmt, row)) + " |")
        lines.append("")
        if not pooled:
            continue
        lines += [f"Equal-P_fa view: Pd at each detector's empirical {PFA:g} quantile of all its "
                  f"{out['h0_cal'] + out['h0_check']} H0 windows (realised rate {PFA:g} on them by "
                  "construction)" + (f"; the clairvoyant rows at theirs, of "
                                     f"{out['limits_from']['h0_cal'] + out['limits_from']['h0_check']}"
                                     if "limits_from" in out else "") + ":",
                  "", head, "|" + "---|" * (2 + len(out["snrs"]))]
        for fam in out["families"]:
            for k, d in dets.items():
                row = _row(d, nz, fam, out["snrs"], "pd_pooled")
                if row is not None:
                    lines.append(f"| {fam} | {d['label']} | " + " | ".join(map(_fmt, row)) + " |")
        lines.append("")
    (OUT / f"bench_{tag}.md").write_text("\n".join(lines))
    plot(out, OUT / f"bench_{tag}.png")


def plot(out, path):
    """Pd against SNR per (noise, family) panel; the clairvoyant limits dashed,
    over their own SNR grid, so the horizontal gap to them reads in dB."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fams = out["families"]
    fig, axes = plt.subplots(len(out["noises"]), len(fams), figsize=(3.2 * len(fams), 3.0 * len(out["noises"])),
                             squeeze=False, sharey=True)
    for i, nz in enumerate(out["noises"]):
        for j, fam in enumerate(fams):
            ax = axes[i][j]
            for c, (k, d) in enumerate(out["detectors"].items()):
                pd = d["noise"].get(nz, {}).get("pd", {}).get(fam)
                if pd is None:
                    continue
                style = dict(ls="--", lw=1.4, marker=None, color="k" if "coherent" in k else "0.45") \
                    if is_limit(k) else dict(ls="-", marker="o", color=f"C{c % 10}")
                ax.plot(d.get("snrs", out["snrs"]), pd, label=d["label"], **style)
            ax.set_title(f"{fam}, {nz}")
            ax.grid(alpha=0.3)
            ax.set_xlabel("SNR (dB)")
            if j == 0:
                ax.set_ylabel(f"Pd at P_fa {PFA:g}")
    title = f"Pd vs SNR, {out['h1']} signals per point, thresholds from {out['h0_cal']} H0 windows"
    if "limits_from" not in out:
        axes[0][0].legend(fontsize=7)
        fig.suptitle(title)
        fig.tight_layout()
    else:  # one legend below the panels, which it would cover
        if len(fams) < 3:
            fig.set_size_inches(max(fig.get_size_inches()[0], 7.0), fig.get_size_inches()[1])
        fig.suptitle(title + "\ndashed: the clairvoyant limits (true phase known)", fontsize=9)
        _legend_below(fig, axes)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _legend_below(fig, axes, ncol=3):
    """One legend under the panels with every label of any panel, once."""
    seen = {}
    for ax in np.ravel(axes):
        for h, lab in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(lab, h)
    ncol = max(1, min(ncol, int(fig.get_size_inches()[0] / 3.4)))  # labels up to ~45 characters
    rows = -(-len(seen) // ncol)
    h_in = fig.get_size_inches()[1]
    fig.set_size_inches(fig.get_size_inches()[0], h_in + 0.22 * rows)
    fig.legend(list(seen.values()), list(seen), loc="lower center", ncol=ncol, fontsize=7,
               frameon=False)
    fig.tight_layout(rect=(0, 0.22 * rows / (h_in + 0.22 * rows), 1, 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--detectors", default="crpfb,beyond,followup,soap,soap-fe")
    ap.add_argument("--families", default=",".join(FAMILIES))
    ap.add_argument("--noises", default="cgg0.5,gauss")
    ap.add_argument("--snrs", default="-14,-13,-12,-11,-10")
    ap.add_argument("--h0-cal", type=int, default=3000)
    ap.add_argument("--h0-check", type=int, default=5000)
    ap.add_argument("--h1", type=int, default=200)
    ap.add_argument("--tag", default="main")
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--limits", metavar="JSON",
                    help="a bench result holding the clairvoyant detectors (bench_limits.json): "
                         "its rows are added to the md and drawn dashed in the png")
    ap.add_argument("--replot", metavar="TAG", nargs="+",
                    help="rewrite the md and png of existing results bench_TAG.json (with --limits)"
                         " without running anything; the json is left as it is")
    ap.add_argument("--png-only", action="store_true",
                    help="with --replot: redraw the png only (for md files edited by hand)")
    a = ap.parse_args()
    lim = None
    if a.limits:
        lpath = Path(a.limits)
        lim = json.loads(lpath.read_text())
        try:
            source = str(lpath.resolve().relative_to(REPO))
        except ValueError:
            source = str(lpath)
    if a.replot:
        for tag in a.replot:
            out = json.loads((OUT / f"bench_{tag}.json").read_text())
            out = merge_limits(out, lim, source) if lim else out
            if a.png_only:
                plot(out, OUT / f"bench_{tag}.png")
            else:
                write(out, tag, json_too=False)
        return
    dets = {n: make_detector(n) for n in a.detectors.split(",")}
    out = run(dets, a.families.split(","), a.noises.split(","),
              [int(s) for s in a.snrs.split(",")], a.h0_cal, a.h0_check, a.h1)
    if not a.no_write:
        write(out, a.tag)
        if lim:  # the json stays this run's own; md and png show the limit beside it
            write(merge_limits(out, lim, source), a.tag, json_too=False)


if __name__ == "__main__":
    main()
