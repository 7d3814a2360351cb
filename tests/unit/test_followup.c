/* test_followup.c - the follow-up's configuration, workspace and refusals
 * (its statistic is checked against the numpy reference model in
 * tests/python/test_followup.py). */
#include "test_common.h"

#define BP_BYTES                                                                   \
    (CRPFB_WORKSPACE_BYTES(2000, 1, 16, 1) + CRPFB_FOLLOWUP_BYTES(8, 16, 32, 1) +   \
     CRPFB_FOLLOWUP_SEARCH_BYTES(8, 16, 32, 3, 1, 4, 4) +                           \
     CRPFB_FRONT_END_BYTES(16, 32, 1))
static unsigned char ws[BP_BYTES] __attribute__((aligned(64)));
static crpfb_real z[2 * 512];

static void test_preset_and_workspace(void **state)
{
    crpfb_config cfg, s2;
    crpfb_detector det;
    crpfb_result a, b;
    size_t i;
    (void)state;
    crpfb_config_beyond_paper(&cfg);
    crpfb_config_sim2(&s2);
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    assert_int_equal(s2.followup.candidates, 0);
    assert_true(cfg.followup.candidates > 0 && cfg.filters == s2.filters);
    assert_int_equal(crpfb_workspace_size(&s2), CRPFB_WORKSPACE_BYTES(2000, 1, 16, 1));
    assert_int_equal(crpfb_workspace_size(&cfg),
                     CRPFB_WORKSPACE_BYTES(cfg.filters, 1, 16, 1) +
                         CRPFB_FOLLOWUP_BYTES(cfg.followup.candidates, 16, 32, 1) + /* whole: S = 1 */
                         CRPFB_FOLLOWUP_SEARCH_BYTES(cfg.followup.candidates, 16, 32, cfg.followup.levels,
                                                     cfg.followup.whole, cfg.followup.freq_cells,
                                                     cfg.followup.chirp_cells) +
                         CRPFB_FRONT_END_BYTES(16, 32, 1));
    assert_true(crpfb_workspace_size(&cfg) <= sizeof ws);
    assert_int_equal(crpfb_init(&det, &cfg, ws, crpfb_workspace_size(&cfg) - 1, NULL),
                     CRPFB_E_WORKSPACE_SMALL);
    assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    for (i = 0; i < 512; i++) { /* a chirp, so that the statistic is not trivial */
        double t = (double)i / 512.0, ph = 6.2831853 * (10.0 * t + 15.0 * t * t);
        z[2 * i] = (crpfb_real)cos(ph);
        z[2 * i + 1] = (crpfb_real)sin(ph);
    }
    assert_int_equal(crpfb_process(&det, z, 512, &a), CRPFB_OK);
    assert_int_equal(crpfb_process(&det, z, 512, &b), CRPFB_OK);
    assert_true(a.metric == b.metric);
    /* a noiseless chirp: three levels of coherent spans (2 x 256, 4 x 128 and
     * 8 x 64 samples) and the whole block, each at most the chirp's energy
     * 512, plus the bank's Psi (at most 512 too) */
    assert_true(cfg.followup.whole == 1 && cfg.followup.levels == 3 && cfg.followup.bank_weight == 1.0);
    assert_true(a.metric > 2200.0 && a.metric <= 5.0 * 512.0 + 1.0);
}

static void test_refusals(void **state)
{
    crpfb_config cfg;
    (void)state;
    crpfb_config_beyond_paper(&cfg);
    cfg.followup.spans = 0;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    cfg.followup.spans = 5; /* does not divide 16 */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    cfg.followup.spans = 1u << 25; /* 2^25 << 7 must not wrap to a divisor 0 */
    cfg.followup.levels = 8;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    cfg.followup.spans = 2;
    cfg.followup.levels = 9;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    cfg.followup.levels = 4; /* 2, 4, 8, 16 spans of a 16-subinterval block */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    cfg.followup.levels = 5;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    crpfb_config_beyond_paper(&cfg);
    cfg.followup.candidates = CRPFB_FOLLOWUP_MAX + 1;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    crpfb_config_beyond_paper(&cfg);
    cfg.filters = 3;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    crpfb_config_beyond_paper(&cfg);
    cfg.followup.keep = cfg.followup.candidates + 1; /* more kept than scored */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    cfg.followup.keep = cfg.followup.candidates;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    crpfb_config_beyond_paper(&cfg);
    cfg.particles = 2;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    crpfb_config_beyond_paper(&cfg);
    cfg.followup.chirp_cells = 1025;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
    crpfb_config_beyond_paper(&cfg);
    cfg.followup.whole = 2;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    cfg.followup.whole = 1; /* the span buffer holds the whole block */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    cfg.front_end.shape = 0.0;
    assert_int_equal(crpfb_workspace_size(&cfg),
                     CRPFB_WORKSPACE_BYTES(cfg.filters, 1, 16, 1) +
                         CRPFB_FOLLOWUP_BYTES(cfg.followup.candidates, 16, 32, 1) +
                         CRPFB_FOLLOWUP_SEARCH_BYTES(cfg.followup.candidates, 16, 32, cfg.followup.levels,
                                                     cfg.followup.whole, cfg.followup.freq_cells,
                                                     cfg.followup.chirp_cells));
    /* off: the other fields are not looked at */
    cfg.followup.candidates = 0;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    assert_string_equal(crpfb_status_str(CRPFB_E_FOLLOWUP), "CRPFB_E_FOLLOWUP");
}

/* The track is the best candidate's refined model: on a noiseless chirp
 * (IF 10 + 30 t Hz) it follows the IF within a Hz, closer than the bank
 * winner's trajectory, and the local metrics and cost increments
 * are those of the track (computed here in double). */
static void test_track_is_refined(void **state)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    static crpfb_real curve[512], fk[16], ck[16];
    const crpfb_real *costs;
    double se = 0, se_bank = 0;
    uint32_t k, n, bank = 0, m;
    size_t i;
    (void)state;
    crpfb_config_beyond_paper(&cfg);
    cfg.front_end.shape = 0.0; /* the window as given: local metrics checked on it */
    assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    for (i = 0; i < 512; i++) {
        double t = (double)i / 512.0, ph = 6.283185307179586 * (10.0 * t + 15.0 * t * t);
        z[2 * i] = (crpfb_real)cos(ph);
        z[2 * i + 1] = (crpfb_real)sin(ph);
    }
    assert_int_equal(crpfb_process(&det, z, 512, &res), CRPFB_OK);
    assert_int_equal(crpfb_track_ifreq(&det, &res, curve, 512), CRPFB_OK);
    assert_int_equal(crpfb_filter_costs(&det, 0, &costs), CRPFB_OK);
    for (m = 1; m < cfg.filters; m++)
        if (costs[m] < costs[bank])
            bank = m;
    assert_int_equal(crpfb_filter_trajectory(&det, 0, bank, fk, ck), CRPFB_OK);
    for (k = 0; k < 16; k++) {
        double re = 0, im = 0, e = 0;
        for (n = 0; n < 32; n++) {
            const double tau = (double)n / 512.0, t = (double)(32 * k + n) / 512.0;
            const double ph = 6.283185307179586 * ((double)res.freq[k] * tau +
                                                   0.5 * (double)res.chirp[k] * tau * tau);
            const double zr = z[2 * (32 * k + n)], zi = z[2 * (32 * k + n) + 1];
            const double fb = (double)fk[k] + (double)ck[k] * tau - (10.0 + 30.0 * t);
            re += zr * cos(ph) + zi * sin(ph); /* z conj(h) */
            im += zi * cos(ph) - zr * sin(ph);
            e += zr * zr + zi * zi;
            se += ((double)curve[32 * k + n] - (10.0 + 30.0 * t)) *
                  ((double)curve[32 * k + n] - (10.0 + 30.0 * t));
            se_bank += fb * fb;
        }
        assert_float_equal(res.local[k], (re * re + im * im) / 32.0, 2e-3);
        assert_float_equal(res.dcost[k], e - res.local[k], 2e-3);
    }
    /* within the grid's resolution (0.59 Hz RMS measured; the cubic's
     * curvature comes from the half-second spans' slopes, in steps of
     * 4 Hz/s), and closer than the bank winner (0.87 Hz on this clean
     * chirp; in noise the gap is wide: tests/python/test_followup.py) */
    assert_true(sqrt(se / 512.0) < 1.0);
    assert_true(se < se_bank);
    /* the winner is a candidate: among the followup.candidates least costs */
    n = 0;
    for (m = 0; m < cfg.filters; m++)
        n += costs[m] < costs[res.winner[0]];
    assert_true(n < cfg.followup.candidates);
}

/* Threads take whole candidates: the statistic does not depend on their count. */
static void threads_same_bits(uint32_t keep)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    static crpfb_real first_freq[16];
    double first = 0;
    uint32_t x = 777u, first_winner = 0;
    unsigned t;
    size_t i;
    crpfb_config_beyond_paper(&cfg);
    cfg.followup.keep = keep; /* 0: every candidate in full; 2: pruned after the first level */
    assert_int_equal(crpfb_test_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
    for (i = 0; i < 512; i++) { /* a weak chirp in uniform noise */
        double ph = 6.2831853 * (-20.0 * i / 512.0 + 30.0 * (i / 512.0) * (i / 512.0));
        x = x * 1664525u + 1013904223u;
        z[2 * i] = (crpfb_real)(0.4 * cos(ph) + (double)(x >> 8) / 8388608.0 - 1.0);
        x = x * 1664525u + 1013904223u;
        z[2 * i + 1] = (crpfb_real)(0.4 * sin(ph) + (double)(x >> 8) / 8388608.0 - 1.0);
    }
    for (t = 1; t <= CRPFB_MAX_THREADS; t++) {
        assert_int_equal(crpfb_set_threads(&det, t), CRPFB_OK);
        assert_int_equal(crpfb_process(&det, z, 512, &res), CRPFB_OK);
        if (t == 1) {
            first = res.metric;
            first_winner = res.winner[0];
            memcpy(first_freq, res.freq, sizeof first_freq);
        }
        assert_true(res.metric == first);
        assert_true(res.winner[0] == first_winner); /* and so is the track */
        assert_memory_equal(res.freq, first_freq, sizeof first_freq);
    }
    assert_true(first > 0.0);
}

static void test_threads_same_bits(void **state)
{
    (void)state;
    threads_same_bits(0);
    threads_same_bits(1); /* (its second pass on the calling thread) */
    threads_same_bits(2);
}

/* Spans of one or two samples (K7: the quadratic fit was singular, NaN
 * phases) and grid steps beyond the real type (K8: refused). */
static void test_degenerate_spans(void **state)
{
    static unsigned char small[1u << 16] __attribute__((aligned(64)));
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    uint32_t L;
    size_t i;
    (void)state;
    for (L = 1; L <= 2; L++) {
        crpfb_config_sim2(&cfg);
        cfg.samples_per_sub = L;
        cfg.subs_per_block = 2;
        cfg.filters = 8;
        cfg.followup.candidates = 2;
        cfg.followup.spans = 1; /* one span of 2 L samples, then 2 spans of L */
        cfg.followup.levels = 2;
        cfg.followup.whole = 1;
        assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
        assert_true(crpfb_workspace_size(&cfg) <= sizeof small);
        assert_int_equal(crpfb_init(&det, &cfg, small, sizeof small, NULL), CRPFB_OK);
        for (i = 0; i < 4 * L; i++)
            z[i] = (crpfb_real)(0.3 * (double)i - 0.7);
        assert_int_equal(crpfb_process(&det, z, 2 * L, &res), CRPFB_OK);
        assert_true(isfinite(res.metric));
    }
    if (sizeof(crpfb_real) != 4)
        return; /* the double build holds these steps */
    crpfb_config_beyond_paper(&cfg);
    cfg.sample_rate = 1e22; /* 1/8 s of it is 6.4e-20 s: chirp steps of 2.4e38 Hz/s */
    cfg.f_min = -1.0;
    cfg.f_max = 1.0;
    cfg.c_min = -1.0;
    cfg.c_max = 1.0;
    cfg.sigma_v = 0.0;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_REAL_RANGE);
    cfg.followup.candidates = 0; /* the bank alone holds */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_preset_and_workspace),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_degenerate_spans),
        cmocka_unit_test(test_threads_same_bits),
        cmocka_unit_test(test_track_is_refined),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
