/* test_noise.c - circular complex generalized Gaussian noise. */
#include "test_common.h"

#define NS (1u << 18)

static crpfb_real buf[2 * NS];
static crpfb_real buf2[2 * NS];

/* E|w|^4 of unit-variance CGG of shape s (docs/spec.md §7) */
static double fourth_moment(double s)
{
    return tgamma(1.0 / s) * tgamma(3.0 / s) / (tgamma(2.0 / s) * tgamma(2.0 / s));
}

static void check_moments(double shape, uint64_t seed)
{
    double m2 = 0, m4 = 0, mre = 0, mim = 0, q_re = 0, q_im = 0, m4_ref, var4;
    size_t i;
    assert_int_equal(crpfb_noise_cgg(seed, 7, shape, buf, NS), CRPFB_OK);
    for (i = 0; i < NS; i++) {
        double re = buf[2 * i], im = buf[2 * i + 1], p = re * re + im * im;
        m2 += p;
        m4 += p * p;
        mre += re;
        mim += im;
        q_re += re * re - im * im; /* Re E[w^2] */
        q_im += 2 * re * im;       /* Im E[w^2] */
    }
    m2 /= NS;
    m4 /= NS;
    mre /= NS;
    mim /= NS;
    q_re /= NS;
    q_im /= NS;
    m4_ref = fourth_moment(shape);
    /* E|w|^8 = G(5/s) G(1/s)^3 / G(2/s)^4 bounds the spread of the m4 estimate */
    var4 = tgamma(5.0 / shape) * pow(tgamma(1.0 / shape), 3) / pow(tgamma(2.0 / shape), 4) -
           m4_ref * m4_ref;
    /* 6 standard errors */
    if (fabs(m2 - 1.0) > 6.0 * sqrt((m4_ref - 1.0) / NS))
        fail_msg("shape %g: E|w|^2 = %.5f, expected 1", shape, m2);
    if (fabs(m4 - m4_ref) > 6.0 * sqrt(var4 / NS))
        fail_msg("shape %g: E|w|^4 = %.5f, expected %.5f", shape, m4, m4_ref);
    /* circular: E w = 0 and E w^2 = 0 (each component has variance 1/2) */
    if (fabs(mre) > 6.0 * sqrt(0.5 / NS) || fabs(mim) > 6.0 * sqrt(0.5 / NS))
        fail_msg("shape %g: mean %.5f %+.5fj", shape, mre, mim);
    if (fabs(q_re) > 6.0 * sqrt(m4_ref / NS) || fabs(q_im) > 6.0 * sqrt(m4_ref / NS))
        fail_msg("shape %g: E w^2 = %.5f %+.5fj", shape, q_re, q_im);
}

static void test_gaussian_moments(void **state)
{
    (void)state;
    assert_close(fourth_moment(1.0), 2.0, 1e-12);
    check_moments(1.0, 1);
}

static void test_cgg05_moments(void **state)
{
    (void)state;
    assert_close(fourth_moment(0.5), 120.0 / 36.0, 1e-12); /* G(2) G(6) / G(4)^2 */
    check_moments(0.5, 2);
}

/* non-integer 1/s: the Marsaglia-Tsang branch, with and without the a < 1 boost */
static void test_other_shapes(void **state)
{
    (void)state;
    check_moments(0.7, 3);
    check_moments(2.0, 4);
    check_moments(0.25, 5);
}

/* complex Gaussian: |w|^2 ~ Exp(1), so P(|w|^2 > t) = exp(-t) */
static void test_gaussian_tail(void **state)
{
    size_t i, c1 = 0, c4 = 0;
    double p1 = exp(-1.0), p4 = exp(-4.0);
    (void)state;
    assert_int_equal(crpfb_noise_gaussian(11, 0, buf, NS), CRPFB_OK);
    for (i = 0; i < NS; i++) {
        double p = (double)buf[2 * i] * buf[2 * i] + (double)buf[2 * i + 1] * buf[2 * i + 1];
        c1 += p > 1.0;
        c4 += p > 4.0;
    }
    if (fabs((double)c1 / NS - p1) > 6.0 * sqrt(p1 * (1 - p1) / NS))
        fail_msg("P(|w|^2 > 1) = %.5f, expected %.5f", (double)c1 / NS, p1);
    if (fabs((double)c4 / NS - p4) > 6.0 * sqrt(p4 * (1 - p4) / NS))
        fail_msg("P(|w|^2 > 4) = %.5f, expected %.5f", (double)c4 / NS, p4);
}

/* CGG(0.5): |w|^2 = g^2 / 6 with g ~ Gamma(2, 1), so
 * P(|w|^2 > t) = P(g > sqrt(6 t)) = (1 + r) exp(-r), r = sqrt(6 t) */
static void test_cgg05_tail(void **state)
{
    size_t i, c = 0;
    double t = 10.0, r = sqrt(6.0 * t), p = (1 + r) * exp(-r);
    (void)state;
    assert_int_equal(crpfb_noise_cgg(12, 3, 0.5, buf, NS), CRPFB_OK);
    for (i = 0; i < NS; i++) {
        double q = (double)buf[2 * i] * buf[2 * i] + (double)buf[2 * i + 1] * buf[2 * i + 1];
        c += q > t;
    }
    if (fabs((double)c / NS - p) > 6.0 * sqrt(p * (1 - p) / NS))
        fail_msg("P(|w|^2 > %g) = %.6f, expected %.6f", t, (double)c / NS, p);
}

static void test_determinism(void **state)
{
    (void)state;
    /* same arguments, same samples */
    assert_int_equal(crpfb_noise_cgg(99, 123456789012ull, 0.5, buf, 4096), CRPFB_OK);
    assert_int_equal(crpfb_noise_cgg(99, 123456789012ull, 0.5, buf2, 4096), CRPFB_OK);
    assert_memory_equal(buf, buf2, 2 * 4096 * sizeof(crpfb_real));
    /* a prefix is the same as a shorter window (sample n depends on n only) */
    assert_int_equal(crpfb_noise_cgg(99, 123456789012ull, 0.5, buf2, 1000), CRPFB_OK);
    assert_memory_equal(buf, buf2, 2 * 1000 * sizeof(crpfb_real));
    /* other window, other seed, other shape: different samples */
    assert_int_equal(crpfb_noise_cgg(99, 123456789013ull, 0.5, buf2, 4096), CRPFB_OK);
    assert_memory_not_equal(buf, buf2, 2 * 4096 * sizeof(crpfb_real));
    assert_int_equal(crpfb_noise_cgg(99, 123456789012ull + (1ull << 32), 0.5, buf2, 4096), CRPFB_OK);
    assert_memory_not_equal(buf, buf2, 2 * 4096 * sizeof(crpfb_real));
    assert_int_equal(crpfb_noise_cgg(98, 123456789012ull, 0.5, buf2, 4096), CRPFB_OK);
    assert_memory_not_equal(buf, buf2, 2 * 4096 * sizeof(crpfb_real));
    /* the Gaussian is shape 1 */
    assert_int_equal(crpfb_noise_gaussian(5, 6, buf, 512), CRPFB_OK);
    assert_int_equal(crpfb_noise_cgg(5, 6, 1.0, buf2, 512), CRPFB_OK);
    assert_memory_equal(buf, buf2, 2 * 512 * sizeof(crpfb_real));
}

/* The documented mapping, re-derived here for a complex Gaussian sample:
 * |w|^2 = -ln u(w0), phase 2 pi u(w3) with the words of round 0. */
static void test_documented_mapping(void **state)
{
    uint32_t w[4];
    uint32_t n;
    (void)state;
    assert_int_equal(crpfb_noise_gaussian(0x1234567890abcdefull, 0x0000000500000007ull, buf, 64),
                     CRPFB_OK);
    for (n = 0; n < 64; n++) {
        double u0, u3, r, re, im;
        crpfb_rng_draw(NULL, 0x1234567890abcdefull, n, 7u, 5u, 0u, 3u, w);
        u0 = ((double)w[0] + 0.5) / 4294967296.0;
        u3 = ((double)w[3] + 0.5) / 4294967296.0;
        r = sqrt(-log(u0));
        re = r * cos(6.28318530717958647692 * u3);
        im = r * sin(6.28318530717958647692 * u3);
        assert_close(buf[2 * n], re, 1e-6);
        assert_close(buf[2 * n + 1], im, 1e-6);
    }
}

static void test_add_signal(void **state)
{
    crpfb_real z[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    const crpfb_real s[8] = {1, -1, 0.5f, 0, 2, 2, -4, 1};
    size_t i;
    (void)state;
    assert_int_equal(crpfb_noise_add_signal(z, s, 0.5, 4), CRPFB_OK);
    for (i = 0; i < 8; i++) assert_close(z[i], (double)(i + 1) + 0.5 * s[i], 1e-7);
    assert_int_equal(crpfb_noise_add_signal(NULL, s, 1.0, 4), CRPFB_E_NULL);
    assert_int_equal(crpfb_noise_add_signal(z, NULL, 1.0, 4), CRPFB_E_NULL);
    assert_int_equal(crpfb_noise_add_signal(z, s, NAN, 4), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_noise_add_signal(z, s, INFINITY, 4), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_noise_add_signal(NULL, NULL, 1.0, 0), CRPFB_OK);
}

/* The shape family of the adaptive front end's table entries: the shapes
 * crpfb_noise.h gives, in turn, each window crpfb_noise_cgg of its shape
 * (also through the calibration's source with shape CRPFB_NOISE_MIX). */
static void test_shape_family(void **state)
{
    static const double documented[5] = {1.0, 0.85, 0.6, 0.45, 0.35};
    static crpfb_real a[2 * 512], b[2 * 512];
    crpfb_cgg_noise src = {77, CRPFB_NOISE_MIX};
    double m[2][2] = {{0, 0}, {0, 0}};
    uint64_t w;
    size_t i;
    (void)state;
    assert_int_equal(CRPFB_NOISE_MIX_SHAPES, 5);
    for (w = 0; w < 10; w++) {
        const uint64_t window = w == 9 ? 0x100000004ull : w; /* beyond 32 bits too */
        assert_true(crpfb_noise_mix_shape(window) == documented[window % 5]);
        assert_int_equal(crpfb_noise_cgg_mix(77, window, a, 512), CRPFB_OK);
        assert_int_equal(crpfb_noise_cgg(77, window, documented[window % 5], b, 512), CRPFB_OK);
        assert_memory_equal(a, b, sizeof a);
        memset(b, 0, sizeof b);
        assert_int_equal(crpfb_noise_cgg_source(&src, window, b, 512), CRPFB_OK);
        assert_memory_equal(a, b, sizeof a);
    }
    /* Var(log |z|^2) = psi'(1/s) / s^2 over the windows of shape 1 (w = 0, 5, ...)
     * and of shape 0.35 (w = 4, 9, ...): 1.6449 and 3.4142 (scipy.special.polygamma) */
    for (w = 0; w < 80; w++) {
        const int k = w % 5 == 4;
        if (w % 5 != 0 && w % 5 != 4) continue;
        assert_int_equal(crpfb_noise_cgg_mix(3, w, a, 512), CRPFB_OK);
        for (i = 0; i < 512; i++) {
            const double l = log((double)a[2 * i] * a[2 * i] + (double)a[2 * i + 1] * a[2 * i + 1]);
            m[k][0] += l / (16 * 512);
            m[k][1] += l * l / (16 * 512);
        }
    }
    assert_close(m[0][1] - m[0][0] * m[0][0], 1.6449, 0.06);
    assert_close(m[1][1] - m[1][0] * m[1][0], 3.4142, 0.06);
    assert_int_equal(crpfb_noise_cgg_mix(1, 0, NULL, 4), CRPFB_E_NULL);
}

static void test_bad_arguments(void **state)
{
    (void)state;
    assert_int_equal(crpfb_noise_cgg(1, 0, 0.0, buf, 4), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_noise_cgg(1, 0, -0.5, buf, 4), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_noise_cgg(1, 0, NAN, buf, 4), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_noise_cgg(1, 0, INFINITY, buf, 4), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_noise_cgg(1, 0, 0.09, buf, 4), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_noise_cgg(1, 0, 10.5, buf, 4), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_noise_cgg(1, 0, 0.5, NULL, 4), CRPFB_E_NULL);
    assert_int_equal(crpfb_noise_gaussian(1, 0, NULL, 4), CRPFB_E_NULL);
    assert_int_equal(crpfb_noise_cgg(1, 0, 0.5, NULL, 0), CRPFB_OK);
    if (sizeof(size_t) > 4)
        assert_int_equal(crpfb_noise_cgg(1, 0, 0.5, buf, (size_t)0x100000001ull), CRPFB_E_ARGUMENT);
    /* shape bounds themselves are accepted and finite */
    assert_int_equal(crpfb_noise_cgg(1, 0, CRPFB_NOISE_SHAPE_MIN, buf, 256), CRPFB_OK);
    assert_int_equal(crpfb_noise_cgg(1, 0, CRPFB_NOISE_SHAPE_MAX, buf2, 256), CRPFB_OK);
    {
        size_t i;
        for (i = 0; i < 512; i++) {
            assert_true(isfinite(buf[i]));
            assert_true(isfinite(buf2[i]));
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_gaussian_moments),
        cmocka_unit_test(test_cgg05_moments),
        cmocka_unit_test(test_other_shapes),
        cmocka_unit_test(test_gaussian_tail),
        cmocka_unit_test(test_cgg05_tail),
        cmocka_unit_test(test_determinism),
        cmocka_unit_test(test_documented_mapping),
        cmocka_unit_test(test_add_signal),
        cmocka_unit_test(test_shape_family),
        cmocka_unit_test(test_bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
