/* test_front_end.c - the front end (crpfb_config.front_end.shape): its
 * refusals, its workspace segment, and known answers of the detector it
 * feeds (the formula itself is checked against the numpy reference model and
 * the CGG density in tests/python/test_front_end.py). */
#include "test_common.h"

#define FE_BYTES (CRPFB_WORKSPACE_BYTES(64, 1, 16, 1) + CRPFB_FRONT_END_BYTES(16, 32, 1))
static unsigned char ws_a[FE_BYTES] __attribute__((aligned(64)));
static unsigned char ws_b[FE_BYTES] __attribute__((aligned(64)));
static crpfb_real z[2 * 512], zs[2 * 512];

static void small_sim2(crpfb_config *cfg, double shape)
{
    crpfb_config_sim2(cfg);
    cfg->filters = 64;
    cfg->front_end.shape = shape;
}

static void test_refusals(void **state)
{
    const double bad[] = {-0.5, 0.25, 0.4999, 1.0000001, 3.0, NAN, INFINITY};
    const double good[] = {0.0, 0.5, 0.75, 1.0};
    crpfb_config cfg;
    size_t i;
    (void)state;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        small_sim2(&cfg, bad[i]);
        assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FRONT_END);
        assert_int_equal(crpfb_workspace_size(&cfg), 0);
    }
    for (i = 0; i < sizeof good / sizeof good[0]; i++) {
        small_sim2(&cfg, good[i]);
        assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    }
    assert_string_equal(crpfb_status_str(CRPFB_E_FRONT_END), "CRPFB_E_FRONT_END");
    /* adaptive: 0 or 1, and only without a shape of its own */
    for (i = 0; i < sizeof good / sizeof good[0]; i++) {
        small_sim2(&cfg, good[i]);
        cfg.front_end.adaptive = 1;
        assert_int_equal(crpfb_config_check(&cfg), good[i] == 0.0 ? CRPFB_OK : CRPFB_E_FRONT_END);
        cfg.front_end.adaptive = 2;
        assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FRONT_END);
    }
    small_sim2(&cfg, 0.0);
    cfg.front_end.adaptive = 1; /* the front end's segment, and each sample's key and rank */
    assert_int_equal(crpfb_workspace_size(&cfg),
                     FE_BYTES + 512 * (sizeof(double) + sizeof(uint32_t)));
    assert_int_equal(crpfb_workspace_size(&cfg),
                     CRPFB_WORKSPACE_BYTES(64, 1, 16, 1) + CRPFB_FRONT_END_ADAPTIVE_BYTES(16, 32, 1));
    cfg.samples_per_sub = 7; /* a segment that needs the rounding */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    assert_int_equal(crpfb_workspace_size(&cfg),
                     CRPFB_WORKSPACE_BYTES(64, 1, 16, 1) + CRPFB_FRONT_END_ADAPTIVE_BYTES(16, 7, 1));
    cfg.samples_per_sub = 32;
    /* real_input: 0 or 1, with or without a front end (only the adaptive one
     * reads it), and it costs nothing */
    cfg.front_end.real_input = 1;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    assert_int_equal(crpfb_workspace_size(&cfg),
                     FE_BYTES + 512 * (sizeof(double) + sizeof(uint32_t)));
    cfg.front_end.real_input = 2;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FRONT_END);
    small_sim2(&cfg, 0.0);
    cfg.front_end.real_input = 1;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    /* known_power: 0 or 1, only with the adaptive front end, and free */
    small_sim2(&cfg, 0.0);
    cfg.front_end.adaptive = 1;
    cfg.front_end.known_power = 1;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    assert_int_equal(crpfb_workspace_size(&cfg),
                     FE_BYTES + 512 * (sizeof(double) + sizeof(uint32_t)));
    cfg.front_end.known_power = 2;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FRONT_END);
    for (i = 0; i < sizeof good / sizeof good[0]; i++) {
        small_sim2(&cfg, good[i]);
        cfg.front_end.known_power = 1;
        assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FRONT_END);
    }
}

/* One sample (fewer than 8: read as Gaussian, s = 1) of |z|^2 = 1. Told a
 * power of 4 it goes through the linear front end at that power: 1/4 of
 * metric. Told 0.1, the sample is beyond what Gaussian noise of that power
 * gives ((ln 1 + 9) 0.1 = 0.9), and told 0 the power is not known: by rank,
 * unit power, metric 1. Without known_power the power is ignored. */
static void test_known_power(void **state)
{
    static unsigned char ws_one[1u << 14] __attribute__((aligned(64)));
    const double power[] = {4.0, 0.1, 0.0, 1.0};
    const double want[] = {0.25, 1.0, 1.0, 1.0};
    const int linear[] = {1, 0, 0, 1}; /* 0.1: the window's power disagrees; 0: not known */
    const double bad[] = {-1.0, NAN, INFINITY, -INFINITY};
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    crpfb_real one[2] = {1, 0};
    size_t i;
    (void)state;
    crpfb_config_sim2(&cfg);
    cfg.samples_per_sub = 1;
    cfg.subs_per_block = 1;
    cfg.filters = 4;
    cfg.front_end.adaptive = 1;
    cfg.front_end.known_power = 1;
    assert_true(crpfb_workspace_size(&cfg) <= sizeof ws_one);
    assert_int_equal(crpfb_set_noise_power(NULL, 1.0), CRPFB_E_NULL);
    memset(&det, 0, sizeof det);
    assert_int_equal(crpfb_set_noise_power(&det, 1.0), CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_test_init(&det, &cfg, ws_one, sizeof ws_one, NULL), CRPFB_OK);
    for (i = 0; i < 4; i++) {
        assert_int_equal(crpfb_set_noise_power(&det, power[i]), CRPFB_OK);
        assert_int_equal(crpfb_process(&det, one, 1, &res), CRPFB_OK);
        assert_true(fabs(res.metric - want[i]) < 1e-6);
        assert_true(res.front_end_shape == 1.0);
        assert_int_equal(res.front_end_linear, linear[i]);
    }
    assert_int_equal(crpfb_set_noise_power(&det, 4.0), CRPFB_OK);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) /* refused, the power kept */
        assert_int_equal(crpfb_set_noise_power(&det, bad[i]), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_process(&det, one, 1, &res), CRPFB_OK);
    assert_true(fabs(res.metric - 0.25) < 1e-6);
    /* the map onto the scale-free moments: n = 1, v = 1, a = sd / sqrt(2 sd^2 + mean^2) */
    cfg.front_end.h0_mean = 2.0;
    cfg.front_end.h0_sd = 1.0;
    assert_int_equal(crpfb_test_init(&det, &cfg, ws_one, sizeof ws_one, NULL), CRPFB_OK);
    assert_int_equal(crpfb_set_noise_power(&det, 4.0), CRPFB_OK);
    assert_int_equal(crpfb_process(&det, one, 1, &res), CRPFB_OK);
    assert_int_equal(res.front_end_linear, 1);
    assert_true(fabs(res.metric - (2.0 + (0.25 - 2.0) / sqrt(6.0))) < 1e-6);
    assert_int_equal(crpfb_set_noise_power(&det, 0.0), CRPFB_OK); /* by rank: not mapped */
    assert_int_equal(crpfb_process(&det, one, 1, &res), CRPFB_OK);
    assert_int_equal(res.front_end_linear, 0);
    assert_true(fabs(res.metric - 1.0) < 1e-6);
    {
        const double moments[][2] = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 1.0}, {1.0, -1.0},
                                     {NAN, 1.0}, {1.0, INFINITY}};
        for (i = 0; i < sizeof moments / sizeof moments[0]; i++) {
            crpfb_config b = cfg;
            b.front_end.h0_mean = moments[i][0];
            b.front_end.h0_sd = moments[i][1];
            assert_int_equal(crpfb_config_check(&b), CRPFB_E_FRONT_END);
        }
    }
    cfg.front_end.h0_mean = 0.0;
    cfg.front_end.h0_sd = 0.0;
    cfg.front_end.known_power = 0;
    assert_int_equal(crpfb_test_init(&det, &cfg, ws_one, sizeof ws_one, NULL), CRPFB_OK);
    assert_int_equal(crpfb_set_noise_power(&det, 4.0), CRPFB_OK);
    assert_int_equal(crpfb_process(&det, one, 1, &res), CRPFB_OK);
    assert_true(fabs(res.metric - 1.0) < 1e-6);
}

static void test_workspace(void **state)
{
    crpfb_config cfg;
    crpfb_segment seg[CRPFB_SEG_COUNT];
    (void)state;
    small_sim2(&cfg, 0.0);
    assert_int_equal(crpfb_workspace_size(&cfg), CRPFB_WORKSPACE_BYTES(64, 1, 16, 1));
    small_sim2(&cfg, 1.0); /* the Gaussian's front end is linear: nothing to store */
    assert_int_equal(crpfb_workspace_size(&cfg), CRPFB_WORKSPACE_BYTES(64, 1, 16, 1));
    small_sim2(&cfg, 0.5);
    assert_int_equal(crpfb_workspace_size(&cfg), FE_BYTES);
    assert_int_equal(crpfb_workspace_layout(&cfg, seg), CRPFB_OK);
    assert_string_equal(seg[CRPFB_SEG_FRONT_END].name, "front_end");
    assert_int_equal(seg[CRPFB_SEG_FRONT_END].bytes, 2 * 512 * sizeof(crpfb_real));
}

/* Pseudo-random samples of a chirp in noise, with per-sample gains far apart. */
static void fill(crpfb_real *out, crpfb_real *scaled)
{
    uint32_t x = 12345u;
    size_t i;
    for (i = 0; i < 512; i++) {
        double t = (double)i / 512.0, ph = 6.2831853 * (12.0 * t + 20.0 * t * t), u, v, g;
        x = x * 1664525u + 1013904223u;
        u = (double)(x >> 8) / 16777216.0 - 0.5;
        x = x * 1664525u + 1013904223u;
        v = (double)(x >> 8) / 16777216.0 - 0.5;
        g = exp(6.0 * ((double)((x >> 4) & 0xffu) / 255.0 - 0.5)); /* 0.05 .. 20 */
        out[2 * i] = (crpfb_real)(0.5 * cos(ph) + u);
        out[2 * i + 1] = (crpfb_real)(0.5 * sin(ph) + v);
        scaled[2 * i] = (crpfb_real)(g * out[2 * i]);
        scaled[2 * i + 1] = (crpfb_real)(g * out[2 * i + 1]);
    }
}

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

static void test_known_answers(void **state)
{
    const double eps = sizeof(crpfb_real) == 4 ? 2e-5 : 1e-12;
    crpfb_config cfg;
    crpfb_detector a, b;
    crpfb_result ra, rb;
    size_t i;
    (void)state;
    fill(z, zs);
    /* s = 0.5 keeps the phase alone: per-sample gains change nothing */
    small_sim2(&cfg, 0.5);
    assert_int_equal(crpfb_test_init(&a, &cfg, ws_a, sizeof ws_a, NULL), CRPFB_OK);
    assert_int_equal(crpfb_process(&a, z, 512, &ra), CRPFB_OK);
    assert_int_equal(crpfb_process(&a, zs, 512, &rb), CRPFB_OK);
    assert_true(rel(rb.metric, ra.metric) < eps);
    assert_int_equal(ra.winner[0], rb.winner[0]);
    /* on unit-modulus samples s = 0.5 is the identity: the paper's metric */
    for (i = 0; i < 512; i++) {
        double m = sqrt((double)z[2 * i] * z[2 * i] + (double)z[2 * i + 1] * z[2 * i + 1]);
        zs[2 * i] = (crpfb_real)(z[2 * i] / m);
        zs[2 * i + 1] = (crpfb_real)(z[2 * i + 1] / m);
    }
    small_sim2(&cfg, 0.0);
    assert_int_equal(crpfb_test_init(&b, &cfg, ws_b, sizeof ws_b, NULL), CRPFB_OK);
    assert_int_equal(crpfb_process(&a, zs, 512, &ra), CRPFB_OK);
    assert_int_equal(crpfb_process(&b, zs, 512, &rb), CRPFB_OK);
    assert_true(rel(ra.metric, rb.metric) < eps);
    /* the window is not written; a global scale leaves s = 0.75 unchanged */
    small_sim2(&cfg, 0.75);
    assert_int_equal(crpfb_test_init(&a, &cfg, ws_a, sizeof ws_a, NULL), CRPFB_OK);
    fill(z, zs);
    for (i = 0; i < 1024; i++)
        zs[i] = z[i];
    assert_int_equal(crpfb_process(&a, z, 512, &ra), CRPFB_OK);
    assert_memory_equal(z, zs, sizeof z);
    for (i = 0; i < 1024; i++)
        zs[i] = (crpfb_real)(1e4 * (double)z[i]);
    assert_int_equal(crpfb_process(&a, zs, 512, &rb), CRPFB_OK);
    assert_true(rel(rb.metric, ra.metric) < 10 * eps);
    /* an all-zero window: no phase anywhere, metric 0 */
    memset(z, 0, sizeof z);
    assert_int_equal(crpfb_process(&a, z, 512, &ra), CRPFB_OK);
    assert_true(ra.metric == 0.0);
    /* bad samples are refused before the front end sees them */
    z[7] = (crpfb_real)NAN;
    assert_int_equal(crpfb_process(&a, z, 512, &ra), CRPFB_E_NONFINITE_INPUT);
}

/* The smallest subnormal as the only sample (found by fuzz_process): its
 * |z|^(2s-2) z was stored as a subnormal real before the scaling and lost
 * its digits, so the window's power came out 0.6 % off. One sample of unit
 * power after the front end: the metric is 1. */
static void test_subnormal_sample(void **state)
{
    static unsigned char ws_one[1u << 14] __attribute__((aligned(64)));
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    crpfb_real one[2];
    (void)state;
    crpfb_config_sim2(&cfg);
    cfg.samples_per_sub = 1;
    cfg.subs_per_block = 1;
    cfg.filters = 4;
    cfg.front_end.shape = 0.9765625;
    assert_true(crpfb_workspace_size(&cfg) <= sizeof ws_one);
    assert_int_equal(crpfb_test_init(&det, &cfg, ws_one, sizeof ws_one, NULL), CRPFB_OK);
    one[0] = sizeof(crpfb_real) == 4 ? (crpfb_real)-0x1p-149 : (crpfb_real)-0x1p-1074;
    one[1] = 0;
    assert_true(one[0] != 0);
    assert_int_equal(crpfb_process(&det, one, 1, &res), CRPFB_OK);
    assert_true(fabs(res.metric - 1.0) < 1e-5);
}

/* The library's own functions (src/model/model.h): the rank order is
 * checked on its own against a comparison sort here. */
double crpfb__front_end_shape_estimate(const crpfb_real *z, size_t n, int real_input,
                                       double *key);
void crpfb__front_end_ranked(double shape, const crpfb_real *z, size_t n, int real_input,
                             const double *key, uint32_t *order, crpfb_real *out);

static const double *rank_keys;

static int by_key_then_index(const void *a, const void *b)
{
    const uint32_t i = *(const uint32_t *)a, j = *(const uint32_t *)b;
    if (rank_keys[i] != rank_keys[j])
        return rank_keys[i] < rank_keys[j] ? -1 : 1;
    return i < j ? -1 : 1;
}

/* The ranked front end at s = 1 gives the sample of rank k (by log |z|^2,
 * ties by index) the amplitude sqrt(-log(1 - (k + 1/2) / used)), increasing
 * in k: so the amplitudes give the order back. Windows with many equal
 * moduli (ties; equal keys whose floats are equal too), moduli 1e-30 .. 1e30
 * apart, near-equal keys that only the double tells apart, and zeros (no
 * rank), above and below the radix sort's 256 entries. */
static void test_rank_order(void **state)
{
    static crpfb_real w[2 * 1024], out[2 * 1024];
    static double key[1024];
    static uint32_t order[1024], want[1024];
    static const size_t sizes[] = {512, 1024, 300, 255, 100, 7};
    size_t c, i, k;
    (void)state;
    for (c = 0; c < 3 * sizeof sizes / sizeof sizes[0]; c++) {
        const size_t n = sizes[c / 3];
        uint32_t x = 99u + (uint32_t)c, used = 0;
        double power = 0, scale;
        for (i = 0; i < n; i++) {
            x = x * 1664525u + 1013904223u;
            if (c % 3 == 0) { /* components from {-2, .., 2}: many equal moduli */
                w[2 * i] = (crpfb_real)((int)(x >> 29) % 5 - 2);
                w[2 * i + 1] = (crpfb_real)((int)(x >> 26 & 7u) % 5 - 2);
            } else if (c % 3 == 1) { /* far apart in scale */
                const double g = pow(10.0, (double)(x >> 20 & 63u) - 30.0);
                w[2 * i] = (crpfb_real)(g * ((double)(x >> 8 & 0xfffu) / 4096.0 - 0.5));
                w[2 * i + 1] = (crpfb_real)(g * 0.25);
            } else { /* 2^15 (1 + a few ulps): keys near 20.8, nearer than a float's step there */
                const double ulp = sizeof(crpfb_real) == 4 ? 0x1p-23 : 0x1p-52;
                w[2 * i] = (crpfb_real)(32768.0 * (1.0 + (double)(x >> 29) * ulp));
                w[2 * i + 1] = 0;
            }
        }
        (void)crpfb__front_end_shape_estimate(w, n, 0, key);
        for (i = 0; i < n; i++)
            if (key[i] > -HUGE_VAL)
                want[used++] = (uint32_t)i;
        rank_keys = key;
        qsort(want, used, sizeof want[0], by_key_then_index);
        crpfb__front_end_ranked(1.0, w, n, 0, key, order, out);
        for (k = 0; k < used; k++) {
            const double q = sqrt(-log1p(-((double)k + 0.5) / (double)used));
            power += q * q;
        }
        scale = sqrt((double)n / power);
        for (i = 0; i < n; i++)
            if (!(key[i] > -HUGE_VAL))
                assert_true(out[2 * i] == 0 && out[2 * i + 1] == 0);
        for (k = 0; k < used; k++) {
            const uint32_t j = want[k];
            const double q = scale * sqrt(-log1p(-((double)k + 0.5) / (double)used));
            const double a = sqrt((double)out[2 * j] * out[2 * j] + (double)out[2 * j + 1] * out[2 * j + 1]);
            if (fabs(a - q) > 1e-5 * q)
                fail_msg("window %zu (n %zu): rank %zu is sample %u, amplitude %.9g, want %.9g", c, n, k,
                         (unsigned)j, a, q);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_workspace),
        cmocka_unit_test(test_known_answers),
        cmocka_unit_test(test_subnormal_sample),
        cmocka_unit_test(test_known_power),
        cmocka_unit_test(test_rank_order),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
