/*
 * test_algo.c - the comparison detectors: FB-CRPF, parallel-resampling CRPFs
 * and the chirplet chain.
 *
 * Reductions to simpler schemes (local and RNA resampling with one group are
 * systematic; an FB-CRPF over one subinterval is its forward CRPF), the chain
 * against a brute-force maximum over its grid when the continuity constraint
 * is vacuous, the TV feature against its formula, workspace sizes against the
 * documented layout, and a specific status for every bad option.
 */
#include "test_common.h"

#define WS_BYTES (4u << 20)
static _Alignas(64) unsigned char ws_a[WS_BYTES];
static _Alignas(64) unsigned char ws_b[WS_BYTES];
static crpfb_real window[2 * 4096];

/* One CRPF of N particles over sim2's window (16 subintervals of 32 samples). */
static void crpf_config(crpfb_config *cfg, uint32_t N)
{
    crpfb_config_sim2(cfg);
    cfg->filters = 1;
    cfg->particles = N;
    cfg->prior = CRPFB_PRIOR_FULL;
    cfg->seed = 77;
}

static void run(const crpfb_config *cfg, unsigned char *ws, crpfb_detector *det, crpfb_result *res)
{
    size_t n = crpfb_window_length(cfg);
    assert_true(n > 0 && n <= 4096);
    assert_true(crpfb_workspace_size(cfg) <= WS_BYTES);
    crpfb_test_chirp_window(window, n, cfg->sample_rate, 5, 12.0, 30.0, 0.6);
    assert_int_equal(crpfb_init(det, cfg, ws, WS_BYTES, NULL), CRPFB_OK);
    assert_int_equal(crpfb_process(det, window, n, res), CRPFB_OK);
}

static void assert_same_result(const crpfb_result *a, const crpfb_result *b)
{
    size_t i, PK = (size_t)a->blocks * a->subs_per_block;
    assert_true(a->metric == b->metric);
    for (i = 0; i < PK; i++) {
        assert_true(a->freq[i] == b->freq[i]);
        assert_true(a->chirp[i] == b->chirp[i]);
        assert_true(a->local[i] == b->local[i]);
    }
}

/* Local resampling and RNA with one group are systematic resampling. */
static void test_one_group_is_systematic(void **state)
{
    static const int schemes[] = {CRPFB_RESAMPLE_LOCAL, CRPFB_RESAMPLE_RNA};
    crpfb_config cfg;
    crpfb_detector da, db;
    crpfb_result ra, rb;
    size_t s;
    (void)state;
    crpf_config(&cfg, 64);
    cfg.crpf.resampler = CRPFB_RESAMPLE_SYSTEMATIC;
    run(&cfg, ws_a, &da, &ra);
    for (s = 0; s < 2; s++) {
        cfg.crpf.resampler = schemes[s];
        cfg.crpf.groups = 1;
        run(&cfg, ws_b, &db, &rb);
        assert_same_result(&ra, &rb);
    }
    /* and every scheme differs from multinomial (the draws are not the same) */
    cfg.crpf.resampler = CRPFB_RESAMPLE_MULTINOMIAL;
    cfg.crpf.groups = 0;
    run(&cfg, ws_b, &db, &rb);
    assert_true(ra.metric != rb.metric);
}

/* Zero-initialised options keep the detector as it was: multinomial
 * resampling, the bank, default groups / steps unused. */
static void test_zero_options_are_defaults(void **state)
{
    crpfb_config cfg;
    crpfb_detector da, db;
    crpfb_result ra, rb;
    (void)state;
    crpf_config(&cfg, 32);
    run(&cfg, ws_a, &da, &ra);
    cfg.crpf.resampler = CRPFB_RESAMPLE_MULTINOMIAL;
    cfg.crpf.imh_steps = 17;     /* options of other schemes change nothing */
    cfg.crpf.rna_exchange = 0.5;
    cfg.fb.backward = CRPFB_BACKWARD_GAUSS;
    cfg.chain.df = 3;
    run(&cfg, ws_b, &db, &rb);
    assert_same_result(&ra, &rb);
}

/* RNA with one particle per group exchanges whole groups; LR with one
 * particle per group never resamples, so it cannot depend on q. */
static void test_local_one_particle_groups_ignore_q(void **state)
{
    crpfb_config cfg;
    crpfb_detector da, db;
    crpfb_result ra, rb;
    (void)state;
    crpf_config(&cfg, 40);
    cfg.crpf.resampler = CRPFB_RESAMPLE_LOCAL; /* default: 40 groups of one */
    cfg.q = 1;
    run(&cfg, ws_a, &da, &ra);
    cfg.q = 9;
    run(&cfg, ws_b, &db, &rb);
    assert_same_result(&ra, &rb);
    cfg.crpf.groups = 4; /* groups of 10 do resample, and q matters */
    run(&cfg, ws_b, &db, &rb);
    assert_true(ra.metric != rb.metric);
}

/* With one subinterval the FB-CRPF's backward pass starts from the forward
 * cloud scored on the same z_1: its track is the CRPF's. */
static void test_fb_one_sub_is_crpf(void **state)
{
    crpfb_config cfg;
    crpfb_detector da, db;
    crpfb_result ra, rb;
    (void)state;
    crpf_config(&cfg, 50);
    cfg.subs_per_block = 1;
    run(&cfg, ws_a, &da, &ra);
    cfg.algorithm = CRPFB_ALGO_FB_CRPF;
    run(&cfg, ws_b, &db, &rb);
    assert_same_result(&ra, &rb);
}

/* The FB-CRPF's TV is the formula's for its own track; the backward pass
 * changes the early estimates (not the CRPF's track) and keeps the last. */
static void test_fb_tv_and_backward_track(void **state)
{
    static const int kinds[] = {CRPFB_TV_CURVE, CRPFB_TV_FREQ, CRPFB_TV_CHIRP};
    crpfb_config cfg;
    crpfb_detector da, db;
    crpfb_result ra, rb;
    size_t t, k, K;
    (void)state;
    crpf_config(&cfg, 100);
    K = cfg.subs_per_block;
    run(&cfg, ws_a, &da, &ra);
    cfg.algorithm = CRPFB_ALGO_FB_CRPF;
    for (t = 0; t < 3; t++) {
        double ts = 1.0 / cfg.sample_rate, span = (cfg.samples_per_sub - 1) * ts, tv = 0;
        cfg.fb.tv_kind = kinds[t];
        run(&cfg, ws_b, &db, &rb);
        for (k = 0; k < K; k++) {
            double f = rb.freq[k], c = rb.chirp[k];
            if (kinds[t] == CRPFB_TV_CURVE) {
                tv += span * fabs(c);
                if (k + 1 < K)
                    tv += fabs(rb.freq[k + 1] - f - c * span);
            } else if (k + 1 < K) {
                tv += kinds[t] == CRPFB_TV_FREQ ? fabs(rb.freq[k + 1] - f)
                                                : fabs(rb.chirp[k + 1] - c);
            }
        }
        assert_close(rb.tv, tv, 1e-9);
    }
    assert_true(rb.freq[K - 1] == ra.freq[K - 1] || rb.local[K - 1] >= ra.local[K - 1] * 0.999f);
    {
        int differs = 0;
        for (k = 0; k + 1 < K; k++)
            differs |= rb.freq[k] != ra.freq[k];
        assert_true(differs);
    }
}

/* |<z, h(f, c)>|^2 of one subinterval, in double, independently of the kernel. */
static double corr(const crpfb_real *z, uint32_t L, double fs, double f, double c)
{
    double re = 0, im = 0;
    uint32_t n;
    for (n = 0; n < L; n++) {
        double t = n / fs, ph = 2 * M_PI * (f * t + 0.5 * c * t * t);
        re += z[2 * n] * cos(ph) + z[2 * n + 1] * sin(ph);
        im += z[2 * n + 1] * cos(ph) - z[2 * n] * sin(ph);
    }
    return (re * re + im * im) / L;
}

/* With jumps as large as the grid, every chain is admissible and the best
 * one takes each subinterval's best node. */
static void test_chain_vacuous_constraint(void **state)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    uint32_t nf, nc, i, j, k;
    double psi = 0;
    (void)state;
    crpfb_config_sim2(&cfg);
    cfg.algorithm = CRPFB_ALGO_CHIRPLET_CHAIN;
    cfg.chain.jump_f = 1000;
    cfg.chain.jump_c = 1000;
    run(&cfg, ws_a, &det, &res);
    assert_int_equal(crpfb_chain_grid(&cfg, &nf, &nc), CRPFB_OK);
    assert_int_equal(nf, 21); /* 160 Hz at 8 Hz */
    assert_int_equal(nc, 3);  /* 240 Hz/s at 128 Hz/s: -120, 0, 120 */
    for (k = 0; k < cfg.subs_per_block; k++) {
        double best = 0;
        const crpfb_real *zk = window + 2 * (size_t)k * cfg.samples_per_sub;
        for (i = 0; i < nf; i++)
            for (j = 0; j < nc; j++) {
                double s = corr(zk, cfg.samples_per_sub, cfg.sample_rate, -80.0 + 8.0 * i,
                                -120.0 + 120.0 * j);
                best = s > best ? s : best;
            }
        assert_close(res.local[k], best, 2e-4);
        psi += best;
    }
    assert_close(res.metric, psi, 2e-4);
}

/* On a strong tone on a grid frequency the default chain sits on it; every
 * step of the chain keeps the continuity constraint. */
static void test_chain_tracks_tone(void **state)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    size_t k, n;
    (void)state;
    crpfb_config_sim2(&cfg);
    cfg.algorithm = CRPFB_ALGO_CHIRPLET_CHAIN;
    n = crpfb_window_length(&cfg);
    crpfb_test_chirp_window(window, n, cfg.sample_rate, 9, 16.0, 0.0, 3.0);
    assert_int_equal(crpfb_init(&det, &cfg, ws_a, WS_BYTES, NULL), CRPFB_OK);
    assert_int_equal(crpfb_process(&det, window, n, &res), CRPFB_OK);
    for (k = 0; k < cfg.subs_per_block; k++) {
        assert_close(res.freq[k], 16.0, 1e-6);
        assert_close(res.chirp[k] + 1000.0, 1000.0, 1e-9); /* c = 0 */
        if (k > 0)
            assert_true(fabs(res.freq[k] - res.freq[k - 1] - res.chirp[k - 1] / 16.0) <= 16.0);
    }
    assert_int_equal(res.winner[0], 0);
}

/* Sizes: the chain's layout written out from the header's documentation;
 * the FB-CRPF's is the bank's; a static array sized by the macro works. */
static size_t rup(size_t x)
{
    return (x + CRPFB_SEGMENT_ALIGN - 1) / CRPFB_SEGMENT_ALIGN * CRPFB_SEGMENT_ALIGN;
}

static void test_workspace_sizes(void **state)
{
    static _Alignas(64) unsigned char ws_static[CRPFB_WORKSPACE_BYTES_CHAIN(63, 16, 1)];
    static const double dfs[] = {0, 1, 2.5, 8, 40};
    static const uint32_t Ks[] = {1, 4, 16};
    crpfb_config cfg;
    crpfb_detector det;
    size_t a, b;
    (void)state;
    for (a = 0; a < 5; a++)
        for (b = 0; b < 3; b++) {
            uint32_t nf, nc;
            size_t G, lanes, want, K = Ks[b];
            crpfb_config_sim2(&cfg);
            cfg.algorithm = CRPFB_ALGO_CHIRPLET_CHAIN;
            cfg.subs_per_block = (uint32_t)K;
            cfg.chain.df = dfs[a];
            cfg.chain.dc = dfs[a] * 10;
            assert_int_equal(crpfb_chain_grid(&cfg, &nf, &nc), CRPFB_OK);
            G = (size_t)nf * nc;
            lanes = (G + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES;
            want = rup(sizeof(crpfb_real)) + 5 * rup(K * sizeof(crpfb_real)) + rup(4) +
                   rup((size_t)CRPFB_MAX_THREADS * lanes * CRPFB__SCRATCH_ARRAYS *
                       sizeof(crpfb_real)) +
                   rup(K * lanes * sizeof(crpfb_real)) + rup(K * G * 4);
            assert_int_equal(crpfb_workspace_size(&cfg), want);
            assert_int_equal(crpfb_workspace_size(&cfg), CRPFB_WORKSPACE_BYTES_CHAIN(G, K, 1));
        }
    crpf_config(&cfg, 400);
    cfg.algorithm = CRPFB_ALGO_FB_CRPF;
    assert_int_equal(crpfb_workspace_size(&cfg), CRPFB_WORKSPACE_BYTES_FB_CRPF(1, 400, 16, 1));
    crpfb_config_sim2(&cfg);
    cfg.algorithm = CRPFB_ALGO_CHIRPLET_CHAIN;
    assert_int_equal(crpfb_workspace_size(&cfg), sizeof ws_static);
    assert_int_equal(crpfb_init(&det, &cfg, ws_static, sizeof ws_static - 1, NULL),
                     CRPFB_E_WORKSPACE_SMALL);
    assert_int_equal(crpfb_init(&det, &cfg, ws_static, sizeof ws_static, NULL), CRPFB_OK);
}

static void test_statuses(void **state)
{
    crpfb_config cfg;
    (void)state;
#define EXPECT(field, value, status)                                                \
    do {                                                                            \
        crpf_config(&cfg, 8);                                                       \
        cfg.field = value;                                                          \
        assert_int_equal(crpfb_config_check(&cfg), status);                         \
        assert_true((crpfb_workspace_size(&cfg) == 0) == (status != CRPFB_OK));     \
    } while (0)
    EXPECT(algorithm, 3, CRPFB_E_ALGORITHM);
    EXPECT(algorithm, -1, CRPFB_E_ALGORITHM);
    EXPECT(crpf.resampler, 5, CRPFB_E_RESAMPLER);
    EXPECT(crpf.groups, 9, CRPFB_E_GROUPS);
    crpf_config(&cfg, 8);
    cfg.crpf.resampler = CRPFB_RESAMPLE_IMH;
    cfg.crpf.imh_steps = 0x7fffffffu;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_IMH_STEPS);
    EXPECT(crpf.imh_steps, 0x7fffffffu, CRPFB_OK); /* unused by other schemes */
    EXPECT(crpf.rna_exchange, 1.01, CRPFB_E_RNA_EXCHANGE);
    EXPECT(crpf.rna_exchange, -0.1, CRPFB_E_RNA_EXCHANGE);
    EXPECT(crpf.rna_exchange, NAN, CRPFB_E_RNA_EXCHANGE);
    /* each algorithm checks its own options; another's are not read */
    EXPECT(fb.backward, 2, CRPFB_OK);
    EXPECT(fb.tv_kind, 3, CRPFB_OK);
    EXPECT(chain.jump_f, 0xffffffffu, CRPFB_OK);
    EXPECT(chain.df, -1, CRPFB_OK);
#define EXPECT_ALGO(algo, field, value, status)                                     \
    do {                                                                            \
        crpf_config(&cfg, 8);                                                       \
        cfg.algorithm = algo;                                                       \
        cfg.field = value;                                                          \
        assert_int_equal(crpfb_config_check(&cfg), status);                         \
        assert_int_equal(crpfb_workspace_size(&cfg), 0);                            \
    } while (0)
    EXPECT_ALGO(CRPFB_ALGO_FB_CRPF, fb.backward, 2, CRPFB_E_BACKWARD);
    EXPECT_ALGO(CRPFB_ALGO_FB_CRPF, fb.backward, -1, CRPFB_E_BACKWARD);
    EXPECT_ALGO(CRPFB_ALGO_FB_CRPF, fb.tv_kind, 3, CRPFB_E_TV_KIND);
    EXPECT_ALGO(CRPFB_ALGO_FB_CRPF, crpf.resampler, 5, CRPFB_E_RESAMPLER);
    EXPECT_ALGO(CRPFB_ALGO_CHIRPLET_CHAIN, chain.jump_f, 0xffffffffu, CRPFB_E_CHAIN_GRID);
    EXPECT_ALGO(CRPFB_ALGO_CHIRPLET_CHAIN, chain.jump_c, 0xffffffffu, CRPFB_E_CHAIN_GRID);
#undef EXPECT_ALGO
    crpf_config(&cfg, 8);
    cfg.algorithm = CRPFB_ALGO_CHIRPLET_CHAIN;
    cfg.chain.df = -1;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_CHAIN_GRID);
    cfg.chain.df = 1e-6; /* 1.6e8 frequencies */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_CHAIN_GRID);
    cfg.chain.df = INFINITY;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_CHAIN_GRID);
    assert_string_equal(crpfb_status_str(CRPFB_E_GROUPS), "CRPFB_E_GROUPS");
    assert_string_equal(crpfb_status_str(CRPFB_E_CHAIN_GRID), "CRPFB_E_CHAIN_GRID");
#undef EXPECT
}

/* The FB-CRPF and the chain have no data-free trajectory to report. */
static void test_trajectory_refused(void **state)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_real f[16], c[16];
    (void)state;
    crpfb_config_sim2(&cfg);
    cfg.filters = 8;
    cfg.algorithm = CRPFB_ALGO_FB_CRPF;
    assert_int_equal(crpfb_init(&det, &cfg, ws_a, WS_BYTES, NULL), CRPFB_OK);
    assert_int_equal(crpfb_filter_trajectory(&det, 0, 0, f, c), CRPFB_E_ARGUMENT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_group_is_systematic),
        cmocka_unit_test(test_zero_options_are_defaults),
        cmocka_unit_test(test_local_one_particle_groups_ignore_q),
        cmocka_unit_test(test_fb_one_sub_is_crpf),
        cmocka_unit_test(test_fb_tv_and_backward_track),
        cmocka_unit_test(test_chain_vacuous_constraint),
        cmocka_unit_test(test_chain_tracks_tone),
        cmocka_unit_test(test_workspace_sizes),
        cmocka_unit_test(test_statuses),
        cmocka_unit_test(test_trajectory_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
