/* config.c - the paper's configurations, validation, sizes. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "algo/bank_grid.h"
#include "math/mathx.h"

/* Common to the paper's experiments (docs/spec.md §8): ts = 1/512 s, L = 32
 * (subinterval 1/16 s), M = 2000 one-particle filters, q = 5. */
static void config_common(crpfb_config *cfg)
{
    memset(cfg, 0, sizeof *cfg); /* every option not named below: its default */
    cfg->sample_rate = 512.0;
    cfg->samples_per_sub = 32;
    cfg->subs_per_block = 16;
    cfg->blocks = 1;
    cfg->filters = 2000;
    cfg->particles = 1;
    cfg->f_min = -80.0;
    cfg->f_max = 80.0;
    cfg->c_min = -120.0;
    cfg->c_max = 120.0;
    cfg->prior = CRPFB_PRIOR_COND2;
    cfg->sigma_v = 5.0;
    cfg->q = 5;
    cfg->seed = 1;
    cfg->followup.candidates = 0; /* the paper's detector: no follow-up */
    cfg->followup.spans = 0;
    cfg->followup.freq_cells = 0;
    cfg->followup.chirp_cells = 0;
    cfg->followup.levels = 0;
    cfg->followup.bank_weight = 0.0;
    cfg->evaluation = CRPFB_EVAL_EXACT;
    cfg->grid.df = 0.0; /* derived (CRPFB_EVAL_GRID) */
    cfg->grid.dc = 0.0;
}

void crpfb_config_sim1(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    config_common(cfg);
    cfg->subs_per_block = 8; /* T = 0.5 s */
    cfg->prior = CRPFB_PRIOR_COND1;
}

void crpfb_config_sim2(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    config_common(cfg); /* T = 1 s, condition 2 */
}

void crpfb_config_sim3(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    config_common(cfg);
    cfg->subs_per_block = 4; /* 4 blocks x 4 subintervals, T = 1 s */
    cfg->blocks = 4;
    cfg->f_min = -40.0;
    cfg->f_max = 40.0;
    cfg->c_min = -260.0;
    cfg->c_max = 260.0;
    cfg->prior = CRPFB_PRIOR_COND3;
}

void crpfb_config_beyond_paper(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    crpfb_config_sim2(cfg);
    cfg->followup.candidates = 8;
    cfg->followup.spans = 2;
    cfg->followup.freq_cells = 4;
    cfg->followup.chirp_cells = 4;
    cfg->followup.levels = 3;   /* spans of 0.5 s, 0.25 s and 0.125 s */
    cfg->followup.whole = 1;    /* and the whole second along a cubic IF */
    cfg->followup.bank_weight = 1.0; /* plus the bank's own Psi */
    cfg->front_end.shape = 0.5; /* sim2's noise is CGG(0.5) */
}

void crpfb_config_default(crpfb_config *cfg)
{
    crpfb_config_sim2(cfg);
}

/* largest sizes the 32-bit indices and counters allow */
#define CRPFB__INDEX_MAX 0x7fffffffull
#define CRPFB__BLOCK_MAX 0x3fffffffull /* block p shares a counter word with the stream */

static crpfb_status check_followup(const crpfb_config *cfg)
{
    const uint32_t levels = cfg->followup.levels == 0 ? 1u : cfg->followup.levels;
    const uint64_t finest = (uint64_t)cfg->followup.spans << (levels > 8u ? 0u : levels - 1u);
    if (cfg->followup.candidates == 0)
        return CRPFB_OK;
    if (levels > 8u || cfg->followup.spans == 0 || finest > cfg->subs_per_block ||
        cfg->subs_per_block % finest != 0 ||
        !crpfb__finite(cfg->followup.bank_weight) || cfg->followup.bank_weight < 0.0 ||
        cfg->followup.candidates > cfg->filters ||
        cfg->followup.candidates > CRPFB_FOLLOWUP_MAX || cfg->particles != 1 ||
        cfg->followup.freq_cells > 1024u || cfg->followup.chirp_cells > 1024u ||
        cfg->followup.whole > 1u)
        return CRPFB_E_FOLLOWUP;
    return CRPFB_OK;
}

/* Largest chirplet-chain grid (nodes per subinterval). */
#define CRPFB__CHAIN_MAX_NODES (1u << 20)

/* Grid points of [lo, hi] at a step of at most `step` (ends included). */
static uint32_t grid_points(double lo, double hi, double step)
{
    double n = (hi - lo) / step;
    if (hi <= lo)
        return 1;
    if (!(n <= (double)CRPFB__CHAIN_MAX_NODES))
        return 0; /* too many (or NaN) */
    return (uint32_t)ceil(n - 1e-9) + 1u;
}

/* nf x nc of the chain grid; 0 when a step is bad or the grid too large. */
uint32_t crpfb__chain_nodes(const crpfb_config *cfg, uint32_t *nf, uint32_t *nc)
{
    const double dT = (double)cfg->samples_per_sub / cfg->sample_rate;
    double df = cfg->chain.df, dc = cfg->chain.dc;
    if (!crpfb__finite(df) || !crpfb__finite(dc) || df < 0.0 || dc < 0.0)
        return 0;
    if (df == 0.0)
        df = 0.5 / dT;
    if (dc == 0.0)
        dc = 0.5 / (dT * dT);
    *nf = grid_points(cfg->f_min, cfg->f_max, df);
    *nc = grid_points(cfg->c_min, cfg->c_max, dc);
    if (*nf == 0 || *nc == 0 || (uint64_t)*nf * *nc > CRPFB__CHAIN_MAX_NODES)
        return 0;
    return *nf * *nc;
}

/* Groups the resampler uses when cfg->crpf.groups is 0. */
static uint64_t groups_of(const crpfb_config *cfg)
{
    uint64_t n = cfg->particles;
    if (cfg->crpf.groups != 0)
        return cfg->crpf.groups;
    if (cfg->crpf.resampler == CRPFB_RESAMPLE_LOCAL)
        return n;
    if (cfg->crpf.resampler == CRPFB_RESAMPLE_RNA)
        return n / 4 > 0 ? n / 4 : 1;
    if (cfg->crpf.resampler == CRPFB_RESAMPLE_IMH)
        return n / 2 > 0 ? n / 2 : 1;
    return 1;
}

/* The detector's choice and its options (crpfb_algo.h). */
static crpfb_status check_algorithm(const crpfb_config *cfg)
{
    uint32_t nf, nc;
    uint64_t steps = cfg->crpf.imh_steps != 0 ? cfg->crpf.imh_steps : CRPFB_IMH_STEPS_DEFAULT;
    if (cfg->algorithm < CRPFB_ALGO_BANK || cfg->algorithm > CRPFB_ALGO_CHIRPLET_CHAIN)
        return CRPFB_E_ALGORITHM;
    if (cfg->crpf.resampler < CRPFB_RESAMPLE_MULTINOMIAL || cfg->crpf.resampler > CRPFB_RESAMPLE_IMH)
        return CRPFB_E_RESAMPLER;
    if (cfg->crpf.groups > cfg->particles)
        return CRPFB_E_GROUPS;
    /* sampler s draws with counters s B + slot .. : all below 2^31 */
    if (cfg->crpf.resampler == CRPFB_RESAMPLE_IMH &&
        groups_of(cfg) * steps + cfg->particles > CRPFB__INDEX_MAX)
        return CRPFB_E_IMH_STEPS;
    if (!crpfb__finite(cfg->crpf.rna_exchange) || cfg->crpf.rna_exchange < 0.0 || cfg->crpf.rna_exchange > 1.0)
        return CRPFB_E_RNA_EXCHANGE;
    if (cfg->fb.backward < CRPFB_BACKWARD_COPY || cfg->fb.backward > CRPFB_BACKWARD_GAUSS)
        return CRPFB_E_BACKWARD;
    if (cfg->fb.tv_kind < CRPFB_TV_CURVE || cfg->fb.tv_kind > CRPFB_TV_CHIRP)
        return CRPFB_E_TV_KIND;
    if (cfg->chain.jump_f > CRPFB__CHAIN_MAX_NODES || cfg->chain.jump_c > CRPFB__CHAIN_MAX_NODES)
        return CRPFB_E_CHAIN_GRID;
    if (cfg->algorithm == CRPFB_ALGO_CHIRPLET_CHAIN &&
        (crpfb__chain_nodes(cfg, &nf, &nc) == 0 ||
         (uint64_t)nf * nc * cfg->subs_per_block > CRPFB__INDEX_MAX))
        return CRPFB_E_CHAIN_GRID;
    return CRPFB_OK;
}

static int positive_real(double x)
{
    crpfb_real r = (crpfb_real)x;
    return r > 0 && crpfb__finite((double)r);
}

/*
 * What the real type must hold. The times ts, dT, T and 1/T must be finite
 * and positive in crpfb_real (T at least the smallest normal, so that the
 * prior's 1/T computed in crpfb_real is finite too). The generator's normals
 * are bounded (|normal| <= sqrt(-2 ln 2^-24) < CRPFB__NORMAL_MAX), so the
 * states are too:
 *   |c_k| <= C = max(|c_min|, |c_max|) + K V,  V = CRPFB__NORMAL_MAX sigma_v,
 *   |f_k| <= F = max(|f_min|, |f_max|) + K dT C + K (dT/2) V;
 * the phase of an atom inside a subinterval, at most F L ts + C (L ts)^2
 * turns, must stay below CRPFB__PHASE_MAX, where turns are still wrapped
 * exactly (and far from overflow).
 */
#define CRPFB__NORMAL_MAX 5.77
#ifdef CRPFB_DOUBLE
#define CRPFB__PHASE_MAX 281474976710656.0 /* 2^48 */
#define CRPFB__REAL_TINY DBL_MIN
#define CRPFB__REAL_BIG (DBL_MAX / 16)
#else
#define CRPFB__PHASE_MAX 1048576.0         /* 2^20 */
#define CRPFB__REAL_TINY ((double)FLT_MIN)
#define CRPFB__REAL_BIG ((double)FLT_MAX / 16)
#endif

/* x within the real type's range with a margin of 16 for the rounding of the
 * few operations that combine such bounds (false for NaN) */
static int real_holds(double x)
{
    return x <= CRPFB__REAL_BIG;
}

/*
 * Every other quantity the bank computes in crpfb_real is bounded by one of
 * these (prior.c, dynamics.c, kernels/lfm.c, the track): the ends of the
 * ranges and their widths (f0 = f_min + (f_max - f_min) u, the same for
 * c0); (f_max - f_min) / T (the chirp limits of conditions 2 and 3);
 * sigma_v times the largest normal; the state's excursion over K steps (C,
 * F) and dT C; dT^2 (tau^2 in the kernel's anchors). Energies and costs are
 * bounded by CRPFB_SAMPLE_MAX.
 */
static int derived_hold(const crpfb_config *cfg, double fa, double ca, double dT, double V,
                        double C, double F, double T)
{
    const double fspan = cfg->f_max - cfg->f_min, cspan = cfg->c_max - cfg->c_min;
    const int cond23 = cfg->prior == CRPFB_PRIOR_COND2 || cfg->prior == CRPFB_PRIOR_COND3;
    return real_holds(fa) && real_holds(ca) && real_holds(fspan) && real_holds(cspan) &&
           (!cond23 || real_holds(fspan / T)) && real_holds(V) && real_holds(C) &&
           real_holds(dT * C) && real_holds(F) && real_holds(dT * dT);
}

void crpfb__state_bounds(const crpfb_config *cfg, double *c_abs, double *f_abs)
{
    const double L = cfg->samples_per_sub, K = cfg->subs_per_block;
    const double dT = L / cfg->sample_rate, vmax = CRPFB__NORMAL_MAX * cfg->sigma_v;
    double fa = fabs(cfg->f_min) > fabs(cfg->f_max) ? fabs(cfg->f_min) : fabs(cfg->f_max);
    double ca = fabs(cfg->c_min) > fabs(cfg->c_max) ? fabs(cfg->c_min) : fabs(cfg->c_max);
    *c_abs = ca + K * vmax;
    *f_abs = fa + K * dT * *c_abs + K * 0.5 * dT * vmax;
}

static crpfb_status check_ranges(const crpfb_config *cfg)
{
    const double fs = cfg->sample_rate, L = cfg->samples_per_sub, K = cfg->subs_per_block;
    const double ts = 1.0 / fs, dT = L / fs, T = K * L / fs, V = CRPFB__NORMAL_MAX * cfg->sigma_v;
    double fa = fabs(cfg->f_min) > fabs(cfg->f_max) ? fabs(cfg->f_min) : fabs(cfg->f_max);
    double ca = fabs(cfg->c_min) > fabs(cfg->c_max) ? fabs(cfg->c_min) : fabs(cfg->c_max);
    double C, F, phase;
    if (!positive_real(ts) || !positive_real(dT) || !positive_real(T) ||
        !positive_real(1.0 / T) || !(T >= CRPFB__REAL_TINY))
        return CRPFB_E_SAMPLE_RATE;
    crpfb__state_bounds(cfg, &C, &F);
    if (cfg->evaluation == CRPFB_EVAL_GRID && cfg->grid.dc > 0)
        C += 0.5 * cfg->grid.dc; /* the map's chirp rows lie up to dc / 2 beyond the states */
    phase = F * dT + C * dT * dT;
    if (!(phase <= CRPFB__PHASE_MAX)) /* (false for NaN or Inf too) */
        return CRPFB_E_PHASE_RANGE;
    if (!derived_hold(cfg, fa, ca, dT, V, C, F, T))
        return CRPFB_E_REAL_RANGE;
    if (cfg->followup.candidates > 0) {
        /* the follow-up's grid offsets on its shortest span T_s: chirps up to
         * cells / T_s^2, frequencies up to cells / T_s (crpfb_real atoms) */
        const uint32_t levels = cfg->followup.levels == 0 ? 1u : cfg->followup.levels;
        const double spans = (double)cfg->followup.spans * (double)(1u << (levels - 1u));
        const double rate = spans / T; /* 1 / T_s */
        const double nf = cfg->followup.freq_cells + 1.0, nc = cfg->followup.chirp_cells + 1.0;
        if (!real_holds(nc * rate * rate) || !real_holds((nf + nc) * rate) ||
            !real_holds(C + nc * rate * rate))
            return CRPFB_E_REAL_RANGE;
    }
    return CRPFB_OK;
}

crpfb_status crpfb_config_check(const crpfb_config *cfg)
{
    crpfb__grid_plan pl;
    crpfb_status st;
    uint64_t samples;
    if (cfg == NULL)
        return CRPFB_E_NULL;
    if (!crpfb__finite(cfg->sample_rate) || cfg->sample_rate <= 0.0)
        return CRPFB_E_SAMPLE_RATE;
    if (cfg->samples_per_sub == 0)
        return CRPFB_E_SAMPLES_PER_SUB;
    if (cfg->subs_per_block == 0)
        return CRPFB_E_SUBS_PER_BLOCK;
    if (cfg->blocks == 0)
        return CRPFB_E_BLOCKS;
    if (cfg->filters == 0)
        return CRPFB_E_FILTERS;
    if (cfg->particles == 0)
        return CRPFB_E_PARTICLES;
    if (!crpfb__finite(cfg->f_min) || !crpfb__finite(cfg->f_max) || cfg->f_min >= cfg->f_max)
        return CRPFB_E_FREQ_RANGE;
    if (cfg->prior < CRPFB_PRIOR_FULL || cfg->prior > CRPFB_PRIOR_COND3)
        return CRPFB_E_PRIOR;
    if (!crpfb__finite(cfg->c_min) || !crpfb__finite(cfg->c_max) || cfg->c_min > cfg->c_max)
        return CRPFB_E_CHIRP_RANGE;
    /* conditions 2 and 3 intersect [c_min, c_max] with a range around 0 */
    if ((cfg->prior == CRPFB_PRIOR_COND2 || cfg->prior == CRPFB_PRIOR_COND3) &&
        (cfg->c_min > 0.0 || cfg->c_max < 0.0))
        return CRPFB_E_CHIRP_RANGE;
    if (!crpfb__finite(cfg->sigma_v) || cfg->sigma_v < 0.0)
        return CRPFB_E_SIGMA_V;
    if (cfg->particles > 1 && cfg->q == 0)
        return CRPFB_E_Q;
    if (check_followup(cfg) != CRPFB_OK)
        return CRPFB_E_FOLLOWUP;
    if (!(cfg->front_end.shape == 0.0 ||
          (cfg->front_end.shape >= 0.5 && cfg->front_end.shape <= 1.0))) /* (NaN fails) */
        return CRPFB_E_FRONT_END;
    samples = (uint64_t)cfg->samples_per_sub * cfg->subs_per_block; /* (each factor < 2^32) */
    if (samples > CRPFB__INDEX_MAX)
        return CRPFB_E_SIZE_OVERFLOW;
    samples *= cfg->blocks;
    if (2u * samples > CRPFB__INDEX_MAX || cfg->blocks > CRPFB__BLOCK_MAX ||
        (uint64_t)cfg->filters * cfg->blocks > CRPFB__INDEX_MAX ||
        (uint64_t)cfg->filters * cfg->particles > CRPFB__INDEX_MAX ||
        (uint64_t)cfg->particles * CRPFB__SCRATCH_ARRAYS * CRPFB_MAX_THREADS > CRPFB__INDEX_MAX)
        return CRPFB_E_SIZE_OVERFLOW;
    st = check_algorithm(cfg);
    if (st != CRPFB_OK)
        return st;
    /* the follow-up and the grid evaluation are options of the bank */
    if (cfg->algorithm != CRPFB_ALGO_BANK && cfg->followup.candidates != 0)
        return CRPFB_E_FOLLOWUP;
    if (cfg->evaluation != CRPFB_EVAL_EXACT && cfg->evaluation != CRPFB_EVAL_GRID)
        return CRPFB_E_EVALUATION;
    if (cfg->evaluation == CRPFB_EVAL_GRID && (cfg->particles != 1 || cfg->algorithm != CRPFB_ALGO_BANK))
        return CRPFB_E_EVALUATION; /* only one-particle trajectories are data-independent */
    if (!crpfb__finite(cfg->grid.df) || cfg->grid.df < 0.0 || !crpfb__finite(cfg->grid.dc) || cfg->grid.dc < 0.0)
        return CRPFB_E_GRID_STEP;
    st = check_ranges(cfg);
    if (st != CRPFB_OK)
        return st;
    st = crpfb__grid_plan_make(cfg, &pl);
    if (st != CRPFB_OK)
        return st;
    if (crpfb__workspace_carve(cfg, NULL, NULL) > (uint64_t)SIZE_MAX)
        return CRPFB_E_SIZE_OVERFLOW; /* a 32-bit size_t cannot hold the workspace */
    return CRPFB_OK;
}

size_t crpfb_window_length(const crpfb_config *cfg)
{
    if (crpfb_config_check(cfg) != CRPFB_OK)
        return 0;
    return (size_t)cfg->samples_per_sub * cfg->subs_per_block * cfg->blocks;
}

size_t crpfb_workspace_size(const crpfb_config *cfg)
{
    if (crpfb_config_check(cfg) != CRPFB_OK)
        return 0;
    return (size_t)crpfb__workspace_carve(cfg, NULL, NULL);
}

crpfb_status crpfb_chain_grid(const crpfb_config *cfg, uint32_t *nf, uint32_t *nc)
{
    crpfb_status st;
    uint32_t a, b;
    if (cfg == NULL || nf == NULL || nc == NULL)
        return CRPFB_E_NULL;
    st = crpfb_config_check(cfg);
    if (st != CRPFB_OK)
        return st;
    if (crpfb__chain_nodes(cfg, &a, &b) == 0)
        return CRPFB_E_CHAIN_GRID;
    *nf = a;
    *nc = b;
    return CRPFB_OK;
}

uint32_t crpfb__groups(const crpfb_config *cfg)
{
    return (uint32_t)groups_of(cfg);
}
