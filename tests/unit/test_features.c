/* test_features.c - each optional feature (CRPFB_WITH_*, crpfb_config.h):
 * built, a configuration asking for it runs; left out, it is refused with
 * CRPFB_E_NOT_BUILT and nothing written. Built in every configuration of
 * tests/configs/ (host_minimal leaves every feature out). */
#include <stdlib.h>
#include <string.h>

#include "test_common.h"

static unsigned char ws[1u << 20] __attribute__((aligned(64)));

/* cfg asks for one feature: with it built, init succeeds; else it is refused */
static void expect(const crpfb_config *cfg, int built, const char *what)
{
    crpfb_detector det, before;
    crpfb_status want = built ? CRPFB_OK : CRPFB_E_NOT_BUILT;
    crpfb_status st = crpfb_config_check(cfg);
    if (st != want)
        fail_msg("%s: check gave %s, expected %s", what, crpfb_status_str(st), crpfb_status_str(want));
    assert_true((crpfb_workspace_size(cfg) == 0) == !built);
    memset(&det, 0x5a, sizeof det);
    before = det;
    st = crpfb_init(&det, cfg, ws, sizeof ws, NULL);
    assert_int_equal(st, want);
    if (!built)
        assert_memory_equal(&det, &before, sizeof det);
}

static void small(crpfb_config *cfg)
{
    crpfb_config_sim2(cfg);
    cfg->filters = 64;
}

static void test_each_feature(void **state)
{
    crpfb_config cfg;
    (void)state;
    small(&cfg); /* the paper's detector is always built */
    expect(&cfg, 1, "exact bank");
    small(&cfg);
    cfg.evaluation = CRPFB_EVAL_GRID;
    expect(&cfg, CRPFB_WITH_GRID, "grid");
    small(&cfg);
    cfg.particles = 8;
    expect(&cfg, CRPFB_WITH_CRPF, "crpf");
    small(&cfg);
    cfg.particles = 8;
    cfg.algorithm = CRPFB_ALGO_FB_CRPF;
    expect(&cfg, CRPFB_WITH_FB_CRPF, "fb-crpf");
    small(&cfg);
    cfg.algorithm = CRPFB_ALGO_CHIRPLET_CHAIN;
    expect(&cfg, CRPFB_WITH_CHAIN, "chain");
    small(&cfg);
    cfg.followup.candidates = 4;
    cfg.followup.spans = 2;
    expect(&cfg, CRPFB_WITH_FOLLOWUP, "followup");
    cfg.followup.keep = 1;
    expect(&cfg, CRPFB_WITH_FOLLOWUP && CRPFB_WITH_FOLLOWUP_KEEP, "followup keep");
    small(&cfg);
    cfg.front_end.shape = 0.5;
    expect(&cfg, CRPFB_WITH_FRONT_END, "front end 0.5");
    small(&cfg);
    cfg.front_end.shape = 0.7;
    expect(&cfg, CRPFB_WITH_FRONT_END && CRPFB_FRONT_END_ANY_SHAPE, "front end 0.7");
    small(&cfg);
    cfg.front_end.adaptive = 1;
    expect(&cfg, CRPFB_WITH_FRONT_END && CRPFB_FRONT_END_ANY_SHAPE, "adaptive front end");
    small(&cfg);
    cfg.whiten.order = 8;
    expect(&cfg, CRPFB_WITH_WHITEN, "whiten");
    assert_string_equal(crpfb_status_str(CRPFB_E_NOT_BUILT), "CRPFB_E_NOT_BUILT");
}

/* A left-out feature's bad options are still no reason to run: the check
 * of what is built is unchanged (a bad grid step is refused as before). */
static void test_bad_options_of_built(void **state)
{
    crpfb_config cfg;
    (void)state;
    small(&cfg);
    cfg.evaluation = CRPFB_EVAL_GRID;
    cfg.grid.df = 5.0; /* not sample_rate / (R L) */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_WITH_GRID ? CRPFB_E_GRID_STEP : CRPFB_E_NOT_BUILT);
    small(&cfg);
    cfg.followup.candidates = 4;
    cfg.followup.spans = 3; /* does not divide K */
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_WITH_FOLLOWUP ? CRPFB_E_FOLLOWUP : CRPFB_E_NOT_BUILT);
}

/* A front-end shape that is not off (0 or 1) is never run as the paper's
 * detector: out of its range it is refused as before when the front end is
 * built, and as not built when it is left out; 0 and 1 run everywhere. */
static void test_front_end_shapes(void **state)
{
    static const double bad[] = {2.0, -1.0, 0.25, 1.0 + 1e-12, -0.0 - 1e-300};
    crpfb_config cfg;
    size_t i;
    (void)state;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        small(&cfg);
        cfg.front_end.shape = bad[i];
        if (crpfb_config_check(&cfg) != (CRPFB_WITH_FRONT_END ? CRPFB_E_FRONT_END : CRPFB_E_NOT_BUILT))
            fail_msg("shape %g: %s", bad[i], crpfb_status_str(crpfb_config_check(&cfg)));
        assert_int_equal(crpfb_workspace_size(&cfg), 0);
    }
    small(&cfg);
    cfg.front_end.shape = NAN;
    assert_int_equal(crpfb_config_check(&cfg),
                     CRPFB_WITH_FRONT_END ? CRPFB_E_FRONT_END : CRPFB_E_NOT_BUILT);
    small(&cfg);
    cfg.front_end.shape = 1.0;
    expect(&cfg, 1, "front end shape 1 (off)");
}

/* followup.bank_weight: the follow-up's statistic must stay finite for
 * every window the detector accepts, so a weight that could overflow it is
 * refused (1e300, DBL_MAX in float; 1e20 in double). */
static void test_followup_weight(void **state)
{
    static const double bad[] = {1e300, 1.79769313486231570815e308, 1e20, 1e7};
    crpfb_config cfg;
    size_t i;
    (void)state;
    if (!CRPFB_WITH_FOLLOWUP)
        skip();
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        crpfb_config_beyond_paper(&cfg);
        cfg.front_end.shape = 0.0;
        cfg.followup.bank_weight = bad[i];
        assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_FOLLOWUP);
    }
    crpfb_config_beyond_paper(&cfg);
    cfg.front_end.shape = 0.0;
    cfg.followup.bank_weight = CRPFB_FOLLOWUP_WEIGHT_MAX;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    {
        /* the largest weight on samples at CRPFB_SAMPLE_MAX: a finite metric */
        const size_t n = crpfb_window_length(&cfg);
        crpfb_real *z = malloc(2 * n * sizeof *z);
        crpfb_detector det;
        crpfb_result res;
        size_t j;
        assert_non_null(z);
        for (j = 0; j < 2 * n; j++)
            z[j] = (j % 3 == 0 ? -1 : 1) * CRPFB_SAMPLE_MAX;
        assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
        assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
        assert_true(res.metric == res.metric && res.metric < 1.79769313486231570815e308);
        free(z);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_feature),
        cmocka_unit_test(test_bad_options_of_built),
        cmocka_unit_test(test_front_end_shapes),
        cmocka_unit_test(test_followup_weight),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
