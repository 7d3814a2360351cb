/*
 * test_lfm.c - accuracy of the LFM correlation kernel.
 *
 * A bank of one filter exposes the kernel through the public API: its local
 * metric |<z_k, h(f_k, c_k)>|^2 per subinterval is compared with the same
 * sum computed in double with sin/cos per sample, for L up to 256 (so the
 * phase recurrence is re-anchored several times).
 */
#include "test_common.h"

#define MAX_L 256
#define K 6

static double ws[65536];
static crpfb_real z[2 * MAX_L * K];
static crpfb_real freq[K], chirp[K];

/* |<z, h>|^2 in double, h_n = exp(j 2 pi (f tau + c tau^2 / 2)) / sqrt(L) */
static double corr_ref(const crpfb_real *zk, unsigned L, double fs, double f, double c)
{
    double ar = 0, ai = 0;
    unsigned n;
    for (n = 0; n < L; n++) {
        double tau = n / fs, ph = 2 * M_PI * (f * tau + c * tau * tau / 2);
        double hr = cos(ph) / sqrt((double)L), hi = sin(ph) / sqrt((double)L);
        ar += zk[2 * n] * hr + zk[2 * n + 1] * hi;
        ai += zk[2 * n + 1] * hr - zk[2 * n] * hi;
    }
    return ar * ar + ai * ai;
}

static double energy(const crpfb_real *zk, unsigned L)
{
    double e = 0;
    unsigned n;
    for (n = 0; n < 2 * L; n++)
        e += (double)zk[n] * zk[n];
    return e;
}

/* uniform in [-1, 1) from the library's generator, a fixed stream for the test */
static double u11(uint32_t i, uint32_t j)
{
    uint32_t w[4];
    crpfb_rng_draw(NULL, 99, i, j, 0, 0, 3, w);
    return 2.0 * crpfb_rng_uniform(w[0]) - 1.0;
}

static void check_L(unsigned L, double detune, double noise, double tol)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    unsigned k, n;
    crpfb_config_sim2(&cfg);
    cfg.samples_per_sub = L;
    cfg.subs_per_block = K;
    cfg.filters = 1;
    cfg.prior = CRPFB_PRIOR_COND1;
    cfg.c_min = -260;
    cfg.c_max = 260;
    cfg.sigma_v = 40;
    cfg.seed = 1000 + L;
    assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    assert_int_equal(crpfb_filter_trajectory(&det, 0, 0, freq, chirp), CRPFB_OK);
    /* a chirp near the filter's trajectory (detune Hz off) plus noise */
    for (k = 0; k < K; k++)
        for (n = 0; n < L; n++) {
            double tau = n / cfg.sample_rate;
            double ph = 2 * M_PI * ((freq[k] + detune) * tau + chirp[k] * tau * tau / 2);
            size_t i = (size_t)k * L + n;
            z[2 * i] = (crpfb_real)(cos(ph) + noise * u11((uint32_t)i, 0));
            z[2 * i + 1] = (crpfb_real)(sin(ph) + noise * u11((uint32_t)i, 1));
        }
    assert_int_equal(crpfb_process(&det, z, (size_t)K * L, &res), CRPFB_OK);
    for (k = 0; k < K; k++) {
        const crpfb_real *zk = z + 2 * (size_t)k * L;
        double ref = corr_ref(zk, L, cfg.sample_rate, res.freq[k], res.chirp[k]);
        double e = energy(zk, L);
        /* relative to the metric, floored at a small part of the energy
         * (a metric near zero has no meaningful relative error) */
        double scale = ref > 1e-3 * e ? ref : 1e-3 * e;
        if (fabs(res.local[k] - ref) > tol * scale)
            fail_msg("L=%u k=%u: float %.9g vs double %.9g (rel %.3g)", L, k, (double)res.local[k],
                     ref, fabs(res.local[k] - ref) / scale);
        assert_close(res.freq[k], freq[k], 1e-6);
    }
}

static void test_matched_chirp_all_lengths(void **state)
{
    static const unsigned Ls[] = {1, 2, 7, 8, 31, 32, 33, 63, 64, 65, 100, 128, 200, 255, 256};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof Ls / sizeof Ls[0]; i++)
        check_L(Ls[i], 0.0, 0.0, 1e-4);
}

static void test_detuned_chirp_in_noise(void **state)
{
    static const unsigned Ls[] = {16, 32, 64, 96, 256};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof Ls / sizeof Ls[0]; i++) {
        check_L(Ls[i], 0.7, 1.0, 1e-4);
        check_L(Ls[i], 3.1, 2.0, 1e-4);
    }
}

/* A noiseless chirp on the filter's trajectory: the metric is ||z_k||^2. */
static void test_matched_metric_is_energy(void **state)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    unsigned k, n, L = 32;
    (void)state;
    crpfb_config_sim2(&cfg);
    cfg.filters = 1;
    cfg.subs_per_block = K;
    assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    assert_int_equal(crpfb_filter_trajectory(&det, 0, 0, freq, chirp), CRPFB_OK);
    for (k = 0; k < K; k++)
        for (n = 0; n < L; n++) {
            double tau = n / cfg.sample_rate;
            double ph = 2 * M_PI * (freq[k] * tau + chirp[k] * tau * tau / 2) + 0.3 * k;
            z[2 * (k * L + n)] = (crpfb_real)(0.25 * cos(ph));
            z[2 * (k * L + n) + 1] = (crpfb_real)(0.25 * sin(ph));
        }
    assert_int_equal(crpfb_process(&det, z, (size_t)K * L, &res), CRPFB_OK);
    for (k = 0; k < K; k++)
        assert_close(res.local[k], 0.0625 * L, 1e-4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_matched_chirp_all_lengths),
        cmocka_unit_test(test_detuned_chirp_in_noise),
        cmocka_unit_test(test_matched_metric_is_energy),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
