/*
 * test_rng.c - the counter-based generator (include/crpfb/crpfb_rng.h).
 *
 * Expectations come from outside the library: the published Random123
 * known-answer vectors, an independent Python Philox4x32-10 (below), the
 * word-to-number formulas of crpfb_rng.h evaluated in double, and the
 * moments of the standard normal distribution.
 */
#include "test_common.h"

#define ARRAY_LEN(a) (sizeof(a) / sizeof((a)[0]))

/* The uniform mapping documented in crpfb_rng.h:
 * uniform(w) = ((w >> U_SHIFT) + 0.5) * 2^-(32 - U_SHIFT). */
#define U_SHIFT 9
#define U_STEPS (1u << (32 - U_SHIFT))        /* 2^23 distinct values */
#define U_SCALE (1.0 / (double)U_STEPS)

static double ref_uniform(uint32_t w)
{
    return ((double)(w >> U_SHIFT) + 0.5) * U_SCALE;
}

static double ref_normal(uint32_t w0, uint32_t w1)
{
    const double two_pi = 6.283185307179586476925286766559;
    return sqrt(-2.0 * log(ref_uniform(w0))) * cos(two_pi * ref_uniform(w1));
}

/*
 * Known answers for philox4x32 with 10 rounds: Random123 tests/kat_vectors
 * (DEShawResearch/random123), columns CTR[4] KEY[2] EXPECTED[4]:
 *
 *   philox4x32 10 00000000 00000000 00000000 00000000 00000000 00000000   6627e8d5 e169c58d bc57ac4c 9b00dbd8
 *   philox4x32 10 ffffffff ffffffff ffffffff ffffffff ffffffff ffffffff   408f276d 41c83b0e a20bc7c6 6d5451fd
 *   philox4x32 10 243f6a88 85a308d3 13198a2e 03707344 a4093822 299f31d0   d16cfe09 94fdcceb 5001e420 24126ea1
 *
 * The same three lines, and the counter-layout vectors further down, come out
 * of this independent implementation written from the SC'11 paper:
 *
 *   M0, M1, W0, W1 = 0xD2511F53, 0xCD9E8D57, 0x9E3779B9, 0xBB67AE85
 *   def philox(ctr, key, rounds=10):
 *       c, k = list(ctr), list(key)
 *       for r in range(rounds):
 *           if r:
 *               k = [(k[0] + W0) & 0xffffffff, (k[1] + W1) & 0xffffffff]
 *           p0, p1 = M0 * c[0], M1 * c[2]
 *           c = [(p1 >> 32) ^ c[1] ^ k[0], p1 & 0xffffffff,
 *                (p0 >> 32) ^ c[3] ^ k[1], p0 & 0xffffffff]
 *       return c
 */
typedef struct kat {
    uint32_t ctr[4];
    uint32_t key[2];
    uint32_t out[4];
} kat;

static const kat philox_kat[] = {
    {{0x00000000u, 0x00000000u, 0x00000000u, 0x00000000u}, {0x00000000u, 0x00000000u},
     {0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u}},
    {{0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, {0xffffffffu, 0xffffffffu},
     {0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu}},
    {{0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}, {0xa4093822u, 0x299f31d0u},
     {0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u}},
};

static void test_philox_known_answers(void **state)
{
    size_t t;
    (void)state;
    for (t = 0; t < ARRAY_LEN(philox_kat); t++) {
        uint32_t out[4] = {0, 0, 0, 0};
        int j;
        crpfb_philox4x32_10(philox_kat[t].key, philox_kat[t].ctr, out);
        for (j = 0; j < 4; j++) {
            if (out[j] != philox_kat[t].out[j])
                fail_msg("KAT %u word %d: %08lx, expected %08lx", (unsigned)t, j,
                         (unsigned long)out[j], (unsigned long)philox_kat[t].out[j]);
        }
    }
}

/* Inputs are read before outputs are written: out may be a fresh array, and
 * the inputs must not be modified. */
static void test_philox_leaves_inputs(void **state)
{
    uint32_t key[2], ctr[4], out[4];
    (void)state;
    memcpy(key, philox_kat[2].key, sizeof key);
    memcpy(ctr, philox_kat[2].ctr, sizeof ctr);
    crpfb_philox4x32_10(key, ctr, out);
    assert_memory_equal(key, philox_kat[2].key, sizeof key);
    assert_memory_equal(ctr, philox_kat[2].ctr, sizeof ctr);
    assert_memory_equal(out, philox_kat[2].out, sizeof out);
}

/*
 * Counter layout of crpfb_rng.h: key = {seed & 0xffffffff, seed >> 32},
 * ctr = {i, m, k, (p << 2) | stream}. Expected words from the Python
 * philox() above with seed 0x0123456789abcdef.
 */
typedef struct draw_case {
    uint32_t i, m, k, p, stream;
    uint32_t out[4];
} draw_case;

#define DRAW_SEED 0x0123456789abcdefull

static const draw_case draw_cases[] = {
    {0, 0, 0, 0, CRPFB_STREAM_INIT, {0xb850222eu, 0xc58cb04bu, 0x14a7a020u, 0x7a84fff9u}},
    {3, 1999, 15, 0, CRPFB_STREAM_PROPAGATE, {0xc03f57f7u, 0x06d4ab35u, 0xbf1b99bbu, 0x5e6eed92u}},
    {7, 5, 2, 3, CRPFB_STREAM_RESAMPLE, {0x42a05e05u, 0xcbb6c91du, 0x0c3e673du, 0xa6d08cf3u}},
};

static void test_draw_known_layout(void **state)
{
    size_t t;
    (void)state;
    for (t = 0; t < ARRAY_LEN(draw_cases); t++) {
        const draw_case *d = &draw_cases[t];
        uint32_t out[4];
        crpfb_rng_draw(NULL, DRAW_SEED, d->i, d->m, d->k, d->p, d->stream, out);
        assert_memory_equal(out, d->out, sizeof out);
    }
}

/* crpfb_rng_draw == crpfb_philox4x32_10 with the documented key and counter,
 * for NULL, for a crpfb_rng whose block is NULL, over many inputs. */
static void test_draw_matches_direct_call(void **state)
{
    static const uint64_t seeds[] = {0u, 1u, 0xffffffffu, 0x100000000ull, DRAW_SEED,
                                     0xffffffffffffffffull};
    static const uint32_t vals[] = {0u, 1u, 2u, 77u, 1999u, 0x7fffffffu, 0xffffffffu};
    const crpfb_rng builtin = {NULL, NULL};
    size_t s, a, b, c;
    uint32_t p, stream;
    (void)state;
    for (s = 0; s < ARRAY_LEN(seeds); s++)
        for (a = 0; a < ARRAY_LEN(vals); a++)
            for (b = 0; b < ARRAY_LEN(vals); b++)
                for (c = 0; c < ARRAY_LEN(vals); c++)
                    for (p = 0; p < 5; p++)
                        for (stream = 0; stream < 3; stream++) {
                            uint32_t key[2], ctr[4], want[4], got[4], got2[4];
                            key[0] = (uint32_t)(seeds[s] & 0xffffffffu);
                            key[1] = (uint32_t)(seeds[s] >> 32);
                            ctr[0] = vals[a];
                            ctr[1] = vals[b];
                            ctr[2] = vals[c];
                            ctr[3] = (p << 2) | stream;
                            crpfb_philox4x32_10(key, ctr, want);
                            crpfb_rng_draw(NULL, seeds[s], vals[a], vals[b], vals[c], p, stream, got);
                            crpfb_rng_draw(&builtin, seeds[s], vals[a], vals[b], vals[c], p, stream, got2);
                            assert_memory_equal(got, want, sizeof want);
                            assert_memory_equal(got2, want, sizeof want);
                        }
}

/* ---- a user-plugged counter-based function -------------------------------- */

typedef struct user_ctx {
    uint64_t salt;
    unsigned long calls;
    uint32_t last_key[2];
    uint32_t last_ctr[4];
} user_ctx;

static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

/* A pure function of (key, ctr, salt), unrelated to Philox. */
static void user_words(uint64_t salt, const uint32_t key[2], const uint32_t ctr[4], uint32_t out[4])
{
    uint64_t h = mix64(salt ^ (((uint64_t)key[1] << 32) | key[0]));
    int j;
    h = mix64(h ^ (((uint64_t)ctr[1] << 32) | ctr[0]));
    h = mix64(h ^ (((uint64_t)ctr[3] << 32) | ctr[2]));
    for (j = 0; j < 4; j++)
        out[j] = (uint32_t)(mix64(h + 0x9e3779b97f4a7c15ull * (uint64_t)(j + 1)) >> 32);
}

static void user_block(void *ctx, const uint32_t key[2], const uint32_t ctr[4], uint32_t out[4])
{
    user_ctx *u = (user_ctx *)ctx;
    u->calls++;
    memcpy(u->last_key, key, sizeof u->last_key);
    memcpy(u->last_ctr, ctr, sizeof u->last_ctr);
    user_words(u->salt, key, ctr, out);
}

static void test_draw_user_block(void **state)
{
    user_ctx u;
    crpfb_rng r;
    uint32_t out[4], want[4];
    const uint32_t key[2] = {0x89abcdefu, 0x01234567u};
    const uint32_t ctr[4] = {7u, 5u, 2u, (3u << 2) | CRPFB_STREAM_RESAMPLE};
    (void)state;
    memset(&u, 0, sizeof u);
    u.salt = 0x5eed5eedull;
    r.generate = user_block;
    r.ctx = &u;
    crpfb_rng_draw(&r, DRAW_SEED, 7u, 5u, 2u, 3u, CRPFB_STREAM_RESAMPLE, out);
    assert_int_equal(u.calls, 1);
    assert_memory_equal(u.last_key, key, sizeof key);
    assert_memory_equal(u.last_ctr, ctr, sizeof ctr);
    user_words(u.salt, key, ctr, want);
    assert_memory_equal(out, want, sizeof want);
}

/* ---- word-to-number mappings ---------------------------------------------- */

static void test_uniform_exact_values(void **state)
{
    static const uint32_t words[] = {0u, 1u, 0x1ffu, 0x200u, 0x3ffu, 0x400u, 0x12345678u,
                                     0x7fffffffu, 0x80000000u, 0x80000200u, 0xdeadbeefu,
                                     0xfffffe00u, 0xffffffffu};
    size_t t;
    (void)state;
    for (t = 0; t < ARRAY_LEN(words); t++) {
        double u = (double)crpfb_rng_uniform(words[t]);
        if (u != ref_uniform(words[t]))
            fail_msg("uniform(%08lx) = %.17g, expected %.17g", (unsigned long)words[t], u,
                     ref_uniform(words[t]));
    }
    /* the ends: half a step inside (0, 1) */
    assert_true((double)crpfb_rng_uniform(0u) == 0.5 * U_SCALE);
    assert_true((double)crpfb_rng_uniform(0xffffffffu) == 1.0 - 0.5 * U_SCALE);
}

/* Every one of the 2^23 values, each with some low bits set (ignored). */
static void test_uniform_all_values(void **state)
{
    uint32_t j;
    uint32_t low = 0x1234567u;
    double prev = 0.0;
    (void)state;
    for (j = 0; j < U_STEPS; j++) {
        uint32_t w = (j << U_SHIFT) | (low & ((1u << U_SHIFT) - 1u));
        double u = (double)crpfb_rng_uniform(w);
        double want = ((double)j + 0.5) * U_SCALE;
        if (u != want)
            fail_msg("uniform(%08lx) = %.17g, expected %.17g", (unsigned long)w, u, want);
        if (!(u > prev) || !(u < 1.0))
            fail_msg("uniform(%08lx) = %.17g not increasing inside (0, 1)", (unsigned long)w, u);
        prev = u;
        low = low * 1664525u + 1013904223u;
    }
}

/* normal(w0, w1) against the formula in double, over Philox words and edge
 * words; the library's ln and cos are polynomials accurate to a few ulp of
 * crpfb_real. */
static void test_normal_formula(void **state)
{
    static const uint32_t edges[] = {0u, 1u, 0x1ffu, 0x200u, 0x40000000u, 0x7fffffffu,
                                     0x80000000u, 0xbfffffffu, 0xc0000000u, 0xfffffe00u,
                                     0xffffffffu};
#ifdef CRPFB_DOUBLE
    const double tol = 1e-9;
#else
    const double tol = 1e-6;
#endif
    const uint32_t key[2] = {0xcafef00du, 0x0badc0deu};
    double worst = 0.0;
    size_t a, b;
    uint32_t n;
    (void)state;
    for (a = 0; a < ARRAY_LEN(edges); a++)
        for (b = 0; b < ARRAY_LEN(edges); b++) {
            double x = (double)crpfb_rng_normal(edges[a], edges[b]);
            double want = ref_normal(edges[a], edges[b]);
            double err = fabs(x - want) / (1.0 + fabs(want));
            if (err > tol)
                fail_msg("normal(%08lx, %08lx) = %.9g, expected %.9g", (unsigned long)edges[a],
                         (unsigned long)edges[b], x, want);
        }
    for (n = 0; n < 200000u; n++) {
        const uint32_t ctr[4] = {n, 0u, 0u, 0u};
        uint32_t w[4];
        int h;
        crpfb_philox4x32_10(key, ctr, w);
        for (h = 0; h < 4; h += 2) {
            double x = (double)crpfb_rng_normal(w[h], w[h + 1]);
            double want = ref_normal(w[h], w[h + 1]);
            double err = fabs(x - want) / (1.0 + fabs(want));
            if (err > worst)
                worst = err;
            if (err > tol)
                fail_msg("normal(%08lx, %08lx) = %.9g, expected %.9g", (unsigned long)w[h],
                         (unsigned long)w[h + 1], x, want);
        }
    }
    print_message("normal: worst error %.3g of (1 + |x|)\n", worst);
}

/* Moments of 2^21 draws from Philox words: mean 0, variance 1, fourth moment
 * 3, P(|x| < 1) = erf(1/sqrt 2); tolerances are 5 standard errors. */
static void test_normal_moments(void **state)
{
    const uint32_t key[2] = {0x01234567u, 0x89abcdefu};
    const uint32_t pairs = 1u << 20;
    const double n = 2.0 * (double)pairs;
    double s1 = 0.0, s2 = 0.0, s4 = 0.0, inside = 0.0;
    uint32_t c;
    (void)state;
    for (c = 0; c < pairs; c++) {
        const uint32_t ctr[4] = {c, 1u, 2u, 3u};
        uint32_t w[4];
        int h;
        crpfb_philox4x32_10(key, ctr, w);
        for (h = 0; h < 4; h += 2) {
            double x = (double)crpfb_rng_normal(w[h], w[h + 1]);
            double x2 = x * x;
            assert_true(isfinite(x));
            s1 += x;
            s2 += x2;
            s4 += x2 * x2;
            inside += fabs(x) < 1.0 ? 1.0 : 0.0;
        }
    }
    {
        double mean = s1 / n;
        double var = s2 / n - mean * mean;
        double m4 = s4 / n;
        double p1 = inside / n;
        double p1_want = 0.68268949213708589717;
        print_message("normal: mean %.5f var %.5f m4 %.4f P(|x|<1) %.5f\n", mean, var, m4, p1);
        assert_true(fabs(mean) < 5.0 / sqrt(n));
        assert_true(fabs(var - 1.0) < 5.0 * sqrt(2.0 / n));
        assert_true(fabs(m4 - 3.0) < 5.0 * sqrt(96.0 / n));
        assert_true(fabs(p1 - p1_want) < 5.0 * sqrt(p1_want * (1.0 - p1_want) / n));
    }
}

/* ---- the bank uses the generator it is given ------------------------------- */

/* Trajectory of filter m of block p, N = 1, from the documented mapping
 * (crpfb_rng.h, docs/algorithm.md), in double, with words from `words`. */
typedef void (*words_fn)(const void *arg, const uint32_t key[2], const uint32_t ctr[4], uint32_t out[4]);

static void philox_words(const void *arg, const uint32_t key[2], const uint32_t ctr[4], uint32_t out[4])
{
    (void)arg;
    crpfb_philox4x32_10(key, ctr, out);
}

static void salted_words(const void *arg, const uint32_t key[2], const uint32_t ctr[4], uint32_t out[4])
{
    user_words(*(const uint64_t *)arg, key, ctr, out);
}

static void ref_trajectory(const crpfb_config *cfg, uint32_t p, uint32_t m, words_fn fn,
                           const void *arg, double *f, double *c)
{
    const uint32_t key[2] = {(uint32_t)(cfg->seed & 0xffffffffu), (uint32_t)(cfg->seed >> 32)};
    const double dT = (double)cfg->samples_per_sub / cfg->sample_rate;
    const double T = dT * (double)cfg->subs_per_block;
    uint32_t ctr[4], w[4];
    double lo = cfg->c_min, hi = cfg->c_max, f0;
    uint32_t k;

    ctr[0] = 0u;
    ctr[1] = m;
    ctr[2] = 0u;
    ctr[3] = (p << 2) | CRPFB_STREAM_INIT;
    fn(arg, key, ctr, w);
    f0 = cfg->f_min + (cfg->f_max - cfg->f_min) * ref_uniform(w[0]);
    if (cfg->prior == CRPFB_PRIOR_COND2 || cfg->prior == CRPFB_PRIOR_COND3) {
        double a = (cfg->f_min - f0) / T, b = (cfg->f_max - f0) / T;
        lo = a > cfg->c_min ? a : cfg->c_min;
        hi = b < cfg->c_max ? b : cfg->c_max;
    }
    f[0] = f0;
    c[0] = lo + (hi - lo) * ref_uniform(w[1]);
    /* propagation: one block of ctr (i, m, g, p, PROPAGATE) serves the four
     * steps k - 1 = 4g + s through its two Box-Muller pairs */
    for (k = 1; k < cfg->subs_per_block; k++) {
        const double two_pi = 6.283185307179586476925286766559;
        uint32_t g = (k - 1) >> 2, slot = (k - 1) & 3u;
        double r, t, v;
        ctr[0] = 0u;
        ctr[1] = m;
        ctr[2] = g;
        ctr[3] = (p << 2) | CRPFB_STREAM_PROPAGATE;
        fn(arg, key, ctr, w);
        r = sqrt(-2.0 * log(ref_uniform(w[slot < 2 ? 0 : 2])));
        t = two_pi * ref_uniform(w[slot < 2 ? 1 : 3]);
        v = cfg->sigma_v * r * ((slot & 1u) ? sin(t) : cos(t));
        f[k] = f[k - 1] + dT * c[k - 1] + 0.5 * dT * v;
        c[k] = c[k - 1] + v;
    }
}

#define RT_M 40u
#define RT_K 11u /* more than two propagation blocks of four steps */
#define RT_L 32u
#define RT_P 2u

static void small_config(crpfb_config *cfg, int32_t prior, uint32_t blocks)
{
    crpfb_config_default(cfg);
    cfg->sample_rate = 512.0;
    cfg->samples_per_sub = RT_L;
    cfg->subs_per_block = RT_K;
    cfg->blocks = blocks;
    cfg->filters = RT_M;
    cfg->particles = 1;
    cfg->f_min = -80.0;
    cfg->f_max = 80.0;
    cfg->c_min = -120.0;
    cfg->c_max = 120.0;
    cfg->prior = prior;
    cfg->sigma_v = 5.0;
    cfg->q = 5;
    cfg->seed = 0x1234abcd5678ef01ull;
}

/* A chirp in deterministic Gaussian noise. */
static void make_window(crpfb_real *z, size_t n, double fs, uint64_t seed)
{
    crpfb_test_chirp_window(z, n, fs, seed, 12.0, 30.0, 0.7);
}

static void check_trajectories(const crpfb_detector *det, const crpfb_config *cfg, words_fn fn,
                               const void *arg)
{
    uint32_t p, m, k;
    for (p = 0; p < cfg->blocks; p++)
        for (m = 0; m < cfg->filters; m++) {
            crpfb_real f[RT_K], c[RT_K];
            double fr[RT_K], cr[RT_K];
            assert_int_equal(crpfb_filter_trajectory(det, p, m, f, c), CRPFB_OK);
            ref_trajectory(cfg, p, m, fn, arg, fr, cr);
            for (k = 0; k < cfg->subs_per_block; k++) {
                /* float sums over K steps: about 1e-5 of the ranges
                 * (100 Hz, 100 Hz/s); one wrong draw moves f by ~0.1 Hz */
                if (!crpfb_test_close(f[k], fr[k], 1e-5, 100.0) || !crpfb_test_close(c[k], cr[k], 1e-5, 100.0))
                    fail_msg("block %u filter %u step %u: (f, c) = (%.7g, %.7g), expected (%.7g, %.7g)",
                             (unsigned)p, (unsigned)m, (unsigned)k, (double)f[k], (double)c[k], fr[k], cr[k]);
            }
        }
}

typedef struct run {
    crpfb_detector det;
    crpfb_result res;
    unsigned char *ws;
} run;

static void run_window(run *r, const crpfb_config *cfg, const crpfb_rng *rng, const crpfb_real *z)
{
    size_t bytes = crpfb_workspace_size(cfg);
    assert_true(bytes > 0);
    r->ws = (unsigned char *)malloc(bytes);
    assert_non_null(r->ws);
    assert_int_equal(crpfb_init(&r->det, cfg, r->ws, bytes, rng), CRPFB_OK);
    assert_int_equal(crpfb_set_threads(&r->det, 1), CRPFB_OK);
    assert_int_equal(crpfb_process(&r->det, z, crpfb_window_length(cfg), &r->res), CRPFB_OK);
}

static void check_track_is_winner(const run *r, const crpfb_config *cfg, words_fn fn, const void *arg)
{
    uint32_t p, k;
    for (p = 0; p < cfg->blocks; p++) {
        double fr[RT_K], cr[RT_K];
        uint32_t m = r->res.winner[p];
        assert_true(m < cfg->filters);
        ref_trajectory(cfg, p, m, fn, arg, fr, cr);
        for (k = 0; k < cfg->subs_per_block; k++) {
            assert_true(crpfb_test_close(r->res.freq[p * cfg->subs_per_block + k], fr[k], 1e-5, 100.0));
            assert_true(crpfb_test_close(r->res.chirp[p * cfg->subs_per_block + k], cr[k], 1e-5, 100.0));
        }
    }
}

/* The built-in generator: trajectories follow the documented mapping of
 * Philox words (conditions 1 and 3, the block index in the counter). */
static void test_bank_uses_philox_layout(void **state)
{
    static crpfb_real z[2 * RT_P * RT_K * RT_L];
    crpfb_config cfg;
    run r;
    (void)state;

    small_config(&cfg, CRPFB_PRIOR_COND1, 1);
    make_window(z, crpfb_window_length(&cfg), cfg.sample_rate, 11u);
    run_window(&r, &cfg, NULL, z);
    check_trajectories(&r.det, &cfg, philox_words, NULL);
    check_track_is_winner(&r, &cfg, philox_words, NULL);
    free(r.ws);

    small_config(&cfg, CRPFB_PRIOR_COND3, RT_P);
    make_window(z, crpfb_window_length(&cfg), cfg.sample_rate, 12u);
    run_window(&r, &cfg, NULL, z);
    check_trajectories(&r.det, &cfg, philox_words, NULL);
    check_track_is_winner(&r, &cfg, philox_words, NULL);
    free(r.ws);
}

/* A user-plugged generator is called with its ctx, decides the bank (a
 * different bank than Philox), and gives deterministic results. */
static void test_bank_uses_user_generator(void **state)
{
    static crpfb_real z[2 * RT_P * RT_K * RT_L];
    crpfb_config cfg;
    user_ctx u1, u2;
    crpfb_rng g1, g2;
    run a, b, ph;
    uint32_t m, k;
    int differs = 0;
    (void)state;

    small_config(&cfg, CRPFB_PRIOR_COND1, 1);
    make_window(z, crpfb_window_length(&cfg), cfg.sample_rate, 21u);
    memset(&u1, 0, sizeof u1);
    memset(&u2, 0, sizeof u2);
    u1.salt = u2.salt = 0x0ddba11ull;
    g1.generate = user_block;
    g1.ctx = &u1;
    g2.generate = user_block;
    g2.ctx = &u2;

    run_window(&a, &cfg, &g1, z);
    assert_true(u1.calls > 0);
    check_trajectories(&a.det, &cfg, salted_words, &u1.salt);
    check_track_is_winner(&a, &cfg, salted_words, &u1.salt);

    /* same generator, fresh detector: bit-identical result */
    run_window(&b, &cfg, &g2, z);
    assert_true(u2.calls > 0);
    assert_memory_equal(&a.res.metric, &b.res.metric, sizeof a.res.metric);
    assert_int_equal(a.res.winner[0], b.res.winner[0]);
    assert_memory_equal(a.res.freq, b.res.freq, RT_K * sizeof(crpfb_real));
    assert_memory_equal(a.res.chirp, b.res.chirp, RT_K * sizeof(crpfb_real));
    assert_memory_equal(a.res.local, b.res.local, RT_K * sizeof(crpfb_real));

    /* the built-in generator gives another bank */
    run_window(&ph, &cfg, NULL, z);
    for (m = 0; m < cfg.filters; m++) {
        crpfb_real fa[RT_K], ca[RT_K], fp[RT_K], cp[RT_K];
        assert_int_equal(crpfb_filter_trajectory(&a.det, 0, m, fa, ca), CRPFB_OK);
        assert_int_equal(crpfb_filter_trajectory(&ph.det, 0, m, fp, cp), CRPFB_OK);
        for (k = 0; k < RT_K; k++)
            if (fa[k] != fp[k] || ca[k] != cp[k])
                differs = 1;
    }
    assert_true(differs);
    free(a.ws);
    free(b.ws);
    free(ph.ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_philox_known_answers),
        cmocka_unit_test(test_philox_leaves_inputs),
        cmocka_unit_test(test_draw_known_layout),
        cmocka_unit_test(test_draw_matches_direct_call),
        cmocka_unit_test(test_draw_user_block),
        cmocka_unit_test(test_uniform_exact_values),
        cmocka_unit_test(test_uniform_all_values),
        cmocka_unit_test(test_normal_formula),
        cmocka_unit_test(test_normal_moments),
        cmocka_unit_test(test_bank_uses_philox_layout),
        cmocka_unit_test(test_bank_uses_user_generator),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
