/*
 * test_followup_search.c - the follow-up's tabled offset search against the
 * direct correlation, in double, of every cell of every span.
 *
 * One filter with sigma_v = 0 follows a straight line (f0 + c0 t, from
 * crpfb_filter_trajectory), so the follow-up's quadratic fit of each span
 * is that line, and with bank_weight = 0 and whole = 0 the metric is the sum
 * over the levels' spans of max over cells (i, j) of
 * |sum_n z_n e^{-j 2 pi (f0 t + c0 t^2 / 2 + i n / (2 Ls) + j n (n - Ls) / (2 Ls^2))}|^2 / Ls,
 * n the sample in the span, t its time. The cases vary the sample rate, L
 * (multiples of 16 or not: the padded tails), K, the levels and the
 * numbers of cells, with noise and a chirp near the line. Run once per
 * kernel by make unit-kernels.
 */
#include "test_common.h"

#define CASES 40
#define MAX_N 1024
static double ws[(1u << 21) / sizeof(double)];
static crpfb_real z[2 * MAX_N];

static uint64_t lcg(uint64_t *s)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return *s >> 11;
}

static double unif(uint64_t *s)
{
    return ((double)lcg(s) + 0.5) / 9007199254740992.0;
}

/* the direct maximum over the cells of span [n0, n0 + Ls) */
static double direct_max(const crpfb_real *w, uint32_t n0, uint32_t Ls, double fs, double f0,
                         double c0, int nf, int nc)
{
    const double two_pi = 6.28318530717958647692;
    double best = 0.0;
    int i, j;
    for (j = -nc; j <= nc; j++)
        for (i = -nf; i <= nf; i++) {
            double re = 0.0, im = 0.0, p;
            uint32_t n;
            for (n = 0; n < Ls; n++) {
                const double t = (double)(n0 + n) / fs;
                const double turns = f0 * t + 0.5 * c0 * t * t + (double)i * n / (2.0 * Ls) +
                                     (double)j * n * ((double)n - Ls) / (2.0 * (double)Ls * Ls);
                const double ph = two_pi * (turns - floor(turns));
                const double zr = w[2 * (n0 + n)], zi = w[2 * (n0 + n) + 1];
                re += zr * cos(ph) + zi * sin(ph);
                im += zi * cos(ph) - zr * sin(ph);
            }
            p = (re * re + im * im) / Ls;
            best = p > best ? p : best;
        }
    return best;
}

static void test_search_is_the_direct_maximum(void **state)
{
    static const uint32_t Ls_of[4] = {8, 12, 20, 32};
    uint64_t s = 20261223;
    int c;
    (void)state;
    for (c = 0; c < CASES; c++) {
        crpfb_config cfg;
        crpfb_detector det;
        crpfb_result res;
        crpfb_real f[64], ch[64];
        const int nf = (int)(lcg(&s) % 7), nc = (int)(lcg(&s) % 7);
        double want = 0.0, f0, c0, df, dc;
        uint32_t n, N, l;
        crpfb_config_sim1(&cfg);
        cfg.sample_rate = lcg(&s) % 2 ? 512.0 : 256.0;
        cfg.samples_per_sub = Ls_of[lcg(&s) % 4];
        cfg.subs_per_block = 2u << (lcg(&s) % 3); /* 2, 4, 8 */
        cfg.filters = 1;
        cfg.sigma_v = 0.0; /* a straight line */
        cfg.f_min = -40.0;
        cfg.f_max = 40.0;
        cfg.c_min = -60.0;
        cfg.c_max = 60.0;
        cfg.seed = lcg(&s);
        cfg.followup.candidates = 1;
        cfg.followup.spans = 1;
        cfg.followup.levels = 1 + (uint32_t)(lcg(&s) % 2);
        cfg.followup.freq_cells = (uint32_t)nf;
        cfg.followup.chirp_cells = (uint32_t)nc;
        cfg.followup.whole = 0;
        cfg.followup.bank_weight = 0.0;
        N = cfg.subs_per_block * cfg.samples_per_sub;
        assert_true(N <= MAX_N);
        assert_int_equal(crpfb_test_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
        assert_int_equal(crpfb_filter_trajectory(&det, 0, 0, f, ch), CRPFB_OK);
        f0 = f[0];
        c0 = ch[0];
        /* noise, and a chirp a few cells off the line */
        df = (unif(&s) - 0.5) * 4.0 * cfg.sample_rate / N;
        dc = (unif(&s) - 0.5) * 4.0 * cfg.sample_rate * cfg.sample_rate / ((double)N * N);
        for (n = 0; n < N; n++) {
            const double t = n / cfg.sample_rate;
            const double ph = 6.28318530717958647692 * ((f0 + df) * t + 0.5 * (c0 + dc) * t * t);
            z[2 * n] = (crpfb_real)(0.8 * cos(ph) + sqrt(-log(unif(&s))) * cos(6.283185307 * unif(&s)));
            z[2 * n + 1] = (crpfb_real)(0.8 * sin(ph) + sqrt(-log(unif(&s))) * sin(6.283185307 * unif(&s)));
        }
        assert_int_equal(crpfb_process(&det, z, N, &res), CRPFB_OK);
        for (l = 0; l < cfg.followup.levels; l++) {
            const uint32_t S = 1u << l, Ls = N / S;
            uint32_t k;
            for (k = 0; k < S; k++)
                want += direct_max(z, k * Ls, Ls, cfg.sample_rate, f0, c0, nf, nc);
        }
        if (fabs(res.metric - want) > 1e-4 * want + 1e-3) {
            fprintf(stderr, "case %d: fs %g L %u K %u levels %u cells %d x %d: %.6f, direct %.6f\n", c,
                    cfg.sample_rate, cfg.samples_per_sub, cfg.subs_per_block, cfg.followup.levels, nf,
                    nc, res.metric, want);
            fail();
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_search_is_the_direct_maximum),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
