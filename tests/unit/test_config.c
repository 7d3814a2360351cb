/*
 * test_config.c - crpfb_config_check, the paper's configurations and
 * crpfb_status_str.
 *
 * Expected statuses are those documented next to each code in crpfb_types.h;
 * the paper's settings are those of docs/spec.md §8.
 */
#include "test_common.h"

#define ARRAY_LEN(a) (sizeof(a) / sizeof((a)[0]))

static void valid(crpfb_config *cfg)
{
    crpfb_config_default(cfg);
}

static void expect(const crpfb_config *cfg, crpfb_status want, const char *what)
{
    crpfb_status got = crpfb_config_check(cfg);
    if (got != want)
        fail_msg("%s: crpfb_config_check = %s (%d), expected %s (%d)", what,
                 crpfb_status_str(got), (int)got, crpfb_status_str(want), (int)want);
}

static double bad_values[3];

static int setup(void **state)
{
    (void)state;
    bad_values[0] = NAN;
    bad_values[1] = INFINITY;
    bad_values[2] = -INFINITY;
    return 0;
}

static void test_default_is_valid(void **state)
{
    crpfb_config cfg;
    (void)state;
    valid(&cfg);
    expect(&cfg, CRPFB_OK, "default");
    assert_int_equal(crpfb_config_check(NULL), CRPFB_E_NULL);
}

static void test_sample_rate(void **state)
{
    static const double bad[] = {0.0, -0.0, -1.0, -512.0};
    crpfb_config cfg;
    size_t t;
    (void)state;
    for (t = 0; t < ARRAY_LEN(bad); t++) {
        valid(&cfg);
        cfg.sample_rate = bad[t];
        expect(&cfg, CRPFB_E_SAMPLE_RATE, "sample_rate <= 0");
    }
    for (t = 0; t < ARRAY_LEN(bad_values); t++) {
        valid(&cfg);
        cfg.sample_rate = bad_values[t];
        expect(&cfg, CRPFB_E_SAMPLE_RATE, "sample_rate not finite");
    }
    valid(&cfg);
    cfg.sample_rate = 64.0;
    expect(&cfg, CRPFB_OK, "small positive sample_rate");
    valid(&cfg);
    cfg.sample_rate = 1e-3; /* 32000 s subintervals: 2.6e6 turns of phase at 80 Hz */
    expect(&cfg, sizeof(crpfb_real) == 4 ? CRPFB_E_PHASE_RANGE : CRPFB_OK,
           "sample_rate so small the phases leave the float range");
    valid(&cfg);
    cfg.sample_rate = 1e-40; /* ts = 1e40 is not a float; in double, the phases overflow */
    expect(&cfg, sizeof(crpfb_real) == 4 ? CRPFB_E_SAMPLE_RATE : CRPFB_E_PHASE_RANGE,
           "ts beyond the real type");
}

static void test_zero_sizes(void **state)
{
    crpfb_config cfg;
    (void)state;
    valid(&cfg);
    cfg.samples_per_sub = 0;
    expect(&cfg, CRPFB_E_SAMPLES_PER_SUB, "samples_per_sub = 0");
    valid(&cfg);
    cfg.subs_per_block = 0;
    expect(&cfg, CRPFB_E_SUBS_PER_BLOCK, "subs_per_block = 0");
    valid(&cfg);
    cfg.blocks = 0;
    expect(&cfg, CRPFB_E_BLOCKS, "blocks = 0");
    valid(&cfg);
    cfg.filters = 0;
    expect(&cfg, CRPFB_E_FILTERS, "filters = 0");
    valid(&cfg);
    cfg.particles = 0;
    expect(&cfg, CRPFB_E_PARTICLES, "particles = 0");

    /* one of each is fine */
    valid(&cfg);
    cfg.samples_per_sub = 1;
    cfg.subs_per_block = 1;
    cfg.blocks = 1;
    cfg.filters = 1;
    cfg.particles = 1;
    expect(&cfg, CRPFB_OK, "all sizes 1");
}

static void test_freq_range(void **state)
{
    crpfb_config cfg;
    size_t t;
    (void)state;
    valid(&cfg);
    cfg.f_min = cfg.f_max;
    expect(&cfg, CRPFB_E_FREQ_RANGE, "f_min == f_max");
    valid(&cfg);
    cfg.f_min = 10.0;
    cfg.f_max = -10.0;
    expect(&cfg, CRPFB_E_FREQ_RANGE, "f_min > f_max");
    for (t = 0; t < ARRAY_LEN(bad_values); t++) {
        valid(&cfg);
        cfg.f_min = bad_values[t];
        expect(&cfg, CRPFB_E_FREQ_RANGE, "f_min not finite");
        valid(&cfg);
        cfg.f_max = bad_values[t];
        expect(&cfg, CRPFB_E_FREQ_RANGE, "f_max not finite");
    }
    valid(&cfg);
    cfg.f_min = -INFINITY;
    cfg.f_max = INFINITY;
    expect(&cfg, CRPFB_E_FREQ_RANGE, "f range infinite");
    valid(&cfg);
    cfg.f_min = 100.0;
    cfg.f_max = 100.5;
    expect(&cfg, CRPFB_OK, "narrow positive f range");
}

static void test_chirp_range(void **state)
{
    static const int32_t priors[] = {CRPFB_PRIOR_FULL, CRPFB_PRIOR_COND1, CRPFB_PRIOR_COND2,
                                     CRPFB_PRIOR_COND3};
    crpfb_config cfg;
    size_t t, p;
    (void)state;
    for (p = 0; p < ARRAY_LEN(priors); p++) {
        valid(&cfg);
        cfg.prior = priors[p];
        cfg.c_min = 130.0;
        cfg.c_max = 120.0;
        expect(&cfg, CRPFB_E_CHIRP_RANGE, "c_min > c_max");
        valid(&cfg);
        cfg.prior = priors[p];
        cfg.c_min = 0.0;
        cfg.c_max = -1e-9;
        expect(&cfg, CRPFB_E_CHIRP_RANGE, "c_min > c_max near 0");
        for (t = 0; t < ARRAY_LEN(bad_values); t++) {
            valid(&cfg);
            cfg.prior = priors[p];
            cfg.c_min = bad_values[t];
            expect(&cfg, CRPFB_E_CHIRP_RANGE, "c_min not finite");
            valid(&cfg);
            cfg.prior = priors[p];
            cfg.c_max = bad_values[t];
            expect(&cfg, CRPFB_E_CHIRP_RANGE, "c_max not finite");
        }
        /* c_min == c_max is a point: allowed */
        valid(&cfg);
        cfg.prior = priors[p];
        cfg.c_min = 0.0;
        cfg.c_max = 0.0;
        expect(&cfg, CRPFB_OK, "c_min == c_max == 0");
        /* a range touching 0 is allowed for every prior */
        valid(&cfg);
        cfg.prior = priors[p];
        cfg.c_min = 0.0;
        cfg.c_max = 50.0;
        expect(&cfg, CRPFB_OK, "c range [0, 50]");
        valid(&cfg);
        cfg.prior = priors[p];
        cfg.c_min = -50.0;
        cfg.c_max = 0.0;
        expect(&cfg, CRPFB_OK, "c range [-50, 0]");
    }
    /* conditions 2 and 3: 0 must lie in [c_min, c_max]; FULL and COND1 do
     * not care */
    for (p = 0; p < ARRAY_LEN(priors); p++) {
        int needs_zero = priors[p] == CRPFB_PRIOR_COND2 || priors[p] == CRPFB_PRIOR_COND3;
        crpfb_status want = needs_zero ? CRPFB_E_CHIRP_RANGE : CRPFB_OK;
        valid(&cfg);
        cfg.prior = priors[p];
        cfg.c_min = 10.0;
        cfg.c_max = 20.0;
        expect(&cfg, want, "c range [10, 20]");
        valid(&cfg);
        cfg.prior = priors[p];
        cfg.c_min = -20.0;
        cfg.c_max = -10.0;
        expect(&cfg, want, "c range [-20, -10]");
        valid(&cfg);
        cfg.prior = priors[p];
        cfg.c_min = 1e-6;
        cfg.c_max = 1e-6;
        expect(&cfg, want, "c range {1e-6}");
    }
}

static void test_prior(void **state)
{
    static const int32_t bad[] = {-1, 4, 5, 100, INT32_MAX, INT32_MIN};
    crpfb_config cfg;
    size_t t;
    int32_t p;
    (void)state;
    for (t = 0; t < ARRAY_LEN(bad); t++) {
        valid(&cfg);
        cfg.prior = bad[t];
        expect(&cfg, CRPFB_E_PRIOR, "unknown prior");
    }
    for (p = CRPFB_PRIOR_FULL; p <= CRPFB_PRIOR_COND3; p++) {
        valid(&cfg);
        cfg.prior = p;
        expect(&cfg, CRPFB_OK, "known prior");
    }
}

static void test_sigma_v(void **state)
{
    crpfb_config cfg;
    size_t t;
    (void)state;
    valid(&cfg);
    cfg.sigma_v = -1.0;
    expect(&cfg, CRPFB_E_SIGMA_V, "sigma_v < 0");
    valid(&cfg);
    cfg.sigma_v = -1e-300;
    expect(&cfg, CRPFB_E_SIGMA_V, "sigma_v slightly < 0");
    for (t = 0; t < ARRAY_LEN(bad_values); t++) {
        valid(&cfg);
        cfg.sigma_v = bad_values[t];
        expect(&cfg, CRPFB_E_SIGMA_V, "sigma_v not finite");
    }
    valid(&cfg);
    cfg.sigma_v = 0.0;
    expect(&cfg, CRPFB_OK, "sigma_v = 0");
    valid(&cfg);
    cfg.sigma_v = 1e3;
    expect(&cfg, CRPFB_OK, "sigma_v large");
    valid(&cfg);
    cfg.sigma_v = 1e6;
    expect(&cfg, sizeof(crpfb_real) == 4 ? CRPFB_E_PHASE_RANGE : CRPFB_OK,
           "sigma_v so large the chirp's phase leaves the range");
}

static void test_q(void **state)
{
    crpfb_config cfg;
    (void)state;
    valid(&cfg);
    cfg.particles = 2;
    cfg.q = 0;
    expect(&cfg, CRPFB_E_Q, "q = 0, N = 2");
    valid(&cfg);
    cfg.particles = 400;
    cfg.q = 0;
    expect(&cfg, CRPFB_E_Q, "q = 0, N = 400");
    valid(&cfg);
    cfg.particles = 1;
    cfg.q = 0;
    expect(&cfg, CRPFB_OK, "q = 0, N = 1 (no resampling)");
    valid(&cfg);
    cfg.particles = 2;
    cfg.q = 1;
    expect(&cfg, CRPFB_OK, "q = 1, N = 2");
}

/* Values finite in double but beyond what the real type can phase: refused,
 * never undefined behaviour later (f_max = 1e39 is no float; the bound on
 * the states' excursion follows the documented formula). */
static void test_phase_range(void **state)
{
    crpfb_config cfg;
    double dT, F;
    (void)state;
    valid(&cfg);
    cfg.f_max = 1e39;
    expect(&cfg, CRPFB_E_PHASE_RANGE, "f_max = 1e39");
    valid(&cfg);
    cfg.c_max = 3e38;
    expect(&cfg, CRPFB_E_PHASE_RANGE, "c_max = 3e38");
    valid(&cfg);
    cfg.sigma_v = 1e39;
    expect(&cfg, CRPFB_E_PHASE_RANGE, "sigma_v = 1e39");
    valid(&cfg);
    cfg.sample_rate = 1e300; /* ts rounds to 0 in float */
    expect(&cfg, sizeof(crpfb_real) == 4 ? CRPFB_E_SAMPLE_RATE : CRPFB_OK, "sample_rate = 1e300");
    /* just inside and just outside the bound for a wide f range */
    valid(&cfg);
    cfg.sigma_v = 0;
    cfg.c_min = cfg.c_max = 0;
    cfg.prior = CRPFB_PRIOR_COND1;
    dT = cfg.samples_per_sub / cfg.sample_rate;
    /* with no chirp and sigma_v = 0 the phase bound is max|f| dT */
    F = (sizeof(crpfb_real) == 4 ? 1048576.0 : 281474976710656.0) / dT;
    cfg.f_min = -0.99 * F;
    cfg.f_max = 0.99 * F;
    expect(&cfg, CRPFB_OK, "phase just inside the bound");
    cfg.f_max = 1.01 * F;
    expect(&cfg, CRPFB_E_PHASE_RANGE, "phase just outside the bound");
}

/* Products of sizes that cannot be indexed with 32 bits. */
static void test_size_overflow(void **state)
{
    crpfb_config cfg;
    (void)state;

    /* P*K*L = 2^33 complex samples per window */
    valid(&cfg);
    cfg.samples_per_sub = 1u << 17;
    cfg.subs_per_block = 1u << 16;
    expect(&cfg, CRPFB_E_SIZE_OVERFLOW, "P*K*L = 2^33");
    assert_int_equal(crpfb_window_length(&cfg), 0);

    /* the same product spread over blocks */
    valid(&cfg);
    cfg.prior = CRPFB_PRIOR_COND3;
    cfg.samples_per_sub = 1u << 11;
    cfg.subs_per_block = 1u << 11;
    cfg.blocks = 1u << 11;
    expect(&cfg, CRPFB_E_SIZE_OVERFLOW, "P*K*L = 2^33 over blocks");

    /* every size at its maximum */
    valid(&cfg);
    cfg.prior = CRPFB_PRIOR_COND3;
    cfg.samples_per_sub = UINT32_MAX;
    cfg.subs_per_block = UINT32_MAX;
    cfg.blocks = UINT32_MAX;
    cfg.filters = UINT32_MAX;
    cfg.particles = UINT32_MAX;
    expect(&cfg, CRPFB_E_SIZE_OVERFLOW, "all sizes UINT32_MAX");

    /* M*P = 2^33 cumulated costs */
    valid(&cfg);
    cfg.prior = CRPFB_PRIOR_COND3;
    cfg.samples_per_sub = 1;
    cfg.subs_per_block = 1;
    cfg.blocks = 1u << 13;
    cfg.filters = 1u << 20;
    expect(&cfg, CRPFB_E_SIZE_OVERFLOW, "M*P = 2^33");

    /* large but representable */
    valid(&cfg);
    cfg.filters = 1000000u;
    expect(&cfg, CRPFB_OK, "M = 10^6");
    valid(&cfg);
    cfg.samples_per_sub = 1u << 12;
    cfg.subs_per_block = 1u << 12;
    cfg.sample_rate = 1e6; /* (so the atoms' phases stay in range: see test_phase_range) */
    expect(&cfg, CRPFB_OK, "P*K*L = 2^24");
    assert_int_equal(crpfb_window_length(&cfg), (size_t)1 << 24);
}

/* ---- the paper's configurations (docs/spec.md §8) -------------------------- */

static void check_common(const crpfb_config *cfg, const char *name)
{
    if (crpfb_config_check(cfg) != CRPFB_OK)
        fail_msg("%s is not valid: %s", name, crpfb_status_str(crpfb_config_check(cfg)));
    assert_true(cfg->sample_rate == 512.0);   /* ts = 1/512 s */
    assert_int_equal(cfg->samples_per_sub, 32); /* dT = 1/16 s */
    assert_int_equal(cfg->filters, 2000);
    assert_int_equal(cfg->particles, 1);
    assert_int_equal(cfg->q, 5);
    assert_true(isfinite(cfg->sigma_v) && cfg->sigma_v >= 0.0);
}

static void test_sim1(void **state)
{
    crpfb_config cfg;
    (void)state;
    memset(&cfg, 0xa5, sizeof cfg);
    crpfb_config_sim1(&cfg);
    check_common(&cfg, "sim1");
    /* T = 0.5 s, K = 8, condition 1, f in [-80, 80], c in [-120, 120] */
    assert_int_equal(cfg.subs_per_block, 8);
    assert_int_equal(cfg.blocks, 1);
    assert_int_equal(cfg.prior, CRPFB_PRIOR_COND1);
    assert_true(cfg.f_min == -80.0 && cfg.f_max == 80.0);
    assert_true(cfg.c_min == -120.0 && cfg.c_max == 120.0);
    assert_true(cfg.sigma_v == 5.0); /* the s1 default of docs/spec.md §2 */
    assert_true((double)cfg.subs_per_block * cfg.samples_per_sub / cfg.sample_rate == 0.5);
    assert_int_equal(crpfb_window_length(&cfg), 8 * 32);
}

static void test_sim2(void **state)
{
    crpfb_config cfg;
    (void)state;
    memset(&cfg, 0xa5, sizeof cfg);
    crpfb_config_sim2(&cfg);
    check_common(&cfg, "sim2");
    /* T = 1 s, K = 16, condition 2, same ranges */
    assert_int_equal(cfg.subs_per_block, 16);
    assert_int_equal(cfg.blocks, 1);
    assert_int_equal(cfg.prior, CRPFB_PRIOR_COND2);
    assert_true(cfg.f_min == -80.0 && cfg.f_max == 80.0);
    assert_true(cfg.c_min == -120.0 && cfg.c_max == 120.0);
    assert_true(cfg.sigma_v == 5.0);
    assert_true((double)cfg.subs_per_block * cfg.samples_per_sub / cfg.sample_rate == 1.0);
    assert_int_equal(crpfb_window_length(&cfg), 16 * 32);
}

static void test_sim3(void **state)
{
    crpfb_config cfg;
    (void)state;
    memset(&cfg, 0xa5, sizeof cfg);
    crpfb_config_sim3(&cfg);
    check_common(&cfg, "sim3");
    /* T = 1 s as 4 blocks x 4 subintervals, condition 3,
     * f in [-40, 40], c in [-260, 260] */
    assert_int_equal(cfg.subs_per_block, 4);
    assert_int_equal(cfg.blocks, 4);
    assert_int_equal(cfg.prior, CRPFB_PRIOR_COND3);
    assert_true(cfg.f_min == -40.0 && cfg.f_max == 40.0);
    assert_true(cfg.c_min == -260.0 && cfg.c_max == 260.0);
    assert_true((double)cfg.blocks * cfg.subs_per_block * cfg.samples_per_sub / cfg.sample_rate == 1.0);
    assert_int_equal(crpfb_window_length(&cfg), 4 * 4 * 32);
}

static void test_default_is_sim2(void **state)
{
    crpfb_config d, s;
    (void)state;
    memset(&d, 0x5a, sizeof d);
    memset(&s, 0xa5, sizeof s);
    crpfb_config_default(&d);
    crpfb_config_sim2(&s);
    assert_true(d.sample_rate == s.sample_rate);
    assert_int_equal(d.samples_per_sub, s.samples_per_sub);
    assert_int_equal(d.subs_per_block, s.subs_per_block);
    assert_int_equal(d.blocks, s.blocks);
    assert_int_equal(d.filters, s.filters);
    assert_int_equal(d.particles, s.particles);
    assert_true(d.f_min == s.f_min && d.f_max == s.f_max);
    assert_true(d.c_min == s.c_min && d.c_max == s.c_max);
    assert_int_equal(d.prior, s.prior);
    assert_true(d.sigma_v == s.sigma_v);
    assert_int_equal(d.q, s.q);
    assert_true(d.seed == s.seed);
}

static void test_window_length(void **state)
{
    crpfb_config cfg;
    (void)state;
    valid(&cfg);
    cfg.prior = CRPFB_PRIOR_COND3;
    cfg.samples_per_sub = 7;
    cfg.subs_per_block = 5;
    cfg.blocks = 3;
    assert_int_equal(crpfb_window_length(&cfg), 7 * 5 * 3);
    cfg.blocks = 0;
    assert_int_equal(crpfb_window_length(&cfg), 0);
    valid(&cfg);
    cfg.f_min = NAN;
    assert_int_equal(crpfb_window_length(&cfg), 0);
    assert_int_equal(crpfb_window_length(NULL), 0);
}

/* ---- status names ------------------------------------------------------- */

#define S(x) {x, #x}
static const struct {
    crpfb_status s;
    const char *name;
} statuses[] = {
    S(CRPFB_OK),
    S(CRPFB_E_NULL),
    S(CRPFB_E_ARGUMENT),
    S(CRPFB_E_NOT_INIT),
    S(CRPFB_E_SAMPLE_RATE),
    S(CRPFB_E_SAMPLES_PER_SUB),
    S(CRPFB_E_SUBS_PER_BLOCK),
    S(CRPFB_E_BLOCKS),
    S(CRPFB_E_FILTERS),
    S(CRPFB_E_PARTICLES),
    S(CRPFB_E_FREQ_RANGE),
    S(CRPFB_E_CHIRP_RANGE),
    S(CRPFB_E_PRIOR),
    S(CRPFB_E_SIGMA_V),
    S(CRPFB_E_Q),
    S(CRPFB_E_SIZE_OVERFLOW),
    S(CRPFB_E_PHASE_RANGE),
    S(CRPFB_E_FOLLOWUP),
    S(CRPFB_E_WHITEN),
    S(CRPFB_E_EVALUATION),
    S(CRPFB_E_GRID_STEP),
    S(CRPFB_E_REAL_RANGE),
    S(CRPFB_E_FRONT_END),
    S(CRPFB_E_WORKSPACE_SMALL),
    S(CRPFB_E_WORKSPACE_ALIGN),
    S(CRPFB_E_THREADS),
    S(CRPFB_E_KERNEL),
    S(CRPFB_E_ABI),
    S(CRPFB_E_WINDOW_LENGTH),
    S(CRPFB_E_NONFINITE_INPUT),
    S(CRPFB_E_NO_RESULT),
    S(CRPFB_E_INPUT_RANGE),
    S(CRPFB_E_WINDOW_OVERLAP),
    S(CRPFB_E_TOO_FEW),
    S(CRPFB_E_NONFINITE_DATA),
    S(CRPFB_E_GEV_DEGENERATE),
    S(CRPFB_E_GEV_PARAM),
    S(CRPFB_E_PFA),
    S(CRPFB_E_WORK_SMALL),
    S(CRPFB_E_GEV_NO_CONVERGENCE),
    S(CRPFB_E_GEV_SUPPORT),
    S(CRPFB_E_NO_TABLE_ENTRY),
    S(CRPFB_E_CALLBACK),
    S(CRPFB_E_ALGORITHM),
    S(CRPFB_E_RESAMPLER),
    S(CRPFB_E_GROUPS),
    S(CRPFB_E_IMH_STEPS),
    S(CRPFB_E_RNA_EXCHANGE),
    S(CRPFB_E_BACKWARD),
    S(CRPFB_E_TV_KIND),
    S(CRPFB_E_CHAIN_GRID),
    S(CRPFB_E_NOT_BUILT),
    S(CRPFB_E_THRESHOLD_RANGE),
    S(CRPFB_E_HULL_PFA),
    S(CRPFB_E_HULL_WORK_SMALL),
};
#undef S

static void test_status_names(void **state)
{
    size_t a, b;
    (void)state;
    for (a = 0; a < ARRAY_LEN(statuses); a++) {
        const char *got = crpfb_status_str(statuses[a].s);
        assert_non_null(got);
        if (strcmp(got, statuses[a].name) != 0)
            fail_msg("crpfb_status_str(%d) = \"%s\", expected \"%s\"", (int)statuses[a].s, got,
                     statuses[a].name);
        for (b = 0; b < a; b++)
            assert_true(statuses[a].s != statuses[b].s); /* the table itself */
    }
}

static void test_status_unknown(void **state)
{
    int v;
    (void)state;
    for (v = -200; v <= 200; v++) {
        size_t a;
        int listed = 0;
        for (a = 0; a < ARRAY_LEN(statuses); a++)
            listed |= (int)statuses[a].s == v;
        if (!listed) {
            const char *got = crpfb_status_str((crpfb_status)v);
            assert_non_null(got);
            if (strcmp(got, "CRPFB_E_UNKNOWN") != 0)
                fail_msg("crpfb_status_str(%d) = \"%s\", expected \"CRPFB_E_UNKNOWN\"", v, got);
        }
    }
    assert_string_equal(crpfb_status_str((crpfb_status)INT32_MIN), "CRPFB_E_UNKNOWN");
    assert_string_equal(crpfb_status_str((crpfb_status)INT32_MAX), "CRPFB_E_UNKNOWN");
}

static void test_version(void **state)
{
    (void)state;
    assert_int_equal(crpfb_version(), CRPFB_VERSION);
    assert_int_equal(CRPFB_VERSION, (CRPFB_VERSION_MAJOR << 16) | (CRPFB_VERSION_MINOR << 8) |
                                        CRPFB_VERSION_PATCH);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_is_valid),
        cmocka_unit_test(test_sample_rate),
        cmocka_unit_test(test_zero_sizes),
        cmocka_unit_test(test_freq_range),
        cmocka_unit_test(test_chirp_range),
        cmocka_unit_test(test_prior),
        cmocka_unit_test(test_sigma_v),
        cmocka_unit_test(test_q),
        cmocka_unit_test(test_phase_range),
        cmocka_unit_test(test_size_overflow),
        cmocka_unit_test(test_sim1),
        cmocka_unit_test(test_sim2),
        cmocka_unit_test(test_sim3),
        cmocka_unit_test(test_default_is_sim2),
        cmocka_unit_test(test_window_length),
        cmocka_unit_test(test_status_names),
        cmocka_unit_test(test_status_unknown),
        cmocka_unit_test(test_version),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
