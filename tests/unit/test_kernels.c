/*
 * test_kernels.c - every compiled kernel the CPU runs gives the scalar
 * kernel's results within rounding, and the kernel choice is validated.
 *
 * `test_kernels --list` prints the available kernels, one per line (the
 * Makefile runs the whole unit suite and the reference checks once per
 * kernel with it). Each kernel's accuracy against a double-precision sum is
 * test_lfm's, run under CRPFB_KERNEL.
 */
#include "test_common.h"

#define WS_BYTES (1u << 20)
static double ws[WS_BYTES / sizeof(double)];
static double ws2[WS_BYTES / sizeof(double)];
static crpfb_real z[2 * 4096];
static crpfb_real costs_scalar[4096];

static void sim2_window(crpfb_config *cfg, uint64_t seed, double amp)
{
    crpfb_config_sim2(cfg);
    crpfb_test_chirp_window(z, crpfb_window_length(cfg), cfg->sample_rate, seed, 60.0, 40.0, amp);
}

static void test_names_and_refusals(void **state)
{
    crpfb_config cfg;
    crpfb_detector det, before;
    int k;
    (void)state;
    assert_string_equal(crpfb_kernel_name(CRPFB_KERNEL_AUTO), "auto");
    assert_string_equal(crpfb_kernel_name(CRPFB_KERNEL_AVX512), "avx512");
    assert_string_equal(crpfb_kernel_name(CRPFB_KERNEL_MVE), "mve");
#if !defined(__ARM_FEATURE_MVE)
    assert_false(crpfb_kernel_available(CRPFB_KERNEL_MVE)); /* Helium only on M-profile */
#endif
    assert_string_equal(crpfb_kernel_name((crpfb_kernel)CRPFB_KERNEL_COUNT), "unknown");
    assert_string_equal(crpfb_kernel_name((crpfb_kernel)-1), "unknown");
    assert_true(crpfb_kernel_available(CRPFB_KERNEL_AUTO));
    assert_true(crpfb_kernel_available(CRPFB_KERNEL_SCALAR));
    assert_false(crpfb_kernel_available((crpfb_kernel)CRPFB_KERNEL_COUNT));
    assert_int_equal(crpfb_set_kernel(NULL, CRPFB_KERNEL_SCALAR), CRPFB_E_NULL);
    memset(&det, 0, sizeof det);
    assert_int_equal(crpfb_set_kernel(&det, CRPFB_KERNEL_SCALAR), CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_get_kernel(&det), CRPFB_KERNEL_AUTO);
    assert_int_equal(crpfb_get_kernel(NULL), CRPFB_KERNEL_AUTO);

    crpfb_config_sim2(&cfg);
    assert_int_equal((crpfb_init)(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    /* the default is the widest available: no available kernel is "better" by id */
    for (k = CRPFB_KERNEL_SCALAR; k < CRPFB_KERNEL_COUNT; k++)
        if (crpfb_kernel_available((crpfb_kernel)k) && k != CRPFB_KERNEL_NEON)
            assert_true((int)crpfb_get_kernel(&det) >= k ||
                        crpfb_get_kernel(&det) == CRPFB_KERNEL_NEON);
    for (k = -2; k <= CRPFB_KERNEL_COUNT + 1; k++) {
        const int ok = k >= 0 && k < CRPFB_KERNEL_COUNT && crpfb_kernel_available((crpfb_kernel)k);
        memcpy(&before, &det, sizeof det);
        if (ok) {
            assert_int_equal(crpfb_set_kernel(&det, (crpfb_kernel)k), CRPFB_OK);
            assert_true(crpfb_get_kernel(&det) != CRPFB_KERNEL_AUTO);
            if (k != CRPFB_KERNEL_AUTO)
                assert_int_equal(crpfb_get_kernel(&det), k);
        } else {
            assert_int_equal(crpfb_set_kernel(&det, (crpfb_kernel)k), CRPFB_E_KERNEL);
            assert_memory_equal(&before, &det, sizeof det); /* left as it was */
        }
    }
}

/* Every available kernel against the scalar one on sim2 windows with and
 * without a signal: every filter's cumulated cost within rounding of the
 * window's energy, the same winner unless the costs tie within it. */
static void test_kernels_agree(void **state)
{
    crpfb_config cfg;
    crpfb_detector ref, det;
    crpfb_result rr, rk;
    const crpfb_real *cs, *ck;
    char ran[128] = "";
    int k, w;
    (void)state;
    for (w = 0; w < 3; w++) {
        double energy = 0;
        size_t n, i;
        sim2_window(&cfg, 100u + (uint64_t)w, w == 2 ? 0.0 : 0.28 + 0.1 * w); /* ~ -11 dB */
        n = crpfb_window_length(&cfg);
        for (i = 0; i < 2 * n; i++)
            energy += (double)z[i] * z[i];
        assert_int_equal((crpfb_init)(&ref, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
        assert_int_equal(crpfb_set_kernel(&ref, CRPFB_KERNEL_SCALAR), CRPFB_OK);
        assert_int_equal(crpfb_process(&ref, z, n, &rr), CRPFB_OK);
        assert_int_equal(crpfb_filter_costs(&ref, 0, &cs), CRPFB_OK);
        memcpy(costs_scalar, cs, cfg.filters * sizeof *cs);
        for (k = CRPFB_KERNEL_SCALAR; k < CRPFB_KERNEL_COUNT; k++) {
            size_t m;
            if (!crpfb_kernel_available((crpfb_kernel)k))
                continue;
            if (w == 0) {
                strcat(ran, " ");
                strcat(ran, crpfb_kernel_name((crpfb_kernel)k));
            }
            assert_int_equal((crpfb_init)(&det, &cfg, ws2, sizeof ws2, NULL), CRPFB_OK);
            assert_int_equal(crpfb_set_kernel(&det, (crpfb_kernel)k), CRPFB_OK);
            assert_int_equal(crpfb_process(&det, z, n, &rk), CRPFB_OK);
            assert_int_equal(crpfb_filter_costs(&det, 0, &ck), CRPFB_OK);
            for (m = 0; m < cfg.filters; m++)
                if (fabs((double)ck[m] - costs_scalar[m]) > 1e-6 * energy)
                    fail_msg("kernel %s filter %zu: cost %.9g vs scalar %.9g",
                             crpfb_kernel_name((crpfb_kernel)k), m, (double)ck[m],
                             (double)costs_scalar[m]);
            if (rk.winner[0] != rr.winner[0])
                assert_true(fabs((double)costs_scalar[rk.winner[0]] - costs_scalar[rr.winner[0]]) <=
                            2e-6 * energy);
            else
                assert_close(rk.metric, rr.metric, 1e-4);
        }
    }
    print_message("kernels run:%s\n", ran);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names_and_refusals),
        cmocka_unit_test(test_kernels_agree),
    };
    if (argc == 2 && strcmp(argv[1], "--list") == 0) {
        int k;
        for (k = CRPFB_KERNEL_SCALAR; k < CRPFB_KERNEL_COUNT; k++)
            if (crpfb_kernel_available((crpfb_kernel)k))
                printf("%s\n", crpfb_kernel_name((crpfb_kernel)k));
        return 0;
    }
    return cmocka_run_group_tests(tests, NULL, NULL);
}
