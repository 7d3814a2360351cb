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

#ifdef __cplusplus
extern "C" {
#endif

/* How the initial state of each filter is drawn (SPEC section 3). */
typedef enum crpfb_prior {
    CRPFB_PRIOR_FULL = 0,  /* every particle: f0 ~ U[f_min, f_max], c0 ~ U[c_min, c_max] */
    CRPFB_PRIOR_COND1 = 1, /* one f0 per filter, c0 ~ U[c_min, c_max] */
    CRPFB_PRIOR_COND2 = 2, /* one f0 per filter, c0 ~ U[(f_min-f0)/T, (f_max-f0)/T] n [c_min, c_max] */
    CRPFB_PRIOR_COND3 = 3  /* condition 2 in each of the P blocks, T = block duration */
} crpfb_prior;

typedef struct crpfb_config {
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
    /* which detector, and its options (crpfb_algo.h); 0 selects each default */
    int32_t algorithm;         /* a crpfb_algorithm */
    int32_t resampler;         /* a crpfb_resampler (N > 1) */
    uint32_t groups;           /* resampling groups, <= N; 0: the resampler's default */
    uint32_t imh_steps;        /* B, burn-in steps of an IMH sampler; 0: CRPFB_IMH_STEPS_DEFAULT */
    double rna_exchange;       /* rho in [0, 1]; 0: CRPFB_RNA_EXCHANGE_DEFAULT */
    int32_t backward;          /* a crpfb_backward (FB-CRPF) */
    int32_t tv_kind;           /* a crpfb_tv: crpfb_result.tv */
    double chain_df;           /* Hz, frequency step of the chain grid; 0: 1 / (2 dT) */
    double chain_dc;           /* Hz/s, chirp step of the chain grid; 0: 1 / (2 dT^2) */
    uint32_t chain_jump_f;     /* chain continuity |f_{k+1} - f_k - c_k dT| <= jump_f grid steps; 0: 2 */
    uint32_t chain_jump_c;     /* |c_{k+1} - c_k| <= jump_c grid steps; 0: 2 */
} crpfb_config;

/* The paper's experiments (SPEC section 8); default == sim2. */
void crpfb_config_default(crpfb_config *cfg);
void crpfb_config_sim1(crpfb_config *cfg);
void crpfb_config_sim2(crpfb_config *cfg);
void crpfb_config_sim3(crpfb_config *cfg);

/* CRPFB_OK or the status of the first bad field. */
crpfb_status crpfb_config_check(const crpfb_config *cfg);

/* Complex samples per window, P*K*L (0 for a bad configuration). */
size_t crpfb_window_length(const crpfb_config *cfg);

/* ---- workspace ---------------------------------------------------------- */

#define CRPFB__RUP(x) ((((size_t)(x)) + (CRPFB_SEGMENT_ALIGN - 1)) & ~(size_t)(CRPFB_SEGMENT_ALIGN - 1))
#define CRPFB__MIN(a, b) ((a) < (b) ? (a) : (b))
#define CRPFB__PAD(x) ((((size_t)(x)) + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES)
/* lanes of one thread's scratch: a chunk of filters (N = 1) or one filter's particles */
#define CRPFB__LANES_FOR(M, N) CRPFB__PAD((N) == 1 ? CRPFB__MIN((size_t)(M), (size_t)CRPFB_CHUNK) : (size_t)(N))
#define CRPFB__SCRATCH_ARRAYS 14

/*
 * Bytes of workspace for M filters, N particles, K subintervals, P blocks
 * (a constant expression, for static arrays). Layout, each segment rounded up
 * to CRPFB_SEGMENT_ALIGN bytes:
 *   M*P reals          cumulated cost of every filter
 *   5 x P*K reals      ||z_k||^2, track f, track c, local metric, winner's cost
 *   P uint32           winner per block
 *   T x lanes x 14     per-thread scratch, T = CRPFB_MAX_THREADS,
 *                      lanes = N == 1 ? min(M, CRPFB_CHUNK) : N, padded to CRPFB_LANES
 */
#define CRPFB_WORKSPACE_BYTES(M, N, K, P)                                           \
    (CRPFB__RUP((size_t)(M) * (size_t)(P) * sizeof(crpfb_real)) +                   \
     5u * CRPFB__RUP((size_t)(P) * (size_t)(K) * sizeof(crpfb_real)) +              \
     CRPFB__RUP((size_t)(P) * sizeof(uint32_t)) +                                   \
     CRPFB__RUP((size_t)CRPFB_MAX_THREADS * CRPFB__LANES_FOR(M, N) *                \
                CRPFB__SCRATCH_ARRAYS * sizeof(crpfb_real)))

/*
 * The chirplet chain (algorithm CRPFB_ALGO_CHIRPLET_CHAIN) ignores filters and
 * particles; G = nf * nc grid nodes (crpfb_chain_grid). On top of the layout
 * above with M = 1, N = G:
 *   K x G reals        node scores |<z_k, h(f, c)>|^2 of the block, G padded to CRPFB_LANES
 *   K x G uint32       back-pointers of the dynamic programme
 * The FB-CRPF needs no more than CRPFB_WORKSPACE_BYTES(M, N, K, P).
 */
#define CRPFB_WORKSPACE_BYTES_CHAIN(G, K, P)                                        \
    (CRPFB_WORKSPACE_BYTES(1, G, K, P) +                                            \
     CRPFB__RUP((size_t)(K) * CRPFB__PAD(G) * sizeof(crpfb_real)) +                 \
     CRPFB__RUP((size_t)(K) * (size_t)(G) * sizeof(uint32_t)))
#define CRPFB_WORKSPACE_BYTES_FB_CRPF(M, N, K, P) CRPFB_WORKSPACE_BYTES(M, N, K, P)

/* Same number at run time, for the configuration's algorithm; 0 when the
 * configuration is invalid. */
size_t crpfb_workspace_size(const crpfb_config *cfg);

/* Grid of the chirplet chain: nf frequencies f_min .. f_max and nc chirp
 * rates c_min .. c_max, evenly spaced, the steps at most chain_df, chain_dc
 * (or their defaults). Any crpfb_config_check status. */
crpfb_status crpfb_chain_grid(const crpfb_config *cfg, uint32_t *nf, uint32_t *nc);

/* ---- detector ----------------------------------------------------------- */

typedef struct crpfb_detector {
    uint32_t magic;             /* private: set by crpfb_init */
    crpfb_config cfg;           /* private copy */
    crpfb_rng rng;              /* private: block == NULL -> built-in Philox */
    double threshold;           /* private: see crpfb_set_threshold */
    unsigned threads;           /* private */
    int has_result;             /* private */
    crpfb_real ts, dT, T_block; /* private: derived times */
    size_t lanes;               /* private: scratch lanes per thread */
    crpfb_real *cost;           /* private: M*P */
    crpfb_real *energy;         /* private: P*K */
    crpfb_real *freq, *chirp, *local, *dcost; /* private: P*K each */
    uint32_t *winner;           /* private: P */
    crpfb_real *scratch;        /* private: T x lanes x 14 */
} crpfb_detector;

/* Output of one window. The arrays point into the detector's workspace and
 * stay valid until the next crpfb_process or crpfb_init on that workspace. */
typedef struct crpfb_result {
    double metric;              /* Psi, summed over blocks */
    double threshold;           /* V_T used for the decision */
    int detected;               /* metric > threshold */
    uint32_t blocks;            /* P */
    uint32_t subs_per_block;    /* K */
    const uint32_t *winner;     /* [P] index of the winning filter per block */
    const crpfb_real *freq;     /* [P*K] f_k of the track, Hz, at the start of subinterval k */
    const crpfb_real *chirp;    /* [P*K] c_k of the track, Hz/s */
    const crpfb_real *local;    /* [P*K] |<z_k, h(f_k, c_k)>|^2 */
    const crpfb_real *dcost;    /* [P*K] winner's incremental cost Delta C_k */
    double tv;                  /* total variation of the track (cfg.tv_kind): the FB-CRPF's
                                   second feature beside metric */
} crpfb_result;

/*
 * Set up det over workspace ws of ws_bytes bytes. rng may be NULL (built-in
 * Philox4x32-10). The threshold starts at +infinity (never detect) until
 * crpfb_set_threshold. Errors: any crpfb_config_check status, CRPFB_E_NULL,
 * CRPFB_E_WORKSPACE_SMALL, CRPFB_E_WORKSPACE_ALIGN. On error det is left as
 * it was.
 */
crpfb_status crpfb_init(crpfb_detector *det, const crpfb_config *cfg, void *ws,
                        size_t ws_bytes, const crpfb_rng *rng);

/* Threshold V_T (not NaN; +inf disables detection). */
crpfb_status crpfb_set_threshold(crpfb_detector *det, double threshold);

/* Threads used by crpfb_process, 1..CRPFB_MAX_THREADS (always 1 without
 * CRPFB_OPENMP); 1 after crpfb_init. Results do not depend on it. */
crpfb_status crpfb_set_threads(crpfb_detector *det, unsigned threads);

/*
 * Process one window z of n complex samples (2n reals, interleaved), n ==
 * crpfb_window_length. A wrong length, a non-finite sample or one beyond
 * +-CRPFB_SAMPLE_MAX is refused (CRPFB_E_WINDOW_LENGTH,
 * CRPFB_E_NONFINITE_INPUT, CRPFB_E_INPUT_RANGE) before anything is written:
 * the detector and *out are left as they were. z must not alias the workspace.
 */
crpfb_status crpfb_process(crpfb_detector *det, const crpfb_real *z, size_t n,
                           crpfb_result *out);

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
