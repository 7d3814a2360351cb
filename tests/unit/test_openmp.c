/*
 * test_openmp.c - the bank split across threads gives bit-identical results
 * to the serial run (chunks of filters are independent and counter-based
 * random numbers do not depend on the order of work).
 */
#include "test_common.h"

static double ws1[1 << 15], ws2[1 << 15];
static crpfb_real z[2 * 1024];

static void fill(size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        uint32_t w[4];
        crpfb_rng_draw(NULL, 77, (uint32_t)i, 0, 0, 0, 3, w);
        z[2 * i] = crpfb_rng_normal(w[0], w[1]) + (crpfb_real)(0.3 * cos(0.7 * i + 1e-4 * i * i));
        z[2 * i + 1] = crpfb_rng_normal(w[2], w[3]) + (crpfb_real)(0.3 * sin(0.7 * i + 1e-4 * i * i));
    }
}

static void compare(const crpfb_config *cfg)
{
    crpfb_detector a, b;
    crpfb_result ra, rb;
    size_t n = crpfb_window_length(cfg), pk = (size_t)cfg->blocks * cfg->subs_per_block;
    uint32_t p;
    fill(n);
    assert_int_equal(crpfb_init(&a, cfg, ws1, sizeof ws1, NULL), CRPFB_OK);
    assert_int_equal(crpfb_init(&b, cfg, ws2, sizeof ws2, NULL), CRPFB_OK);
    assert_int_equal(crpfb_set_threads(&a, 1), CRPFB_OK);
#ifdef CRPFB_OPENMP
    assert_int_equal(crpfb_set_threads(&b, 2), CRPFB_OK);
#else
    assert_int_equal(crpfb_set_threads(&b, 2), CRPFB_E_THREADS);
#endif
    assert_int_equal(crpfb_process(&a, z, n, &ra), CRPFB_OK);
    assert_int_equal(crpfb_process(&b, z, n, &rb), CRPFB_OK);
    assert_true(ra.metric == rb.metric);
    assert_memory_equal(ra.winner, rb.winner, cfg->blocks * sizeof(uint32_t));
    assert_memory_equal(ra.freq, rb.freq, pk * sizeof(crpfb_real));
    assert_memory_equal(ra.chirp, rb.chirp, pk * sizeof(crpfb_real));
    assert_memory_equal(ra.local, rb.local, pk * sizeof(crpfb_real));
    for (p = 0; p < cfg->blocks; p++) {
        const crpfb_real *ca, *cb;
        crpfb_filter_costs(&a, p, &ca);
        crpfb_filter_costs(&b, p, &cb);
        assert_memory_equal(ca, cb, cfg->filters * sizeof(crpfb_real));
    }
}

static void test_threads_bit_identical(void **state)
{
    crpfb_config cfg;
    (void)state;
#ifdef CRPFB_OPENMP
    { /* the comparison means something only if two threads can run */
        int team = 0;
#pragma omp parallel num_threads(2)
        {
#pragma omp atomic
            team++;
        }
        if (team < 2)
            fail_msg("OpenMP gave a team of %d for 2 threads (OMP_THREAD_LIMIT?)", team);
    }
#endif
    crpfb_config_sim2(&cfg);
    compare(&cfg);
    crpfb_config_sim1(&cfg);
    cfg.filters = 1999; /* a ragged last chunk */
    compare(&cfg);
    crpfb_config_sim3(&cfg);
    compare(&cfg);
    crpfb_config_sim2(&cfg); /* filters with resampling */
    cfg.filters = 13;
    cfg.particles = 40;
    compare(&cfg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_threads_bit_identical),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
