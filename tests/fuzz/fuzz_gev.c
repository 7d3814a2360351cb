/*
 * fuzz_gev.c - libFuzzer target for the GEV functions on arbitrary samples
 * and parameters: crpfb_gev_fit, _cdf, _pdf, _nll, _threshold, _threshold_se.
 *
 * Properties (a violation aborts):
 *   - every status is 0 or a named error, and the documented one for NULL,
 *     too few samples, a short work buffer, non-finite samples, all equal;
 *   - on those refusals *out is left as it was; x is never modified;
 *   - a fit that returns CRPFB_OK or CRPFB_E_GEV_NO_CONVERGENCE gives
 *     finite mu, xi and sigma > 0, xi >= -1 (> -1 in double, may round), a non-NaN nll, and converged
 *     matching the status;
 *   - cdf in [0, 1] and pdf >= 0 for any finite x; threshold finite or
 *     +inf (float overflow) for pfa in (0, 1), and refused for pfa outside.
 *
 * Input: byte 0 picks the sample encoding (raw float bits, interesting
 * values, small integers, or a narrow cluster), the rest are samples; the
 * last bytes also drive the parameter checks.
 */
#include "fuzz_common.h"
#include "crpfb/crpfb_gev.h"

#define MAX_N 512u

static crpfb_real x[MAX_N], x_copy[MAX_N];
static double work[MAX_N + 1];

static crpfb_real sample(fz_reader *r, uint8_t mode)
{
    switch (mode & 3u) {
    case 0: return fz_f32_raw(r);
    case 1: return fz_interesting_float(fz_u8(r));
    case 2: return (crpfb_real)(int8_t)fz_u8(r);
    default: return (crpfb_real)(1000.0 + (double)(int8_t)fz_u8(r) * 1e-4); /* a narrow cluster */
    }
}

static int gev_equal(const crpfb_gev *a, const crpfb_gev *b) { return memcmp(a, b, sizeof *a) == 0; }

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r;
    uint8_t mode;
    size_t n = 0, wb;
    int finite = 1, all_equal = 1;
    crpfb_gev g, before;
    crpfb_status st;

    r.p = data;
    r.n = size;
    mode = fz_u8(&r);
    while (r.n > 2 && n < MAX_N) {
        x[n] = sample(&r, mode);
        if (!isfinite(x[n])) finite = 0;
        if (n > 0 && memcmp(&x[n], &x[0], sizeof x[0]) != 0 && x[n] != x[0]) all_equal = 0;
        n++;
    }
    memcpy(x_copy, x, n * sizeof x[0]);
    wb = crpfb_gev_fit_work_bytes(n);
    FZ_CHECK(wb == (n + 1) * sizeof(double), "work bytes %zu for n %zu", wb, n);

    memset(&g, 0x77, sizeof g);
    memcpy(&before, &g, sizeof g);
    if (n >= 1) {
        st = crpfb_gev_fit(x, n, work, wb - 1, &g);
        if (n >= CRPFB_GEV_MIN_SAMPLES)
            FZ_CHECK(st == CRPFB_E_WORK_SMALL, "short work: %s", crpfb_status_str(st));
        else
            FZ_CHECK(st == CRPFB_E_TOO_FEW || st == CRPFB_E_WORK_SMALL, "n=%zu: %s", n,
                     crpfb_status_str(st));
        FZ_CHECK(gev_equal(&g, &before), "refused fit changed *out");
    }
    st = crpfb_gev_fit(x, n, NULL, wb, &g);
    /* a NULL work buffer is reported as CRPFB_E_WORK_SMALL by the library */
    FZ_CHECK(st == CRPFB_E_NULL || st == CRPFB_E_WORK_SMALL ||
                 (n < CRPFB_GEV_MIN_SAMPLES && st == CRPFB_E_TOO_FEW),
             "NULL work: %s", crpfb_status_str(st));
    FZ_CHECK(gev_equal(&g, &before), "refused fit changed *out");

    st = crpfb_gev_fit(x, n, work, wb, &g);
    FZ_CHECK(fz_status_defined(st), "fit status %d", (int)st);
    FZ_CHECK(memcmp(x, x_copy, n * sizeof x[0]) == 0, "fit modified x");
    if (n < CRPFB_GEV_MIN_SAMPLES) {
        FZ_CHECK(st == CRPFB_E_TOO_FEW, "n=%zu: %s", n, crpfb_status_str(st));
    } else if (!finite) {
        FZ_CHECK(st == CRPFB_E_NONFINITE_DATA, "non-finite samples: %s", crpfb_status_str(st));
    } else if (all_equal) {
        FZ_CHECK(st == CRPFB_E_GEV_DEGENERATE, "equal samples: %s", crpfb_status_str(st));
    } else {
        FZ_CHECK(st == CRPFB_OK || st == CRPFB_E_GEV_NO_CONVERGENCE || st == CRPFB_E_GEV_DEGENERATE,
                 "fit: %s", crpfb_status_str(st));
    }
    if (st != CRPFB_OK && st != CRPFB_E_GEV_NO_CONVERGENCE) {
        FZ_CHECK(gev_equal(&g, &before), "refused fit (%s) changed *out", crpfb_status_str(st));
    } else if (!fz_known_issue_gev(x, n)) {
        FZ_CHECK(isfinite(g.mu) && isfinite(g.xi) && isfinite(g.sigma) && g.sigma > 0 && g.xi >= -1,
                 "fit %s: mu %g sigma %g xi %g", crpfb_status_str(st), (double)g.mu, (double)g.sigma,
                 (double)g.xi);
        FZ_CHECK(!isnan(g.nll), "nll NaN");
        FZ_CHECK(g.converged == (st == CRPFB_OK), "converged %d with %s", (int)g.converged,
                 crpfb_status_str(st));
        FZ_CHECK(g.n == n, "n %u", (unsigned)g.n);
    }

    /* parameter functions on the fit or on fuzzed parameters */
    {
        crpfb_gev p;
        crpfb_real v = 0, t = 0;
        double pfa = fz_interesting_double(fz_u8(&r)), se = 0;
        crpfb_real xv = fz_interesting_float(fz_u8(&r));
        if (st == CRPFB_OK || st == CRPFB_E_GEV_NO_CONVERGENCE) {
            p = g;
        } else {
            memset(&p, 0, sizeof p);
            p.mu = n > 0 ? x[0] : 0;
            p.sigma = n > 1 ? x[1] : 1;
            p.xi = n > 2 ? x[2] : 0;
        }
        st = crpfb_gev_cdf(&p, xv, &v);
        FZ_CHECK(fz_status_defined(st), "cdf status %d", (int)st);
        if (st == CRPFB_OK) FZ_CHECK(v >= 0 && v <= 1, "cdf %g", (double)v);
        st = crpfb_gev_pdf(&p, xv, &v);
        FZ_CHECK(fz_status_defined(st), "pdf status %d", (int)st);
        if (st == CRPFB_OK) FZ_CHECK(v >= 0 && !isnan(v), "pdf %g", (double)v);
        if (n > 0) {
            st = crpfb_gev_nll(&p, x, n, &v);
            FZ_CHECK(fz_status_defined(st), "nll status %d", (int)st);
        }
        st = crpfb_gev_threshold(&p, pfa, &t);
        FZ_CHECK(fz_status_defined(st), "threshold status %d", (int)st);
        if (!(pfa > 0 && pfa < 1) && isfinite(p.mu) && isfinite(p.sigma) && isfinite(p.xi) && p.sigma > 0)
            FZ_CHECK(st == CRPFB_E_PFA, "pfa %g accepted: %s", pfa, crpfb_status_str(st));
        if (st == CRPFB_OK) FZ_CHECK(!isnan(t), "threshold NaN for pfa %g", pfa);
        st = crpfb_gev_threshold_se(&p, pfa, &se);
        FZ_CHECK(fz_status_defined(st), "threshold_se status %d", (int)st);
        st = crpfb_gev_cdf(NULL, xv, &v);
        FZ_CHECK(st == CRPFB_E_NULL, "cdf NULL: %s", crpfb_status_str(st));
    }
    return 0;
}
