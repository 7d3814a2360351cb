/*
 * crpfb_detector.h - the CRPFB track-before-detect detector.
 *
 * A window is P blocks x K subintervals x L samples of interleaved complex
 * crpfb_real {re, im}. Each block runs a bank of M cost-reference particle
 * filters of N particles; the filter with the least cumulated cost wins, its
 * estimate sequence is the track, and the metric Psi (summed over blocks) is
 * compared with a threshold.
 *
 * Memory: everything lives in one caller-owned workspace of
 * crpfb_workspace_size(&cfg) bytes (== CRPFB_WORKSPACE_BYTES(M, N, K, P)),
 * aligned to CRPFB_ALIGN. Nothing is allocated, printed or exited in the
 * library. The structs are complete so that they can be static; their fields
 * are private unless documented.
 *
 * Determinism: with the built-in generator the result is a pure function of
 * (configuration, window): the same seed gives the same bank for every window,
 * on any number of threads.
 */
#ifndef CRPFB_DETECTOR_H
#define CRPFB_DETECTOR_H

#include "crpfb_types.h"
#include "crpfb_rng.h"
#include "crpfb_algo.h"
#include "crpfb_workspace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How the initial state of each filter is drawn (docs/spec.md §3). */
typedef enum crpfb_prior {
    CRPFB_PRIOR_FULL = 0,  /* every particle: f0 ~ U[f_min, f_max], c0 ~ U[c_min, c_max] */
    CRPFB_PRIOR_COND1 = 1, /* one f0 per filter, c0 ~ U[c_min, c_max] */
    CRPFB_PRIOR_COND2 = 2, /* one f0 per filter, c0 ~ U[(f_min-f0)/T, (f_max-f0)/T] n [c_min, c_max] */
    CRPFB_PRIOR_COND3 = 3  /* condition 2 in each of the P blocks, T = block duration */
} crpfb_prior;

/*
 * How the bank's costs are evaluated (N = 1 only for the grid).
 *   CRPFB_EVAL_EXACT  every filter correlates every subinterval with its own
 *                     atom h(f_k, c_k): the reference.
 *   CRPFB_EVAL_GRID   per subinterval, a power map |<z_k, h(f, c)>|^2 on the
 *                     grid f = i * grid.df, c = j * grid.dc (one dechirp and
 *                     one FFT per chirp value); every filter looks its cost
 *                     up at its state rounded to the grid. The winner is then
 *                     replayed with the exact kernel, so the track, the local
 *                     metrics and the metric are those of the exact
 *                     trajectory; only the choice of the winner (and
 *                     crpfb_filter_costs) comes from the grid. The loss this
 *                     can cause is bounded in docs/algorithm.md. One thread;
 *                     the workspace is larger (crpfb_workspace_size).
 */
typedef enum crpfb_evaluation {
    CRPFB_EVAL_EXACT = 0,
    CRPFB_EVAL_GRID = 1
} crpfb_evaluation;

/* Options of each feature, one small struct per feature (a zero field
 * selects its default; fields are never left out of a build, only code, so
 * sizeof(crpfb_config) is the same in every build). */

/* Front end matched to the noise (docs/algorithm.md "Front end"). shape 0
 * (or 1) keeps the samples as they are, the paper's detector, which is the
 * locally optimal front end for Gaussian noise. shape in [0.5, 1) is the
 * locally optimal one for circular CGG noise of that shape (crpfb_noise.h):
 * every sample z becomes z |z|^(2s-2), then the window is scaled to unit
 * mean power, before anything else sees it (every algorithm, the grid, the
 * follow-up, the energies). 0.5, sim2's noise, is z / |z|: the phase alone,
 * so the noise-only metric is the same for any circular i.i.d. noise of any
 * power. Gains 1.8 dB in CGG(0.5) noise and loses 1 dB in Gaussian noise:
 * match it to the noise. Costs CRPFB_FRONT_END_BYTES of workspace. Needs
 * CRPFB_WITH_FRONT_END; shapes other than 0.5 also CRPFB_FRONT_END_ANY_SHAPE.
 *
 * adaptive 1 (with shape 0) needs no noise model: each window's shape is
 * estimated from the window itself (the variance of log |z|^2, which is
 * psi'(1/s) / s^2 for CGG(s) whatever its power, and finite for any noise)
 * and clamped to [0.5, 1]: linear, scaled to unit power, in Gaussian noise,
 * the phase alone in CGG(0.5) and heavier tails (where shapes below 0.5 gain
 * nothing at the SNRs the bank works at: docs/robustness.md). The shape used
 * is crpfb_result.front_end_shape. Needs CRPFB_FRONT_END_ANY_SHAPE.
 *
 * real_input 1 says the samples are a real signal times a phasor (audio
 * shifted to baseband by a mix, as crpfb-detect does): each |z| is then
 * that of a real variate, whose Gaussian has Var(log x^2) = pi^2 / 2, not
 * the circular one's pi^2 / 6, and would read as tails far heavier than
 * CGG(0.5). With adaptive 1 the shape is then read from the real family
 * (psi'(1/(2s)) / s^2) and the amplitudes go by rank to half-normal
 * quantiles; the fixed shapes apply the same g either way, so only the
 * adaptive front end reads it. The table thresholds were made on circular
 * noise (docs/noise.md says how they hold on real input).
 *
 * known_power 1 (with adaptive 1) says the caller knows the noise power
 * per sample, crpfb_set_noise_power (1 after crpfb_init): a stream's
 * running floor, or samples the caller has scaled. A window read as
 * Gaussian (shape 1) that Gaussian noise of that power could give (its
 * power per sample within 4 sqrt(1/n) of it, real input 4 sqrt(2/n), and
 * its largest |z|^2 below (ln n + 9) times it; impulses and level steps
 * fail) goes through the linear front end at that power instead of by
 * rank: taking
 * the power from the window itself lets the signal lower its own metric
 * (0.03 of Pd at -12 dB on sim2). The other windows go by rank as
 * before; crpfb_result.front_end_linear says which way a window went.
 *
 * A window that goes linear keeps its own power's chi-square spread, so its
 * noise-only metric spreads wider than the ranks' (sd^2 + mean^2 / n).
 * h0_mean and h0_sd, the noise-only metric's mean and standard deviation of
 * the same configuration without known_power, map it back onto the ranks'
 * distribution, m' = h0_mean + a (m - h0_mean), a = h0_sd / sqrt(h0_sd^2
 * (1 + v) + h0_mean^2 v), v = 1/n (real input 2/n): one threshold then holds
 * for both paths, and the configuration takes its scale-free table entry
 * (crpfb_threshold_lookup, which checks the two against that entry's GEV).
 * The best presets carry them; 0 and 0: no map (calibrate such a detector).
 * Both finite and >= 0, and both 0 or both > 0. */
typedef struct crpfb_front_end_options {
    double shape;
    uint32_t adaptive;    /* 0 or 1 */
    uint32_t real_input;  /* 0 or 1 */
    uint32_t known_power; /* 0 or 1; 1 needs adaptive 1 */
    double h0_mean;       /* the scale-free noise-only metric's mean, or 0 */
    double h0_sd;         /* and its standard deviation, or 0 */
} crpfb_front_end_options;

/* Grid evaluation (evaluation == CRPFB_EVAL_GRID; needs CRPFB_WITH_GRID). */
typedef struct crpfb_grid_options {
    double df; /* Hz, grid step of f; 0: sample_rate / (4 L). Must be sample_rate / (R L)
                  for an integer R in 1..64 */
    double dc; /* Hz/s, grid step of c; 0: sample_rate^2 / (2 R L^2), R from df
                  (4 by default: sample_rate^2 / (8 L^2)) */
} crpfb_grid_options;

/* Coherent follow-up of the bank's best filters (N = 1, CRPFB_ALGO_BANK;
 * needs CRPFB_WITH_FOLLOWUP; candidates 0: off, the paper's detector). Per
 * block, the `candidates` filters of least cost are re-scored: the block is
 * cut into S = spans spans; in each, the candidate's IF is fitted by a
 * quadratic, the span is dechirped by its phase and a grid of
 * (2 freq_cells + 1) x (2 chirp_cells + 1) LFM offsets around it (steps
 * 1/(2 T_s) Hz and 1/T_s^2 Hz/s, T_s the span) is correlated coherently over
 * the span; the span's best power is kept and the spans are summed. With
 * levels = J > 1 the same is done with 2S, 4S, ... 2^(J-1) S spans and the J
 * sums are added (short spans follow a strongly bending IF, long ones
 * integrate more). whole = 1 adds one more level, the whole block as one
 * span: the candidate's IF is the cubic fitted to the first level's refined
 * span centres (one span: a straight line), the block is dechirped by its
 * integral and the same grid (steps 1/(2T), 1/T^2, T the block) is searched.
 * Psi is the best candidate's score plus bank_weight times the bank's Psi
 * (summed over blocks); the best candidate's refined model becomes the
 * result's track (crpfb_result). keep = P (0 < P < candidates) prunes: every
 * candidate is scored on the first level, and only the P best of them
 * (ties: the lower cost) go on to the other levels and whole; the others
 * score 0 (keep 0 or keep = candidates: all are scored in full; keep > 0
 * needs CRPFB_WITH_FOLLOWUP_KEEP). Limits:
 * candidates <= CRPFB_FOLLOWUP_MAX and <= filters, keep <= candidates,
 * cells <= 1024 each side,
 * levels <= 8 (0 means 1), 2^(levels-1) spans divides subs_per_block,
 * bank_weight in [0, CRPFB_FOLLOWUP_WEIGHT_MAX]. docs/results/beyond/. */
typedef struct crpfb_followup_options {
    uint32_t candidates;
    uint32_t spans;
    uint32_t freq_cells;
    uint32_t chirp_cells;
    uint32_t levels;
    uint32_t whole;
    double bank_weight;
    uint32_t keep; /* candidates past the first level (0: all) */
} crpfb_followup_options;

/* CRPFs with resampling (particles N > 1; needs CRPFB_WITH_CRPF). */
typedef struct crpfb_crpf_options {
    int32_t resampler;   /* a crpfb_resampler */
    uint32_t groups;     /* resampling groups, <= N; 0: the resampler's default */
    uint32_t imh_steps;  /* B, burn-in steps of an IMH sampler; 0: CRPFB_IMH_STEPS_DEFAULT */
    double rna_exchange; /* rho in [0, 1]; 0: CRPFB_RNA_EXCHANGE_DEFAULT */
} crpfb_crpf_options;

/* FB-CRPF (algorithm CRPFB_ALGO_FB_CRPF; needs CRPFB_WITH_FB_CRPF). */
typedef struct crpfb_fb_options {
    int32_t backward; /* a crpfb_backward */
    int32_t tv_kind;  /* a crpfb_tv: crpfb_result.tv */
} crpfb_fb_options;

/* Chirplet chain (algorithm CRPFB_ALGO_CHIRPLET_CHAIN; needs CRPFB_WITH_CHAIN). */
typedef struct crpfb_chain_options {
    double df;       /* Hz, frequency step of the chain grid; 0: 1 / (2 dT) */
    double dc;       /* Hz/s, chirp step of the chain grid; 0: 1 / (2 dT^2) */
    uint32_t jump_f; /* continuity |f_{k+1} - f_k - c_k dT| <= jump_f grid steps; 0: 2 */
    uint32_t jump_c; /* |c_{k+1} - c_k| <= jump_c grid steps; 0: 2 */
} crpfb_chain_options;

/* Whitening before the front end (docs/whiten.md; needs CRPFB_WITH_WHITEN;
 * order 0: off, the paper's detector). Two steps make the background white:
 * its stationary lines (at most order / 2, found where the background's
 * prediction-error filter notches and the periodogram stands 20 dB above
 * its surroundings) are removed from each window by their least-squares
 * fit, a notch one bin wide; then a prediction-error filter of order
 * p = order, e[k] = z[k] + sum_{j=1..p} a_j z[k-j] (for the first p samples
 * the backward error, z[k] + sum_j conj(a_j) z[k+j]), designed by
 * Levinson-Durbin from the autocorrelation r[0..p] of the background
 * without its lines (biased, per window, r[0] loaded by
 * CRPFB_WHITEN_LOADING), flattens its colour. The output is scaled so that
 * the background without its lines keeps its power (the gain at most 1e3):
 * white noise passes as it was (with or without lines), and the threshold
 * table keeps its meaning for a background of unit power. The background is what
 * crpfb_background_learn accumulated (an average over the last `memory`
 * windows, exponential forgetting); before anything is learned, each
 * window's own. The stream learns each channel's windows without a
 * detection more than 4 window lengths after the last one (any, for the
 * first 16), and all of a run of detections less than 4 window lengths apart
 * once it has lasted memory window lengths, each window only if it does not
 * overlap the last one learned (docs/whiten.md). order at most CRPFB_WHITEN_MAX and half the window
 * length; memory 0: CRPFB_WHITEN_MEMORY_DEFAULT. Costs CRPFB_WHITEN_BYTES
 * of workspace. */
typedef struct crpfb_whiten_options {
    uint32_t order;
    uint32_t memory;
} crpfb_whiten_options;

#define CRPFB_WHITEN_MAX 32u
#define CRPFB_WHITEN_MEMORY_DEFAULT 64u
#define CRPFB_WHITEN_LOADING 1e-6 /* r[0] (1 + loading): a -60 dB white floor */

typedef struct crpfb_config {
    /* the paper's detector */
    double sample_rate;        /* Hz, 1/ts */
    uint32_t samples_per_sub;  /* L */
    uint32_t subs_per_block;   /* K */
    uint32_t blocks;           /* P */
    uint32_t filters;          /* M, CRPFs in the bank */
    uint32_t particles;        /* N, particles per CRPF */
    double f_min, f_max;       /* Hz, field of view of the IF */
    double c_min, c_max;       /* Hz/s, chirp range */
    int32_t prior;             /* a crpfb_prior */
    double sigma_v;            /* Hz/s, std of the chirp increment per subinterval */
    uint32_t q;                /* resampling exponent, mu ~ C^-q (N > 1) */
    uint64_t seed;             /* generator key */
    /* which detector (crpfb_algo.h) and how the bank's costs are evaluated */
    int32_t algorithm;         /* a crpfb_algorithm (0: the bank) */
    int32_t evaluation;        /* a crpfb_evaluation (0: exact) */
    /* each feature's options */
    crpfb_front_end_options front_end; /* before the bank */
    crpfb_grid_options grid;
    crpfb_followup_options followup;   /* after the bank */
    crpfb_crpf_options crpf;
    crpfb_fb_options fb;
    crpfb_chain_options chain;
    crpfb_whiten_options whiten;       /* before the front end */
} crpfb_config;

/* Most candidates the follow-up re-scores, and the largest weight of the
 * bank's Psi in its statistic (Psi <= P K L CRPFB_SAMPLE_MAX^2 times it must
 * stay finite in double). */
#define CRPFB_FOLLOWUP_MAX 64u
#define CRPFB_FOLLOWUP_WEIGHT_MAX 1e6

/* The paper's experiments (docs/spec.md §8); default == sim2. */
void crpfb_config_default(crpfb_config *cfg);
/* The library's best detector for sim2's geometry and noise: sim2 behind the
 * front end for CGG(0.5) noise (front_end.shape 0.5; set it to 0 for
 * Gaussian noise), with the follow-up's three span levels, the whole-window
 * level and the bank's Psi (docs/results/beyond/README.md). No table entry:
 * calibrate its threshold (crpfb_calibrate). */
void crpfb_config_beyond_paper(crpfb_config *cfg);
/* The library's best detector for each geometry, needing no noise model:
 * simN behind the adaptive front end (front_end.adaptive), with the
 * follow-up (three span levels, the whole block, the bank's Psi).
 * crpfb_threshold_lookup answers it from the entry made on the shape
 * family, which holds across noises (docs/results/noise/). Scale-free: set
 * front_end.known_power where the noise power is known and steady (a
 * stream's floor: crpfb-detect --known-power), which gains in Gaussian
 * noise and takes the same entry (the presets' front_end.h0_mean and h0_sd
 * map its linear windows onto it). */
void crpfb_config_best_sim1(crpfb_config *cfg);
void crpfb_config_best_sim2(crpfb_config *cfg);
void crpfb_config_best_sim3(crpfb_config *cfg);
void crpfb_config_sim1(crpfb_config *cfg);
void crpfb_config_sim2(crpfb_config *cfg);
void crpfb_config_sim3(crpfb_config *cfg);

/* CRPFB_OK or the status of the first bad field. */
crpfb_status crpfb_config_check(const crpfb_config *cfg);

/* Complex samples per window, P*K*L (0 for a bad configuration). */
size_t crpfb_window_length(const crpfb_config *cfg);

/* ---- workspace ----------------------------------------------------------
 * CRPFB_WORKSPACE_BYTES(M, N, K, P) and the layout query: crpfb_workspace.h. */

/* Same number at run time, for the configuration's algorithm; 0 when the
 * configuration is invalid. It adds what CRPFB_WORKSPACE_BYTES does not count:
 * CRPFB_FOLLOWUP_BYTES with a follow-up, and with evaluation ==
 * CRPFB_EVAL_GRID the grid's arrays (the filters' states, one subinterval's
 * power map, the FFT buffers): size such a workspace with this. */
size_t crpfb_workspace_size(const crpfb_config *cfg);

/* Grid of the chirplet chain: nf frequencies f_min .. f_max and nc chirp
 * rates c_min .. c_max, evenly spaced, the steps at most chain.df, chain.dc
 * (or their defaults). Any crpfb_config_check status; CRPFB_E_NOT_BUILT
 * without CRPFB_WITH_CHAIN. */
crpfb_status crpfb_chain_grid(const crpfb_config *cfg, uint32_t *nf, uint32_t *nc);

/* ---- detector ----------------------------------------------------------- */

/* Private fields are renamed by CRPFB_PRIVATE unless CRPFB_ALLOW_PRIVATE_ACCESS
 * is defined (the library's own sources do): read them through the accessors.
 * Bindings that cannot include this header allocate crpfb_detector_sizeof()
 * bytes, aligned to 16. */
#ifdef CRPFB_ALLOW_PRIVATE_ACCESS
#define CRPFB_PRIVATE(member) member
#else
#define CRPFB_PRIVATE(member) private_##member
#endif

struct crpfb__kernels;
struct crpfb__algo;
struct crpfb__stage;

typedef struct crpfb_detector {
    uint32_t CRPFB_PRIVATE(magic);             /* set by crpfb_init */
    crpfb_config CRPFB_PRIVATE(cfg);           /* copy of the configuration */
    crpfb_rng CRPFB_PRIVATE(rng);              /* generate == NULL: built-in Philox */
    const struct crpfb__kernels *CRPFB_PRIVATE(kernels); /* chosen at crpfb_init */
    const struct crpfb__algo *CRPFB_PRIVATE(algo);       /* the configuration's algorithm */
    const struct crpfb__stage *CRPFB_PRIVATE(front_end); /* before the bank, or NULL */
    const struct crpfb__stage *CRPFB_PRIVATE(followup);  /* after the bank, or NULL */
    const struct crpfb__stage *CRPFB_PRIVATE(whiten);    /* before the front end, or NULL */
    uint32_t CRPFB_PRIVATE(background);        /* windows learned (crpfb_background_learn) */
    double CRPFB_PRIVATE(threshold);           /* see crpfb_set_threshold */
    unsigned CRPFB_PRIVATE(threads);
    int CRPFB_PRIVATE(has_result);
    size_t CRPFB_PRIVATE(window_len);          /* P*K*L complex samples */
    uint32_t CRPFB_PRIVATE(filters);           /* costs kept per block (the chain: 1) */
    crpfb_real CRPFB_PRIVATE(ts), CRPFB_PRIVATE(dT), CRPFB_PRIVATE(T_block); /* derived times */
    size_t CRPFB_PRIVATE(lanes);               /* scratch lanes per thread */
    /* the workspace's segments (crpfb_segment_id), placed once by crpfb_init */
    crpfb_real *CRPFB_PRIVATE(cost);           /* M*P cumulated costs */
    crpfb_real *CRPFB_PRIVATE(energy);         /* P*K */
    crpfb_real *CRPFB_PRIVATE(freq), *CRPFB_PRIVATE(chirp); /* P*K track */
    crpfb_real *CRPFB_PRIVATE(local), *CRPFB_PRIVATE(dcost); /* P*K */
    uint32_t *CRPFB_PRIVATE(winner);           /* P */
    crpfb_real *CRPFB_PRIVATE(scratch);        /* T x lanes x CRPFB__SCRATCH_ARRAYS */
    void *CRPFB_PRIVATE(seg)[CRPFB_SEG_COUNT]; /* every segment's base, the above included */
    unsigned char *CRPFB_PRIVATE(ws);          /* the workspace */
    size_t CRPFB_PRIVATE(ws_used);             /* its bytes in use, crpfb_workspace_size */
    double CRPFB_PRIVATE(front_end_shape);     /* the last window's, crpfb_result.front_end_shape */
    double CRPFB_PRIVATE(noise_power);         /* see crpfb_set_noise_power */
    double CRPFB_PRIVATE(front_end_power);     /* the last window's power into the front end */
    int CRPFB_PRIVATE(front_end_linear);       /* the last window went linear (known_power) */
} crpfb_detector;

/* Output of one window. The arrays point into the detector's workspace and
 * stay valid until the next crpfb_process or crpfb_init on that workspace.
 *
 * Where the fields come from. Without the follow-up (followup.candidates 0,
 * the paper's detector): winner is the bank's least-cost filter, and the
 * track (freq, chirp, so crpfb_track_ifreq's IF curve), local and dcost are
 * its estimates. With the follow-up (the best presets): metric is the
 * follow-up's statistic plus bank_weight times the bank's Psi (its winner's
 * local metrics, summed before they are replaced), and per block winner is
 * the candidate of best follow-up score and the track is its refined model:
 * the whole block's cubic IF with followup.whole, else per first-level span
 * the quadratic IF, each plus its best grid cell; (f_k, c_k) is the tangent
 * of that IF at subinterval k's centre sample (within max|IF''| ((L-1) ts)^2
 * / 8 of it), and local and dcost are computed along this track. A block
 * whose every candidate scores 0 (all-zero data), or whose refined track
 * would leave the bounds of the bank's states (hundreds of Hz beyond the
 * prior for sim2), keeps the bank's. */
typedef struct crpfb_result {
    double metric;              /* Psi, summed over blocks (with the follow-up: see above) */
    double threshold;           /* V_T used for the decision */
    int detected;               /* metric > threshold */
    uint32_t blocks;            /* P */
    uint32_t subs_per_block;    /* K */
    const uint32_t *winner;     /* [P] index of the winning filter per block (the bank's
                                   least cost, or the follow-up's best candidate) */
    const crpfb_real *freq;     /* [P*K] f_k of the track, Hz, at the start of subinterval k */
    const crpfb_real *chirp;    /* [P*K] c_k of the track, Hz/s */
    const crpfb_real *local;    /* [P*K] |<z_k, h(f_k, c_k)>|^2 along the track */
    const crpfb_real *dcost;    /* [P*K] ||z_k||^2 - local_k, the track's incremental cost */
    double tv;                  /* FB-CRPF: total variation of the track (cfg.fb.tv_kind), its
                                   second feature beside metric; 0 for the other algorithms */
    double front_end_shape;     /* the front end's shape for this window (front_end.shape, or
                                   the estimate when adaptive); 0 without a front end */
    int front_end_linear;       /* 1: the window went through the linear front end at the
                                   told noise power (front_end.known_power), metric mapped by
                                   h0_mean and h0_sd when set; else 0 */
} crpfb_result;

/*
 * The build options that set struct and workspace sizes, as the caller was
 * compiled with them. crpfb_init passes it, and a library built with other
 * options (CRPFB_DOUBLE, CRPFB_MAX_THREADS, CRPFB_LANES, CRPFB_CHUNK)
 * refuses with CRPFB_E_ABI instead of reading past the caller's buffers.
 */
#define CRPFB_ABI_TAG                                                              \
    ((uint32_t)sizeof(crpfb_real) | ((uint32_t)sizeof(crpfb_detector) << 4) |   \
     ((uint32_t)(CRPFB_MAX_THREADS & 0xff) << 16) | ((uint32_t)(CRPFB_LANES & 0x7f) << 24) | \
     ((uint32_t)((CRPFB_CHUNK / CRPFB_LANES) & 1u) << 31))

/*
 * Set up det over workspace ws of ws_bytes bytes. rng may be NULL (built-in
 * Philox4x32-10). The threshold starts at +infinity (never detect) until
 * crpfb_set_threshold; the kernel is the widest the CPU runs
 * (crpfb_kernels.h). Errors: CRPFB_E_ABI (the caller was compiled with other
 * build options than the library), any crpfb_config_check status,
 * CRPFB_E_NULL, CRPFB_E_WORKSPACE_SMALL, CRPFB_E_WORKSPACE_ALIGN. On error
 * det is left as it was. crpfb_init is a macro passing CRPFB_ABI_TAG;
 * (crpfb_init)(...) calls the function without the check (for bindings that
 * compare crpfb_abi_get themselves).
 */
crpfb_status crpfb_init(crpfb_detector *det, const crpfb_config *cfg, void *ws,
                        size_t ws_bytes, const crpfb_rng *rng);
crpfb_status crpfb_init_abi(crpfb_detector *det, const crpfb_config *cfg, void *ws,
                            size_t ws_bytes, const crpfb_rng *rng, uint32_t abi_tag);
#define crpfb_init(det, cfg, ws, ws_bytes, rng) \
    crpfb_init_abi((det), (cfg), (ws), (ws_bytes), (rng), CRPFB_ABI_TAG)

/* Threshold V_T (not NaN; +inf disables detection). */
crpfb_status crpfb_set_threshold(crpfb_detector *det, double threshold);

/* The noise power per sample of the windows that follow, for
 * front_end.known_power (ignored without it): finite and > 0, or 0 for
 * "not known" (every window then goes by rank); 1 after crpfb_init.
 * Anything else is CRPFB_E_ARGUMENT and changes nothing. */
crpfb_status crpfb_set_noise_power(crpfb_detector *det, double power);

/* Threads used by crpfb_process, 1..CRPFB_MAX_THREADS (always 1 without
 * CRPFB_OPENMP); 1 after crpfb_init. Results do not depend on it. */
crpfb_status crpfb_set_threads(crpfb_detector *det, unsigned threads);

/*
 * Process one window z of n complex samples (2n reals, interleaved), n ==
 * crpfb_window_length. A wrong length, a window that overlaps the first
 * crpfb_workspace_size bytes of the workspace, a non-finite sample or one
 * beyond +-CRPFB_SAMPLE_MAX is refused (CRPFB_E_WINDOW_LENGTH,
 * CRPFB_E_WINDOW_OVERLAP, CRPFB_E_NONFINITE_INPUT, CRPFB_E_INPUT_RANGE)
 * before anything is written: the detector and *out are left as they were.
 */
crpfb_status crpfb_process(crpfb_detector *det, const crpfb_real *z, size_t n,
                           crpfb_result *out);

/*
 * The whitening stage's background (crpfb_config.whiten; docs/whiten.md).
 * crpfb_background_learn accumulates noise-only window z (n complex samples,
 * n == crpfb_window_length) into the background's autocorrelation: the mean
 * of the windows learned so far, then exponential forgetting with weight
 * 1/memory, and designs the filter every later window gets.
 * crpfb_background_reset forgets it all (each window is then whitened by its
 * own autocorrelation, as after crpfb_init). crpfb_background_filter copies
 * the learned filter: a[0 .. 2(order+1)-1], complex interleaved, a_0 = 1
 * (n_a >= 2(whiten.order + 1) doubles), the order Levinson-Durbin reached
 * (below whiten.order when a reflection coefficient reached magnitude 1),
 * the output gain sqrt(r[0] / E_order) and the windows learned.
 * Errors: CRPFB_E_NULL, CRPFB_E_NOT_INIT, CRPFB_E_WHITEN (the detector's
 * configuration has no whitening), and for learn the refusals of
 * crpfb_process (CRPFB_E_WINDOW_LENGTH, CRPFB_E_WINDOW_OVERLAP,
 * CRPFB_E_NONFINITE_INPUT, CRPFB_E_INPUT_RANGE; nothing written); for the
 * filter CRPFB_E_ARGUMENT (n_a too small) and CRPFB_E_NO_RESULT (nothing
 * learned).
 */
crpfb_status crpfb_background_learn(crpfb_detector *det, const crpfb_real *z, size_t n);
crpfb_status crpfb_background_reset(crpfb_detector *det);
crpfb_status crpfb_background_filter(const crpfb_detector *det, double *a, size_t n_a,
                                     uint32_t *order, double *gain, uint32_t *windows);
/* The learned stationary lines, those removed from every window before the
 * filter (held by eight learned windows, or by the first one learned):
 * *count of them, at most whiten.order / 2, their frequencies in Hz in
 * [-sample_rate/2, sample_rate/2) into freq (n_freq >= whiten.order / 2).
 * The statuses of crpfb_background_filter. */
crpfb_status crpfb_background_lines(const crpfb_detector *det, double *freq, size_t n_freq,
                                    uint32_t *count);

/* Cumulated costs C_cum of the M filters of block p from the last window. */
crpfb_status crpfb_filter_costs(const crpfb_detector *det, uint32_t block,
                                const crpfb_real **costs);

/* Trajectory (f_k, c_k), k = 0..K-1, of filter m of block p when N == 1 (a
 * pure function of the configuration, independent of the data).
 * CRPFB_E_ARGUMENT when N > 1 or m, p out of range. */
crpfb_status crpfb_filter_trajectory(const crpfb_detector *det, uint32_t block,
                                     uint32_t filter, crpfb_real *freq,
                                     crpfb_real *chirp);

/* Per-sample IF of the track: out[n] = f_k + c_k * tau for sample n in
 * subinterval k, tau its local time. n_out must equal the window length. */
crpfb_status crpfb_track_ifreq(const crpfb_detector *det, const crpfb_result *res,
                            crpfb_real *out, size_t n_out);

/* ---- ABI tag (checked by bindings) ---------------------------------------- */

typedef struct crpfb_abi {
    uint32_t version;
    uint32_t real_size;
    uint32_t config_size;
    uint32_t detector_size;
    uint32_t result_size;
    uint32_t max_threads;
} crpfb_abi;

void crpfb_abi_get(crpfb_abi *abi);

/* sizeof(crpfb_detector) of the library as built: bindings allocate the
 * detector as that many bytes (aligned to 16) instead of mirroring its
 * private fields. */
size_t crpfb_detector_sizeof(void);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_DETECTOR_H */
