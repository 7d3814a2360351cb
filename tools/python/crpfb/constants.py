"""The library's enumerations, one home for the binding, the reference model
and the package namespace (values of include/crpfb/*.h)."""

# crpfb_prior (crpfb_detector.h)
PRIOR_FULL = 0
PRIOR_COND1 = 1
PRIOR_COND2 = 2
PRIOR_COND3 = 3

# crpfb_evaluation: exact correlations (the reference) or power maps on a grid
EVAL_EXACT = 0
EVAL_GRID = 1

# crpfb_algo.h: the detector (Config.algorithm) and its options
ALGO_BANK = 0
ALGO_FB_CRPF = 1
ALGO_CHIRPLET_CHAIN = 2
RESAMPLE_MULTINOMIAL = 0
RESAMPLE_SYSTEMATIC = 1
RESAMPLE_LOCAL = 2
RESAMPLE_RNA = 3
RESAMPLE_IMH = 4
BACKWARD_COPY = 0
BACKWARD_GAUSS = 1
TV_CURVE = 0
TV_FREQ = 1
TV_CHIRP = 2

NAMES = [n for n in list(globals()) if n.split("_")[0] in
         ("PRIOR", "EVAL", "ALGO", "RESAMPLE", "BACKWARD", "TV")]
