/*
 * test_bank.c - the bank and the detector against properties the
 * specification states: a noiseless chirp on a filter's trajectory is found
 * by that filter with zero cost, Psi = Sum ||z_k||^2 - C_cum, determinism,
 * the priors' ranges, the CRPF with resampling, the IF curve.
 */
#include "test_common.h"

#define MAXW 4096

static double ws[1 << 17];
static crpfb_real z[2 * MAXW], curve[MAXW];
static crpfb_real freq[64], chirp[64];

static void noise(crpfb_real *x, size_t n, uint32_t stream, double sd)
{
    size_t i;
    for (i = 0; i < n; i++) {
        uint32_t w[4];
        crpfb_rng_draw(NULL, 4242, (uint32_t)i, stream, 0, 0, 3, w);
        x[2 * i] = (crpfb_real)(sd * crpfb_rng_normal(w[0], w[1]));
        x[2 * i + 1] = (crpfb_real)(sd * crpfb_rng_normal(w[2], w[3]));
    }
}

/* z += amplitude * piecewise LFM following (freq, chirp) of block p */
static void add_track(const crpfb_config *cfg, uint32_t p, double amp)
{
    uint32_t k, n, K = cfg->subs_per_block, L = cfg->samples_per_sub;
    for (k = 0; k < K; k++)
        for (n = 0; n < L; n++) {
            double tau = n / cfg->sample_rate;
            double ph = 2 * M_PI * (freq[k] * tau + chirp[k] * tau * tau / 2) + 0.1 * k;
            size_t i = ((size_t)p * K + k) * L + n;
            z[2 * i] += (crpfb_real)(amp * cos(ph));
            z[2 * i + 1] += (crpfb_real)(amp * sin(ph));
        }
}

static double window_energy(const crpfb_config *cfg, uint32_t p)
{
    size_t n = (size_t)cfg->subs_per_block * cfg->samples_per_sub, i;
    const crpfb_real *zb = z + 2 * (size_t)p * n;
    double e = 0;
    for (i = 0; i < 2 * n; i++)
        e += (double)zb[i] * zb[i];
    return e;
}

static void small_sim2(crpfb_config *cfg)
{
    crpfb_config_sim2(cfg);
    cfg->filters = 300;
}

static void test_bank_contains_truth_selects_it(void **state)
{
    static const uint32_t picks[] = {0, 17, 150, 299};
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    const crpfb_real *costs;
    size_t i, n;
    (void)state;
    small_sim2(&cfg);
    n = crpfb_window_length(&cfg);
    assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    for (i = 0; i < sizeof picks / sizeof picks[0]; i++) {
        uint32_t k;
        double e;
        memset(z, 0, sizeof z);
        assert_int_equal(crpfb_filter_trajectory(&det, 0, picks[i], freq, chirp), CRPFB_OK);
        add_track(&cfg, 0, 0.5);
        e = window_energy(&cfg, 0);
        assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
        assert_int_equal(res.winner[0], picks[i]);
        assert_int_equal(crpfb_filter_costs(&det, 0, &costs), CRPFB_OK);
        /* the true trajectory's local metric is ||z_k||^2: zero cost */
        for (k = 0; k < cfg.subs_per_block; k++) {
            assert_close(res.local[k], 0.25 * cfg.samples_per_sub, 1e-4);
            assert_close(res.freq[k], freq[k], 1e-6);
            assert_close(res.chirp[k], chirp[k], 1e-6);
        }
        assert_true(fabs(costs[picks[i]]) < 1e-4 * e);
        assert_close(res.metric, e, 1e-4);
    }
}

static void test_metric_identity_in_noise(void **state)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    const crpfb_real *costs;
    size_t n;
    double e, psi_from_local = 0, cum = 0;
    uint32_t k, m;
    (void)state;
    small_sim2(&cfg);
    n = crpfb_window_length(&cfg);
    assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    noise(z, n, 1, 1.0);
    e = window_energy(&cfg, 0);
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    assert_int_equal(crpfb_filter_costs(&det, 0, &costs), CRPFB_OK);
    for (k = 0; k < cfg.subs_per_block; k++) {
        psi_from_local += res.local[k];
        cum += res.dcost[k];
        assert_true(res.dcost[k] > -1e-4 * e); /* Cauchy-Schwarz: Delta C >= 0 */
    }
    /* Psi = Sum ||z_k||^2 - C_cum of the winner, which has the least cost */
    assert_close(res.metric, psi_from_local, 1e-12);
    assert_close(res.metric, e - costs[res.winner[0]], 1e-5);
    assert_close(cum, costs[res.winner[0]], 1e-5);
    for (m = 0; m < cfg.filters; m++)
        assert_true(costs[m] >= costs[res.winner[0]]);
    /* decision against a settable threshold */
    assert_int_equal(res.detected, 0); /* +inf by default */
    assert_int_equal(crpfb_set_threshold(&det, res.metric - 1), CRPFB_OK);
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    assert_int_equal(res.detected, 1);
    assert_int_equal(crpfb_set_threshold(&det, res.metric), CRPFB_OK);
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    assert_int_equal(res.detected, 0); /* strictly greater */
}

static void test_seed_determines_bank(void **state)
{
    static double ws2[1 << 15];
    static crpfb_real copy[4096];
    crpfb_config cfg;
    crpfb_detector a, b;
    crpfb_result ra, rb;
    const crpfb_real *ca, *cb;
    size_t n;
    (void)state;
    small_sim2(&cfg);
    n = crpfb_window_length(&cfg);
    noise(z, n, 2, 1.0);
    assert_int_equal(crpfb_init(&a, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    assert_int_equal(crpfb_init(&b, &cfg, ws2, sizeof ws2, NULL), CRPFB_OK);
    assert_int_equal(crpfb_process(&a, z, n, &ra), CRPFB_OK);
    assert_int_equal(crpfb_process(&b, z, n, &rb), CRPFB_OK);
    crpfb_filter_costs(&a, 0, &ca);
    crpfb_filter_costs(&b, 0, &cb);
    assert_memory_equal(ca, cb, cfg.filters * sizeof(crpfb_real));
    assert_true(ra.metric == rb.metric);
    memcpy(copy, ca, cfg.filters * sizeof(crpfb_real));
    cfg.seed = 2;
    assert_int_equal(crpfb_init(&b, &cfg, ws2, sizeof ws2, NULL), CRPFB_OK);
    assert_int_equal(crpfb_process(&b, z, n, &rb), CRPFB_OK);
    crpfb_filter_costs(&b, 0, &cb);
    assert_memory_not_equal(copy, cb, cfg.filters * sizeof(crpfb_real));
    /* the same window twice gives the same result (no hidden state) */
    assert_int_equal(crpfb_process(&a, z, n, &ra), CRPFB_OK);
    crpfb_filter_costs(&a, 0, &ca);
    assert_memory_equal(copy, ca, cfg.filters * sizeof(crpfb_real));
}

static void check_prior(int prior, uint32_t K, uint32_t P, double f_a, double f_b, double c_a,
                        double c_b)
{
    crpfb_config cfg;
    crpfb_detector det;
    uint32_t m, p;
    double T;
    double lo_seen = 1e30, hi_seen = -1e30, f_lo = 1e30, f_hi = -1e30;
    crpfb_config_sim2(&cfg);
    cfg.prior = prior;
    cfg.subs_per_block = K;
    cfg.blocks = P;
    cfg.filters = 4000;
    cfg.f_min = f_a;
    cfg.f_max = f_b;
    cfg.c_min = c_a;
    cfg.c_max = c_b;
    T = K * cfg.samples_per_sub / cfg.sample_rate;
    assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    for (p = 0; p < P; p++)
        for (m = 0; m < cfg.filters; m++) {
            double f0, c0, lo = c_a, hi = c_b;
            assert_int_equal(crpfb_filter_trajectory(&det, p, m, freq, chirp), CRPFB_OK);
            f0 = freq[0];
            c0 = chirp[0];
            assert_true(f0 >= f_a && f0 <= f_b);
            if (prior == CRPFB_PRIOR_COND2 || prior == CRPFB_PRIOR_COND3) {
                /* paper eq. 8: the line f0 + c0 t stays in the field of view */
                lo = fmax((f_a - f0) / T, c_a);
                hi = fmin((f_b - f0) / T, c_b);
            }
            if (!(c0 >= lo - 1e-4 * fabs(lo) - 1e-6 && c0 <= hi + 1e-4 * fabs(hi) + 1e-6))
                fail_msg("prior %d block %u filter %u: c0 %g outside [%g, %g]", prior, p, m, c0,
                         lo, hi);
            lo_seen = fmin(lo_seen, c0);
            hi_seen = fmax(hi_seen, c0);
            f_lo = fmin(f_lo, f0);
            f_hi = fmax(f_hi, f0);
        }
    /* the draws fill their ranges */
    assert_true(f_lo < f_a + 0.01 * (f_b - f_a) && f_hi > f_b - 0.01 * (f_b - f_a));
    if (prior == CRPFB_PRIOR_COND1 || prior == CRPFB_PRIOR_FULL)
        assert_true(lo_seen < c_a + 0.01 * (c_b - c_a) && hi_seen > c_b - 0.01 * (c_b - c_a));
    else { /* widest chirps come from f0 at the edges of the field of view */
        double lo_b = fmax(-(f_b - f_a) / T, c_a), hi_b = fmin((f_b - f_a) / T, c_b);
        assert_true(lo_seen < lo_b + 0.1 * (hi_b - lo_b) && hi_seen > hi_b - 0.1 * (hi_b - lo_b));
    }
}

static void test_prior_ranges(void **state)
{
    (void)state;
    check_prior(CRPFB_PRIOR_FULL, 16, 1, -80, 80, -120, 120);
    check_prior(CRPFB_PRIOR_COND1, 8, 1, -80, 80, -120, 120);
    check_prior(CRPFB_PRIOR_COND2, 16, 1, -80, 80, -120, 120);
    check_prior(CRPFB_PRIOR_COND2, 16, 1, -80, 80, -1000, 1000); /* line range binds */
    check_prior(CRPFB_PRIOR_COND3, 4, 4, -40, 40, -260, 260);
    check_prior(CRPFB_PRIOR_COND3, 4, 4, 10, 30, -50, 0);
}

/* CRPF-detector: one filter, many particles, resampling. */
static void test_crpf_tracks_strong_chirp(void **state)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res, res2;
    size_t n, i;
    uint32_t k;
    double e;
    (void)state;
    crpfb_config_sim2(&cfg);
    cfg.filters = 1;
    cfg.particles = 200;
    cfg.prior = CRPFB_PRIOR_FULL;
    n = crpfb_window_length(&cfg);
    /* a constant-chirp line, 0 dB per sample, in noise */
    for (k = 0; k < cfg.subs_per_block; k++) {
        double t0 = k * cfg.samples_per_sub / cfg.sample_rate;
        freq[k] = (crpfb_real)(-30 + 40 * t0);
        chirp[k] = 40;
    }
    noise(z, n, 3, sqrt(0.5));
    add_track(&cfg, 0, 1.0);
    e = window_energy(&cfg, 0);
    assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    assert_int_equal(res.winner[0], 0);
    /* the estimate follows the line within a couple of Hz after a few steps */
    for (k = 4; k < cfg.subs_per_block; k++)
        if (fabs(res.freq[k] - freq[k]) > 3.0)
            fail_msg("step %u: f %.2f vs true %.2f", k, (double)res.freq[k], (double)freq[k]);
    /* most of the signal energy (half of e) is captured */
    assert_true(res.metric > 0.4 * e);
    /* deterministic; IF curve is f_k + c_k tau */
    assert_int_equal(crpfb_process(&det, z, n, &res2), CRPFB_OK);
    assert_true(res.metric == res2.metric);
    assert_int_equal(crpfb_track_ifreq(&det, &res, curve, n), CRPFB_OK);
    for (i = 0; i < n; i++) {
        size_t kk = i / cfg.samples_per_sub, j = i % cfg.samples_per_sub;
        assert_close(curve[i], res.freq[kk] + res.chirp[kk] * (j / cfg.sample_rate), 1e-6);
    }
}

/* Condition 3: P independent banks, Psi summed over blocks. */
static void test_blocks_are_independent_banks(void **state)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    uint32_t p, k, target[4] = {5, 99, 0, 42};
    size_t n;
    double psi = 0;
    (void)state;
    crpfb_config_sim3(&cfg);
    cfg.filters = 100;
    n = crpfb_window_length(&cfg);
    assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    noise(z, n, 4, 0.1);
    for (p = 0; p < cfg.blocks; p++) {
        assert_int_equal(crpfb_filter_trajectory(&det, p, target[p], freq, chirp), CRPFB_OK);
        add_track(&cfg, p, 1.0);
    }
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    for (p = 0; p < cfg.blocks; p++) {
        assert_int_equal(res.winner[p], target[p]);
        for (k = 0; k < cfg.subs_per_block; k++)
            psi += res.local[p * cfg.subs_per_block + k];
    }
    assert_close(res.metric, psi, 1e-12);
    /* block p's trajectories differ from block 0's */
    {
        crpfb_real f0[4], c0[4], f1[4], c1[4];
        crpfb_filter_trajectory(&det, 0, 7, f0, c0);
        crpfb_filter_trajectory(&det, 1, 7, f1, c1);
        assert_true(f0[0] != f1[0]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bank_contains_truth_selects_it),
        cmocka_unit_test(test_metric_identity_in_noise),
        cmocka_unit_test(test_seed_determines_bank),
        cmocka_unit_test(test_prior_ranges),
        cmocka_unit_test(test_crpf_tracks_strong_chirp),
        cmocka_unit_test(test_blocks_are_independent_banks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
