/* test_whiten.c - the whitening stage (crpfb_config.whiten,
 * crpfb_background_learn): Levinson-Durbin against a direct solve of the
 * Toeplitz normal equations on known AR processes, an AR(1) recovered, a
 * tone notched, white noise passed almost unchanged, a chirp crossing the
 * tone's frequency still found, and the refusals. (The whole stage against
 * the numpy reference model: tests/python/test_whiten.py; the stream's
 * false-alarm rates: test_stream_whiten there.) */
#include "test_common.h"

#define N 512 /* sim2's window */
#define P 8
#define BYTES (CRPFB_WORKSPACE_BYTES(64, 1, 16, 1) + CRPFB_WHITEN_BYTES(P, 16, 32, 1))
static unsigned char ws[BYTES] __attribute__((aligned(64)));
static unsigned char ws_plain[CRPFB_WORKSPACE_BYTES(64, 1, 16, 1)] __attribute__((aligned(64)));
static crpfb_real z[2 * N];

/* ---- test signals: a reproducible complex Gaussian stream ------------------- */
static uint64_t lcg = 88172645463325252ull;

static double uniform01(void)
{
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    return ((double)(lcg >> 11) + 0.5) / 9007199254740992.0;
}

/* unit-power circular complex Gaussian sample */
static void cnormal(double *re, double *im)
{
    const double r = sqrt(-log(uniform01())), t = 2.0 * M_PI * uniform01();
    *re = r * cos(t);
    *im = r * sin(t);
}

/* The AR process x[k] = sum_j c_j x[k-j] + w[k] (c complex, q taps), kept
 * running across windows in state (q complex), plus a tone of power tone2 at
 * ftone Hz (phase running in *ph), plus a chirp of amplitude chirp from -60
 * to +60 Hz over the window. */
typedef struct source {
    int q;
    double c[2 * 4];
    double state[2 * 4];
    double tone2, ftone, ph;
    double chirp;
} source;

static void fill(source *s, crpfb_real *out)
{
    int k, j;
    for (k = 0; k < N; k++) {
        double xr, xi, t = (double)k / 512.0;
        cnormal(&xr, &xi);
        for (j = 0; j < s->q; j++) {
            const double cr = s->c[2 * j], ci = s->c[2 * j + 1];
            xr += cr * s->state[2 * j] - ci * s->state[2 * j + 1];
            xi += cr * s->state[2 * j + 1] + ci * s->state[2 * j];
        }
        for (j = s->q - 1; j > 0; j--) {
            s->state[2 * j] = s->state[2 * (j - 1)];
            s->state[2 * j + 1] = s->state[2 * (j - 1) + 1];
        }
        if (s->q > 0) {
            s->state[0] = xr;
            s->state[1] = xi;
        }
        if (s->tone2 > 0) {
            xr += sqrt(s->tone2) * cos(s->ph);
            xi += sqrt(s->tone2) * sin(s->ph);
            s->ph = fmod(s->ph + 2.0 * M_PI * s->ftone / 512.0, 2.0 * M_PI);
        }
        if (s->chirp > 0) { /* f(t) = -60 + 120 t */
            const double ph = 2.0 * M_PI * (-60.0 * t + 60.0 * t * t);
            xr += s->chirp * cos(ph);
            xi += s->chirp * sin(ph);
        }
        out[2 * k] = (crpfb_real)xr;
        out[2 * k + 1] = (crpfb_real)xi;
    }
}

static void small(crpfb_config *cfg, uint32_t order)
{
    crpfb_config_sim2(cfg);
    cfg->filters = 64;
    cfg->whiten.order = order;
}

static void init(crpfb_detector *det, uint32_t order)
{
    crpfb_config cfg;
    small(&cfg, order);
    assert_int_equal(crpfb_init(det, &cfg, order ? ws : ws_plain, order ? sizeof ws : sizeof ws_plain,
                                NULL),
                     CRPFB_OK);
    assert_int_equal(crpfb_set_threshold(det, HUGE_VAL), CRPFB_OK);
}

static double metric(crpfb_detector *det, const crpfb_real *w)
{
    crpfb_result res;
    assert_int_equal(crpfb_process(det, w, N, &res), CRPFB_OK);
    return res.metric;
}

/* ---- an independent design: the normal equations solved directly ------------ */

/* r[0..p] of one window, biased, in double */
static void autocorr(const crpfb_real *w, int p, double *r)
{
    int j, k;
    for (j = 0; j <= p; j++) {
        double sr = 0, si = 0;
        for (k = j; k < N; k++) {
            sr += (double)w[2 * k] * w[2 * (k - j)] + (double)w[2 * k + 1] * w[2 * (k - j) + 1];
            si += (double)w[2 * k + 1] * w[2 * (k - j)] - (double)w[2 * k] * w[2 * (k - j) + 1];
        }
        r[2 * j] = sr / N;
        r[2 * j + 1] = si / N;
    }
}

/* sum_j a_j r[i-j] = -r[i], i, j = 1..p, r[-m] = conj(r[m]), r[0] loaded:
 * complex Gaussian elimination with partial pivoting. a[0] = 1; *gain =
 * sqrt(E0 / Ep). */
static void direct_pef(const double *r, int p, double *a, double *gain)
{
    double A[P][P][2], b[P][2];
    const double r0 = r[0] * (1.0 + CRPFB_WHITEN_LOADING);
    double E;
    int i, j, k;
    for (i = 0; i < p; i++) {
        for (j = 0; j < p; j++) {
            const int m = i - j;
            if (m == 0) {
                A[i][j][0] = r0;
                A[i][j][1] = 0;
            } else if (m > 0) {
                A[i][j][0] = r[2 * m];
                A[i][j][1] = r[2 * m + 1];
            } else {
                A[i][j][0] = r[-2 * m];
                A[i][j][1] = -r[-2 * m + 1];
            }
        }
        b[i][0] = -r[2 * (i + 1)];
        b[i][1] = -r[2 * (i + 1) + 1];
    }
    for (k = 0; k < p; k++) {
        int piv = k;
        for (i = k + 1; i < p; i++)
            if (hypot(A[i][k][0], A[i][k][1]) > hypot(A[piv][k][0], A[piv][k][1]))
                piv = i;
        if (piv != k) {
            for (j = 0; j < p; j++) {
                double t0 = A[k][j][0], t1 = A[k][j][1];
                A[k][j][0] = A[piv][j][0];
                A[k][j][1] = A[piv][j][1];
                A[piv][j][0] = t0;
                A[piv][j][1] = t1;
            }
            {
                double t0 = b[k][0], t1 = b[k][1];
                b[k][0] = b[piv][0];
                b[k][1] = b[piv][1];
                b[piv][0] = t0;
                b[piv][1] = t1;
            }
        }
        for (i = k + 1; i < p; i++) {
            const double d = A[k][k][0] * A[k][k][0] + A[k][k][1] * A[k][k][1];
            const double fr = (A[i][k][0] * A[k][k][0] + A[i][k][1] * A[k][k][1]) / d;
            const double fi = (A[i][k][1] * A[k][k][0] - A[i][k][0] * A[k][k][1]) / d;
            for (j = k; j < p; j++) {
                A[i][j][0] -= fr * A[k][j][0] - fi * A[k][j][1];
                A[i][j][1] -= fr * A[k][j][1] + fi * A[k][j][0];
            }
            b[i][0] -= fr * b[k][0] - fi * b[k][1];
            b[i][1] -= fr * b[k][1] + fi * b[k][0];
        }
    }
    for (i = p - 1; i >= 0; i--) {
        double sr = b[i][0], si = b[i][1], d, xr, xi;
        for (j = i + 1; j < p; j++) {
            sr -= A[i][j][0] * a[2 * (j + 1)] - A[i][j][1] * a[2 * (j + 1) + 1];
            si -= A[i][j][0] * a[2 * (j + 1) + 1] + A[i][j][1] * a[2 * (j + 1)];
        }
        d = A[i][i][0] * A[i][i][0] + A[i][i][1] * A[i][i][1];
        xr = (sr * A[i][i][0] + si * A[i][i][1]) / d;
        xi = (si * A[i][i][0] - sr * A[i][i][1]) / d;
        a[2 * (i + 1)] = xr;
        a[2 * (i + 1) + 1] = xi;
    }
    a[0] = 1;
    a[1] = 0;
    E = r0; /* E_p = r0 + sum_j a_j conj(r[j]) */
    for (j = 1; j <= p; j++)
        E += a[2 * j] * r[2 * j] + a[2 * j + 1] * r[2 * j + 1];
    *gain = sqrt(r0 / E);
}

/* Levinson-Durbin on known AR(2) and AR(3) backgrounds, through the
 * learned filter, equals the direct solve on the same autocorrelation (the
 * mean of the windows' own, as the detector accumulates them). */
static void test_levinson_equals_direct_solve(void **state)
{
    static const source procs[] = {
        {2, {0.9195, -0.1757, -0.3671, 0.3092}, {0}, 0, 0, 0, 0}, /* poles 0.8 e^{0.5j}, 0.6 e^{-1.2j} */
        {3, {0.5, 0.5, 0.2, -0.3, -0.1, 0.2}, {0}, 0, 0, 0, 0},   /* poles of modulus 0.42..0.80 */
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof procs / sizeof procs[0]; i++) {
        crpfb_detector det;
        source s = procs[i];
        double rsum[2 * (P + 1)] = {0}, r[2 * (P + 1)], a[2 * (P + 1)], want[2 * (P + 1)];
        double gain, want_gain;
        uint32_t order, windows;
        int w, j;
        init(&det, P);
        for (w = 0; w < 16; w++) {
            fill(&s, z);
            assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_OK);
            autocorr(z, P, r);
            for (j = 0; j < 2 * (P + 1); j++)
                rsum[j] += r[j] / 16.0;
        }
        assert_int_equal(crpfb_background_filter(&det, a, 2 * (P + 1), &order, &gain, &windows),
                         CRPFB_OK);
        assert_int_equal(order, P);
        assert_int_equal(windows, 16);
        direct_pef(rsum, P, want, &want_gain);
        for (j = 0; j < 2 * (P + 1); j++)
            if (fabs(a[j] - want[j]) > 1e-9)
                fail_msg("process %zu: a[%d] = %.12g, direct solve %.12g", i, j, a[j], want[j]);
        assert_true(crpfb_test_close(gain, want_gain, 1e-10, 0));
        /* and the process's own coefficients: a_j = -c_j for j <= q, ~0 beyond */
        for (j = 1; j <= P; j++) {
            const double cr = j <= s.q ? -s.c[2 * (j - 1)] : 0, ci = j <= s.q ? -s.c[2 * (j - 1) + 1] : 0;
            if (hypot(a[2 * j] - cr, a[2 * j + 1] - ci) > 0.05)
                fail_msg("process %zu: a_%d = %g%+gi, expected %g%+gi", i, j, a[2 * j],
                         a[2 * j + 1], cr, ci);
        }
    }
}

/* AR(1) pole 0.9: a_1 = -0.9, the rest near 0, and the gain the ratio of
 * the process's power to its innovation's, sqrt(1 / (1 - 0.81)). */
static void test_ar1_recovered(void **state)
{
    crpfb_detector det;
    source s = {1, {0.9, 0}, {0}, 0, 0, 0, 0};
    double a[2 * (P + 1)], gain;
    uint32_t order, windows;
    int w, j;
    (void)state;
    init(&det, P);
    for (w = 0; w < 64; w++) {
        fill(&s, z);
        assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_OK);
    }
    assert_int_equal(crpfb_background_filter(&det, a, sizeof a / sizeof a[0], &order, &gain, &windows),
                     CRPFB_OK);
    assert_true(fabs(a[2] + 0.9) < 0.01 && fabs(a[3]) < 0.01);
    for (j = 2; j <= P; j++)
        assert_true(hypot(a[2 * j], a[2 * j + 1]) < 0.02);
    assert_true(fabs(gain - sqrt(1.0 / 0.19)) < 0.1);
    { /* a coloured background has no lines */
        double f[P / 2];
        uint32_t lines;
        assert_int_equal(crpfb_background_lines(&det, f, P / 2, &lines), CRPFB_OK);
        assert_int_equal(lines, 0);
        assert_int_equal(crpfb_background_lines(&det, f, P / 2 - 1, &lines), CRPFB_E_ARGUMENT);
    }
}

/* Three tones over white noise of power 3 (each source adds a unit): two 5 dB
 * above it, one 3 dB below it: three lines, each to 0.02 Hz; with p = 4
 * only two (at most p / 2): the third is left to the filter. */
static void test_lines(void **state)
{
    static const double want[3] = {-31.7, 5.0, 47.3};
    crpfb_detector det;
    crpfb_config cfg;
    source s1 = {0, {0}, {0}, 10.0, -31.7, 0.0, 0}, s2 = {0, {0}, {0}, 10.0, 47.3, 1.0, 0};
    source s3 = {0, {0}, {0}, 1.5, 5.0, 2.0, 0};
    double f[P / 2];
    uint32_t lines, i, j;
    int w, k, pass;
    (void)state;
    for (pass = 0; pass < 2; pass++) {
        small(&cfg, pass == 0 ? P : 4);
        assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), CRPFB_OK);
        for (w = 0; w < 16; w++) {
            static crpfb_real t1[2 * N], t2[2 * N];
            fill(&s1, z);
            s2.tone2 = 10.0;
            fill(&s2, t1);
            fill(&s3, t2);
            for (k = 0; k < 2 * N; k++) /* three tones over one unit of noise (s2's, s3's tones only) */
                z[k] += t1[k] + t2[k];
            assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_OK);
        }
        assert_int_equal(crpfb_background_lines(&det, f, P / 2, &lines), CRPFB_OK);
        assert_int_equal(lines, pass == 0 ? 3 : 2);
        for (i = 0; i < lines; i++) {
            double best = 1e9;
            for (j = 0; j < 3; j++)
                best = fabs(f[i] - want[j]) < best ? fabs(f[i] - want[j]) : best;
            if (!(best < 0.02))
                fail_msg("order %u: a line at %.4f Hz", cfg.whiten.order, f[i]);
        }
    }
}

/* |e^{j w}-transfer of the filter|^2 at f Hz */
static double response(const double *a, uint32_t order, double f)
{
    double re = 0, im = 0;
    uint32_t j;
    for (j = 0; j <= order; j++) { /* a_j e^{-j w j} */
        const double w = -2.0 * M_PI * f / 512.0 * j;
        re += a[2 * j] * cos(w) - a[2 * j + 1] * sin(w);
        im += a[2 * j] * sin(w) + a[2 * j + 1] * cos(w);
    }
    return re * re + im * im;
}

/* White noise plus a tone 10 dB above it: the line is learned to 0.01 Hz,
 * so its least-squares fit leaves less than (pi df T)^2 / 3 = 3e-4 of its
 * power in a window; the filter of what remains is nearly flat (the tone
 * is not notched twice); and the detector's metric on such a window, over
 * the background's power, is that of the noise alone without the stage
 * (while without the stage it is many times more: the test can fail). */
static void test_tone_notched(void **state)
{
    crpfb_detector det, plain;
    source s = {0, {0}, {0}, 10.0, 23.4, 0.3, 0};
    double a[2 * (P + 1)], f[P / 2], gain, m_whiten, m_tone, m_noise;
    uint32_t order, windows, lines;
    uint64_t seed;
    int w;
    (void)state;
    init(&det, P);
    init(&plain, 0);
    for (w = 0; w < 64; w++) {
        fill(&s, z);
        assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_OK);
    }
    assert_int_equal(crpfb_background_lines(&det, f, P / 2, &lines), CRPFB_OK);
    assert_int_equal(lines, 1);
    if (!(fabs(f[0] - 23.4) < 0.01))
        fail_msg("line at %.5f Hz, the tone at 23.4", f[0]);
    assert_int_equal(crpfb_background_filter(&det, a, sizeof a / sizeof a[0], &order, &gain, &windows),
                     CRPFB_OK);
    assert_true(response(a, order, 23.4) > 0.7 && response(a, order, -100.0) > 0.7);
    assert_true(fabs(gain - 1.0) < 0.02); /* the output has the power of the noise without the line */
    /* the metric: the same noise with and without the tone */
    seed = lcg;
    fill(&s, z);
    m_whiten = metric(&det, z);
    m_tone = metric(&plain, z);
    lcg = seed;
    s.tone2 = 0;
    fill(&s, z);
    m_noise = metric(&plain, z);
    if (!(m_whiten < 1.6 * m_noise && m_tone > 20.0 * m_noise))
        fail_msg("metrics: whitened %g, tone %g, noise alone %g", m_whiten, m_tone,
                 m_noise);
    /* the whitened window's metric is noise-like */
    assert_true(m_whiten < 1.6 * m_noise && m_whiten > 0.6 * m_noise);
}

/* White noise: the learned filter is almost the identity, and the metric of
 * a window changes by a few per cent at most. */
static void test_white_passes(void **state)
{
    crpfb_detector det, plain;
    source s = {0, {0}, {0}, 0, 0, 0, 0};
    double a[2 * (P + 1)], gain, m0, m1;
    uint32_t order, windows;
    int w, j;
    (void)state;
    init(&det, P);
    init(&plain, 0);
    for (w = 0; w < 64; w++) {
        fill(&s, z);
        assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_OK);
    }
    assert_int_equal(crpfb_background_filter(&det, a, sizeof a / sizeof a[0], &order, &gain, &windows),
                     CRPFB_OK);
    for (j = 1; j <= P; j++)
        assert_true(hypot(a[2 * j], a[2 * j + 1]) < 0.03);
    assert_true(fabs(gain - 1.0) < 0.01);
    for (w = 0; w < 4; w++) {
        fill(&s, z);
        m0 = metric(&plain, z);
        m1 = metric(&det, z);
        if (!crpfb_test_close(m0, m1, 0.06, 0))
            fail_msg("white window %d: metric %g whitened, %g without", w, m1, m0);
    }
}

/* A chirp from -60 to +60 Hz crossing a tone 10 dB above the noise at
 * 23.4 Hz: whitened, it keeps most of the metric it has in white noise alone
 * (the line's removal is a notch one bin wide; the order-8 filter's own notch
 * would be about 64 Hz wide and halve it: docs/whiten.md). */
static void test_chirp_through_tone(void **state)
{
    crpfb_detector det, plain;
    source s = {0, {0}, {0}, 10.0, 23.4, 0.0, 0};
    double m_on_tone, m_white, m_noise;
    uint64_t seed;
    int w;
    (void)state;
    init(&det, P);
    init(&plain, 0);
    for (w = 0; w < 64; w++) {
        fill(&s, z);
        assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_OK);
    }
    seed = lcg;
    s.chirp = 0.5; /* -6 dB */
    fill(&s, z);
    m_on_tone = metric(&det, z); /* the output has the noise's power */
    lcg = seed;
    s.tone2 = 0;
    fill(&s, z);
    m_white = metric(&plain, z);
    lcg = seed;
    s.chirp = 0;
    fill(&s, z);
    m_noise = metric(&plain, z);
    if (!(m_on_tone > 0.85 * m_white && m_white > 2.0 * m_noise))
        fail_msg("chirp on the tone %g, in white noise %g, noise alone %g", m_on_tone, m_white,
                 m_noise);
}

/* Nothing learned: each window is whitened by its own autocorrelation (a
 * tone is notched from the first window on); reset returns there. */
static void test_own_window_and_reset(void **state)
{
    crpfb_detector det, plain;
    source s = {0, {0}, {0}, 10.0, 23.4, 0.0, 0};
    double a[2 * (P + 1)], gain, m_first, m_again;
    uint32_t order, windows;
    (void)state;
    init(&det, P);
    init(&plain, 0);
    fill(&s, z);
    assert_int_equal(crpfb_background_filter(&det, a, sizeof a / sizeof a[0], &order, &gain, &windows),
                     CRPFB_E_NO_RESULT);
    m_first = metric(&det, z);
    assert_true(m_first < 0.1 * metric(&plain, z));
    assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_OK);
    assert_int_equal(crpfb_background_reset(&det), CRPFB_OK);
    assert_int_equal(crpfb_background_filter(&det, a, sizeof a / sizeof a[0], &order, &gain, &windows),
                     CRPFB_E_NO_RESULT);
    m_again = metric(&det, z);
    assert_true(m_again == m_first);
}

/* Degenerate windows: all zero (r[0] = 0: passed through, gain 1), a pure
 * tone (a singular Toeplitz matrix: the loading and the stop keep it
 * finite), the largest samples (the output stays within CRPFB_SAMPLE_MAX). */
static void test_degenerate(void **state)
{
    crpfb_detector det;
    crpfb_result res;
    double a[2 * (P + 1)], gain;
    uint32_t order, windows;
    int k;
    (void)state;
    init(&det, P);
    memset(z, 0, sizeof z);
    assert_int_equal(crpfb_process(&det, z, N, &res), CRPFB_OK);
    assert_true(res.metric == 0.0);
    assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_OK);
    assert_int_equal(crpfb_background_filter(&det, a, sizeof a / sizeof a[0], &order, &gain, &windows),
                     CRPFB_OK);
    assert_int_equal(order, 0);
    assert_true(gain == 1.0 && a[0] == 1.0 && a[2] == 0.0);
    assert_int_equal(crpfb_background_reset(&det), CRPFB_OK);
    for (k = 0; k < N; k++) { /* a pure tone */
        z[2 * k] = (crpfb_real)cos(0.7 * k);
        z[2 * k + 1] = (crpfb_real)sin(0.7 * k);
    }
    assert_int_equal(crpfb_process(&det, z, N, &res), CRPFB_OK);
    assert_true(isfinite(res.metric));
    assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_OK);
    assert_int_equal(crpfb_background_filter(&det, a, sizeof a / sizeof a[0], &order, &gain, &windows),
                     CRPFB_OK);
    assert_true(isfinite(gain) && gain <= 1e3);
    assert_int_equal(crpfb_background_lines(&det, a, P / 2, &order), CRPFB_OK);
    assert_int_equal(order, 1); /* the tone is a line */
    for (k = 0; k < 2 * N; k++) /* a learned tone, then the largest samples */
        z[k] = (crpfb_real)(k % 3 == 0 ? CRPFB_SAMPLE_MAX : -CRPFB_SAMPLE_MAX);
    assert_int_equal(crpfb_process(&det, z, N, &res), CRPFB_OK);
    assert_true(isfinite(res.metric));
}

/* Bad input gets the detector's statuses, and leaves the background as it was. */
static void test_refusals(void **state)
{
    crpfb_detector det, plain;
    crpfb_config cfg;
    source s = {1, {0.9, 0}, {0}, 0, 0, 0, 0};
    double a[2 * (P + 1)], b[2 * (P + 1)], gain, gain2;
    uint32_t order, windows, order2, windows2;
    (void)state;
    init(&det, P);
    init(&plain, 0);
    fill(&s, z);
    assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_OK);
    assert_int_equal(crpfb_background_filter(&det, a, sizeof a / sizeof a[0], &order, &gain, &windows),
                     CRPFB_OK);
    assert_int_equal(crpfb_background_learn(NULL, z, N), CRPFB_E_NULL);
    assert_int_equal(crpfb_background_learn(&det, NULL, N), CRPFB_E_NULL);
    assert_int_equal(crpfb_background_learn(&det, z, N - 1), CRPFB_E_WINDOW_LENGTH);
    assert_int_equal(crpfb_background_learn(&det, (const crpfb_real *)(void *)ws, N),
                     CRPFB_E_WINDOW_OVERLAP);
    z[17] = (crpfb_real)NAN;
    assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_E_NONFINITE_INPUT);
    z[17] = (crpfb_real)(2.0 * CRPFB_SAMPLE_MAX);
    assert_int_equal(crpfb_background_learn(&det, z, N), CRPFB_E_INPUT_RANGE);
    assert_int_equal(crpfb_background_filter(&det, b, sizeof b / sizeof b[0], &order2, &gain2, &windows2),
                     CRPFB_OK);
    assert_memory_equal(a, b, sizeof a);
    assert_true(gain == gain2 && order == order2 && windows == windows2);
    assert_int_equal(crpfb_background_filter(&det, b, 2 * P + 1, &order2, &gain2, &windows2),
                     CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_background_filter(&det, NULL, 2 * P + 2, &order2, &gain2, &windows2),
                     CRPFB_E_NULL);
    /* a detector without whitening has no background */
    z[17] = 0;
    assert_int_equal(crpfb_background_learn(&plain, z, N), CRPFB_E_WHITEN);
    assert_int_equal(crpfb_background_reset(&plain), CRPFB_E_WHITEN);
    assert_int_equal(crpfb_background_reset(NULL), CRPFB_E_NULL);
    /* the options: order up to CRPFB_WHITEN_MAX and half the window */
    small(&cfg, CRPFB_WHITEN_MAX);
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
    small(&cfg, CRPFB_WHITEN_MAX + 1);
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_WHITEN);
    small(&cfg, 9);
    cfg.samples_per_sub = 1;
    cfg.subs_per_block = 17;
    assert_int_equal(crpfb_config_check(&cfg), CRPFB_E_WHITEN);
    cfg.subs_per_block = 18;
    assert_int_equal(crpfb_config_check(&cfg) == CRPFB_E_WHITEN, 0);
    assert_string_equal(crpfb_status_str(CRPFB_E_WHITEN), "CRPFB_E_WHITEN");
}

/* The segment: CRPFB_WHITEN_BYTES more workspace, named "whiten"; none when off. */
static void test_workspace(void **state)
{
    crpfb_config cfg;
    crpfb_segment seg[CRPFB_SEG_COUNT];
    (void)state;
    small(&cfg, 0);
    assert_int_equal(crpfb_workspace_size(&cfg), CRPFB_WORKSPACE_BYTES(64, 1, 16, 1));
    small(&cfg, P);
    assert_int_equal(crpfb_workspace_size(&cfg), BYTES);
    assert_int_equal(crpfb_workspace_layout(&cfg, seg), CRPFB_OK);
    assert_string_equal(seg[CRPFB_SEG_WHITEN].name, "whiten");
    assert_int_equal(seg[CRPFB_SEG_WHITEN].bytes,
                     (5 + 12 * (P + 1) + 5 * (P / 2 + 1)) * sizeof(double) + 4 * N * sizeof(crpfb_real));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_levinson_equals_direct_solve),
        cmocka_unit_test(test_ar1_recovered),
        cmocka_unit_test(test_tone_notched),
        cmocka_unit_test(test_lines),
        cmocka_unit_test(test_white_passes),
        cmocka_unit_test(test_chirp_through_tone),
        cmocka_unit_test(test_own_window_and_reset),
        cmocka_unit_test(test_degenerate),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_workspace),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
