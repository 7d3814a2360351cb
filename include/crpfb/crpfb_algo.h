/*
 * crpfb_algo.h - which detector a crpfb_config runs, and its options.
 *
 * Every enum's value 0 is the default, so a zero-initialised field keeps the
 * behaviour of a configuration written before the field existed.
 */
#ifndef CRPFB_ALGO_H
#define CRPFB_ALGO_H

#ifdef __cplusplus
extern "C" {
#endif

/* crpfb_config.algorithm */
typedef enum crpfb_algorithm {
    CRPFB_ALGO_BANK = 0,           /* the CRPF bank (N = 1) or CRPFs with resampling (N > 1) */
    CRPFB_ALGO_FB_CRPF = 1,        /* forward CRPF, then a backward CRPF from its final cloud;
                                      the track is the backward estimate (features Psi, TV) */
    CRPFB_ALGO_CHIRPLET_CHAIN = 2  /* best chain of LFM chirplets on an (f, c) grid (DP) */
} crpfb_algorithm;

/* crpfb_config.resampler (N > 1). Groups of G = N / groups particles occupy
 * consecutive slots (group g: slots floor(g N / groups) .. floor((g+1) N / groups) - 1). */
typedef enum crpfb_resampler {
    CRPFB_RESAMPLE_MULTINOMIAL = 0, /* N independent draws over all particles */
    CRPFB_RESAMPLE_SYSTEMATIC = 1,  /* one uniform, N evenly spaced draws */
    CRPFB_RESAMPLE_LOCAL = 2,       /* systematic inside every group, groups independent
                                       (default groups = N: one particle per group) */
    CRPFB_RESAMPLE_RNA = 3,         /* local, then each group passes E particles to the next
                                       on a ring (default groups = N/4) */
    CRPFB_RESAMPLE_IMH = 4          /* one independent Metropolis-Hastings chain per group
                                       (sampler), B burn-in steps (default groups = N/2) */
} crpfb_resampler;

/* crpfb_config.backward: how the backward CRPF of the FB-CRPF starts */
typedef enum crpfb_backward {
    CRPFB_BACKWARD_COPY = 0,  /* the forward cloud at K, costs reset to Delta C on z_K */
    CRPFB_BACKWARD_GAUSS = 1  /* N draws around the forward estimate at K, spreads of one
                                 step of process noise: (dT/2) sigma_v, sigma_v */
} crpfb_backward;

/* crpfb_config.fb.tv_kind: the FB-CRPF's total-variation feature of the track */
typedef enum crpfb_tv {
    CRPFB_TV_CURVE = 0, /* TV of the per-sample piecewise-linear IF over the window */
    CRPFB_TV_FREQ = 1,  /* sum |f_{k+1} - f_k| of the start frequencies */
    CRPFB_TV_CHIRP = 2  /* sum |c_{k+1} - c_k| of the chirp rates */
} crpfb_tv;

/* Defaults of the numeric options (a field of 0 selects them). */
#define CRPFB_IMH_STEPS_DEFAULT 10     /* B, burn-in steps per sampler */
#define CRPFB_RNA_EXCHANGE_DEFAULT 0.25 /* rho: E = max(1, round(rho G)) particles per group */
#define CRPFB_CHAIN_JUMP_DEFAULT 2     /* allowed jumps, in grid steps */

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_ALGO_H */
