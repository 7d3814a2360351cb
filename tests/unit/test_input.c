/*
 * test_input.c - refused input leaves everything as it was.
 *
 * A window of the wrong length or with a NaN/Inf sample is refused before
 * anything is written (crpfb_detector.h): the workspace, the detector struct
 * and the caller's result are compared byte for byte with snapshots. Also:
 * NULL arguments, an uninitialised detector, a NaN threshold, the accessors
 * before any window and with out-of-range arguments.
 */
#include <stdio.h>

#include "test_common.h"

#define ARRAY_LEN(a) (sizeof(a) / sizeof((a)[0]))

typedef struct fixture {
    crpfb_config cfg;
    crpfb_detector det;
    unsigned char *ws;
    size_t ws_bytes;
    crpfb_real *z;   /* a good window */
    crpfb_real *bad; /* scratch copy for bad windows */
    size_t n;
} fixture;

/* a chirp in deterministic Gaussian noise */
static void make_window(crpfb_real *z, size_t n, double fs, uint64_t seed)
{
    crpfb_test_chirp_window(z, n, fs, seed, 25.0, -30.0, 0.5);
}

static fixture *fixture_new(const crpfb_config *cfg)
{
    fixture *f = (fixture *)calloc(1, sizeof *f);
    assert_non_null(f);
    f->cfg = *cfg;
    f->ws_bytes = crpfb_workspace_size(cfg);
    assert_true(f->ws_bytes > 0);
    f->ws = (unsigned char *)malloc(f->ws_bytes);
    assert_non_null(f->ws);
    memset(f->ws, 0xee, f->ws_bytes);
    f->n = crpfb_window_length(cfg);
    f->z = (crpfb_real *)malloc(2 * (f->n + 1) * sizeof(crpfb_real));
    f->bad = (crpfb_real *)malloc(2 * (f->n + 1) * sizeof(crpfb_real));
    assert_non_null(f->z);
    assert_non_null(f->bad);
    make_window(f->z, f->n + 1, cfg->sample_rate, 7u);
    memset(&f->det, 0, sizeof f->det);
    assert_int_equal(crpfb_init(&f->det, cfg, f->ws, f->ws_bytes, NULL), CRPFB_OK);
    return f;
}

static void fixture_free(fixture *f)
{
    free(f->z);
    free(f->bad);
    free(f->ws);
    free(f);
}

/* crpfb_process(det, z, n) is refused with `want` and changes nothing. */
static void expect_refused(fixture *f, const crpfb_real *z, size_t n, crpfb_status want, const char *what)
{
    unsigned char *ws_snap = (unsigned char *)malloc(f->ws_bytes);
    crpfb_detector det_snap;
    crpfb_result out, out_snap;
    crpfb_status st;
    assert_non_null(ws_snap);
    memcpy(ws_snap, f->ws, f->ws_bytes);
    memcpy(&det_snap, &f->det, sizeof det_snap);
    memset(&out, 0x5a, sizeof out);
    memcpy(&out_snap, &out, sizeof out);

    st = crpfb_process(&f->det, z, n, &out);
    if (st != want)
        fail_msg("%s: crpfb_process = %s, expected %s", what, crpfb_status_str(st), crpfb_status_str(want));
    if (memcmp(&f->det, &det_snap, sizeof det_snap) != 0)
        fail_msg("%s: the detector struct changed", what);
    if (memcmp(f->ws, ws_snap, f->ws_bytes) != 0)
        fail_msg("%s: the workspace changed", what);
    if (memcmp(&out, &out_snap, sizeof out) != 0)
        fail_msg("%s: the result struct changed", what);
    free(ws_snap);
}

static void check_bad_windows(fixture *f)
{
    const size_t n = f->n;
    const size_t where[] = {0, n / 2, n - 1};
    double bad_values[3];
    size_t a, b, part;

    bad_values[0] = NAN;
    bad_values[1] = INFINITY;
    bad_values[2] = -INFINITY;

    /* wrong lengths */
    expect_refused(f, f->z, n - 1, CRPFB_E_WINDOW_LENGTH, "n - 1 samples");
    expect_refused(f, f->z, n + 1, CRPFB_E_WINDOW_LENGTH, "n + 1 samples");
    expect_refused(f, f->z, 0, CRPFB_E_WINDOW_LENGTH, "0 samples");
    expect_refused(f, f->z, 2 * n, CRPFB_E_WINDOW_LENGTH, "2n samples (reals counted as samples)");
    expect_refused(f, f->z, n / 2, CRPFB_E_WINDOW_LENGTH, "n/2 samples");

    /* a non-finite re or im at the first, a middle and the last sample */
    for (a = 0; a < ARRAY_LEN(where); a++)
        for (part = 0; part < 2; part++)
            for (b = 0; b < ARRAY_LEN(bad_values); b++) {
                char what[96];
                memcpy(f->bad, f->z, 2 * n * sizeof(crpfb_real));
                f->bad[2 * where[a] + part] = (crpfb_real)bad_values[b];
                snprintf(what, sizeof what, "%s in %s of sample %lu of %lu",
                         b == 0 ? "NaN" : b == 1 ? "+Inf" : "-Inf", part ? "im" : "re",
                         (unsigned long)where[a], (unsigned long)n);
                expect_refused(f, f->bad, n, CRPFB_E_NONFINITE_INPUT, what);
            }
    /* a finite sample beyond CRPFB_SAMPLE_MAX (its energy could overflow) */
    for (a = 0; a < ARRAY_LEN(where); a++) {
        memcpy(f->bad, f->z, 2 * n * sizeof(crpfb_real));
        f->bad[2 * where[a] + (a & 1)] = (crpfb_real)(a == 1 ? -2.0 : 2.0) * CRPFB_SAMPLE_MAX;
        expect_refused(f, f->bad, n, CRPFB_E_INPUT_RANGE, "sample beyond CRPFB_SAMPLE_MAX");
    }
    /* a NaN wins over a too-large sample elsewhere */
    memcpy(f->bad, f->z, 2 * n * sizeof(crpfb_real));
    f->bad[0] = (crpfb_real)2.0 * CRPFB_SAMPLE_MAX;
    f->bad[2 * n - 1] = (crpfb_real)NAN;
    expect_refused(f, f->bad, n, CRPFB_E_NONFINITE_INPUT, "too large and NaN");
    /* NaN in both parts and in every sample */
    for (a = 0; a < 2 * n; a++)
        f->bad[a] = (crpfb_real)NAN;
    expect_refused(f, f->bad, n, CRPFB_E_NONFINITE_INPUT, "all NaN");

    /* NULL pointers */
    {
        crpfb_result out;
        assert_int_equal(crpfb_process(NULL, f->z, n, &out), CRPFB_E_NULL);
    }
    expect_refused(f, NULL, n, CRPFB_E_NULL, "NULL window");
    {
        unsigned char *ws_snap = (unsigned char *)malloc(f->ws_bytes);
        crpfb_detector det_snap;
        assert_non_null(ws_snap);
        memcpy(ws_snap, f->ws, f->ws_bytes);
        memcpy(&det_snap, &f->det, sizeof det_snap);
        assert_int_equal(crpfb_process(&f->det, f->z, n, NULL), CRPFB_E_NULL);
        assert_memory_equal(&f->det, &det_snap, sizeof det_snap);
        assert_memory_equal(f->ws, ws_snap, f->ws_bytes);
        free(ws_snap);
    }
}

static void same_result(const crpfb_result *a, const crpfb_result *b, uint32_t P, uint32_t K)
{
    assert_memory_equal(&a->metric, &b->metric, sizeof a->metric);
    assert_int_equal(a->detected, b->detected);
    assert_memory_equal(a->winner, b->winner, P * sizeof(uint32_t));
    assert_memory_equal(a->freq, b->freq, (size_t)P * K * sizeof(crpfb_real));
    assert_memory_equal(a->chirp, b->chirp, (size_t)P * K * sizeof(crpfb_real));
    assert_memory_equal(a->local, b->local, (size_t)P * K * sizeof(crpfb_real));
    assert_memory_equal(a->dcost, b->dcost, (size_t)P * K * sizeof(crpfb_real));
}

static void run_bad_input(const crpfb_config *cfg)
{
    fixture *f = fixture_new(cfg);
    crpfb_result first, again;
    const crpfb_real *costs = NULL;
    size_t PK = (size_t)cfg->blocks * cfg->subs_per_block;
    crpfb_real *track1 = (crpfb_real *)malloc(4 * PK * sizeof(crpfb_real));
    uint32_t *win1 = (uint32_t *)malloc(cfg->blocks * sizeof(uint32_t));
    assert_non_null(track1);
    assert_non_null(win1);

    /* before any window: refusals keep "no result" */
    check_bad_windows(f);
    assert_int_equal(crpfb_filter_costs(&f->det, 0, &costs), CRPFB_E_NO_RESULT);

    /* after a good window: refusals keep the result */
    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &first), CRPFB_OK);
    memcpy(track1, first.freq, PK * sizeof(crpfb_real));
    memcpy(track1 + PK, first.chirp, PK * sizeof(crpfb_real));
    memcpy(track1 + 2 * PK, first.local, PK * sizeof(crpfb_real));
    memcpy(track1 + 3 * PK, first.dcost, PK * sizeof(crpfb_real));
    memcpy(win1, first.winner, cfg->blocks * sizeof(uint32_t));
    check_bad_windows(f);
    /* the result arrays still hold the first window's values */
    assert_memory_equal(first.freq, track1, PK * sizeof(crpfb_real));
    assert_memory_equal(first.local, track1 + 2 * PK, PK * sizeof(crpfb_real));
    assert_memory_equal(first.winner, win1, cfg->blocks * sizeof(uint32_t));

    /* and the detector still computes the same thing */
    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &again), CRPFB_OK);
    same_result(&first, &again, cfg->blocks, cfg->subs_per_block);
    assert_memory_equal(again.freq, track1, PK * sizeof(crpfb_real));
    assert_memory_equal(again.chirp, track1 + PK, PK * sizeof(crpfb_real));
    assert_memory_equal(again.dcost, track1 + 3 * PK, PK * sizeof(crpfb_real));

    free(track1);
    free(win1);
    fixture_free(f);
}

static void small_config(crpfb_config *cfg, uint32_t N)
{
    memset(cfg, 0, sizeof *cfg); /* padding too: the detector's copy is compared bytewise */
    crpfb_config_default(cfg);
    cfg->samples_per_sub = 16;
    cfg->subs_per_block = 5;
    cfg->blocks = 2;
    cfg->prior = CRPFB_PRIOR_COND3;
    cfg->filters = 23;
    cfg->particles = N;
}

static void test_bad_windows(void **state)
{
    crpfb_config cfg;
    (void)state;
    memset(&cfg, 0, sizeof cfg); /* padding too: compared bytewise */
    crpfb_config_sim2(&cfg);
    run_bad_input(&cfg);
    small_config(&cfg, 1);
    run_bad_input(&cfg);
    small_config(&cfg, 9);
    run_bad_input(&cfg);
}

/* ---- an uninitialised detector -------------------------------------------- */

/* Samples at +-CRPFB_SAMPLE_MAX are accepted and give a finite metric. */
static void test_sample_limit_accepted(void **state)
{
    crpfb_config cfg;
    fixture *f;
    crpfb_result out;
    (void)state;
    small_config(&cfg, 1);
    f = fixture_new(&cfg);
    memcpy(f->bad, f->z, 2 * f->n * sizeof(crpfb_real));
    f->bad[1] = CRPFB_SAMPLE_MAX;
    f->bad[2 * f->n - 2] = -CRPFB_SAMPLE_MAX;
    assert_int_equal(crpfb_process(&f->det, f->bad, f->n, &out), CRPFB_OK);
    assert_true(isfinite(out.metric) && out.metric > 0);
    fixture_free(f);
}

static void test_not_initialised(void **state)
{
    static const unsigned char fills[] = {0x00, 0xa5, 0xff};
    crpfb_config cfg;
    crpfb_real *z;
    size_t n, t;
    (void)state;
    memset(&cfg, 0, sizeof cfg); /* padding too: compared bytewise */
    crpfb_config_sim2(&cfg);
    n = crpfb_window_length(&cfg);
    z = (crpfb_real *)calloc(2 * n, sizeof(crpfb_real));
    assert_non_null(z);
    for (t = 0; t < ARRAY_LEN(fills); t++) {
        crpfb_detector det, snap;
        crpfb_result out, out_snap;
        memset(&det, fills[t], sizeof det);
        memcpy(&snap, &det, sizeof det);
        memset(&out, 0x5a, sizeof out);
        memcpy(&out_snap, &out, sizeof out);
        assert_int_equal(crpfb_process(&det, z, n, &out), CRPFB_E_NOT_INIT);
        assert_memory_equal(&det, &snap, sizeof det);
        assert_memory_equal(&out, &out_snap, sizeof out);
    }
    free(z);
}

/* ---- threshold ---------------------------------------------------------- */

static void test_threshold(void **state)
{
    crpfb_config cfg;
    fixture *f;
    crpfb_result res;
    crpfb_detector snap;
    double metric;
    (void)state;
    small_config(&cfg, 1);
    f = fixture_new(&cfg);

    /* starts at +inf: never detects */
    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &res), CRPFB_OK);
    assert_true(isinf(res.threshold) && res.threshold > 0.0);
    assert_int_equal(res.detected, 0);
    metric = res.metric;
    assert_true(isfinite(metric));

    /* NaN refused, nothing changes */
    memcpy(&snap, &f->det, sizeof snap);
    assert_int_equal(crpfb_set_threshold(&f->det, NAN), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_set_threshold(&f->det, -NAN), CRPFB_E_ARGUMENT);
    assert_memory_equal(&f->det, &snap, sizeof snap);
    assert_int_equal(crpfb_set_threshold(NULL, 1.0), CRPFB_E_NULL);

    /* below and above the metric */
    assert_int_equal(crpfb_set_threshold(&f->det, metric * 0.5), CRPFB_OK);
    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &res), CRPFB_OK);
    assert_true(res.threshold == metric * 0.5);
    assert_int_equal(res.detected, 1);
    assert_int_equal(crpfb_set_threshold(&f->det, metric * 2.0), CRPFB_OK);
    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &res), CRPFB_OK);
    assert_int_equal(res.detected, 0);
    /* metric > threshold, strictly */
    assert_int_equal(crpfb_set_threshold(&f->det, metric), CRPFB_OK);
    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &res), CRPFB_OK);
    assert_true(res.metric == metric);
    assert_int_equal(res.detected, 0);
    /* -inf: always; +inf: never */
    assert_int_equal(crpfb_set_threshold(&f->det, -INFINITY), CRPFB_OK);
    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &res), CRPFB_OK);
    assert_int_equal(res.detected, 1);
    assert_int_equal(crpfb_set_threshold(&f->det, INFINITY), CRPFB_OK);
    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &res), CRPFB_OK);
    assert_int_equal(res.detected, 0);

    /* a NaN threshold refused after a valid one keeps the valid one */
    assert_int_equal(crpfb_set_threshold(&f->det, metric * 0.5), CRPFB_OK);
    assert_int_equal(crpfb_set_threshold(&f->det, NAN), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &res), CRPFB_OK);
    assert_true(res.threshold == metric * 0.5);
    assert_int_equal(res.detected, 1);

    fixture_free(f);
}

static void test_threads(void **state)
{
    crpfb_config cfg;
    fixture *f;
    crpfb_detector snap;
    (void)state;
    small_config(&cfg, 1);
    f = fixture_new(&cfg);
    memcpy(&snap, &f->det, sizeof snap);
    assert_int_equal(crpfb_set_threads(&f->det, 0), CRPFB_E_THREADS);
    assert_int_equal(crpfb_set_threads(&f->det, CRPFB_MAX_THREADS + 1), CRPFB_E_THREADS);
    assert_memory_equal(&f->det, &snap, sizeof snap);
    assert_int_equal(crpfb_set_threads(&f->det, 1), CRPFB_OK);
    assert_int_equal(crpfb_set_threads(&f->det, CRPFB_MAX_THREADS), CRPFB_OK);
    assert_int_equal(crpfb_set_threads(NULL, 1), CRPFB_E_NULL);
    fixture_free(f);
}

/* ---- accessors ------------------------------------------------------------ */

static void test_accessors(void **state)
{
    crpfb_config cfg;
    fixture *f;
    crpfb_result res;
    const crpfb_real *costs;
    crpfb_real *curve, fbuf[5], cbuf[5];
    uint32_t p, k, nn;
    (void)state;
    small_config(&cfg, 1);
    f = fixture_new(&cfg);
    curve = (crpfb_real *)malloc((f->n + 1) * sizeof(crpfb_real));
    assert_non_null(curve);

    /* before any window */
    costs = NULL;
    assert_int_equal(crpfb_filter_costs(&f->det, 0, &costs), CRPFB_E_NO_RESULT);
    assert_null(costs);
    memset(&res, 0, sizeof res);
    assert_int_equal(crpfb_track_ifreq(&f->det, &res, curve, f->n), CRPFB_E_NO_RESULT);

    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &res), CRPFB_OK);

    /* filter costs: range of block, NULL */
    assert_int_equal(crpfb_filter_costs(&f->det, 0, &costs), CRPFB_OK);
    assert_non_null(costs);
    assert_int_equal(crpfb_filter_costs(&f->det, cfg.blocks - 1, &costs), CRPFB_OK);
    costs = NULL;
    assert_int_equal(crpfb_filter_costs(&f->det, cfg.blocks, &costs), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_filter_costs(&f->det, UINT32_MAX, &costs), CRPFB_E_ARGUMENT);
    assert_null(costs);
    assert_int_equal(crpfb_filter_costs(&f->det, 0, NULL), CRPFB_E_NULL);
    assert_int_equal(crpfb_filter_costs(NULL, 0, &costs), CRPFB_E_NULL);
    /* the winner has the least cumulated cost of its block */
    for (p = 0; p < cfg.blocks; p++) {
        uint32_t m;
        assert_int_equal(crpfb_filter_costs(&f->det, p, &costs), CRPFB_OK);
        for (m = 0; m < cfg.filters; m++)
            assert_true(costs[m] >= costs[res.winner[p]]);
    }

    /* IF curve: wrong sizes, NULL, and the values f_k + c_k * n * ts */
    assert_int_equal(crpfb_track_ifreq(&f->det, &res, curve, f->n - 1), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_track_ifreq(&f->det, &res, curve, f->n + 1), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_track_ifreq(&f->det, &res, curve, 0), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_track_ifreq(&f->det, &res, NULL, f->n), CRPFB_E_NULL);
    assert_int_equal(crpfb_track_ifreq(&f->det, NULL, curve, f->n), CRPFB_E_NULL);
    assert_int_equal(crpfb_track_ifreq(NULL, &res, curve, f->n), CRPFB_E_NULL);
    assert_int_equal(crpfb_track_ifreq(&f->det, &res, curve, f->n), CRPFB_OK);
    for (p = 0; p < cfg.blocks; p++)
        for (k = 0; k < cfg.subs_per_block; k++)
            for (nn = 0; nn < cfg.samples_per_sub; nn++) {
                size_t pk = (size_t)p * cfg.subs_per_block + k;
                double want = (double)res.freq[pk] + (double)res.chirp[pk] * (double)nn / cfg.sample_rate;
                double got = (double)curve[pk * cfg.samples_per_sub + nn];
                if (!crpfb_test_close(got, want, 1e-5, 1.0))
                    fail_msg("IF at block %u sub %u sample %u: %.7g, expected %.7g", (unsigned)p,
                             (unsigned)k, (unsigned)nn, got, want);
            }

    /* trajectory: ranges; N > 1 is refused below */
    assert_int_equal(crpfb_filter_trajectory(&f->det, 0, 0, fbuf, cbuf), CRPFB_OK);
    assert_int_equal(crpfb_filter_trajectory(&f->det, cfg.blocks, 0, fbuf, cbuf), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_filter_trajectory(&f->det, 0, cfg.filters, fbuf, cbuf), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_filter_trajectory(&f->det, 0, 0, NULL, cbuf), CRPFB_E_NULL);
    assert_int_equal(crpfb_filter_trajectory(&f->det, 0, 0, fbuf, NULL), CRPFB_E_NULL);
    free(curve);
    fixture_free(f);

    small_config(&cfg, 9);
    f = fixture_new(&cfg);
    assert_int_equal(crpfb_process(&f->det, f->z, f->n, &res), CRPFB_OK);
    assert_int_equal(crpfb_filter_trajectory(&f->det, 0, 0, fbuf, cbuf), CRPFB_E_ARGUMENT);
    fixture_free(f);
}

/* Accessors on an uninitialised detector. */
static void test_accessors_not_initialised(void **state)
{
    crpfb_detector det;
    crpfb_result res;
    const crpfb_real *costs = NULL;
    crpfb_real buf[16];
    (void)state;
    memset(&det, 0, sizeof det);
    memset(&res, 0, sizeof res);
    assert_int_equal(crpfb_set_threshold(&det, 1.0), CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_set_threads(&det, 1), CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_filter_costs(&det, 0, &costs), CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_track_ifreq(&det, &res, buf, 16), CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_filter_trajectory(&det, 0, 0, buf, buf + 8), CRPFB_E_NOT_INIT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_windows),
        cmocka_unit_test(test_sample_limit_accepted),
        cmocka_unit_test(test_not_initialised),
        cmocka_unit_test(test_threshold),
        cmocka_unit_test(test_threads),
        cmocka_unit_test(test_accessors),
        cmocka_unit_test(test_accessors_not_initialised),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
