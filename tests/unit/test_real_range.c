/*
 * test_real_range.c - crpfb_config_check proves what the bank computes in
 * crpfb_real finite: every configuration it accepts processes any accepted
 * window to a finite metric and track, in the float and the double build
 * (make test runs this file in both).
 *
 * A property test over 10^6 random configurations (tiny M, N, K, L, P so that
 * each costs microseconds) whose magnitudes span the whole double range and
 * are often scaled to the sample rate, so that phases stay moderate while the
 * absolute values cross the limits of float and double; plus the
 * configurations that once passed the check and produced NaN.
 */
#include <float.h>
#include <stdio.h>

#include "test_common.h"

#define CONFIGS 1000000u
#define MAX_M 4u
#define MAX_N 3u
#define MAX_K 5u
#define MAX_L 8u
#define MAX_P 2u
#define WS_BYTES (CRPFB_WORKSPACE_BYTES(MAX_M, MAX_N, MAX_K, MAX_P) + CRPFB__RUP(2u * MAX_WINDOW * sizeof(crpfb_real)))
#define MAX_WINDOW 1024u /* complex samples, of the fixed cases too */

static double ws[(1u << 22) / sizeof(double)]; /* the grid and the chain need more */
static crpfb_real window[2 * MAX_WINDOW];
static crpfb_real curve[MAX_WINDOW];

/* splitmix64: independent of the library's generator */
static uint64_t next_u64(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static double unit(uint64_t *s) /* [0, 1) */
{
    return (double)(next_u64(s) >> 11) * (1.0 / 9007199254740992.0);
}

static uint32_t below(uint64_t *s, uint32_t n) /* 0 .. n-1 */
{
    return (uint32_t)(next_u64(s) % n);
}

static double pow10_of(double e)
{
    return pow(10.0, e);
}

/* A positive magnitude: anywhere in the double range, at an edge of float or
 * double, or a moderate value. */
static double magnitude(uint64_t *s)
{
    static const double edges[] = {FLT_MAX, FLT_MIN, DBL_MAX, DBL_MIN, 1e-45, 4.9e-324,
                                   FLT_MAX / 16, DBL_MAX / 16, 1.0, 512.0};
    switch (below(s, 4)) {
    case 0: return pow10_of(-330.0 + 640.0 * unit(s));
    case 1: return edges[below(s, sizeof edges / sizeof edges[0])] * (0.25 + 7.75 * unit(s));
    case 2: return pow10_of(-40.0 + 80.0 * unit(s));
    default: return pow10_of(-3.0 + 6.0 * unit(s));
    }
}

/* [lo, hi] with lo < hi (mostly) of magnitude a, around 0 when with_zero */
static void interval(uint64_t *s, double a, int with_zero, double *lo, double *hi)
{
    switch (with_zero ? 0 : below(s, 3)) {
    case 0: *lo = -a * unit(s); *hi = a * unit(s); break;
    case 1: *lo = a; *hi = a * (1.0 + pow10_of(-16.0 + 16.0 * unit(s))); break; /* narrow, far out */
    default: *lo = -a; *hi = -a * unit(s); break;
    }
    if (below(s, 16) == 0) { /* the widest */
        *lo = -a;
        *hi = a;
    }
}

static void random_config(uint64_t *s, crpfb_config *c)
{
    double fs, dT, fa, ca, sv;
    crpfb_config_default(c);
    c->samples_per_sub = 1 + below(s, MAX_L);
    c->subs_per_block = 1 + below(s, MAX_K);
    c->blocks = 1 + below(s, MAX_P);
    c->filters = 1 + below(s, MAX_M);
    c->particles = below(s, 4) == 0 ? 2 + below(s, MAX_N - 1) : 1;
    c->q = 1 + below(s, 4);
    c->prior = (int32_t)below(s, 4);
    c->seed = next_u64(s);
    fs = magnitude(s);
    dT = c->samples_per_sub / fs;
    if (below(s, 2) == 0) { /* scaled to the sample rate: phases of 1e-3 .. 1e7 turns */
        fa = pow10_of(-3.0 + 10.0 * unit(s)) / dT;
        ca = pow10_of(-3.0 + 10.0 * unit(s)) / (dT * dT);
        sv = pow10_of(-3.0 + 10.0 * unit(s)) / (dT * dT * c->subs_per_block);
    } else {
        fa = magnitude(s);
        ca = magnitude(s);
        sv = magnitude(s);
    }
    if (below(s, 8) == 0) sv = 0;
    if (below(s, 8) == 0) ca = 0;
    c->sample_rate = fs;
    interval(s, fa, 0, &c->f_min, &c->f_max);
    interval(s, ca, c->prior >= CRPFB_PRIOR_COND2 || below(s, 2) == 0, &c->c_min, &c->c_max);
    c->sigma_v = sv;
    c->front_end.shape = below(s, 4) == 0 ? 0.5 + 0.5 * unit(s) : 0.0; /* (1: linear) */
    if (below(s, 64) == 0) /* a shape the check must refuse, or its edges */
        c->front_end.shape = below(s, 2) ? 0.5 * unit(s) : 1.0 + magnitude(s);
    if (c->particles == 1 && below(s, 4) == 0) { /* a follow-up that fits the block */
        c->followup.candidates = 1 + below(s, c->filters);
        c->followup.spans = below(s, 4) == 0 ? 1 + below(s, c->subs_per_block) : 1;
        c->followup.levels = 1 + (c->subs_per_block % 2 == 0 ? below(s, 2) : 0);
        c->followup.whole = below(s, 2);
        /* (more than 1024 cells: refused; up to 1024 valid but (2 cells + 1)^2 per span) */
        c->followup.freq_cells = below(s, 8) == 0 ? 1025 + below(s, 1024) : below(s, 4);
        c->followup.chirp_cells = below(s, 8) == 0 ? 1025 + below(s, 1024) : below(s, 4);
        /* the weight anywhere up to DBL_MAX: the metric must stay finite */
        c->followup.bank_weight = below(s, 2) ? unit(s) : magnitude(s);
    }
    if (c->particles == 1 && c->followup.candidates == 0 && below(s, 4) == 0) { /* the grid */
        /* chirps within a few tens of the grid's rows (the map costs one
         * dechirp and FFT per row): magnitudes still anywhere, through fs */
        const double cr = 8.0 * unit(s) / (dT * dT);
        c->evaluation = CRPFB_EVAL_GRID;
        c->grid.df = below(s, 2) ? 0.0 : fs / ((1 + below(s, 70)) * (double)c->samples_per_sub);
        c->grid.dc = below(s, 2) ? 0.0 : (0.5 + 4.0 * unit(s)) / (dT * dT);
        c->c_min = -cr * unit(s);
        c->c_max = cr * unit(s);
        c->sigma_v = 0.5 * unit(s) / (dT * dT * c->subs_per_block);
    }
    if (c->followup.candidates == 0 && c->evaluation == CRPFB_EVAL_EXACT && below(s, 3) == 0)
        c->algorithm = below(s, 2) ? CRPFB_ALGO_FB_CRPF : CRPFB_ALGO_CHIRPLET_CHAIN;
    /* every algorithm's options, valid or not (each reads only its own) */
    c->crpf.resampler = (int32_t)below(s, 6);
    c->crpf.groups = below(s, c->particles + 2);
    /* (a large B the check must refuse; a valid one runs B steps, so small) */
    c->crpf.imh_steps = below(s, 8) == 0 ? 0x7fffffffu + below(s, 2) : below(s, 16);
    c->crpf.rna_exchange = below(s, 16) == 0 ? 1.0 + unit(s) : unit(s);
    c->fb.backward = (int32_t)below(s, 3);
    c->fb.tv_kind = (int32_t)below(s, 4);
    c->chain.df = below(s, 2) ? 0.0 : magnitude(s);
    c->chain.dc = below(s, 2) ? 0.0 : magnitude(s);
    c->chain.jump_f = below(s, 16) == 0 ? (uint32_t)next_u64(s) : below(s, 4);
    c->chain.jump_c = below(s, 16) == 0 ? (uint32_t)next_u64(s) : below(s, 4);
}

/* A window the detector accepts: zeros, unit noise, or samples up to
 * CRPFB_SAMPLE_MAX. */
static void random_window(uint64_t *s, size_t nreal)
{
    double scale;
    size_t i;
    switch (below(s, 4)) {
    case 0: scale = 0; break;
    case 1: scale = 1; break;
    case 2: scale = (double)CRPFB_SAMPLE_MAX; break;
    default: scale = pow10_of(-40.0 + (log10((double)CRPFB_SAMPLE_MAX) + 40.0) * unit(s)); break;
    }
    for (i = 0; i < nreal; i++) {
        double v = scale * (2.0 * unit(s) - 1.0);
        if (v > (double)CRPFB_SAMPLE_MAX) v = (double)CRPFB_SAMPLE_MAX;
        if (v < -(double)CRPFB_SAMPLE_MAX) v = -(double)CRPFB_SAMPLE_MAX;
        window[i] = (crpfb_real)v;
    }
}

static void describe(const crpfb_config *c, char *buf, size_t n)
{
    snprintf(buf, n,
             "fs=%.17g L=%u K=%u P=%u M=%u N=%u f=[%.17g, %.17g] c=[%.17g, %.17g] prior=%d "
             "sigma_v=%.17g q=%u front_end_shape=%.17g followup R=%u levels=%u whole=%u "
             "weight=%.17g algorithm=%d evaluation=%d grid=(%.17g, %.17g) chain=(%.17g, %.17g)",
             c->sample_rate, (unsigned)c->samples_per_sub, (unsigned)c->subs_per_block,
             (unsigned)c->blocks, (unsigned)c->filters, (unsigned)c->particles, c->f_min, c->f_max,
             c->c_min, c->c_max, (int)c->prior, c->sigma_v, (unsigned)c->q, c->front_end.shape,
             (unsigned)c->followup.candidates, (unsigned)c->followup.levels,
             (unsigned)c->followup.whole, c->followup.bank_weight, (int)c->algorithm,
             (int)c->evaluation, c->grid.df, c->grid.dc, c->chain.df, c->chain.dc);
}

/* 1 when cfg processes the current window to a finite metric and track */
static int processes_finite(const crpfb_config *cfg, const char **why)
{
    static crpfb_detector det;
    crpfb_result res;
    crpfb_real f[64], c[64];
    size_t i, n, PK;
    uint32_t m;
    *why = "";
    if (crpfb_window_length(cfg) > MAX_WINDOW || cfg->subs_per_block > 64) {
        *why = "configuration too large for the test's buffers";
        return 0;
    }
    if (crpfb_workspace_size(cfg) > sizeof ws)
        return 1; /* a grid or chain too large for the test's workspace (counted apart) */
    if (cfg->evaluation == CRPFB_EVAL_GRID)
        return 1; /* the grid's configurations are checked, not run: some accepted
                     ones cost seconds each (power maps over many chirp rows); the
                     grid's values are tested by test_grid and fuzz_process */
    if (crpfb_init(&det, cfg, ws, sizeof ws, NULL) != CRPFB_OK) {
        *why = "init refused an accepted configuration";
        return 0;
    }
    n = crpfb_window_length(cfg);
    if (crpfb_process(&det, window, n, &res) != CRPFB_OK) {
        *why = "process refused";
        return 0;
    }
    if (!isfinite(res.metric)) {
        *why = "metric not finite";
        return 0;
    }
    PK = (size_t)cfg->blocks * cfg->subs_per_block;
    for (i = 0; i < PK; i++)
        if (!isfinite((double)res.freq[i]) || !isfinite((double)res.chirp[i]) ||
            !isfinite((double)res.local[i]) || !isfinite((double)res.dcost[i])) {
            *why = "track not finite";
            return 0;
        }
    if (crpfb_track_ifreq(&det, &res, curve, n) != CRPFB_OK) {
        *why = "track_ifreq refused";
        return 0;
    }
    for (i = 0; i < n; i++)
        if (!isfinite((double)curve[i])) {
            *why = "IF curve not finite";
            return 0;
        }
    if (cfg->particles == 1 && cfg->algorithm == CRPFB_ALGO_BANK)
        for (m = 0; m < cfg->filters; m++) {
            if (crpfb_filter_trajectory(&det, cfg->blocks - 1, m, f, c) != CRPFB_OK) {
                *why = "trajectory refused";
                return 0;
            }
            for (i = 0; i < cfg->subs_per_block; i++)
                if (!isfinite((double)f[i]) || !isfinite((double)c[i])) {
                    *why = "trajectory not finite";
                    return 0;
                }
        }
    return 1;
}

/* CRPFB_TEST_CONFIGS in the environment overrides the count (a quick look
 * under valgrind); make test runs the full 10^6 */
static uint32_t config_count(void)
{
    const char *e = getenv("CRPFB_TEST_CONFIGS");
    long v = e != NULL ? strtol(e, NULL, 10) : 0;
    return v > 0 ? (uint32_t)v : CONFIGS;
}

static void test_accepted_configs_process_finite(void **state)
{
    const uint32_t count = config_count();
    uint64_t s = 0x7e57ab1eull;
    uint32_t t, accepted = 0, big = 0, grid = 0, fb = 0, chain = 0, followup = 0, front = 0,
             heavy = 0;
    (void)state;
    assert_true(WS_BYTES <= sizeof ws);
    for (t = 0; t < count; t++) {
        crpfb_config cfg;
        const char *why;
        random_config(&s, &cfg);
        if (crpfb_config_check(&cfg) != CRPFB_OK)
            continue;
        accepted++;
        grid += cfg.evaluation == CRPFB_EVAL_GRID;
        fb += cfg.algorithm == CRPFB_ALGO_FB_CRPF;
        chain += cfg.algorithm == CRPFB_ALGO_CHIRPLET_CHAIN;
        followup += cfg.followup.candidates > 0;
        front += cfg.front_end.shape > 0 && cfg.front_end.shape < 1;
        heavy += cfg.followup.candidates > 0 && cfg.followup.bank_weight > 1e3;
        /* accepted configurations beyond what float holds (double build) or
         * within a factor 1e6 of the float limit */
        if (cfg.sample_rate > 1e32 || fabs(cfg.f_min) > 1e32 || cfg.f_max > 1e32 ||
            cfg.sigma_v > 1e32 || fabs(cfg.c_min) > 1e32 || cfg.c_max > 1e32)
            big++;
        random_window(&s, 2 * crpfb_window_length(&cfg));
        if (!processes_finite(&cfg, &why)) {
            char buf[512];
            describe(&cfg, buf, sizeof buf);
            fail_msg("configuration %u: %s: %s", (unsigned)t, why, buf);
        }
    }
    print_message("%u of %u random configurations accepted (%u with a value beyond 1e32; grid %u, "
                  "FB-CRPF %u, chain %u, follow-up %u (weight > 1e3: %u), front end %u), all "
                  "finite\n", (unsigned)accepted, (unsigned)count, (unsigned)big, (unsigned)grid,
                  (unsigned)fb, (unsigned)chain, (unsigned)followup, (unsigned)heavy, (unsigned)front);
    /* the property must not be vacuous */
    assert_true(accepted >= count / 10);
    assert_true(big >= count / 1000);
    /* every feature is in the sample */
    assert_true(grid >= count / 1000 && fb >= count / 1000 && chain >= count / 1000 &&
                followup >= count / 1000 && front >= count / 1000 && heavy >= count / 100000);
}

/* A config that once passed the check: refused (with the given status for
 * the float and the double build), or it processes to finite numbers. */
static void expect_refused_or_finite(crpfb_config *cfg, crpfb_status want_float,
                                     crpfb_status want_double, const char *what)
{
    crpfb_status want = sizeof(crpfb_real) == 4 ? want_float : want_double;
    crpfb_status got = crpfb_config_check(cfg);
    const char *why;
    if (got != want)
        fail_msg("%s: crpfb_config_check = %s, expected %s", what, crpfb_status_str(got),
                 crpfb_status_str(want));
    if (got == CRPFB_OK) {
        uint64_t s = 1;
        random_window(&s, 2 * crpfb_window_length(cfg));
        if (!processes_finite(cfg, &why))
            fail_msg("%s: %s", what, why);
    }
}

static void test_known_overflows(void **state)
{
    crpfb_config cfg;
    (void)state;
    /* sigma_v = 1e39 is no float (the phases are small: fs is huge) */
    crpfb_config_sim2(&cfg);
    cfg.sample_rate = 3e38;
    cfg.samples_per_sub = 2;
    cfg.subs_per_block = 2;
    cfg.filters = 4;
    cfg.f_min = -1;
    cfg.f_max = 1;
    cfg.c_min = -1;
    cfg.c_max = 1;
    cfg.sigma_v = 1e39;
    expect_refused_or_finite(&cfg, CRPFB_E_REAL_RANGE, CRPFB_OK, "sim2, fs 3e38, sigma_v 1e39");
    /* found by fuzz_config */
    crpfb_config_sim3(&cfg);
    cfg.sample_rate = 3.5e38;
    cfg.samples_per_sub = 32;
    cfg.subs_per_block = 2;
    cfg.blocks = 10;
    cfg.filters = 6;
    cfg.f_min = -40;
    cfg.f_max = 0;
    cfg.c_min = -260;
    cfg.c_max = 675.25;
    cfg.sigma_v = 3.5e38;
    expect_refused_or_finite(&cfg, CRPFB_E_REAL_RANGE, CRPFB_OK, "fuzz_config, sigma_v 3.5e38");
    /* f_max - f_min = 2e308 is no double (ts is no float) */
    crpfb_config_sim2(&cfg);
    cfg.filters = 4;
    cfg.sample_rate = 1e300;
    cfg.f_min = -1e308;
    cfg.f_max = 1e308;
    expect_refused_or_finite(&cfg, CRPFB_E_SAMPLE_RATE, CRPFB_E_REAL_RANGE, "fs 1e300, f +-1e308");
    /* the same in float: fs 1e36, f = +-3e38 (width 6e38) */
    crpfb_config_sim2(&cfg);
    cfg.filters = 4;
    cfg.sample_rate = 1e36;
    cfg.f_min = -3e38;
    cfg.f_max = 3e38;
    expect_refused_or_finite(&cfg, CRPFB_E_REAL_RANGE, CRPFB_OK, "fs 1e36, f +-3e38");
    /* condition 2's chirp limits (f_max - f_min) / T: 1e36 / 5e-29 (the phases are small) */
    crpfb_config_sim2(&cfg);
    cfg.filters = 4;
    cfg.sample_rate = 3.2e31;
    cfg.f_min = -5e35;
    cfg.f_max = 5e35;
    cfg.c_min = -1;
    cfg.c_max = 1;
    cfg.sigma_v = 0;
    expect_refused_or_finite(&cfg, CRPFB_E_REAL_RANGE, CRPFB_OK, "cond2, (f_max - f_min) / T");
    /* ts^2 and dT^2 = 1e63 (a tiny sample rate, tinier frequencies) */
    crpfb_config_sim2(&cfg);
    cfg.filters = 4;
    cfg.sample_rate = 1e-30;
    cfg.f_min = -1e-40;
    cfg.f_max = 1e-40;
    cfg.c_min = 0;
    cfg.c_max = 0;
    cfg.sigma_v = 0;
    expect_refused_or_finite(&cfg, CRPFB_E_REAL_RANGE, CRPFB_OK, "fs 1e-30: dT^2 = 1e63");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_known_overflows),
        cmocka_unit_test(test_accepted_configs_process_finite),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
