"""crpfb: Python bench for the CRPFB track-before-detect library.

    import crpfb
    cfg = crpfb.Config.sim2(filters=1, particles=400, prior=crpfb.PRIOR_FULL)
    det = crpfb.Detector(cfg)
    res = det.process(z)

Submodules that do not need the shared library:
    crpfb.signals    s1, s2, cgg_noise (docs/spec.md §7)
    crpfb.reference  numpy reference model of the detector (docs/spec.md §2–6)
    crpfb.philox     numpy Philox4x32-10 with the library's counter mapping

    crpfb.archive    detection over many recordings on a Dask cluster
    crpfb.plot       spectrogram with the detector's events (matplotlib, the [plot] extra)

crpfb.calibrate(detector_or_config, windows, pfa) is crpfb-detect --calibrate's
threshold (crpfb_calibrate on the library's noise).

The C binding (Config, Detector, gev_fit, ...) loads libcrpfb on first use:
$CRPFB_LIB, else the library installed inside the package (pip install),
else build/libcrpfb.so of the repository.
"""

from pathlib import Path as _Path

from . import philox, reference, signals  # noqa: F401

# The library's best detector for sim2's geometry, as Config overrides:
# crpfb.Config.sim2(**crpfb.BEYOND_PAPER) (C: crpfb_config_beyond_paper).
# The front end matched to sim2's CGG(0.5) noise and a coherent follow-up of
# the bank's best filters; docs/results/beyond/. In Gaussian noise use
# dict(BEYOND_PAPER, front_end_shape=0) (the Gaussian's front end is linear).
BEYOND_PAPER = dict(followup_candidates=8, followup_spans=2, followup_freq_cells=4,
                    followup_chirp_cells=4, followup_levels=3, followup_whole=1,
                    followup_bank_weight=1.0, front_end_shape=0.5)

def _version():
    """The version of include/crpfb/crpfb_types.h (a checkout), else of the
    installed distribution (whose build read the same header)."""
    header = _Path(__file__).resolve().parents[3] / "include" / "crpfb" / "crpfb_types.h"
    if header.is_file():
        import re
        parts = dict(re.findall(r"#define CRPFB_VERSION_(MAJOR|MINOR|PATCH) (\d+)",
                                header.read_text()))
        if len(parts) == 3:
            return f"{parts['MAJOR']}.{parts['MINOR']}.{parts['PATCH']}"
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version("crpfb")
    except PackageNotFoundError:
        return "unknown"


__version__ = _version()

from .constants import (  # noqa: F401 (re-exported)
    PRIOR_FULL, PRIOR_COND1, PRIOR_COND2, PRIOR_COND3,
    EVAL_EXACT, EVAL_GRID, ALGO_BANK, ALGO_FB_CRPF,
    ALGO_CHIRPLET_CHAIN, RESAMPLE_MULTINOMIAL, RESAMPLE_SYSTEMATIC, RESAMPLE_LOCAL,
    RESAMPLE_RNA, RESAMPLE_IMH, BACKWARD_COPY, BACKWARD_GAUSS,
    TV_CURVE, TV_FREQ, TV_CHIRP)

_ALGO_NAMES = ["ALGO_BANK", "ALGO_FB_CRPF", "ALGO_CHIRPLET_CHAIN", "RESAMPLE_MULTINOMIAL",
               "RESAMPLE_SYSTEMATIC", "RESAMPLE_LOCAL", "RESAMPLE_RNA", "RESAMPLE_IMH",
               "BACKWARD_COPY", "BACKWARD_GAUSS", "TV_CURVE", "TV_FREQ", "TV_CHIRP"]

_LIB_NAMES = {"Library", "CrpfbError", "CrpfbAbiError", "library", "load",
              "default_library_path", "STATUS_NAMES"}
_BINDING_NAMES = {"Config", "Detector", "Result", "BatchResult", "NoThresholdError",
                  "CONFIG_FIELDS", "KERNELS", "kernels_available"}
_GEV_NAMES = {"Gev", "gev_fit", "gev_threshold", "gev_threshold_se", "gev_available",
              "gev_cdf", "gev_pdf", "gev_quantile", "gev_nll"}
_NOISE_NAMES = {"noise_available"}
_HULL_NAMES = {"Hull", "hull_learn", "hull_peel_count"}
_STREAM_NAMES = {"Stream", "Window", "stream_events"}
_EVENT_NAMES = {"Event", "Events", "Frame"}
_RECORDING_NAMES = {"read_sigmf", "read_samples", "open_recording", "RecordingError"}
_THRESHOLD_NAMES = {"threshold_lookup", "table_threshold"}
_CALIBRATION_NAMES = {"calibrate"}

# where each lazily loaded public name lives (the modules load libcrpfb on use)
_HOMES = {}
for _module, _names in (("_lib", _LIB_NAMES), ("binding", _BINDING_NAMES), ("gev", _GEV_NAMES),
                        ("noise", _NOISE_NAMES), ("hull", _HULL_NAMES),
                        ("stream", _STREAM_NAMES), ("thresholds", _THRESHOLD_NAMES),
                        ("calibration", _CALIBRATION_NAMES),
                        ("recordings", _RECORDING_NAMES), ("events", _EVENT_NAMES)):
    _HOMES.update(dict.fromkeys(_names, _module))

__all__ = sorted(["BEYOND_PAPER", "PRIOR_FULL", "PRIOR_COND1", "PRIOR_COND2", "PRIOR_COND3",
                  "EVAL_EXACT", "EVAL_GRID",
                  "signals", "reference", "philox"] + _ALGO_NAMES + list(_HOMES))


def __getattr__(name):
    module = _HOMES.get(name)
    if module is None:
        raise AttributeError(f"module 'crpfb' has no attribute {name!r}")
    from importlib import import_module
    return getattr(import_module(f".{module}", __name__), name)
