/*
 * test_limits.c - inputs at the edges of the real type and of the buffers,
 * in the float and the double build (make test runs this file in both):
 * crpfb_noise_add_signal with sums beyond the real type, a window that
 * overlaps the workspace, the threshold table of another real type, the GEV
 * fit of samples near DBL_MAX and DBL_MIN, the empirical rank for n pfa up
 * to 2^42.
 */
#include <float.h>

#include "test_common.h"

#define IS_FLOAT (sizeof(crpfb_real) == 4)
#define REAL_MAX (IS_FLOAT ? (double)FLT_MAX : DBL_MAX)

/* ---- crpfb_noise_add_signal ------------------------------------------------ */

static void test_add_signal_range(void **state)
{
    crpfb_real z[8], s[8], before[8];
    size_t i;
    (void)state;
    for (i = 0; i < 8; i++) {
        z[i] = (crpfb_real)(i + 1);
        s[i] = (crpfb_real)(0.5 * (double)i - 1.0);
    }
    memcpy(before, z, sizeof z);
    /* an amplitude finite in double, beyond float */
    assert_int_equal(crpfb_noise_add_signal(z, s, 1e39, 4),
                     IS_FLOAT ? CRPFB_E_ARGUMENT : CRPFB_OK);
    if (IS_FLOAT) {
        assert_memory_equal(z, before, sizeof z);
    } else {
        for (i = 0; i < 8; i++) assert_true((double)z[i] == (double)before[i] + 1e39 * (double)s[i]);
        memcpy(z, before, sizeof z);
    }
    /* a finite amplitude whose product leaves the real type: nothing written */
    s[3] = (crpfb_real)(REAL_MAX / 4);
    assert_int_equal(crpfb_noise_add_signal(z, s, 8.0, 4), CRPFB_E_ARGUMENT);
    assert_memory_equal(z, before, sizeof z);
    /* a sum at the edge: z + a s just above the largest real */
    s[3] = (crpfb_real)(REAL_MAX / 2);
    z[3] = (crpfb_real)(REAL_MAX / 2);
    memcpy(before, z, sizeof z);
    assert_int_equal(crpfb_noise_add_signal(z, s, 1.0, 4), CRPFB_E_ARGUMENT);
    assert_memory_equal(z, before, sizeof z);
    /* a non-finite sample */
    s[3] = (crpfb_real)NAN;
    assert_int_equal(crpfb_noise_add_signal(z, s, 1.0, 4), CRPFB_E_ARGUMENT);
    assert_memory_equal(z, before, sizeof z);
    /* and below the edge it adds */
    s[3] = (crpfb_real)(REAL_MAX / 4);
    z[3] = (crpfb_real)(REAL_MAX / 4);
    assert_int_equal(crpfb_noise_add_signal(z, s, 1.0, 4), CRPFB_OK);
    assert_true((double)z[3] == REAL_MAX / 2 || (double)z[3] == (double)(crpfb_real)(REAL_MAX / 2));
    assert_true(isfinite((double)z[3]));
}

/* ---- a window overlapping the workspace ----------------------------------- */

#define OV_M 8
#define OV_K 3
#define OV_L 8
#define OV_WS CRPFB_WORKSPACE_BYTES(OV_M, 1, OV_K, 1)
/* the workspace, and room for a window on either side of it */
static double ov_buf[(OV_WS + 2 * 2 * OV_K * OV_L * sizeof(crpfb_real)) / sizeof(double) + 16];

static void ov_config(crpfb_config *cfg)
{
    crpfb_config_sim2(cfg);
    cfg->filters = OV_M;
    cfg->subs_per_block = OV_K;
    cfg->samples_per_sub = OV_L;
}

static void test_window_overlapping_workspace(void **state)
{
    const size_t n = OV_K * OV_L, win_bytes = 2 * n * sizeof(crpfb_real);
    unsigned char *base = (unsigned char *)ov_buf;
    unsigned char *ws = base + win_bytes; /* (a multiple of 8: aligned) */
    static unsigned char ws_before[OV_WS];
    crpfb_config cfg;
    crpfb_detector det, det_before;
    crpfb_result res, res_before;
    crpfb_real *z;
    size_t i, need, offsets[4];
    (void)state;
    ov_config(&cfg);
    need = crpfb_workspace_size(&cfg);
    assert_true(need == OV_WS);
    assert_int_equal(crpfb_init(&det, &cfg, ws, need, NULL), CRPFB_OK);
    /* a window that shares bytes with the workspace: its start, middle, last
     * real, and one that ends one real inside */
    offsets[0] = 0;
    offsets[1] = need / 2;
    offsets[2] = need - sizeof(crpfb_real);
    offsets[3] = (size_t)-1; /* starts before the workspace */
    for (i = 0; i < 4; i++) {
        unsigned char *at = offsets[i] == (size_t)-1 ? ws - win_bytes + sizeof(crpfb_real)
                                                    : ws + offsets[i];
        z = (crpfb_real *)(void *)at;
        memcpy(&det_before, &det, sizeof det);
        memcpy(ws_before, ws, need);
        memset(&res, 0x5A, sizeof res);
        memcpy(&res_before, &res, sizeof res);
        assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_E_WINDOW_OVERLAP);
        assert_memory_equal(&det, &det_before, sizeof det);
        assert_memory_equal(ws, ws_before, need);
        assert_memory_equal(&res, &res_before, sizeof res);
    }
    /* adjacent windows, just before and just after the workspace, are fine */
    z = (crpfb_real *)(void *)(ws - win_bytes);
    crpfb_test_chirp_window(z, n, cfg.sample_rate, 1, 30, 0, 1);
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    assert_true(isfinite(res.metric));
    z = (crpfb_real *)(void *)(ws + need);
    crpfb_test_chirp_window(z, n, cfg.sample_rate, 1, 30, 0, 1);
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    assert_true(isfinite(res.metric));
}

/* ---- the table belongs to the real type that made it ----------------------- */

static void test_table_of_other_real_type(void **state)
{
    size_t i;
    (void)state;
    assert_true(crpfb_threshold_table_size() >= 1);
    for (i = 0; i < crpfb_threshold_table_size(); i++) {
        const crpfb_threshold_entry *t = crpfb_threshold_table_entry(i), *e = NULL;
        crpfb_real v = (crpfb_real)-1;
        crpfb_status want = t->real_size == sizeof(crpfb_real) ? CRPFB_OK : CRPFB_E_NO_TABLE_ENTRY;
        assert_int_equal(t->real_size, 4); /* the committed table is the float build's */
        assert_int_equal(crpfb_threshold_find(&t->cfg, t->noise_shape, &e), want);
        assert_int_equal(crpfb_threshold_lookup(&t->cfg, t->noise_shape, t->pfa[0],
                                                CRPFB_THRESHOLD_GEV, &v), want);
        if (want != CRPFB_OK) assert_true(v == (crpfb_real)-1 && e == NULL); /* untouched */
    }
}

/* ---- the GEV fit at the ends of the double range ----------------------------- */

#define FIT_N 400
static crpfb_real fit_x[FIT_N], fit_y[FIT_N];
static double fit_work[FIT_N + 1];

/* Gumbel(0, 1) quantiles at (i + 0.5) / n, shuffled by a stride */
static double gumbel_sample(size_t i)
{
    double u = ((double)((i * 157u) % FIT_N) + 0.5) / FIT_N;
    return -log(-log(u));
}

/* The fit is equivariant: the fit of 2^e x is 2^e times the fit of x (mu,
 * sigma), xi the same. Compares a fit of samples of magnitude 2^e with the
 * fit of the same samples at magnitude 1. */
static void fit_at_scale(double centre, double spread, int e)
{
    crpfb_gev g1, g2;
    crpfb_status s1, s2;
    size_t i;
    for (i = 0; i < FIT_N; i++) {
        fit_y[i] = (crpfb_real)(centre + spread * gumbel_sample(i));
        fit_x[i] = (crpfb_real)ldexp((double)fit_y[i], e);
    }
    s1 = crpfb_gev_fit(fit_y, FIT_N, fit_work, sizeof fit_work, &g1);
    s2 = crpfb_gev_fit(fit_x, FIT_N, fit_work, sizeof fit_work, &g2);
    assert_int_equal(s1, CRPFB_OK);
    if (s2 != CRPFB_OK)
        fail_msg("fit at 2^%d: %s", e, crpfb_status_str(s2));
    assert_true(isfinite((double)g2.mu) && g2.sigma > 0 && isfinite((double)g2.sigma));
    assert_close(ldexp((double)g1.mu, e), g2.mu, 1e-12);
    assert_close(ldexp((double)g1.sigma, e), g2.sigma, 1e-12);
    assert_close(g1.xi, g2.xi, 1e-12);
    /* and it is the Gumbel it was drawn from (a known answer) */
    assert_close(g1.mu, centre, 0.05);
    assert_close(g1.sigma, spread, 0.1);
    assert_true(fabs((double)g1.xi) < 0.1);
}

static void test_gev_fit_near_real_limits(void **state)
{
    (void)state;
    if (IS_FLOAT) {
        fit_at_scale(0.75, 0.02, 127);   /* near FLT_MAX = 2^128 */
        fit_at_scale(0.75, 0.02, -100);  /* small */
    } else {
        fit_at_scale(0.75, 0.02, 1023);  /* near DBL_MAX = 2^1024: the sum of samples overflows */
        fit_at_scale(0.75, 0.02, -1000); /* near DBL_MIN: the squares underflow */
    }
}

/* A spread whose sigma is beyond the real type: refused, not infinite. */
static void test_gev_fit_scale_beyond_real(void **state)
{
    crpfb_gev g;
    size_t i;
    (void)state;
    for (i = 0; i < FIT_N; i++)
        fit_x[i] = (crpfb_real)(REAL_MAX * (i % 2 ? 1.0 : -1.0) * (0.5 + 0.5 * (double)i / FIT_N));
    memset(&g, 0x5A, sizeof g);
    {
        crpfb_status st = crpfb_gev_fit(fit_x, FIT_N, fit_work, sizeof fit_work, &g);
        if (st == CRPFB_OK || st == CRPFB_E_GEV_NO_CONVERGENCE)
            assert_true(isfinite((double)g.mu) && isfinite((double)g.sigma) && g.sigma > 0);
        else
            assert_int_equal(st, CRPFB_E_GEV_DEGENERATE);
    }
}

/* ---- the empirical rank for large n pfa ------------------------------------------ */

static void test_threshold_rank_exact(void **state)
{
    (void)state;
    if (SIZE_MAX < UINT64_MAX) {
        skip();
        return;
    }
    /* 10^13 * 0.1: the double 0.1 is above 0.1, so k = 10^12 exactly (a
     * relative tolerance of 1e-12 would add one) */
    assert_true(crpfb_threshold_rank((size_t)10000000000000ull, 0.1) == (size_t)9000000000000ull);
    /* exact binary pfa: k = 2^42 */
    assert_true(crpfb_threshold_rank((size_t)1 << 62, ldexp(1.0, -20)) ==
                ((size_t)1 << 62) - ((size_t)1 << 42));
    /* 2^62 pfa a hair below 2^42 + 1: floor, k/n <= pfa */
    assert_true(crpfb_threshold_rank((size_t)1 << 62, ldexp(1.0, -20) + ldexp(1.0, -62) * 0.75) ==
                ((size_t)1 << 62) - ((size_t)1 << 42));
    /* a decimal pfa stored a hair below the decimal still counts its integer */
    assert_true(crpfb_threshold_rank(1000000, 1e-6) == 999999);
    assert_true(crpfb_threshold_rank((size_t)1000000000000000000ull, 1e-6) ==
                (size_t)1000000000000000000ull - (size_t)1000000000000ull);
    /* n pfa just below 1 with the largest n */
    assert_true(crpfb_threshold_rank(SIZE_MAX, 0.5) == SIZE_MAX - SIZE_MAX / 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_add_signal_range),
        cmocka_unit_test(test_window_overlapping_workspace),
        cmocka_unit_test(test_table_of_other_real_type),
        cmocka_unit_test(test_gev_fit_near_real_limits),
        cmocka_unit_test(test_gev_fit_scale_beyond_real),
        cmocka_unit_test(test_threshold_rank_exact),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
