/* test_threshold.c - empirical thresholds by selection, and the precomputed table. */
#include "test_common.h"

#define NMAX 20000

static crpfb_real a[NMAX], b[NMAX];

static int cmp_real(const void *p, const void *q)
{
    crpfb_real x = *(const crpfb_real *)p, y = *(const crpfb_real *)q;
    return (x > y) - (x < y);
}

/* xorshift64*, test-side data only */
static uint64_t rs = 88172645463325252ull;
static double rnd(void)
{
    rs ^= rs >> 12;
    rs ^= rs << 25;
    rs ^= rs >> 27;
    return (double)((rs * 2685821657736338717ull) >> 11) * (1.0 / 9007199254740992.0);
}

static void test_rank_rule(void **state)
{
    (void)state;
    /* r = n - floor(n pfa): at most floor(n pfa) metrics exceed x_(r) */
    assert_int_equal(crpfb_threshold_rank(100000, 1e-3), 99900);
    assert_int_equal(crpfb_threshold_rank(100000, 1e-2), 99000);
    assert_int_equal(crpfb_threshold_rank(1000, 0.01), 990);
    assert_int_equal(crpfb_threshold_rank(100, 0.29), 71); /* 100 * 0.29 = 28.999999999999996 */
    assert_int_equal(crpfb_threshold_rank(100, 0.07), 93);
    assert_int_equal(crpfb_threshold_rank(1500, 1e-3), 1499); /* floor(1.5) = 1 */
    assert_int_equal(crpfb_threshold_rank(999, 1e-3), 0);     /* no sample can exceed */
    assert_int_equal(crpfb_threshold_rank(10, 0.5), 5);
    assert_int_equal(crpfb_threshold_rank(0, 0.5), 0);
    assert_int_equal(crpfb_threshold_rank(10, 0.0), 0);
    assert_int_equal(crpfb_threshold_rank(10, 1.0), 0);
    assert_int_equal(crpfb_threshold_rank(10, NAN), 0);
}

/* selection against sorting, for many shapes of input */
static void check_against_sort(size_t n, double pfa)
{
    crpfb_real v;
    size_t r = crpfb_threshold_rank(n, pfa), i, above = 0, k = n - r;
    memcpy(b, a, n * sizeof a[0]);
    qsort(b, n, sizeof b[0], cmp_real);
    assert_int_equal(crpfb_threshold_empirical(a, n, pfa, &v), CRPFB_OK);
    if (v != b[r - 1]) fail_msg("n %zu pfa %g: %.9g vs sorted %.9g", n, pfa, (double)v, (double)b[r - 1]);
    /* a is a permutation of the input, partitioned around the result */
    for (i = 0; i < n; i++) above += a[i] > v;
    assert_true(above <= k);
    for (i = 0; i < r - 1; i++) assert_true(a[i] <= v);
    for (i = r; i < n; i++) assert_true(a[i] >= v);
    qsort(a, n, sizeof a[0], cmp_real);
    assert_memory_equal(a, b, n * sizeof a[0]);
}

static void test_empirical_selection(void **state)
{
    static const size_t sizes[] = {10, 11, 100, 1000, 1500, 4097, 20000};
    static const double pfas[] = {0.5, 0.1, 1e-2, 1e-3};
    size_t si, pi, i, kind;
    (void)state;
    for (kind = 0; kind < 6; kind++)
        for (si = 0; si < sizeof sizes / sizeof sizes[0]; si++)
            for (pi = 0; pi < sizeof pfas / sizeof pfas[0]; pi++) {
                size_t n = sizes[si];
                if (crpfb_threshold_rank(n, pfas[pi]) == 0) continue;
                for (i = 0; i < n; i++) {
                    switch (kind) {
                    case 0: a[i] = (crpfb_real)rnd(); break;                     /* random */
                    case 1: a[i] = (crpfb_real)i; break;                         /* sorted */
                    case 2: a[i] = (crpfb_real)(n - i); break;                   /* reversed */
                    case 3: a[i] = (crpfb_real)(int)(rnd() * 4); break;          /* many ties */
                    case 4: a[i] = 7; break;                                     /* all equal */
                    default: a[i] = (crpfb_real)((i % 2) ? i : n - i); break;    /* organ pipe */
                    }
                }
                check_against_sort(n, pfas[pi]);
            }
}

static void test_empirical_errors(void **state)
{
    crpfb_real v = 0;
    size_t i;
    (void)state;
    for (i = 0; i < 100; i++) a[i] = (crpfb_real)i;
    assert_int_equal(crpfb_threshold_empirical(NULL, 100, 0.1, &v), CRPFB_E_NULL);
    assert_int_equal(crpfb_threshold_empirical(a, 100, 0.1, NULL), CRPFB_E_NULL);
    assert_int_equal(crpfb_threshold_empirical(a, 100, 0.0, &v), CRPFB_E_PFA);
    assert_int_equal(crpfb_threshold_empirical(a, 100, 1.0, &v), CRPFB_E_PFA);
    assert_int_equal(crpfb_threshold_empirical(a, 100, NAN, &v), CRPFB_E_PFA);
    assert_int_equal(crpfb_threshold_empirical(a, 100, 1e-3, &v), CRPFB_E_TOO_FEW);
    assert_int_equal(crpfb_threshold_empirical(a, 0, 0.5, &v), CRPFB_E_TOO_FEW);
    a[40] = (crpfb_real)NAN;
    memcpy(b, a, 100 * sizeof a[0]);
    assert_int_equal(crpfb_threshold_empirical(a, 100, 0.1, &v), CRPFB_E_NONFINITE_DATA);
    assert_memory_equal(a, b, 100 * sizeof a[0]); /* unchanged */
    a[40] = (crpfb_real)INFINITY;
    assert_int_equal(crpfb_threshold_empirical(a, 100, 0.1, &v), CRPFB_E_NONFINITE_DATA);
    /* the threshold itself: 10 of 0..99 exceed 89 */
    for (i = 0; i < 100; i++) a[i] = (crpfb_real)(99 - i);
    assert_int_equal(crpfb_threshold_empirical(a, 100, 0.1, &v), CRPFB_OK);
    assert_true(v == 89);
}

/* The tail threshold at pfas down to the smallest subnormal: equal metrics
 * give their common value; spread metrics give u + mean excess * (ln(k/n) -
 * ln pfa) (the formula, in long double here), or CRPFB_E_THRESHOLD_RANGE
 * when that exceeds the real type. Never CRPFB_OK with a non-finite value. */
static void test_tail_tiny_pfa(void **state)
{
    static const double tiny[] = {1e-3, 1e-100, 1e-300, 1e-310, 4.9e-324};
    const size_t n = 1500, k = 75; /* frac 0.05 */
    crpfb_real v;
    size_t i, j;
    (void)state;
    for (j = 0; j < sizeof tiny / sizeof tiny[0]; j++) {
        for (i = 0; i < n; i++)
            a[i] = (crpfb_real)28.375;
        v = -1;
        assert_int_equal(crpfb_threshold_tail(a, n, tiny[j], 0.0, &v), CRPFB_OK);
        assert_true(v == (crpfb_real)28.375);
    }
    for (j = 0; j < sizeof tiny / sizeof tiny[0]; j++) {
        long double u = n - k - 1, ex = 0, want;
        for (i = 0; i < n; i++)
            a[i] = (crpfb_real)(double)((n - 1 - i)); /* 0 .. n-1, exact */
        for (i = n - k; i < n; i++)
            ex += (long double)i - u;
        want = u + ex / k * (logl((long double)k / n) - logl((long double)tiny[j]));
        assert_int_equal(crpfb_threshold_tail(a, n, tiny[j], 0.05, &v), CRPFB_OK);
        assert_close((double)v, (double)want, 1e-6 * (double)want);
    }
    /* near the top of the real type: the quantile overflows at small pfa */
    for (i = 0; i < n; i++)
        a[i] = (crpfb_real)((double)i / (double)n *
                            (sizeof(crpfb_real) == 4 ? 3.0e38 : 1.7e308) * 0.5);
    v = -1;
    assert_int_equal(crpfb_threshold_tail(a, n, 1e-300, 0.05, &v), CRPFB_E_THRESHOLD_RANGE);
    assert_true(v == -1);
    assert_int_equal(crpfb_threshold_tail(a, n, 0.049, 0.05, &v), CRPFB_OK); /* near u: finite */
    assert_true(isfinite((double)v));
    assert_string_equal(crpfb_status_str(CRPFB_E_THRESHOLD_RANGE), "CRPFB_E_THRESHOLD_RANGE");
}

/* The table's GEV at any pfa in (0, 1): OK only with a finite value. */
static void test_lookup_tiny_pfa(void **state)
{
    static const double tiny[] = {1e-12, 1e-300, 1e-310, 4.9e-324};
    size_t i, j;
    (void)state;
    for (i = 0; i < crpfb_threshold_table_size(); i++) {
        const crpfb_threshold_entry *t = crpfb_threshold_table_entry(i);
        for (j = 0; j < sizeof tiny / sizeof tiny[0]; j++) {
            crpfb_real v = 0;
            crpfb_status st = crpfb_threshold_lookup(&t->cfg, t->noise_shape, tiny[j],
                                                     CRPFB_THRESHOLD_GEV, &v);
            assert_true(st == CRPFB_OK || st == CRPFB_E_THRESHOLD_RANGE ||
                        st == CRPFB_E_NO_TABLE_ENTRY);
            if (st == CRPFB_OK)
                assert_true(isfinite((double)v));
        }
    }
}

static const crpfb_threshold_entry *entry_named(const char *name)
{
    size_t i;
    for (i = 0; i < crpfb_threshold_table_size(); i++)
        if (!strcmp(crpfb_threshold_table_entry(i)->name, name)) return crpfb_threshold_table_entry(i);
    return NULL;
}

/* The double build: every entry is the float build's, and refused. */
static int table_is_other_real(void)
{
    size_t i;
    crpfb_real v;
    const crpfb_threshold_entry *e;
    if (sizeof(crpfb_real) == 4)
        return 0;
    for (i = 0; i < crpfb_threshold_table_size(); i++) {
        const crpfb_threshold_entry *t = crpfb_threshold_table_entry(i);
        assert_int_equal(t->real_size, 4);
        assert_int_equal(crpfb_threshold_find(&t->cfg, t->noise_shape, &e), CRPFB_E_NO_TABLE_ENTRY);
        assert_int_equal(crpfb_threshold_lookup(&t->cfg, t->noise_shape, t->pfa[0],
                                                CRPFB_THRESHOLD_GEV, &v),
                         CRPFB_E_NO_TABLE_ENTRY);
    }
    return 1;
}

static void test_table_lookup(void **state)
{
    size_t i, j;
    crpfb_config cfg;
    crpfb_real v;
    const crpfb_threshold_entry *e;
    (void)state;
    if (table_is_other_real())
        skip();
    assert_true(crpfb_threshold_table_size() >= 1);
    assert_null(crpfb_threshold_table_entry(crpfb_threshold_table_size()));
    for (i = 0; i < crpfb_threshold_table_size(); i++) {
        const crpfb_threshold_entry *t = crpfb_threshold_table_entry(i);
        crpfb_real direct3;
        crpfb_gev g;
        assert_int_equal(crpfb_config_check(&t->cfg), CRPFB_OK);
        assert_int_equal(crpfb_threshold_find(&t->cfg, t->noise_shape, &e), CRPFB_OK);
        assert_ptr_equal(e, t);
        assert_int_equal(crpfb_threshold_entry_gev(t, &g), CRPFB_OK);
        assert_int_equal(g.cov_ok, 1);
        assert_true(t->windows >= 10000 && t->gev_windows >= 10000);
        if (t->cfg.front_end.adaptive)
            continue; /* the lookup takes its shape family's entry: test_adaptive_lookup */
        for (j = 0; j < t->n_pfa; j++) {
            crpfb_real direct;
            double se;
            assert_int_equal(crpfb_threshold_lookup(&t->cfg, t->noise_shape, t->pfa[j],
                                                    CRPFB_THRESHOLD_GEV, &v), CRPFB_OK);
            assert_true(v == (crpfb_real)t->gev[j]);
            /* the stored GEV threshold is that of the stored fit */
            assert_int_equal(crpfb_gev_threshold(&g, t->pfa[j], &direct), CRPFB_OK);
            assert_close(direct, t->gev[j], 1e-6);
            assert_int_equal(crpfb_gev_threshold_se(&g, t->pfa[j], &se), CRPFB_OK);
            assert_true(se > 0 && se < 0.1 * t->gev[j]);
            if (j > 0) assert_true(t->gev[j] > t->gev[j - 1]);
            /* auto, without the adaptive front end: the paper's GEV */
            assert_int_equal(crpfb_threshold_lookup(&t->cfg, t->noise_shape, t->pfa[j],
                                                    CRPFB_THRESHOLD_AUTO, &v), CRPFB_OK);
            assert_true(v == (crpfb_real)t->gev[j]);
            if ((double)t->windows * t->pfa[j] >= 100) {
                assert_int_equal(crpfb_threshold_lookup(&t->cfg, t->noise_shape, t->pfa[j],
                                                        CRPFB_THRESHOLD_EMPIRICAL, &v), CRPFB_OK);
                assert_true(v == (crpfb_real)t->emp[j]);
                /* GEV and empirical agree (both estimate the same quantile) */
                if (!crpfb_test_close(t->emp[j], t->gev[j], 0.05, 0))
                    fail_msg("%s pfa %g: empirical %g vs GEV %g", t->name, t->pfa[j],
                             (double)t->emp[j], (double)t->gev[j]);
            } else {
                assert_true(isnan(t->emp[j]));
                assert_int_equal(crpfb_threshold_lookup(&t->cfg, t->noise_shape, t->pfa[j],
                                                        CRPFB_THRESHOLD_EMPIRICAL, &v),
                                 CRPFB_E_NO_TABLE_ENTRY);
            }
        }
        /* an untabulated pfa: from the fit */
        assert_int_equal(crpfb_threshold_lookup(&t->cfg, t->noise_shape, 3e-3, CRPFB_THRESHOLD_GEV, &v),
                         CRPFB_OK);
        assert_true(v > t->gev[0] && v < t->gev[1]);
        assert_int_equal(crpfb_threshold_lookup(&t->cfg, t->noise_shape, 3e-3,
                                                CRPFB_THRESHOLD_AUTO, &direct3), CRPFB_OK);
        assert_true(direct3 == v);
        assert_int_equal(crpfb_threshold_lookup(&t->cfg, t->noise_shape, 3e-3,
                                                CRPFB_THRESHOLD_EMPIRICAL, &v),
                         CRPFB_E_NO_TABLE_ENTRY);
    }
    /* refused: configurations and noises the table was not made for */
    e = crpfb_threshold_table_entry(0);
    cfg = e->cfg;
    cfg.filters += 1;
    assert_int_equal(crpfb_threshold_find(&cfg, e->noise_shape, &e), CRPFB_E_NO_TABLE_ENTRY);
    assert_int_equal(crpfb_threshold_lookup(&cfg, 1.0, 1e-3, CRPFB_THRESHOLD_GEV, &v),
                     CRPFB_E_NO_TABLE_ENTRY);
    e = crpfb_threshold_table_entry(0);
    cfg = e->cfg;
    cfg.seed ^= 1;
    assert_int_equal(crpfb_threshold_lookup(&cfg, e->noise_shape, 1e-3, CRPFB_THRESHOLD_GEV, &v),
                     CRPFB_E_NO_TABLE_ENTRY);
    cfg = e->cfg;
    cfg.sigma_v *= 1.0000001;
    assert_int_equal(crpfb_threshold_lookup(&cfg, e->noise_shape, 1e-3, CRPFB_THRESHOLD_GEV, &v),
                     CRPFB_E_NO_TABLE_ENTRY);
    cfg = e->cfg;
    assert_int_equal(crpfb_threshold_lookup(&cfg, 0.7, 1e-3, CRPFB_THRESHOLD_GEV, &v),
                     CRPFB_E_NO_TABLE_ENTRY);
    /* argument errors */
    assert_int_equal(crpfb_threshold_lookup(&cfg, e->noise_shape, 0.0, CRPFB_THRESHOLD_GEV, &v),
                     CRPFB_E_PFA);
    assert_int_equal(crpfb_threshold_lookup(&cfg, e->noise_shape, 1e-3, 7, &v), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_threshold_lookup(NULL, 1.0, 1e-3, CRPFB_THRESHOLD_GEV, &v), CRPFB_E_NULL);
    assert_int_equal(crpfb_threshold_lookup(&cfg, 1.0, 1e-3, CRPFB_THRESHOLD_GEV, NULL), CRPFB_E_NULL);
    assert_int_equal(crpfb_threshold_find(&cfg, 1.0, NULL), CRPFB_E_NULL);
}

/* the paper's configurations are in the table, for both noises */
static void test_table_has_paper_entries(void **state)
{
    static const char *names[] = {"sim1/gauss", "sim1/cgg0.5", "sim2/gauss",
                                  "sim2/cgg0.5", "sim3/gauss", "sim3/cgg0.5"};
    size_t i;
    crpfb_config cfg;
    const crpfb_threshold_entry *e;
    (void)state;
    if (table_is_other_real())
        skip();
    for (i = 0; i < 6; i++) {
        e = entry_named(names[i]);
        if (e == NULL) fail_msg("no table entry %s", names[i]);
        if (i < 2) crpfb_config_sim1(&cfg);
        else if (i < 4) crpfb_config_sim2(&cfg);
        else crpfb_config_sim3(&cfg);
        assert_int_equal(crpfb_threshold_find(&cfg, (i % 2) ? 0.5 : 1.0, &e), CRPFB_OK);
        assert_string_equal(e->name, names[i]);
        assert_true(e->windows >= 100000 && e->gev_windows >= 10000);
        assert_int_equal(e->n_pfa, 5);
    }
}

/* A configuration with the adaptive front end is for unknown noise: every
 * lookup, whatever noise_shape, gives its shape family's entry (made on
 * crpfb_noise_cgg_mix), whose threshold lies within the spread of the
 * Gaussian and CGG(0.5) entries' (the family holds both and heavier tails). */
static void test_adaptive_lookup(void **state)
{
    static const char *geometries[] = {"best-sim1", "best-sim2", "best-sim3"};
    size_t g, j;
    (void)state;
    if (crpfb_threshold_table_entry(0)->real_size != sizeof(crpfb_real))
        skip();
    for (g = 0; g < 3; g++) {
        char name[32];
        const crpfb_threshold_entry *a, *b, *mix, *found;
        crpfb_config cfg;
        snprintf(name, sizeof name, "%s/gauss", geometries[g]);
        a = entry_named(name);
        snprintf(name, sizeof name, "%s/cgg0.5", geometries[g]);
        b = entry_named(name);
        snprintf(name, sizeof name, "%s/mix", geometries[g]);
        mix = entry_named(name);
        if (a == NULL || b == NULL || mix == NULL) fail_msg("no entries for %s", geometries[g]);
        assert_true(a->cfg.front_end.adaptive == 1);
        assert_true(mix->noise_shape == CRPFB_NOISE_MIX);
        assert_int_equal(crpfb_threshold_find(&a->cfg, CRPFB_NOISE_MIX, &found), CRPFB_OK);
        assert_ptr_equal(found, mix);
        for (j = 0; j < a->n_pfa; j++) {
            const double shapes[] = {1.0, 0.5, 0.3};
            const double lo = a->gev[j] < b->gev[j] ? a->gev[j] : b->gev[j];
            const double hi = a->gev[j] > b->gev[j] ? a->gev[j] : b->gev[j];
            size_t k;
            assert_true(mix->pfa[j] == a->pfa[j]);
            if (!(mix->gev[j] > lo - 0.02 * hi && mix->gev[j] < hi + 0.02 * hi))
                fail_msg("%s pfa %g: mix %g outside %g .. %g", mix->name, mix->pfa[j],
                         (double)mix->gev[j], lo, hi);
            for (k = 0; k < 3; k++) {
                crpfb_real v;
                assert_int_equal(crpfb_threshold_lookup(&a->cfg, shapes[k], a->pfa[j],
                                                        CRPFB_THRESHOLD_GEV, &v), CRPFB_OK);
                assert_true(v == mix->gev[j]);
                assert_int_equal(crpfb_threshold_lookup(&a->cfg, shapes[k], a->pfa[j],
                                                        CRPFB_THRESHOLD_AUTO, &v), CRPFB_OK);
                assert_true(v == (isnan(mix->emp[j]) ? mix->gev[j] : mix->emp[j]));
            }
        }
        /* told the noise power: the same entry, its linear windows mapped
         * onto it by the preset's moments, which must be the entry's */
        if (g == 0) crpfb_config_best_sim1(&cfg);
        else if (g == 1) crpfb_config_best_sim2(&cfg);
        else crpfb_config_best_sim3(&cfg);
        assert_int_equal(crpfb_threshold_find(&cfg, CRPFB_NOISE_MIX, &found), CRPFB_OK);
        assert_ptr_equal(found, mix);
        cfg.front_end.known_power = 1;
        assert_int_equal(crpfb_threshold_find(&cfg, CRPFB_NOISE_MIX, &found), CRPFB_E_NO_TABLE_ENTRY);
        for (j = 0; j < mix->n_pfa; j++) {
            crpfb_real v;
            assert_int_equal(crpfb_threshold_lookup(&cfg, 1.0, mix->pfa[j], CRPFB_THRESHOLD_GEV, &v),
                             CRPFB_OK);
            assert_true(v == mix->gev[j]);
        }
        {
            crpfb_config off = cfg;
            crpfb_real v;
            off.front_end.h0_sd *= 1.0001; /* not the entry's: no threshold */
            assert_int_equal(crpfb_threshold_lookup(&off, 1.0, 1e-3, CRPFB_THRESHOLD_GEV, &v),
                             CRPFB_E_NO_TABLE_ENTRY);
            off = cfg;
            off.front_end.h0_mean = 0.0; /* no map: calibrate it */
            off.front_end.h0_sd = 0.0;
            assert_int_equal(crpfb_threshold_lookup(&off, 1.0, 1e-3, CRPFB_THRESHOLD_GEV, &v),
                             CRPFB_E_NO_TABLE_ENTRY);
        }
    }
}

/* Staleness: the metrics of the first windows of every entry, recomputed by
 * this build of the detector, are the committed ones: bit for bit with a
 * kernel that does not fuse multiply-adds (scalar, SSE2: the table's
 * arithmetic), within rounding with the others. */
static void test_table_check_metrics(void **state)
{
    size_t i, k;
    static unsigned char ws[1 << 20];
    static crpfb_real z[2 * 4096];
    (void)state;
    for (i = 0; i < crpfb_threshold_table_size(); i++) {
        const crpfb_threshold_entry *t = crpfb_threshold_table_entry(i);
        crpfb_detector det;
        crpfb_result res;
        crpfb_kernel kern;
        int exact;
        size_t n = crpfb_window_length(&t->cfg);
        if (t->real_size != sizeof(crpfb_real)) {
            skip();
        }
        assert_true(crpfb_workspace_size(&t->cfg) <= sizeof ws && n <= 4096);
        assert_int_equal(crpfb_init(&det, &t->cfg, ws, sizeof ws, NULL), CRPFB_OK);
        assert_int_equal(crpfb_set_threads(&det, 1), CRPFB_OK);
        kern = crpfb_get_kernel(&det);
        /* the best presets' entries were made with the AVX2 kernel (the
         * scalar one takes 11 ms a window): within rounding on every kernel */
        exact = (kern == CRPFB_KERNEL_SCALAR || kern == CRPFB_KERNEL_SSE2) &&
                strncmp(t->name, "best-", 5) != 0;
        for (k = 0; k < t->n_check; k++) {
            float f;
            crpfb_cgg_noise src;
            src.seed = t->noise_seed;
            src.shape = t->noise_shape; /* (CRPFB_NOISE_MIX: the shape family) */
            assert_int_equal(crpfb_noise_cgg_source(&src, t->first_window + k, z, n), CRPFB_OK);
            assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
            f = (float)res.metric;
            if (!exact) {
                if (fabs((double)f - (double)t->check[k]) > 1e-5 * fabs((double)t->check[k]))
                    fail_msg("%s window %zu: metric %.9g, table %.9g (kernel %s)", t->name, k,
                             (double)f, (double)t->check[k], crpfb_kernel_name(kern));
            } else if (memcmp(&f, &t->check[k], sizeof f) != 0)
                fail_msg("%s window %zu: metric %a, table %a: the table was made by another "
                         "detector kernel (make threshold-table)", t->name, k, (double)f,
                         (double)t->check[k]);
        }
    }
}

static crpfb_real metrics[NMAX];
static double work[NMAX + 1];
static crpfb_real window[2 * 512];

/* The small entry, regenerated by crpfb_calibrate exactly as the generator
 * does, is the committed one bit for bit. */
static void test_table_regenerate_small_entry(void **state)
{
    const crpfb_threshold_entry *t = entry_named("sim2-m64/gauss");
    static unsigned char ws[1 << 18];
    crpfb_detector det;
    crpfb_calibration cal;
    crpfb_cgg_noise noise;
    crpfb_gev gev;
    crpfb_real gthr[CRPFB_TABLE_MAX_PFA], ethr[CRPFB_TABLE_MAX_PFA];
    float f;
    uint32_t j;
    (void)state;
    assert_non_null(t);
    if (t->real_size != sizeof(crpfb_real)) skip();
    assert_true(t->windows <= NMAX && crpfb_window_length(&t->cfg) <= 512);
    assert_int_equal(crpfb_init(&det, &t->cfg, ws, sizeof ws, NULL), CRPFB_OK);
    assert_int_equal(crpfb_set_threads(&det, 1), CRPFB_OK); /* (the result does not depend on it) */
    /* the generator's arithmetic: scalar, or SSE2, which gives the same bits faster */
    assert_int_equal(crpfb_set_kernel(&det, crpfb_kernel_available(CRPFB_KERNEL_SSE2)
                                                ? CRPFB_KERNEL_SSE2
                                                : CRPFB_KERNEL_SCALAR),
                     CRPFB_OK);
    noise.seed = t->noise_seed;
    noise.shape = t->noise_shape;
    memset(&cal, 0, sizeof cal);
    cal.noise = crpfb_noise_cgg_source;
    cal.noise_ctx = &noise;
    cal.first_window = t->first_window;
    cal.windows = t->windows;
    cal.gev_windows = t->gev_windows;
    cal.pfa = t->pfa;
    cal.n_pfa = t->n_pfa;
    assert_int_equal(crpfb_calibrate(&det, &cal, window, crpfb_window_length(&t->cfg), metrics, work,
                                     sizeof work, &gev, gthr, ethr),
                     CRPFB_OK);
#define SAME(x, y) do { f = (float)(x); if (memcmp(&f, &(y), sizeof f)) \
        fail_msg("%s: %s = %a, table %a", t->name, #y, (double)f, (double)(y)); } while (0)
    SAME(gev.mu, t->mu);
    SAME(gev.sigma, t->sigma);
    SAME(gev.xi, t->xi);
    assert_true(gev.nll == t->nll);
    for (j = 0; j < t->n_pfa; j++) {
        SAME(gthr[j], t->gev[j]);
        if (!isnan(t->emp[j])) SAME(ethr[j], t->emp[j]);
    }
    for (j = 0; j < t->n_check; j++) SAME(metrics[j], t->check[j]);
#undef SAME
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rank_rule),
        cmocka_unit_test(test_empirical_selection),
        cmocka_unit_test(test_empirical_errors),
        cmocka_unit_test(test_table_lookup),
        cmocka_unit_test(test_table_has_paper_entries),
        cmocka_unit_test(test_adaptive_lookup),
        cmocka_unit_test(test_table_check_metrics),
        cmocka_unit_test(test_table_regenerate_small_entry),
        cmocka_unit_test(test_tail_tiny_pfa),
        cmocka_unit_test(test_lookup_tiny_pfa),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
