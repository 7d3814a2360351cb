/*
 * test_grid.c - the grid evaluation (CRPFB_EVAL_GRID) against independent
 * references: every filter's grid cost against a direct double-precision
 * correlation at its state rounded to the grid, either way near a cell
 * boundary (CRPFB_GRID_SMALL: within its 16-bit states' rounding; power-of-two and other
 * lengths, map tiles); the exact evaluation: the same winner on noiseless
 * chirps, and a metric within the bound of docs/algorithm.md; the refusal
 * of bad grid parameters.
 */
#include "test_common.h"

#define MAXW 4096

static crpfb_real z[2 * MAXW];
static crpfb_real freq[64], chirp[64];

/* unit-variance complex Gaussian noise from the library's generator (a
 * stream of its own), scaled by sd */
static void noise(crpfb_real *x, size_t n, uint32_t stream, double sd)
{
    size_t i;
    for (i = 0; i < n; i++) {
        uint32_t w[4];
        crpfb_rng_draw(NULL, 777, (uint32_t)i, stream, 0, 0, 3, w);
        x[2 * i] = (crpfb_real)(sd * crpfb_rng_normal(w[0], w[1]));
        x[2 * i + 1] = (crpfb_real)(sd * crpfb_rng_normal(w[2], w[3]));
    }
}

/* A workspace for cfg, aligned to 64 bytes inside a malloc'ed block;
 * release() frees it. */
static void *blocks_[4];
static int nblocks_;

static void *workspace_for(const crpfb_config *cfg)
{
    size_t need = crpfb_workspace_size(cfg);
    unsigned char *p;
    assert_true(need > 0 && nblocks_ < 4);
    p = malloc(need + 64);
    assert_non_null(p);
    blocks_[nblocks_++] = p;
    return p + (64 - (uintptr_t)p % 64);
}

static void release(void)
{
    while (nblocks_ > 0)
        free(blocks_[--nblocks_]);
}

/* |<z_k, h(f, c)>|^2 in double, h the unit-norm atom */
static double correlate(const crpfb_real *zk, uint32_t L, double fs, double f, double c)
{
    double ar = 0, ai = 0;
    uint32_t n;
    for (n = 0; n < L; n++) {
        double tau = n / fs, ph = 2 * M_PI * (f * tau + 0.5 * c * tau * tau);
        double hr = cos(ph), hi = sin(ph);
        ar += zk[2 * n] * hr + zk[2 * n + 1] * hi;
        ai += zk[2 * n + 1] * hr - zk[2 * n] * hi;
    }
    return (ar * ar + ai * ai) / L;
}

/* distance of x from the nearest rounding boundary (k + 1/2) */
static double from_boundary(double x)
{
    double r = x - floor(x);
    return fabs(r - 0.5);
}

/*
 * How far (in grid steps) the grid's states may lie from the exact
 * trajectory's: float against double rounding (1e-3); with CRPFB_GRID_SMALL
 * the 16-bit states' roundings too (docs/grid.md), at most half a unit each:
 * c's unit dc / 2^s (s the largest <= 15 with (c_abs / dc) 2^s + K + 1 <=
 * 32767, c_abs = max |c| + 5.77 K sigma_v), the prior's and K - 1 steps'
 * roundings; f's unit fs / 2^16, the prior's and K - 1 steps', plus dT times c's
 * accumulated ones and dT/2 times the normals'. For sim2 0.048 of a bin
 * and 0.008 of a row.
 */
static void state_tolerance(const crpfb_config *cfg, double df, double dc, double *tf,
                            double *tc)
{
    *tf = *tc = 1e-3;
#if CRPFB_GRID_SMALL
    {
        const double K = cfg->subs_per_block, dT = cfg->samples_per_sub / cfg->sample_rate;
        const double ca = fmax(fabs(cfg->c_min), fabs(cfg->c_max)) + K * 5.77 * cfg->sigma_v;
        double uc;
        int sh = 15;
        while (sh > 0 && ca / dc * ldexp(1.0, sh) + K + 1 > 32767.0)
            sh--;
        uc = dc / ldexp(1.0, sh);
        *tc += 0.5 * K * uc / dc;
        *tf += (0.5 * K * cfg->sample_rate / 65536.0 + dT * 0.5 * uc * K * (K - 1) / 2 +
                0.25 * dT * uc * (K - 1)) / df;
    }
#else
    (void)cfg;
    (void)df;
    (void)dc;
#endif
}

/*
 * Every filter's grid cost (crpfb_filter_costs) equals the sum over k of
 * ||z_k||^2 - |<z_k, h(f^, c^)>|^2 with (f^, c^) its trajectory
 * (crpfb_filter_trajectory) rounded to the grid of steps (df, dc). A state
 * within state_tolerance of a cell boundary may be rounded either way: the
 * cost must lie between the least and the largest sum over those cells.
 */
static void check_grid_costs(const crpfb_config *cfg, double df, double dc)
{
    crpfb_detector det;
    crpfb_result res;
    const crpfb_real *costs;
    const uint32_t K = cfg->subs_per_block, L = cfg->samples_per_sub;
    const size_t n = crpfb_window_length(cfg);
    void *ws = workspace_for(cfg);
    uint32_t p, m, k, either = 0;
    double tol_f, tol_c;
    state_tolerance(cfg, df, dc, &tol_f, &tol_c);
    assert_true(n <= MAXW);
    noise(z, n, 1, 1.0);
    assert_int_equal(crpfb_init(&det, cfg, ws, crpfb_workspace_size(cfg), NULL), CRPFB_OK);
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    for (p = 0; p < cfg->blocks; p++) {
        const crpfb_real *zb = z + 2 * (size_t)p * K * L;
        assert_int_equal(crpfb_filter_costs(&det, p, &costs), CRPFB_OK);
        for (m = 0; m < cfg->filters; m++) {
            double lo = 0, hi = 0, scale = 0;
            assert_int_equal(crpfb_filter_trajectory(&det, p, m, freq, chirp), CRPFB_OK);
            for (k = 0; k < K; k++) {
                const crpfb_real *zk = zb + 2 * (size_t)k * L;
                const double fq = freq[k] / df, cq = chirp[k] / dc;
                double e = 0, f2[2], c2[2], best = HUGE_VAL, worst = -HUGE_VAL;
                uint32_t i, a, b, nf = 1, nc = 1;
                f2[0] = floor(fq + 0.5);
                c2[0] = floor(cq + 0.5);
                if (from_boundary(fq) < tol_f) { /* the other side of the boundary */
                    f2[1] = f2[0] + (fq < f2[0] ? -1 : 1);
                    nf = 2;
                }
                if (from_boundary(cq) < tol_c) {
                    c2[1] = c2[0] + (cq < c2[0] ? -1 : 1);
                    nc = 2;
                }
                either += nf * nc > 1;
                for (i = 0; i < 2 * L; i++)
                    e += (double)zk[i] * zk[i];
                for (a = 0; a < nf; a++)
                    for (b = 0; b < nc; b++) {
                        const double t =
                            e - correlate(zk, L, cfg->sample_rate, f2[a] * df, c2[b] * dc);
                        best = t < best ? t : best;
                        worst = t > worst ? t : worst;
                    }
                lo += best;
                hi += worst;
                scale += e;
            }
            if (costs[m] < lo - 1e-4 * scale || costs[m] > hi + 1e-4 * scale)
                fail_msg("block %u filter %u: grid cost %.7g, reference %.7g .. %.7g", p, m,
                         (double)costs[m], lo, hi);
        }
    }
    /* the boundaries' neighbourhoods are a small part of the cells */
    assert_true(either < cfg->filters * cfg->blocks * K / 5);
    (void)ws;
    release();
}

static void test_grid_costs_sim2(void **state)
{
    crpfb_config cfg;
    (void)state;
    crpfb_config_sim2(&cfg);
    cfg.filters = 500;
    cfg.evaluation = CRPFB_EVAL_GRID;
    /* derived steps: fs / (4 L) and fs^2 / (8 L^2) */
    check_grid_costs(&cfg, 4.0, 32.0);
}

static void test_grid_costs_given_steps_and_blocks(void **state)
{
    crpfb_config cfg;
    (void)state;
    crpfb_config_sim3(&cfg);
    cfg.filters = 200;
    cfg.evaluation = CRPFB_EVAL_GRID;
    cfg.grid.df = 8.0; /* R = 2 */
    cfg.grid.dc = 20.0;
    check_grid_costs(&cfg, 8.0, 20.0);
}

static void test_grid_costs_length_not_power_of_two(void **state)
{
    crpfb_config cfg;
    (void)state;
    crpfb_config_sim1(&cfg);
    cfg.sample_rate = 384.0;
    cfg.samples_per_sub = 24; /* direct DFT, R L = 96 bins */
    cfg.filters = 200;
    cfg.evaluation = CRPFB_EVAL_GRID;
    check_grid_costs(&cfg, 384.0 / 96.0, 384.0 * 384.0 / (8.0 * 24 * 24));
}

static void test_grid_costs_in_tiles(void **state)
{
    crpfb_config cfg;
    (void)state;
    crpfb_config_sim2(&cfg);
    cfg.filters = 300;
    cfg.evaluation = CRPFB_EVAL_GRID;
#if CRPFB_GRID_SMALL
    /* the map holds the prior's range plus 2 sigma: a narrow prior's filters
     * with a fast walk soon spread wider (30 rows against 24 at the last
     * steps; the 16-bit states allow steps down to about 1.8 here) */
    cfg.c_min = -10.0;
    cfg.c_max = 10.0;
    cfg.sigma_v = 10.0;
    cfg.grid.dc = 8.0;
    check_grid_costs(&cfg, 4.0, 8.0);
    /* the moves stored (the derived steps): the map holds the prior's range
     * plus 1 sigma, 6 rows for c in +-40, and the steps from the tenth span 7
     * (their second tile on the cells alone) */
    crpfb_config_sim2(&cfg);
    cfg.evaluation = CRPFB_EVAL_GRID;
    cfg.c_min = -40.0;
    cfg.c_max = 40.0;
    check_grid_costs(&cfg, 4.0, 32.0);
    /* a walk whose steps move the row by more than one (sigma_v = 20 Hz/s
     * against dc = 32): the plan stores the moves, crpfb_init finds some the
     * digits cannot hold, and the trajectories are drawn every window */
    cfg.c_min = -120.0;
    cfg.c_max = 120.0;
    cfg.sigma_v = 20.0;
    check_grid_costs(&cfg, 4.0, 32.0);
#else
    cfg.grid.dc = 0.25; /* about 1,600 chirp rows: more than the map holds at once */
    check_grid_costs(&cfg, 4.0, 0.25);
#endif
}

/* 1 - |<h(f, c), h(f + a, c + b)>|^2, the worst over the cell |a| <= df/2,
 * |b| <= dc/2 (scanned): eta of docs/algorithm.md */
static double worst_cell_loss(uint32_t L, double fs, double df, double dc)
{
    double worst = 0;
    int i, j;
    uint32_t n;
    for (i = -10; i <= 10; i++)
        for (j = -10; j <= 10; j++) {
            double a = df / 2 * i / 10, b = dc / 2 * j / 10, sr = 0, si = 0, loss;
            for (n = 0; n < L; n++) {
                double tau = n / fs, ph = 2 * M_PI * (a * tau + 0.5 * b * tau * tau);
                sr += cos(ph);
                si += sin(ph);
            }
            loss = 1 - (sr * sr + si * si) / ((double)L * L);
            worst = loss > worst ? loss : worst;
        }
    return worst;
}

/* The bound of docs/algorithm.md on Psi_exact - Psi_grid for one window:
 * sum over k of eps_k (2 sqrt(l_k) + eps_k) for the exact and for the grid
 * winner, eps_k = ||z_k|| sqrt(2 (1 - sqrt(1 - eta))). */
static double loss_bound(const crpfb_config *cfg, const crpfb_result *ex, const crpfb_result *gr,
                         double eta)
{
    const uint32_t L = cfg->samples_per_sub;
    const size_t PK = (size_t)cfg->blocks * cfg->subs_per_block;
    const double d = sqrt(2 * (1 - sqrt(1 - eta)));
    double bound = 0;
    size_t s;
    uint32_t i;
    for (s = 0; s < PK; s++) {
        double e = 0, eps;
        for (i = 0; i < 2 * L; i++)
            e += (double)z[2 * s * L + i] * z[2 * s * L + i];
        eps = sqrt(e) * d;
        bound += eps * (2 * sqrt(fabs(ex->local[s])) + eps) + eps * (2 * sqrt(fabs(gr->local[s])) + eps);
    }
    return bound;
}

/*
 * Noiseless chirps on the trajectories of chosen filters: the exact bank
 * finds the filter with zero cost; the grid evaluation picks the same one,
 * reports the exact trajectory and the same metric. In noise (where the
 * winners may differ): 0 <= Psi_exact - Psi_grid <= the bound, the grid's
 * track is its winner's exact trajectory and its local metrics are exact
 * correlations along it.
 */
static void test_grid_agrees_with_exact(void **state)
{
    static const uint32_t picks[] = {3, 250, 777, 1500, 1999};
    crpfb_config ce, cg;
    crpfb_detector de, dg;
    crpfb_result re, rg;
    void *wse, *wsg;
    const uint32_t K = 16, L = 32;
    size_t n, s, i;
    double eta;
    int agree = 0, w;
    (void)state;
    crpfb_config_sim2(&ce);
    cg = ce;
    cg.evaluation = CRPFB_EVAL_GRID;
    n = crpfb_window_length(&ce);
    wse = workspace_for(&ce);
    wsg = workspace_for(&cg);
    assert_int_equal(crpfb_init(&de, &ce, wse, crpfb_workspace_size(&ce), NULL), CRPFB_OK);
    assert_int_equal(crpfb_init(&dg, &cg, wsg, crpfb_workspace_size(&cg), NULL), CRPFB_OK);
    eta = worst_cell_loss(L, 512.0, 4.0, 32.0);
    assert_true(eta > 0.07 && eta < 0.08); /* the figure docs/algorithm.md states (0.077) */

    for (i = 0; i < sizeof picks / sizeof picks[0]; i++) {
        uint32_t k, t;
        assert_int_equal(crpfb_filter_trajectory(&de, 0, picks[i], freq, chirp), CRPFB_OK);
        memset(z, 0, sizeof z);
        for (k = 0; k < K; k++)
            for (t = 0; t < L; t++) {
                double tau = t / 512.0, ph = 2 * M_PI * (freq[k] * tau + chirp[k] * tau * tau / 2);
                z[2 * (k * L + t)] = (crpfb_real)cos(ph + 0.3 * k);
                z[2 * (k * L + t) + 1] = (crpfb_real)sin(ph + 0.3 * k);
            }
        assert_int_equal(crpfb_process(&de, z, n, &re), CRPFB_OK);
        assert_int_equal(re.winner[0], picks[i]);
        assert_int_equal(crpfb_process(&dg, z, n, &rg), CRPFB_OK);
        assert_int_equal(rg.winner[0], picks[i]);
        assert_close(rg.metric, re.metric, 1e-6);
    }

    for (w = 0; w < 12; w++) {
        double gap, bound;
        crpfb_test_chirp_window(z, n, 512.0, 50 + (uint64_t)w, -40 + 6 * w, 60 - 10 * w,
                                w < 6 ? 0.6 : 0.3);
        assert_int_equal(crpfb_process(&de, z, n, &re), CRPFB_OK);
        assert_int_equal(crpfb_process(&dg, z, n, &rg), CRPFB_OK);
        gap = re.metric - rg.metric;
        bound = loss_bound(&ce, &re, &rg, eta);
        if (gap < -1e-5 * re.metric || gap > bound)
            fail_msg("window %d: exact %.7g, grid %.7g, bound %.4g", w, re.metric, rg.metric, bound);
        agree += re.winner[0] == rg.winner[0];
        /* the track is the grid winner's exact trajectory, local metrics along it */
        assert_int_equal(crpfb_filter_trajectory(&dg, 0, rg.winner[0], freq, chirp), CRPFB_OK);
        for (s = 0; s < K; s++) {
            assert_close(rg.freq[s], freq[s], 1e-6);
            assert_close(rg.chirp[s], chirp[s], 1e-5);
            assert_true(fabs(rg.local[s] - correlate(z + 2 * s * L, L, 512.0, freq[s], chirp[s])) <
                        1e-3 * (1 + rg.local[s]));
        }
    }
    assert_true(agree >= 6); /* most winners agree at these SNRs (10 of 12 today) */
    (void)wse;
    (void)wsg;
    release();
}

/* Results depend only on the window: no state carries over. */
static void test_grid_repeatable(void **state)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    void *ws;
    size_t n;
    double m1, m2;
    uint32_t w1;
    (void)state;
    crpfb_config_sim3(&cfg);
    cfg.evaluation = CRPFB_EVAL_GRID;
    n = crpfb_window_length(&cfg);
    ws = workspace_for(&cfg);
    assert_int_equal(crpfb_init(&det, &cfg, ws, crpfb_workspace_size(&cfg), NULL), CRPFB_OK);
    noise(z, n, 3, 1.0);
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    m1 = res.metric;
    w1 = res.winner[2];
    noise(z, n, 4, 2.0);
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    noise(z, n, 3, 1.0);
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    m2 = res.metric;
    assert_true(m1 == m2);
    assert_int_equal(res.winner[2], w1);
    (void)ws;
    release();
}

static void test_grid_refusals(void **state)
{
    static const struct {
        double df, dc;
        int any; /* refused whatever the evaluation */
    } bad_steps[] = {{-1.0, 0.0, 1}, {0.0, -1.0, 1}, {NAN, 0.0, 1}, {0.0, NAN, 1},
                     {INFINITY, 0.0, 1}, {0.0, INFINITY, 1}, {5.0, 0.0, 1} /* R = 3.2 */,
                     {16.0 / 65.0, 0.0, 1} /* R = 65 */, {1e-6, 0.0, 1} /* R too large */,
                     {0.0, 1e-9, 0} /* chirp rows beyond 2^21 */};
    crpfb_config cfg, good;
    crpfb_detector det, before;
    size_t i;
    void *ws;
    (void)state;
    crpfb_config_sim2(&good);
    good.evaluation = CRPFB_EVAL_GRID;
    assert_int_equal(crpfb_config_check(&good), CRPFB_OK);

    cfg = good;
    cfg.evaluation = 2;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_EVALUATION);
    cfg.evaluation = -1;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_EVALUATION);
    cfg = good;
    cfg.particles = 8; /* resampling makes the trajectories depend on the data */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_EVALUATION);
    cfg.evaluation = CRPFB_EVAL_EXACT;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    for (i = 0; i < sizeof bad_steps / sizeof bad_steps[0]; i++) {
        cfg = good;
        cfg.grid.df = bad_steps[i].df;
        cfg.grid.dc = bad_steps[i].dc;
        if (crpfb_config_check(&cfg) != CRPFB_E_GRID_STEP)
            fail_msg("grid_df %g grid_dc %g: %s", cfg.grid.df, cfg.grid.dc,
                     crpfb_status_str(crpfb_config_check(&cfg)));
        assert_int_equal(crpfb_workspace_size(&cfg), 0);
        cfg.evaluation = CRPFB_EVAL_EXACT; /* the exact bank does not read the grid's options */
        assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    }
    assert_string_equal(crpfb_status_str(CRPFB_E_GRID_STEP), "CRPFB_E_GRID_STEP");
    assert_string_equal(crpfb_status_str(CRPFB_E_EVALUATION), "CRPFB_E_EVALUATION");

#if CRPFB_GRID_SMALL
    /* 16-bit chirps hold |c| <= c_abs in units of dc / 2^s with 2^s >= 64:
     * and K + 1 roundings within 32767: sim2's c_abs = 120 + 16 * 5.77 * 5 =
     * 581.6 Hz/s, so dc = 1.0 (2^s = 32) is refused and dc = 1.2 (64) taken;
     * and f needs 64 units of fs / 2^16 per bin, so R L <= 1024 */
    cfg = good;
    cfg.grid.dc = 1.0;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_GRID_STEP);
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
    cfg.grid.dc = 1.2;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    cfg = good;
    cfg.grid.df = 512.0 / (32 * 32); /* R = 32: R L = 1024 bins */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    cfg.grid.df = 512.0 / (64 * 32); /* R = 64: 2048 */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_GRID_STEP);
#endif

    /* a grid step that lets the map's chirp rows leave the phase range */
    cfg = good;
    cfg.grid.dc = 1e200; /* beyond the phase bound of float and double alike */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_PHASE_RANGE);

    /* the grid's workspace is larger; the exact size is refused, det unchanged */
    ws = workspace_for(&good);
    assert_true(crpfb_workspace_size(&good) >
                CRPFB_WORKSPACE_BYTES(good.filters, 1, good.subs_per_block, good.blocks));
    memset(&det, 0x5a, sizeof det);
    before = det;
    assert_int_equal(crpfb_init(&det, &good, ws, crpfb_workspace_size(&good) - 1, NULL),
                     CRPFB_E_WORKSPACE_SMALL);
    assert_memory_equal(&det, &before, sizeof det);
    cfg = good;
    cfg.grid.df = 5.0;
    assert_int_equal(crpfb_init(&det, &cfg, ws, crpfb_workspace_size(&good), NULL),
                     CRPFB_E_GRID_STEP);
    assert_memory_equal(&det, &before, sizeof det);
    (void)ws;
    release();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grid_costs_sim2),
        cmocka_unit_test(test_grid_costs_given_steps_and_blocks),
        cmocka_unit_test(test_grid_costs_length_not_power_of_two),
        cmocka_unit_test(test_grid_costs_in_tiles),
        cmocka_unit_test(test_grid_agrees_with_exact),
        cmocka_unit_test(test_grid_repeatable),
        cmocka_unit_test(test_grid_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
