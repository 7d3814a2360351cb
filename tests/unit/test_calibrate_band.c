/*
 * test_calibrate_band.c - the threshold crpfb_calibrate gives from 1,500
 * noise-only windows delivers the false-alarm rate asked for: at pfa 1e-3
 * the realised rate, averaged over disjoint groups of 1,500 windows and
 * measured on an independent set of windows, lies in [0.7, 1.2] x 1e-3.
 * The paper's GEV threshold does not (it is checked to be outside the band,
 * so the test can tell the two apart).
 *
 * A small bank (sim2's geometry with 32 filters over 0.5 s) keeps the run
 * to seconds; the measurement on sim2 itself is in
 * docs/results/beyond/calibration.md.
 */
#include <stdlib.h>

#include "test_common.h"

#define GROUP 1500
#define GROUPS 20
#define EVAL 100000
#define EVAL_FIRST 1000000u

static unsigned char ws[1 << 18];
static crpfb_real window[2 * 512];
static crpfb_real metrics[EVAL];
static double work[EVAL + 2];

static size_t small_detector(crpfb_detector *det)
{
    crpfb_config cfg;
    crpfb_config_sim2(&cfg);
    cfg.filters = 32;
    cfg.subs_per_block = 8;
    assert_int_equal(crpfb_init(det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    return crpfb_window_length(&cfg);
}

static int ascending(const void *a, const void *b)
{
    crpfb_real x = *(const crpfb_real *)a, y = *(const crpfb_real *)b;
    return (x > y) - (x < y);
}

/* share of the sorted eval metrics above v */
static double exceed(const crpfb_real *sorted, size_t n, crpfb_real v)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (sorted[mid] <= v)
            lo = mid + 1;
        else
            hi = mid;
    }
    return (double)(n - lo) / (double)n;
}

static void test_realised_pfa_band(void **state)
{
    static crpfb_real sorted[EVAL];
    static const double pfa = 1e-3;
    crpfb_detector det;
    crpfb_calibration cal;
    crpfb_cgg_noise noise = {0xBADC0FFEEull, 0.5};
    crpfb_gev gev;
    crpfb_real gthr, tthr;
    double tail_rate = 0.0, gev_rate = 0.0;
    size_t n = small_detector(&det), g;
    (void)state;

    /* the independent windows */
    memset(&cal, 0, sizeof cal);
    cal.noise = crpfb_noise_cgg_source;
    cal.noise_ctx = &noise;
    cal.first_window = EVAL_FIRST;
    cal.windows = EVAL;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, n, sorted, NULL, 0, NULL, NULL, NULL),
                     CRPFB_OK);
    qsort(sorted, EVAL, sizeof sorted[0], ascending);

    for (g = 0; g < GROUPS; g++) {
        memset(&cal, 0, sizeof cal);
        cal.noise = crpfb_noise_cgg_source;
        cal.noise_ctx = &noise;
        cal.first_window = (uint64_t)g * GROUP;
        cal.windows = GROUP;
        cal.pfa = &pfa;
        cal.n_pfa = 1;
        cal.tail_thr = &tthr;
        assert_int_equal(crpfb_calibrate(&det, &cal, window, n, metrics, work, sizeof work, &gev,
                                         &gthr, NULL),
                         CRPFB_OK);
        tail_rate += exceed(sorted, EVAL, tthr) / GROUPS;
        gev_rate += exceed(sorted, EVAL, gthr) / GROUPS;
    }
    print_message("realised/pfa: tail %.3f, GEV %.3f (%d groups of %d, %d check windows)\n",
                  tail_rate / pfa, gev_rate / pfa, GROUPS, GROUP, EVAL);
    assert_true(tail_rate >= 0.7 * pfa && tail_rate <= 1.2 * pfa);
    assert_true(gev_rate > 1.2 * pfa);
}

/* the estimator against its formula on a known sample */
static void test_tail_formula(void **state)
{
    static crpfb_real x[1000];
    crpfb_real v, e;
    size_t i;
    (void)state;
    for (i = 0; i < 1000; i++) x[i] = (crpfb_real)i; /* 0 .. 999 */
    /* k = 50: u = x_(950) = 949, excesses 1 .. 50, mean 25.5 */
    assert_int_equal(crpfb_threshold_tail(x, 1000, 1e-3, 0.05, &v), CRPFB_OK);
    assert_float_equal(v, 949.0 + 25.5 * log(0.05 / 1e-3), 1e-3);
    /* pfa at or above the modelled share: the empirical threshold */
    assert_int_equal(crpfb_threshold_tail(x, 1000, 0.1, 0.05, &v), CRPFB_OK);
    assert_int_equal(crpfb_threshold_empirical(x, 1000, 0.1, &e), CRPFB_OK);
    assert_float_equal(v, e, 0.0);
    /* default fraction */
    assert_int_equal(crpfb_threshold_tail(x, 1000, 1e-3, 0.0, &e), CRPFB_OK);
    assert_int_equal(crpfb_threshold_tail(x, 1000, 1e-3, CRPFB_TAIL_FRACTION, &v), CRPFB_OK);
    assert_float_equal(v, e, 0.0);
    /* refusals */
    assert_int_equal(crpfb_threshold_tail(NULL, 1000, 1e-3, 0.05, &v), CRPFB_E_NULL);
    assert_int_equal(crpfb_threshold_tail(x, 1000, 0.0, 0.05, &v), CRPFB_E_PFA);
    assert_int_equal(crpfb_threshold_tail(x, 1000, 1e-3, 1.0, &v), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_threshold_tail(x, 1000, 1e-3, -0.1, &v), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_threshold_tail(x, 100, 1e-3, 0.05, &v), CRPFB_E_TOO_FEW);
    x[3] = (crpfb_real)NAN;
    v = 7;
    assert_int_equal(crpfb_threshold_tail(x, 1000, 1e-3, 0.05, &v), CRPFB_E_NONFINITE_DATA);
    assert_float_equal(v, 7, 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tail_formula),
        cmocka_unit_test(test_realised_pfa_band),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
