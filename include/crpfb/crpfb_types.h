/*
 * crpfb_types.h - real type, status codes, version.
 *
 * Every public function returns a crpfb_status: 0 is success, every error is
 * negative and has a name (crpfb_status_str).
 */
#ifndef CRPFB_TYPES_H
#define CRPFB_TYPES_H

#include <stddef.h>
#include <stdint.h>

#include "crpfb_config.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CRPFB_VERSION_MAJOR 0
#define CRPFB_VERSION_MINOR 1
#define CRPFB_VERSION_PATCH 0
#define CRPFB_VERSION ((CRPFB_VERSION_MAJOR << 16) | (CRPFB_VERSION_MINOR << 8) | CRPFB_VERSION_PATCH)

/* One real type for the whole build: float by default, double with CRPFB_DOUBLE. */
#ifdef CRPFB_DOUBLE
typedef double crpfb_real;
#else
typedef float crpfb_real;
#endif

/* Largest accepted magnitude of a sample's re or im: the energy of a
 * subinterval (at most 2^31 reals) stays finite in the real type. */
#ifdef CRPFB_DOUBLE
#define CRPFB_SAMPLE_MAX 1e148
#else
#define CRPFB_SAMPLE_MAX 1e14f
#endif

typedef enum crpfb_status {
    CRPFB_OK = 0,

    /* arguments */
    CRPFB_E_NULL = -1,            /* a required pointer is NULL */
    CRPFB_E_ARGUMENT = -2,        /* another argument is out of its documented range */
    CRPFB_E_NOT_INIT = -3,        /* detector not initialised by crpfb_init */

    /* configuration (crpfb_config_check) */
    CRPFB_E_SAMPLE_RATE = -10,    /* sample_rate not finite or <= 0 */
    CRPFB_E_SAMPLES_PER_SUB = -11,/* samples_per_sub == 0 */
    CRPFB_E_SUBS_PER_BLOCK = -12, /* subs_per_block == 0 */
    CRPFB_E_BLOCKS = -13,         /* blocks == 0 */
    CRPFB_E_FILTERS = -14,        /* filters == 0 */
    CRPFB_E_PARTICLES = -15,      /* particles == 0 */
    CRPFB_E_FREQ_RANGE = -16,     /* f_min/f_max not finite or f_min >= f_max */
    CRPFB_E_CHIRP_RANGE = -17,    /* c_min/c_max not finite, c_min > c_max, or (conditions 2, 3) 0 outside [c_min, c_max] */
    CRPFB_E_PRIOR = -18,          /* unknown prior mode */
    CRPFB_E_SIGMA_V = -19,        /* sigma_v not finite or < 0 */
    CRPFB_E_Q = -20,              /* q == 0 while particles > 1 */
    CRPFB_E_SIZE_OVERFLOW = -21,  /* a product of sizes overflows 32-bit indices */
    CRPFB_E_PHASE_RANGE = -22,    /* f, c, sigma_v and the subinterval length let an atom's
                                     phase leave the range the real type wraps exactly */
    CRPFB_E_FOLLOWUP = -29,       /* followup options out of range (crpfb_config in
                                     crpfb_detector.h), or a follow-up on an algorithm
                                     without one-particle trajectories */
    CRPFB_E_WHITEN = -28,         /* whiten.order above CRPFB_WHITEN_MAX or half the window
                                     length, or a background given to a detector
                                     without whitening (whiten.order 0) */
    CRPFB_E_EVALUATION = -23,     /* unknown evaluation, or CRPFB_EVAL_GRID with particles > 1
                                     or another algorithm than the bank */
    CRPFB_E_GRID_STEP = -24,      /* grid.df or grid.dc negative or not finite, grid.df not
                                     sample_rate / (R L) for an integer R in 1..64, or a grid
                                     too fine for 32-bit indices */
    CRPFB_E_FRONT_END = -26,      /* front_end.shape neither 0 nor in [0.5, 1] */
    CRPFB_E_REAL_RANGE = -25,     /* a field, or a quantity the bank derives from the fields
                                     (range widths, (f_max - f_min)/T, sigma_v times the largest
                                     normal, the state's excursion over K steps, dT c, dT^2), is
                                     not finite in crpfb_real (with a margin of 16) */

    /* memory */
    CRPFB_E_WORKSPACE_SMALL = -30,/* workspace smaller than crpfb_workspace_size */
    CRPFB_E_WORKSPACE_ALIGN = -31,/* workspace not aligned to CRPFB_ALIGN */
    CRPFB_E_THREADS = -32,        /* thread count 0 or above CRPFB_MAX_THREADS */
    CRPFB_E_KERNEL = -33,         /* kernel not compiled in, or the CPU lacks its instructions */
    CRPFB_E_ABI = -34,            /* caller compiled with other build options than the library */

    /* input window */
    CRPFB_E_WINDOW_LENGTH = -40,  /* window length differs from crpfb_window_length */
    CRPFB_E_NONFINITE_INPUT = -41,/* a sample is NaN or infinite */
    CRPFB_E_NO_RESULT = -42,      /* no window processed yet */
    CRPFB_E_INPUT_RANGE = -43,    /* a sample's magnitude exceeds CRPFB_SAMPLE_MAX */
    CRPFB_E_WINDOW_OVERLAP = -44, /* the window overlaps the detector's workspace */

    /* statistics: GEV, thresholds, calibration */
    CRPFB_E_TOO_FEW = -50,        /* fewer metrics than the routine needs (CRPFB_GEV_MIN_SAMPLES
                                     for a fit, 1 for a quantile) */
    CRPFB_E_NONFINITE_DATA = -51, /* a metric or sample is NaN or infinite */
    CRPFB_E_GEV_DEGENERATE = -52, /* all samples equal: no scale to fit */
    CRPFB_E_GEV_PARAM = -53,      /* sigma <= 0 or a parameter not finite */
    CRPFB_E_PFA = -54,            /* pfa outside (0, 1) */
    CRPFB_E_WORK_SMALL = -55,     /* work buffer smaller than its *_work_bytes query */
    CRPFB_E_GEV_NO_CONVERGENCE = -56, /* fit stopped before converging; best estimate flagged */
    CRPFB_E_GEV_SUPPORT = -57,    /* x outside the support (pdf/nll) -- reported, not fatal */
    CRPFB_E_NO_TABLE_ENTRY = -58, /* no precomputed threshold for this configuration */
    CRPFB_E_CALLBACK = -59,       /* a user callback asked to stop or failed */
    CRPFB_E_THRESHOLD_RANGE = -60,/* the threshold for this pfa is not finite in crpfb_real
                                     (the tail model's quantile overflows) */

    /* detector choice and its options (crpfb_algo.h) */
    CRPFB_E_ALGORITHM = -70,      /* unknown algorithm */
    CRPFB_E_RESAMPLER = -71,      /* unknown resampler */
    CRPFB_E_GROUPS = -72,         /* groups above particles */
    CRPFB_E_IMH_STEPS = -73,      /* imh_steps so large the sampler's draws overflow 32-bit counters */
    CRPFB_E_RNA_EXCHANGE = -74,   /* rna_exchange not finite or outside [0, 1] */
    CRPFB_E_BACKWARD = -75,       /* unknown backward initialisation */
    CRPFB_E_TV_KIND = -76,        /* unknown total-variation feature */
    CRPFB_E_CHAIN_GRID = -77,     /* chain grid step not finite or < 0, jump too large, or too many nodes */
    CRPFB_E_NOT_BUILT = -78,      /* the configuration asks for a feature this build left out
                                     (CRPFB_WITH_*, CRPFB_FRONT_END_ANY_SHAPE: crpfb_config.h) */

    /* convex hull (crpfb_hull.h) */
    CRPFB_E_HULL_WORK_SMALL = -80,/* work buffer smaller than crpfb_hull_work_bytes */
    CRPFB_E_HULL_PFA = -81        /* even the unpeeled hull lets more than pfa of the held-out
                                     points out: more training points are needed */
} crpfb_status;

/* The names these codes had when only the GEV fit returned them. */
#define CRPFB_E_GEV_TOO_FEW CRPFB_E_TOO_FEW
#define CRPFB_E_GEV_NONFINITE CRPFB_E_NONFINITE_DATA
#define CRPFB_E_GEV_PFA CRPFB_E_PFA
#define CRPFB_E_GEV_WORK_SMALL CRPFB_E_WORK_SMALL

/* Name of a status ("CRPFB_E_NULL", ...); "CRPFB_E_UNKNOWN" for a value not listed. */
const char *crpfb_status_str(crpfb_status s);

/* Library version, CRPFB_VERSION of the build. */
uint32_t crpfb_version(void);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_TYPES_H */
