/*
 * test_check_order.c - which status a configuration with a bad paper field
 * gets does not depend on the options around it: the model's bounds
 * (sample rate, phase range, real range of the paper's fields) are reported
 * as they are without the follow-up, the front end or the grid. The
 * reference is the same configuration with the option off.
 */
#include "test_common.h"

/* paper fields the model refuses, each with every option's default */
static void bad_model(int i, crpfb_config *cfg)
{
    switch (i) {
    case 0:
        if (sizeof(crpfb_real) < sizeof(double))
            cfg->sample_rate = 1e300; /* ts not positive in float */
        else
            cfg->sigma_v = 1e300; /* (double holds that ts) */
        break;
    case 1:
        cfg->sigma_v = 1e37; /* the states' excursion: an atom's phase */
        break;
    case 2:
        cfg->sample_rate = 1e-30; /* dT^2 beyond the real type */
        break;
    default:
        cfg->f_min = -1e30; /* phases of the range's ends */
        cfg->f_max = 1e30;
        break;
    }
}

static crpfb_status status_without_options(int i)
{
    crpfb_config cfg;
    crpfb_config_sim2(&cfg);
    bad_model(i, &cfg);
    return crpfb_config_check(&cfg);
}

static void test_followup_does_not_hide_the_model(void **state)
{
    int i;
    (void)state;
    for (i = 0; i < 4; i++) {
        const crpfb_status want = status_without_options(i);
        crpfb_config cfg;
        crpfb_status st;
        assert_int_not_equal(want, CRPFB_OK);
        crpfb_config_beyond_paper(&cfg); /* the follow-up and the front end */
        bad_model(i, &cfg);
        st = crpfb_config_check(&cfg);
        if (st != want)
            fail_msg("case %d with the follow-up: %s, without: %s", i, crpfb_status_str(st),
                     crpfb_status_str(want));
        crpfb_config_beyond_paper(&cfg);
        cfg.front_end.shape = 0.0; /* the follow-up alone */
        bad_model(i, &cfg);
        assert_int_equal(crpfb_config_check(&cfg), want);
        crpfb_config_sim2(&cfg);
        cfg.front_end.shape = 0.5; /* the front end alone */
        bad_model(i, &cfg);
        assert_int_equal(crpfb_config_check(&cfg), want);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_followup_does_not_hide_the_model),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
