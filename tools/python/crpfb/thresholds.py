"""Detection thresholds of the library's precomputed table (crpfb_threshold.h).

    crpfb.threshold_lookup(cfg, 1e-3)                   # Gaussian noise
    crpfb.threshold_lookup(cfg, 1e-3, noise_shape=0.5)  # CGG(0.5) noise

The table holds thresholds for exactly the configurations it was made for
(every field equal) and this build's real type; any other raises CrpfbError
CRPFB_E_NO_TABLE_ENTRY. table_threshold is the same lookup answering None.
"""

from ctypes import byref
from typing import Optional

from ._checks import as_real
from ._lib import THRESHOLD, CrpfbError

# crpfb_threshold_lookup's methods
METHODS = {"gev": 0, "empirical": 1, "auto": 2}
NO_TABLE_ENTRY = -58  # CRPFB_E_NO_TABLE_ENTRY

# crpfb-detect's defaults: the threshold a Detector takes from the table
DEFAULT_PFA = 1e-3
DEFAULT_NOISE_SHAPE = 1.0


def threshold_lookup(cfg, pfa: float, noise_shape: float = 1.0, method: str = "gev") -> float:
    """crpfb_threshold_lookup: the precomputed threshold for cfg (a Config) under
    noise of this shape (1 Gaussian, 0.5 CGG) at pfa, by method "gev",
    "empirical" or "auto" (the tools' choice: the paper's GEV, and for the
    adaptive front end the empirical value where tabulated). For the adaptive
    front end noise_shape is not used: the answer is the configuration's entry
    made on the shape family (crpfb.noise.cgg_mix, docs/noise.md). CrpfbError CRPFB_E_NO_TABLE_ENTRY for a configuration the
    table does not hold, CRPFB_E_PFA for pfa outside (0, 1)."""
    lib = cfg._lib
    lib.require(THRESHOLD)
    if method not in METHODS:
        raise ValueError(f"method must be one of {sorted(METHODS)}, not {method!r}")
    pfa = as_real(pfa, "pfa")
    noise_shape = as_real(noise_shape, "noise_shape")
    out = lib.real()
    lib.check(lib.dll.crpfb_threshold_lookup(byref(cfg.struct), noise_shape, pfa, METHODS[method],
                                             byref(out)),
              "crpfb_threshold_lookup")
    return float(out.value)


def table_threshold(cfg, pfa: float = DEFAULT_PFA,
                    noise_shape: float = DEFAULT_NOISE_SHAPE) -> Optional[float]:
    """The table's threshold for cfg at pfa under this noise, as crpfb-detect
    takes it (method "auto": the paper's GEV; for the adaptive front end the
    empirical value where the table has one), or None when the table has no entry for cfg (other
    errors raise)."""
    try:
        return threshold_lookup(cfg, pfa, noise_shape, method="auto")
    except CrpfbError as e:
        if e.status == NO_TABLE_ENTRY:
            return None
        raise
