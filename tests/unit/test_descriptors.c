/*
 * test_descriptors.c - what the detector promises whichever algorithm and
 * stages a configuration runs (each of this build's): crpfb_init leaves
 * *det as it was on every error, crpfb_process writes nothing (neither the
 * result nor the workspace) when it refuses a window, and two detectors of
 * the grid evaluation (whose arrays live in their own workspace) processed
 * at the same time give what each gives alone.
 */
#include "test_common.h"

#define WS_BYTES (1u << 21)
static unsigned char ws_a[WS_BYTES] __attribute__((aligned(64)));
static unsigned char ws_b[WS_BYTES] __attribute__((aligned(64)));
static unsigned char copy[WS_BYTES];

/* The configurations, small: the exact bank, the grid, CRPF, FB-CRPF, the
 * chain, the bank with the front end and the follow-up. 0 past the last. */
static int config_at(int i, crpfb_config *cfg)
{
    crpfb_config_sim2(cfg);
    cfg->filters = 64;
    switch (i) {
    case 0:
        break;
    case 1:
        cfg->evaluation = CRPFB_EVAL_GRID;
        break;
    case 2:
        cfg->filters = 3;
        cfg->particles = 16;
        break;
    case 3:
        cfg->filters = 2;
        cfg->particles = 16;
        cfg->algorithm = CRPFB_ALGO_FB_CRPF;
        break;
    case 4:
        cfg->algorithm = CRPFB_ALGO_CHIRPLET_CHAIN;
        break;
    case 5:
        crpfb_config_beyond_paper(cfg);
        cfg->filters = 64;
        break;
    case 6:
        crpfb_config_beyond_paper(cfg);
        cfg->filters = 64;
        cfg->evaluation = CRPFB_EVAL_GRID;
        break;
    default:
        return 0;
    }
    return 1;
}

static void window(crpfb_real *z, size_t n, uint32_t seed)
{
    size_t i;
    for (i = 0; i < n; i++) {
        uint32_t w[4];
        crpfb_rng_draw(NULL, seed, (uint32_t)i, 0, 0, 0, 5, w);
        z[2 * i] = crpfb_rng_normal(w[0], w[1]) + (crpfb_real)(0.4 * cos(0.9 * i + 2e-4 * i * i));
        z[2 * i + 1] = crpfb_rng_normal(w[2], w[3]) + (crpfb_real)(0.4 * sin(0.9 * i + 2e-4 * i * i));
    }
}

static void test_init_errors_leave_det(void **state)
{
    crpfb_config cfg;
    int i;
    (void)state;
    for (i = 0; config_at(i, &cfg); i++) {
        const size_t need = crpfb_workspace_size(&cfg);
        crpfb_detector det, before;
        crpfb_config bad = cfg;
        if (crpfb_config_check(&cfg) == CRPFB_E_NOT_BUILT)
            continue;
        assert_true(need > 0 && need <= WS_BYTES);
        memset(&det, 0xa5, sizeof det);
        before = det;
        assert_int_equal(crpfb_init(&det, &cfg, NULL, WS_BYTES, NULL), CRPFB_E_NULL);
        assert_int_equal(crpfb_init(&det, NULL, ws_a, WS_BYTES, NULL), CRPFB_E_NULL);
        assert_int_equal(crpfb_init(&det, &cfg, ws_a, need - 1, NULL), CRPFB_E_WORKSPACE_SMALL);
        if (CRPFB_ALIGN > 1)
            assert_int_equal(crpfb_init(&det, &cfg, ws_a + 1, WS_BYTES - 1, NULL),
                             CRPFB_E_WORKSPACE_ALIGN);
        assert_int_equal(crpfb_init_abi(&det, &cfg, ws_a, WS_BYTES, NULL, CRPFB_ABI_TAG ^ 1u),
                         CRPFB_E_ABI);
        bad.blocks = 0;
        assert_int_equal(crpfb_init(&det, &bad, ws_a, WS_BYTES, NULL), CRPFB_E_BLOCKS);
        bad = cfg;
        bad.sigma_v = 1e300;
        assert_int_equal(crpfb_init(&det, &bad, ws_a, WS_BYTES, NULL), CRPFB_E_PHASE_RANGE);
        if (memcmp(&det, &before, sizeof det) != 0)
            fail_msg("configuration %d: a refused crpfb_init wrote *det", i);
    }
}

static void test_refused_windows_write_nothing(void **state)
{
    static crpfb_real z[2 * 8192];
    crpfb_config cfg;
    int i;
    (void)state;
    for (i = 0; config_at(i, &cfg); i++) {
        const size_t n = crpfb_window_length(&cfg), used = crpfb_workspace_size(&cfg);
        crpfb_detector det, before;
        crpfb_result res, res0;
        if (crpfb_config_check(&cfg) == CRPFB_E_NOT_BUILT)
            continue;
        assert_true(n <= 8192 && used <= WS_BYTES);
        assert_int_equal(crpfb_init(&det, &cfg, ws_a, WS_BYTES, NULL), CRPFB_OK);
        window(z, n, 3);
        assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK); /* a result to keep */
        memcpy(copy, ws_a, used);
        before = det;
        memset(&res0, 0x3c, sizeof res0);
        res = res0;
        assert_int_equal(crpfb_process(&det, z, n - 1, &res), CRPFB_E_WINDOW_LENGTH);
        assert_int_equal(crpfb_process(&det, (const crpfb_real *)(void *)ws_a, n, &res),
                         CRPFB_E_WINDOW_OVERLAP);
        z[5] = (crpfb_real)NAN;
        assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_E_NONFINITE_INPUT);
        z[5] = (crpfb_real)(2.0 * CRPFB_SAMPLE_MAX);
        assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_E_INPUT_RANGE);
        if (memcmp(&res, &res0, sizeof res) != 0 || memcmp(&det, &before, sizeof det) != 0 ||
            memcmp(copy, ws_a, used) != 0)
            fail_msg("configuration %d: a refused window wrote the result or the workspace", i);
    }
}

static void run_one(crpfb_detector *det, const crpfb_real *z, size_t n, crpfb_result *res,
                    crpfb_status *st)
{
    *st = crpfb_process(det, z, n, res);
}

/* Two grid detectors (different seeds, different windows) at once, each
 * against its own run alone, repeated so that the runs overlap. */
static void test_grid_detectors_at_once(void **state)
{
    static crpfb_real za[2 * 8192], zb[2 * 8192];
    crpfb_config ca, cb;
    crpfb_detector a, b;
    crpfb_result ra, rb, a1, b1;
    double ma, mb;
    uint32_t wa[4], wb[4];
    size_t n, pk;
    int rep, i;
    (void)state;
    for (i = 1; i <= 6; i += 5) { /* the grid, and the grid with the follow-up */
        config_at(i, &ca);
        if (crpfb_config_check(&ca) == CRPFB_E_NOT_BUILT)
            continue;
        cb = ca;
        cb.seed = 7;
        n = crpfb_window_length(&ca);
        pk = (size_t)ca.blocks * ca.subs_per_block;
        window(za, n, 11);
        window(zb, n, 12);
        assert_int_equal(crpfb_init(&a, &ca, ws_a, WS_BYTES, NULL), CRPFB_OK);
        assert_int_equal(crpfb_init(&b, &cb, ws_b, WS_BYTES, NULL), CRPFB_OK);
        assert_int_equal(crpfb_process(&a, za, n, &a1), CRPFB_OK);
        ma = a1.metric;
        memcpy(wa, a1.winner, sizeof(uint32_t));
        assert_int_equal(crpfb_process(&b, zb, n, &b1), CRPFB_OK);
        mb = b1.metric;
        memcpy(wb, b1.winner, sizeof(uint32_t));
        assert_true(ma != mb || wa[0] != wb[0]); /* the two runs differ */
        for (rep = 0; rep < 4; rep++) {
            crpfb_status sa = CRPFB_E_ARGUMENT, sb = CRPFB_E_ARGUMENT;
#ifdef CRPFB_OPENMP
#pragma omp parallel sections num_threads(2)
            {
#pragma omp section
                run_one(&a, za, n, &ra, &sa);
#pragma omp section
                run_one(&b, zb, n, &rb, &sb);
            }
#else
            run_one(&a, za, n, &ra, &sa);
            run_one(&b, zb, n, &rb, &sb);
#endif
            assert_int_equal(sa, CRPFB_OK);
            assert_int_equal(sb, CRPFB_OK);
            assert_true(ra.metric == ma && rb.metric == mb);
            assert_true(ra.winner[0] == wa[0] && rb.winner[0] == wb[0]);
        }
        (void)pk;
#ifdef CRPFB_OPENMP
        /* and one detector whose follow-up runs on two threads */
        assert_int_equal(crpfb_set_threads(&a, 2), CRPFB_OK);
        assert_int_equal(crpfb_process(&a, za, n, &ra), CRPFB_OK);
        assert_true(ra.metric == ma && ra.winner[0] == wa[0]);
#endif
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_errors_leave_det),
        cmocka_unit_test(test_refused_windows_write_nothing),
        cmocka_unit_test(test_grid_detectors_at_once),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
