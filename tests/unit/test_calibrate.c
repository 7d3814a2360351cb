/* test_calibrate.c - thresholds from noise-only windows. */
#include "test_common.h"

#define NW 1500

static unsigned char ws[1 << 18];
static crpfb_real window[2 * 512], z[2 * 512];
static crpfb_real metrics[NW], metrics2[NW], copy[NW];
static double work[NW + 2];

static const double pfas[3] = {0.1, 1e-2, 1e-3};

/* a small bank (sim2 with 32 filters) so that thousands of windows are quick */
static size_t small_detector(crpfb_detector *det)
{
    crpfb_config cfg;
    crpfb_config_sim2(&cfg);
    cfg.filters = 32;
    assert_int_equal(crpfb_init(det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    assert_int_equal(crpfb_set_threads(det, 1), CRPFB_OK);
    return crpfb_window_length(&cfg);
}

static void base_cal(crpfb_calibration *cal, crpfb_cgg_noise *noise, size_t n)
{
    memset(cal, 0, sizeof *cal);
    cal->noise = crpfb_noise_cgg_source;
    cal->noise_ctx = noise;
    cal->windows = n;
    cal->pfa = pfas;
    cal->n_pfa = 3;
}

typedef struct {
    size_t calls, last_done, last_total, stop_at;
} prog;

static int on_progress(void *ctx, size_t done, size_t total)
{
    prog *p = (prog *)ctx;
    p->calls++;
    p->last_done = done;
    p->last_total = total;
    return p->stop_at != 0 && done >= p->stop_at;
}

/* every output against the building blocks it is made of */
static void test_outputs(void **state)
{
    crpfb_detector det;
    crpfb_calibration cal;
    crpfb_cgg_noise noise = {77, 0.5};
    crpfb_gev gev, ref;
    crpfb_real gthr[3], ethr[3], v;
    crpfb_result res;
    size_t i, n = small_detector(&det);
    (void)state;
    base_cal(&cal, &noise, NW);
    cal.first_window = 1000;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, gthr, ethr),
                     CRPFB_OK);
    /* metric i is crpfb_process on noise window first_window + i */
    for (i = 0; i < NW; i += 97) {
        assert_int_equal(crpfb_noise_cgg(77, 1000 + i, 0.5, z, n), CRPFB_OK);
        assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
        assert_true(metrics[i] == (crpfb_real)res.metric);
    }
    /* the fit is crpfb_gev_fit of the metrics; thresholds are its and the order statistics */
    assert_int_equal(crpfb_gev_fit(metrics, NW, work, sizeof work, &ref), CRPFB_OK);
    assert_true(gev.mu == ref.mu && gev.sigma == ref.sigma && gev.xi == ref.xi);
    assert_int_equal(gev.converged, 1);
    for (i = 0; i < 3; i++) {
        assert_int_equal(crpfb_gev_threshold(&ref, pfas[i], &v), CRPFB_OK);
        assert_true(gthr[i] == v);
        memcpy(copy, metrics, sizeof copy);
        assert_int_equal(crpfb_threshold_empirical(copy, NW, pfas[i], &v), CRPFB_OK);
        assert_true(ethr[i] == v);
    }
    /* GEV and empirical estimate the same quantiles */
    assert_close(gthr[0], ethr[0], 0.03);
    assert_close(gthr[1], ethr[1], 0.06);
    assert_true(gthr[0] < gthr[1] && gthr[1] < gthr[2]);
}

/* the GEV threshold from one set of windows holds its false-alarm rate on another */
static void test_false_alarm_rate(void **state)
{
    crpfb_detector det;
    crpfb_calibration cal;
    crpfb_cgg_noise noise = {5, 1.0};
    crpfb_gev gev;
    crpfb_real gthr[3];
    size_t i, n = small_detector(&det), above1 = 0, above2 = 0;
    (void)state;
    base_cal(&cal, &noise, NW);
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, gthr, NULL),
                     CRPFB_OK);
    cal.first_window = NW; /* fresh windows */
    cal.n_pfa = 0;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics2, NULL, 0, NULL, NULL, NULL),
                     CRPFB_OK);
    for (i = 0; i < NW; i++) {
        above1 += metrics2[i] > gthr[0];
        above2 += metrics2[i] > gthr[1];
    }
    /* binomial(1500, 0.1): 150 +- 11.6; binomial(1500, 0.01): 15 +- 3.9 (5 sd) */
    if (above1 < 92 || above1 > 208) fail_msg("%zu of %d above the 0.1 threshold", above1, NW);
    if (above2 > 35) fail_msg("%zu of %d above the 0.01 threshold", above2, NW);
}

static void test_deterministic(void **state)
{
    crpfb_detector det;
    crpfb_calibration cal;
    uint64_t seed = 9;
    crpfb_cgg_noise noise = {9, 1.0};
    crpfb_gev g1, g2;
    crpfb_real t1[3], t2[3], e1[3], e2[3];
    size_t n = small_detector(&det);
    (void)state;
    base_cal(&cal, &noise, 400);
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &g1, t1, e1),
                     CRPFB_OK);
    /* the Gaussian source is the CGG source of shape 1 */
    cal.noise = crpfb_noise_gaussian_source;
    cal.noise_ctx = &seed;
#if CRPFB_MAX_THREADS > 1
    assert_int_equal(crpfb_set_threads(&det, 2), CRPFB_OK); /* any thread count, same bits */
#endif
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics2, work, sizeof work, &g2, t2, e2),
                     CRPFB_OK);
    assert_memory_equal(metrics, metrics2, 400 * sizeof metrics[0]);
    assert_memory_equal(t1, t2, sizeof t1);
    assert_memory_equal(e1, e2, sizeof e1);
    /* a later start is the same windows: metrics of windows 100.. */
    cal.first_window = 100;
    cal.windows = 50;
    cal.n_pfa = 0;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics2, NULL, 0, NULL, NULL, NULL),
                     CRPFB_OK);
    assert_memory_equal(metrics + 100, metrics2, 50 * sizeof metrics[0]);
    /* gev_windows: the fit uses only the first ones; the empirical thresholds use all */
    cal.first_window = 0;
    cal.windows = 400;
    cal.gev_windows = 100;
    cal.n_pfa = 3;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics2, work, sizeof work, &g2, t2, e2),
                     CRPFB_OK);
    assert_int_equal(g2.n, 100);
    assert_memory_equal(e1, e2, sizeof e1);
    assert_int_equal(crpfb_gev_fit(metrics, 100, work, sizeof work, &g1), CRPFB_OK);
    assert_true(g1.mu == g2.mu && g1.xi == g2.xi);
    /* too few windows for pfa 1e-3: empirical NaN, GEV still given */
    assert_true(isnan(e2[2]));
    assert_true(isfinite(t2[2]));
}

static void test_progress(void **state)
{
    crpfb_detector det;
    crpfb_calibration cal;
    crpfb_cgg_noise noise = {1, 1.0};
    crpfb_gev gev;
    prog p = {0, 0, 0, 0};
    size_t n = small_detector(&det);
    (void)state;
    base_cal(&cal, &noise, 100);
    cal.progress = on_progress;
    cal.progress_ctx = &p;
    cal.progress_every = 30;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, NULL, NULL),
                     CRPFB_OK);
    assert_int_equal(p.calls, 4); /* 30, 60, 90, 100 */
    assert_int_equal(p.last_done, 100);
    assert_int_equal(p.last_total, 100);
    /* only at the end */
    memset(&p, 0, sizeof p);
    cal.progress_every = 0;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, NULL, NULL),
                     CRPFB_OK);
    assert_int_equal(p.calls, 1);
    /* asked to stop */
    memset(&p, 0, sizeof p);
    p.stop_at = 40;
    cal.progress_every = 20;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, NULL, NULL),
                     CRPFB_E_CALLBACK);
    assert_int_equal(p.calls, 2);
}

static crpfb_status failing_noise(void *ctx, uint64_t w, crpfb_real *zz, size_t n)
{
    (void)ctx;
    if (w == 5) return CRPFB_E_ARGUMENT;
    return crpfb_noise_gaussian(1, w, zz, n);
}

static void test_errors(void **state)
{
    crpfb_detector det;
    crpfb_calibration cal;
    crpfb_cgg_noise noise = {1, 1.0}, bad_noise = {1, -1.0}; /* (0 is CRPFB_NOISE_MIX) */
    crpfb_gev gev;
    crpfb_real t[3], e[3];
    static const double bad_pfa[2] = {1e-2, 1.0};
    size_t n = small_detector(&det);
    (void)state;
    base_cal(&cal, &noise, 100);
    assert_int_equal(crpfb_calibrate(NULL, &cal, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_NULL);
    assert_int_equal(crpfb_calibrate(&det, NULL, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_NULL);
    assert_int_equal(crpfb_calibrate(&det, &cal, NULL, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_NULL);
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, NULL, work, sizeof work, &gev, t, e),
                     CRPFB_E_NULL);
    cal.noise = NULL;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_NULL);
    base_cal(&cal, &noise, 0);
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_ARGUMENT);
    base_cal(&cal, &noise, 100);
    cal.pfa = NULL;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_ARGUMENT);
    cal.pfa = bad_pfa;
    cal.n_pfa = 2;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_PFA);
    base_cal(&cal, &noise, 100);
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, crpfb_calibrate_work_bytes(100) - 1,
                                     &gev, t, e),
                     CRPFB_E_WORK_SMALL);
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, NULL, 0, &gev, t, e),
                     CRPFB_E_WORK_SMALL);
    cal.windows = CRPFB_GEV_MIN_SAMPLES - 1;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_TOO_FEW);
    base_cal(&cal, &noise, 100);
    /* wrong window length: the detector's status */
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n - 1, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_WINDOW_LENGTH);
    /* a failing noise source */
    cal.noise = failing_noise;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_CALLBACK);
    cal.noise = crpfb_noise_cgg_source;
    cal.noise_ctx = &bad_noise;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_CALLBACK);
    cal.noise_ctx = NULL;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_CALLBACK);
}

static crpfb_status zero_noise(void *ctx, uint64_t w, crpfb_real *zz, size_t n)
{
    (void)ctx;
    (void)w;
    memset(zz, 0, 2 * n * sizeof zz[0]);
    return CRPFB_OK;
}

static void test_degenerate_metrics(void **state)
{
    crpfb_detector det;
    crpfb_calibration cal;
    crpfb_gev gev;
    crpfb_real t[3], e[3];
    size_t n = small_detector(&det);
    (void)state;
    base_cal(&cal, NULL, 50);
    cal.noise = zero_noise;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev, t, e),
                     CRPFB_E_GEV_DEGENERATE);
}

/* Equal metrics (all-zero windows) at pfas down to the smallest subnormal:
 * every tail threshold is the common metric (no excess above it), finite,
 * never a NaN with CRPFB_OK. */
static void test_tail_tiny_pfa(void **state)
{
    static const double tiny[4] = {1e-3, 1e-300, 1e-310, 4.9e-324};
    crpfb_detector det;
    crpfb_calibration cal;
    crpfb_real tail[4], emp[4];
    size_t i, n = small_detector(&det);
    (void)state;
    base_cal(&cal, NULL, NW);
    cal.noise = zero_noise;
    cal.pfa = tiny;
    cal.n_pfa = 4;
    cal.tail_thr = tail;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, NULL, NULL,
                                     emp),
                     CRPFB_OK);
    for (i = 1; i < NW; i++)
        assert_true(metrics[i] == metrics[0]);
    for (i = 0; i < 4; i++) {
        assert_true(tail[i] == metrics[0]);
        assert_true(isnan((double)emp[i]) == (i > 0)); /* n pfa < 1: documented NaN */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_outputs),
        cmocka_unit_test(test_false_alarm_rate),
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_progress),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_degenerate_metrics),
        cmocka_unit_test(test_tail_tiny_pfa),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
