/* threshold.c - empirical thresholds by selection, and the lookup in the
 * precomputed table (see crpfb_threshold.h). */
#include <float.h>
#include <math.h>

#include "crpfb/crpfb_noise.h"
#include "crpfb/crpfb_threshold.h"
#include "math/heap.h"
#include "math/mathx.h"
#include "stats/threshold_table.h"

/* 1 when v is a finite crpfb_real (tested in double, before the conversion,
 * which is undefined past the type's range). */
static int thr_real_ok(double v)
{
#ifdef CRPFB_DOUBLE
    return fabs(v) <= DBL_MAX;
#else
    return fabs(v) <= FLT_MAX;
#endif
}

/* ---- empirical ------------------------------------------------------------- */

/* Unsigned 128-bit integers, enough for n * m (n < 2^64, m < 2^53). */
typedef struct thr_u128 {
    uint64_t hi, lo;
} thr_u128;

static thr_u128 thr_mul(uint64_t a, uint64_t b)
{
    const uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
    const uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    const uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
    thr_u128 r;
    r.lo = (mid << 32) | (p00 & 0xffffffffu);
    r.hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
    return r;
}

/* x >> s for 0 <= s < 128 */
static thr_u128 thr_shr(thr_u128 x, unsigned s)
{
    thr_u128 r;
    if (s == 0) return x;
    if (s >= 64) {
        r.hi = 0;
        r.lo = x.hi >> (s - 64);
    } else {
        r.hi = x.hi >> s;
        r.lo = (x.lo >> s) | (x.hi << (64 - s));
    }
    return r;
}

static int thr_le(thr_u128 a, thr_u128 b)
{
    return a.hi < b.hi || (a.hi == b.hi && a.lo <= b.lo);
}

/*
 * k = floor(n pfa) exactly: pfa = m 2^-s with m < 2^53 an integer, so
 * k = (n m) >> s in 128 bits; the distance d = 2^s - (n m mod 2^s) to
 * the next integer (in units of 2^-s) counts it as reached when d is at
 * most n m 2^-52 and at most 2^-10 (crpfb_threshold.h).
 */
static uint64_t thr_count(uint64_t n, double pfa)
{
    int ex;
    unsigned s;
    uint64_t m;
    thr_u128 p, k, rem, d, tol, cap;
    m = (uint64_t)ldexp(frexp(pfa, &ex), 53); /* pfa = m 2^(ex - 53), ex <= 0 */
    s = (unsigned)(53 - ex);
    if (s >= 128) return 0; /* n m < 2^117: n pfa < 2^-11, far from 1 */
    if (s < 53) return 0;   /* (pfa >= 1: the caller refuses it) */
    p = thr_mul(n, m);
    k = thr_shr(p, s);
    if (s >= 64) { /* rem = p mod 2^s, d = 2^s - rem */
        const uint64_t top = UINT64_C(1) << (s - 64); /* 2^s = (top, 0) */
        rem.hi = p.hi & (top - 1u);
        rem.lo = p.lo;
        d.hi = top - rem.hi - (rem.lo != 0 ? 1u : 0u);
        d.lo = (uint64_t)0 - rem.lo;
    } else {
        rem.lo = p.lo & ((UINT64_C(1) << s) - 1u);
        d.hi = 0;
        d.lo = (UINT64_C(1) << s) - rem.lo;
    }
    tol = thr_shr(p, 52);
    if (s - 10 >= 64) {
        cap.hi = UINT64_C(1) << (s - 10 - 64);
        cap.lo = 0;
    } else {
        cap.hi = 0;
        cap.lo = UINT64_C(1) << (s - 10);
    }
    return k.lo + (thr_le(d, tol) && thr_le(d, cap) ? 1u : 0u);
}

size_t crpfb_threshold_rank(size_t n, double pfa)
{
    uint64_t k;
    if (!(pfa > 0.0 && pfa < 1.0) || n == 0) return 0;
    k = thr_count((uint64_t)n, pfa);
    if (k < 1u || k >= (uint64_t)n) return 0;
    return n - (size_t)k;
}

static void thr_swap(crpfb_real *a, size_t i, size_t j)
{
    crpfb_real t = a[i];
    a[i] = a[j];
    a[j] = t;
}

CRPFB__HEAP_SIFT(thr, crpfb_real)
CRPFB__HEAP_SELECT(thr, crpfb_real)

/* introselect: on return a[k] holds the element of 0-based rank k, smaller or
 * equal ones before it, greater or equal ones after it */
static void thr_select(crpfb_real *a, size_t n, size_t k)
{
    size_t lo = 0, hi = n - 1, budget = 0, m = n;
    while (m > 1) {
        budget += 2;
        m >>= 1;
    }
    budget += 4;
    while (hi > lo) {
        size_t mid, i, j;
        crpfb_real p;
        if (budget-- == 0) {
            thr_heap_select(a + lo, hi - lo + 1, k - lo);
            return;
        }
        /* median of three to a[lo] */
        mid = lo + (hi - lo) / 2;
        if (a[mid] < a[lo]) thr_swap(a, mid, lo);
        if (a[hi] < a[lo]) thr_swap(a, hi, lo);
        if (a[hi] < a[mid]) thr_swap(a, hi, mid);
        thr_swap(a, lo, mid);
        p = a[lo];
        /* Hoare partition */
        i = lo;
        j = hi + 1;
        for (;;) {
            do i++; while (i <= hi && a[i] < p);
            do j--; while (a[j] > p);
            if (i >= j) break;
            thr_swap(a, i, j);
        }
        thr_swap(a, lo, j);
        if (j == k) return;
        if (j < k)
            lo = j + 1;
        else
            hi = j - 1;
    }
}

crpfb_status crpfb_threshold_empirical(crpfb_real *x, size_t n, double pfa, crpfb_real *out)
{
    size_t r, i;
    if (x == NULL || out == NULL) return CRPFB_E_NULL;
    if (!(pfa > 0.0 && pfa < 1.0)) return CRPFB_E_PFA;
    r = crpfb_threshold_rank(n, pfa);
    if (r == 0) return CRPFB_E_TOO_FEW;
    for (i = 0; i < n; i++)
        if (!crpfb__finite((double)x[i])) return CRPFB_E_NONFINITE_DATA;
    thr_select(x, n, r - 1);
    *out = x[r - 1];
    return CRPFB_OK;
}

/* ---- tail threshold -------------------------------------------------------- */

crpfb_status crpfb_threshold_tail(crpfb_real *x, size_t n, double pfa, double frac,
                                  crpfb_real *out)
{
    size_t k, i;
    double u, v, excess = 0.0, share;
    if (x == NULL || out == NULL) return CRPFB_E_NULL;
    if (!(pfa > 0.0 && pfa < 1.0)) return CRPFB_E_PFA;
    if (!(frac >= 0.0 && frac < 1.0)) return CRPFB_E_ARGUMENT;
    if (frac == 0.0) frac = CRPFB_TAIL_FRACTION;
    k = (size_t)((double)n * frac);
    if (k < CRPFB_TAIL_MIN || k >= n) return CRPFB_E_TOO_FEW;
    share = (double)k / (double)n;
    if (pfa >= share) return crpfb_threshold_empirical(x, n, pfa, out);
    for (i = 0; i < n; i++)
        if (!isfinite((double)x[i])) return CRPFB_E_NONFINITE_DATA;
    thr_select(x, n, n - k - 1); /* the k largest after u */
    u = (double)x[n - k - 1];
    for (i = n - k; i < n; i++) excess += (double)x[i] - u;
    /* ln share - ln pfa, not ln(share / pfa): the ratio overflows for a
     * subnormal pfa, and 0 excess (equal metrics) times inf is NaN */
    v = u + excess / (double)k * (log(share) - log(pfa));
    if (!thr_real_ok(v)) return CRPFB_E_THRESHOLD_RANGE;
    *out = (crpfb_real)v;
    return CRPFB_OK;
}

/* ---- table ------------------------------------------------------------------ */

size_t crpfb_threshold_table_size(void)
{
    return crpfb__threshold_table_n;
}

const crpfb_threshold_entry *crpfb_threshold_table_entry(size_t i)
{
    return i < crpfb__threshold_table_n ? &crpfb__threshold_table[i] : NULL;
}

/* The whitening stage is not compared: it passes white noise with its power
 * (docs/whiten.md), so an entry made without it holds with it. */
static int thr_same_config(const crpfb_config *a, const crpfb_config *b)
{
    return a->sample_rate == b->sample_rate && a->samples_per_sub == b->samples_per_sub &&
           a->subs_per_block == b->subs_per_block && a->blocks == b->blocks &&
           a->filters == b->filters && a->particles == b->particles && a->f_min == b->f_min &&
           a->f_max == b->f_max && a->c_min == b->c_min && a->c_max == b->c_max &&
           a->prior == b->prior && a->sigma_v == b->sigma_v && a->q == b->q &&
           a->seed == b->seed && a->followup.candidates == b->followup.candidates &&
           a->followup.spans == b->followup.spans &&
           a->followup.freq_cells == b->followup.freq_cells &&
           a->followup.chirp_cells == b->followup.chirp_cells &&
           a->followup.levels == b->followup.levels &&
           a->followup.bank_weight == b->followup.bank_weight &&
           a->followup.keep == b->followup.keep &&
           a->evaluation == b->evaluation && a->grid.df == b->grid.df && a->grid.dc == b->grid.dc &&
           a->front_end.shape == b->front_end.shape && a->followup.whole == b->followup.whole &&
           a->front_end.adaptive == b->front_end.adaptive &&
           a->front_end.known_power == b->front_end.known_power && a->algorithm == b->algorithm;
}

crpfb_status crpfb_threshold_find(const crpfb_config *cfg, double noise_shape,
                                  const crpfb_threshold_entry **out)
{
    size_t i;
    if (cfg == NULL || out == NULL) return CRPFB_E_NULL;
    for (i = 0; i < crpfb__threshold_table_n; i++) {
        const crpfb_threshold_entry *e = &crpfb__threshold_table[i];
        /* an entry of another real type holds that build's metrics */
        if (e->real_size == sizeof(crpfb_real) && e->noise_shape == noise_shape &&
            thr_same_config(&e->cfg, cfg)) {
            *out = e;
            return CRPFB_OK;
        }
    }
    return CRPFB_E_NO_TABLE_ENTRY;
}

crpfb_status crpfb_threshold_entry_gev(const crpfb_threshold_entry *e, crpfb_gev *out)
{
    int a, b;
    if (e == NULL || out == NULL) return CRPFB_E_NULL;
    out->mu = (crpfb_real)e->mu;
    out->sigma = (crpfb_real)e->sigma;
    out->xi = (crpfb_real)e->xi;
    out->nll = e->nll;
    for (a = 0; a < 3; a++)
        for (b = 0; b < 3; b++) out->cov[a][b] = e->cov[a][b];
    out->se_mu = sqrt(e->cov[0][0]);
    out->se_sigma = sqrt(e->cov[1][1]);
    out->se_xi = sqrt(e->cov[2][2]);
    out->cov_ok = crpfb__finite(out->se_mu) && crpfb__finite(out->se_sigma) && crpfb__finite(out->se_xi);
    out->converged = 1;
    out->start = CRPFB_GEV_START_LMOMENTS;
    out->iterations = 0;
    out->n = e->gev_windows;
    return CRPFB_OK;
}

static crpfb_status entry_lookup(const crpfb_threshold_entry *e, double pfa, int method,
                                 crpfb_real *out)
{
    crpfb_status st;
    uint32_t i;
    for (i = 0; i < e->n_pfa && i < CRPFB_TABLE_MAX_PFA; i++) {
        if (e->pfa[i] != pfa) continue;
        if (method == CRPFB_THRESHOLD_GEV ||
            (method == CRPFB_THRESHOLD_AUTO && !crpfb__finite(e->emp[i]))) {
            *out = (crpfb_real)e->gev[i];
            return CRPFB_OK;
        }
        if (!crpfb__finite(e->emp[i])) return CRPFB_E_NO_TABLE_ENTRY;
        *out = (crpfb_real)e->emp[i];
        return CRPFB_OK;
    }
    if (method == CRPFB_THRESHOLD_EMPIRICAL) return CRPFB_E_NO_TABLE_ENTRY;
    {
        crpfb_gev g;
        crpfb_real v;
        crpfb_threshold_entry_gev(e, &g);
        st = crpfb_gev_threshold(&g, pfa, &v);
        if (st != CRPFB_OK) return st;
        if (!crpfb__finite((double)v)) return CRPFB_E_THRESHOLD_RANGE;
        *out = v;
        return CRPFB_OK;
    }
}

/* Told the noise power, its windows that go linear are mapped onto the
 * scale-free detector's noise-only distribution by the mean and sd it
 * carries (crpfb_front_end_options): the scale-free entry holds iff those
 * are that entry's. */
static int known_power_maps_onto(const crpfb_config *cfg, const crpfb_threshold_entry *e)
{
    crpfb_gev g;
    double mean, sd;
    if (crpfb_threshold_entry_gev(e, &g) != CRPFB_OK || crpfb_gev_moments(&g, &mean, &sd) != CRPFB_OK)
        return 0;
    return fabs(cfg->front_end.h0_mean - mean) <= 1e-6 * mean &&
           fabs(cfg->front_end.h0_sd - sd) <= 1e-6 * sd;
}

crpfb_status crpfb_threshold_lookup(const crpfb_config *cfg, double noise_shape, double pfa,
                                    int method, crpfb_real *out)
{
    crpfb_config scale_free;
    const crpfb_threshold_entry *e;
    crpfb_status st;
    if (cfg == NULL || out == NULL) return CRPFB_E_NULL;
    if (method != CRPFB_THRESHOLD_GEV && method != CRPFB_THRESHOLD_EMPIRICAL &&
        method != CRPFB_THRESHOLD_AUTO)
        return CRPFB_E_ARGUMENT;
    if (!(pfa > 0.0 && pfa < 1.0)) return CRPFB_E_PFA;
    if (!cfg->front_end.adaptive) { /* auto: the paper's GEV thresholds */
        st = crpfb_threshold_find(cfg, noise_shape, &e);
        return st != CRPFB_OK ? st
                              : entry_lookup(e, pfa,
                                             method == CRPFB_THRESHOLD_AUTO ? CRPFB_THRESHOLD_GEV
                                                                            : method,
                                             out);
    }
    /* The adaptive front end is for noise nobody described: whatever
     * noise_shape says, its entry made on the shape family (whose rate lies
     * between the Gaussian's and the heavy tails': docs/noise.md). */
    scale_free = *cfg;
    scale_free.front_end.known_power = 0;
    st = crpfb_threshold_find(&scale_free, CRPFB_NOISE_MIX, &e);
    if (st != CRPFB_OK)
        return st;
    if (cfg->front_end.known_power && !known_power_maps_onto(cfg, e))
        return CRPFB_E_NO_TABLE_ENTRY;
    return entry_lookup(e, pfa, method, out);
}
