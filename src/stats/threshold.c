/* threshold.c - empirical thresholds by selection, and the lookup in the
 * precomputed table (see crpfb_threshold.h). */
#include <math.h>

#include "crpfb/crpfb_threshold.h"
#include "math/mathx.h"

/* the table itself lives in threshold_table.c */
extern const crpfb_threshold_entry crpfb__threshold_table[];
extern const size_t crpfb__threshold_table_n;

/* ---- empirical ------------------------------------------------------------- */

size_t crpfb_threshold_rank(size_t n, double pfa)
{
    double k;
    if (!(pfa > 0.0 && pfa < 1.0) || n == 0) return 0;
    k = floor((double)n * pfa * (1.0 + 1e-12));
    if (k < 1.0) return 0;
    if (k >= (double)n) return 0;
    return n - (size_t)k;
}

static void thr_swap(crpfb_real *a, size_t i, size_t j)
{
    crpfb_real t = a[i];
    a[i] = a[j];
    a[j] = t;
}

/* max-heap sift on a[lo .. lo+len) */
static void thr_sift(crpfb_real *a, size_t lo, size_t root, size_t len)
{
    for (;;) {
        size_t c = 2 * root + 1;
        if (c >= len) break;
        if (c + 1 < len && a[lo + c + 1] > a[lo + c]) c++;
        if (!(a[lo + c] > a[lo + root])) break;
        thr_swap(a, lo + root, lo + c);
        root = c;
    }
}

/* place the element of 0-based rank k of a[lo..hi] at k by heap selection:
 * a max-heap of the k - lo + 1 smallest, scanning the rest */
static void thr_heapselect(crpfb_real *a, size_t lo, size_t hi, size_t k)
{
    size_t len = k - lo + 1, i;
    for (i = len / 2; i-- > 0;) thr_sift(a, lo, i, len);
    for (i = k + 1; i <= hi; i++) {
        if (a[i] < a[lo]) {
            thr_swap(a, i, lo);
            thr_sift(a, lo, 0, len);
        }
    }
    /* the largest of the smallest len is the answer */
    thr_swap(a, lo, k);
}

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
            thr_heapselect(a, lo, hi, k);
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

/* ---- table ------------------------------------------------------------------ */

size_t crpfb_threshold_table_size(void)
{
    return crpfb__threshold_table_n;
}

const crpfb_threshold_entry *crpfb_threshold_table_entry(size_t i)
{
    return i < crpfb__threshold_table_n ? &crpfb__threshold_table[i] : NULL;
}

static int thr_same_config(const crpfb_config *a, const crpfb_config *b)
{
    return a->sample_rate == b->sample_rate && a->samples_per_sub == b->samples_per_sub &&
           a->subs_per_block == b->subs_per_block && a->blocks == b->blocks &&
           a->filters == b->filters && a->particles == b->particles && a->f_min == b->f_min &&
           a->f_max == b->f_max && a->c_min == b->c_min && a->c_max == b->c_max &&
           a->prior == b->prior && a->sigma_v == b->sigma_v && a->q == b->q &&
           a->seed == b->seed;
}

crpfb_status crpfb_threshold_find(const crpfb_config *cfg, double noise_shape,
                                  const crpfb_threshold_entry **out)
{
    size_t i;
    if (cfg == NULL || out == NULL) return CRPFB_E_NULL;
    for (i = 0; i < crpfb__threshold_table_n; i++) {
        const crpfb_threshold_entry *e = &crpfb__threshold_table[i];
        if (e->noise_shape == noise_shape && thr_same_config(&e->cfg, cfg)) {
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

crpfb_status crpfb_threshold_lookup(const crpfb_config *cfg, double noise_shape, double pfa,
                                    int method, crpfb_real *out)
{
    const crpfb_threshold_entry *e;
    crpfb_status st;
    uint32_t i;
    if (cfg == NULL || out == NULL) return CRPFB_E_NULL;
    if (method != CRPFB_THRESHOLD_GEV && method != CRPFB_THRESHOLD_EMPIRICAL)
        return CRPFB_E_ARGUMENT;
    if (!(pfa > 0.0 && pfa < 1.0)) return CRPFB_E_PFA;
    st = crpfb_threshold_find(cfg, noise_shape, &e);
    if (st != CRPFB_OK) return st;
    for (i = 0; i < e->n_pfa && i < CRPFB_TABLE_MAX_PFA; i++) {
        if (e->pfa[i] != pfa) continue;
        if (method == CRPFB_THRESHOLD_GEV) {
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
        crpfb_threshold_entry_gev(e, &g);
        return crpfb_gev_threshold(&g, pfa, out);
    }
}
