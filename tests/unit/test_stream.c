/*
 * test_stream.c - the stream layer against whole windows.
 *
 * The reference is computed here, independently of the stream: the test
 * cuts the recording into windows at the hop itself, runs crpfb_process on
 * each (and on the last window ending at the last sample, for the flush),
 * and applies its own implementation of the normalisers of crpfb_stream.h.
 * The stream must give the same bits whatever the chunking (1, 7, 4096
 * samples), in callback and poll mode, with one channel or many, and go on
 * past windows the detector refuses. The normalisers are checked under a
 * noise power scaled by 10^-3 .. 10^3 and under a 10 dB drift.
 */
#include <float.h>
#include <stdio.h>

#include "test_common.h"

#define MAXW 4096

static void small_config(crpfb_config *cfg)
{
    crpfb_config_sim2(cfg);
    cfg->filters = 64; /* the table's sim2-m64 entry */
}

/* A chirp at 12 Hz/s from f0 in unit complex Gaussian noise, n samples. */
static crpfb_real *recording(size_t n, uint64_t seed, double f0, double amp)
{
    crpfb_real *z = (crpfb_real *)malloc(2 * n * sizeof(crpfb_real));
    assert_non_null(z);
    crpfb_test_chirp_window(z, n, 512.0, seed, f0, 12.0, amp);
    return z;
}

/* ---- reference: whole windows through crpfb_process ------------------------ */

typedef struct ref_window {
    uint64_t start;
    crpfb_status status;
    double psi, metric, noise_power;
    int detected;
    uint32_t winner;
    crpfb_real freq[64];
} ref_window;

typedef struct ref_floor {
    double power;
    unsigned run;
    int set;
} ref_floor;

static double energy(const crpfb_real *z, size_t n)
{
    double e = 0;
    size_t i;
    for (i = 0; i < 2 * n; i++)
        e += (double)z[i] * z[i];
    return e / (double)n;
}

/* The normalisers as crpfb_stream.h states them. */
static double ref_noise_power(const crpfb_stream_config *sc, const ref_floor *fl, double e)
{
    double p = 1.0;
    if (sc->normalise == CRPFB_NORM_ENERGY)
        p = e;
    else if (sc->normalise == CRPFB_NORM_FLOOR)
        p = fl->set ? fl->power : e;
    return p > 0 && isfinite(p) ? p : 1.0;
}

static void ref_floor_update(const crpfb_stream_config *sc, ref_floor *fl, double e, int det)
{
    if (!fl->set) {
        fl->power = e;
        fl->set = 1;
        fl->run = det ? 1 : 0;
        return;
    }
    fl->run = det ? fl->run + 1 : 0;
    if (!det || fl->run >= sc->floor_hold) {
        double x = e < sc->floor_clip * fl->power ? e : sc->floor_clip * fl->power;
        fl->power += sc->floor_alpha * (x - fl->power);
    }
}

static size_t reference(const crpfb_config *cfg, const crpfb_stream_config *sc,
                        const crpfb_real *z, size_t n, ref_window *out, size_t max)
{
    const size_t W = crpfb_window_length(cfg);
    size_t bytes = crpfb_workspace_size(cfg), count = 0, K = cfg->subs_per_block, k;
    void *ws = malloc(bytes);
    crpfb_detector det;
    ref_floor fl = {0, 0, 0};
    uint64_t start = 0, covered = 0;
    int last = 0;
    assert_non_null(ws);
    assert_int_equal(crpfb_init(&det, cfg, ws, bytes, NULL), CRPFB_OK);
    while (!last) {
        crpfb_result res;
        ref_window *r;
        double e;
        if (start + W > n) { /* the flush: one window ending at the last sample */
            if (n <= covered || n < W)
                break;
            start = n - W;
            last = 1;
        }
        assert_true(count < max);
        r = &out[count++];
        memset(r, 0, sizeof *r);
        r->start = start;
        e = energy(z + 2 * start, W);
        r->noise_power = ref_noise_power(sc, &fl, e);
        r->status = crpfb_process(&det, z + 2 * start, W, &res);
        covered = start + W;
        start += sc->hop;
        if (r->status != CRPFB_OK)
            continue;
        r->psi = res.metric;
        r->metric = res.metric / r->noise_power;
        r->detected = res.metric > sc->threshold * r->noise_power;
        r->winner = res.winner[0];
        for (k = 0; k < K; k++)
            r->freq[k] = res.freq[k];
        if (sc->normalise == CRPFB_NORM_FLOOR)
            ref_floor_update(sc, &fl, e, r->detected);
    }
    free(ws);
    return count;
}

/* ---- the stream under test --------------------------------------------------- */

typedef struct collected {
    ref_window *w;
    size_t count, max;
    uint32_t channel; /* keep this channel's windows */
} collected;

static void keep(collected *c, const crpfb_window_result *w, uint32_t K)
{
    ref_window *r;
    uint32_t k;
    if (w->channel != c->channel)
        return;
    assert_true(c->count < c->max);
    r = &c->w[c->count++];
    memset(r, 0, sizeof *r);
    r->start = w->start;
    r->status = w->status;
    r->psi = w->psi;
    r->metric = w->metric;
    r->noise_power = w->noise_power;
    r->detected = w->detected;
    if (w->status == CRPFB_OK) {
        assert_non_null(w->res);
        r->winner = w->res->winner[0];
        for (k = 0; k < K; k++)
            r->freq[k] = w->res->freq[k];
    } else {
        assert_null(w->res);
    }
}

static int on_window(void *ctx, const crpfb_window_result *w)
{
    keep((collected *)ctx, w, 16);
    return 0;
}

typedef struct stream_box {
    crpfb_stream s;
    void *ws;
} stream_box;

static void box_init(stream_box *b, const crpfb_config *cfg, const crpfb_stream_config *sc,
                     crpfb_window_fn fn, void *ctx)
{
    size_t bytes = crpfb_stream_workspace_size(cfg, sc);
    assert_true(bytes > 0);
    b->ws = malloc(bytes);
    assert_non_null(b->ws);
    assert_int_equal(crpfb_stream_init(&b->s, cfg, sc, b->ws, bytes, fn, ctx), CRPFB_OK);
    /* the kernel of the reference detectors (make unit-kernels) */
    if (crpfb_test_kernel() != CRPFB_KERNEL_AUTO)
        assert_int_equal(crpfb_stream_set_kernel(&b->s, crpfb_test_kernel()), CRPFB_OK);
}

/* Push channels' recordings in chunks of `chunk` samples (callback mode), flush. */
static void run_stream(const crpfb_config *cfg, const crpfb_stream_config *sc,
                       const crpfb_real *const *z, size_t n, size_t chunk, collected *c)
{
    stream_box b;
    size_t done = 0;
    uint32_t ch;
    box_init(&b, cfg, sc, on_window, c);
    while (done < n) {
        const crpfb_real *p[8];
        size_t m = n - done < chunk ? n - done : chunk;
        for (ch = 0; ch < sc->channels; ch++)
            p[ch] = z[ch] + 2 * done;
        assert_int_equal(crpfb_stream_push(&b.s, p, m, NULL), CRPFB_OK);
        done += m;
    }
    assert_int_equal(crpfb_stream_flush(&b.s), CRPFB_OK);
    free(b.ws);
}

static void assert_same(const ref_window *a, size_t na, const ref_window *b, size_t nb)
{
    size_t i, k;
    assert_int_equal(na, nb);
    for (i = 0; i < na; i++) {
        assert_int_equal(a[i].start, b[i].start);
        assert_int_equal(a[i].status, b[i].status);
        assert_true(a[i].psi == b[i].psi);
        assert_true(a[i].noise_power == b[i].noise_power);
        assert_true(a[i].metric == b[i].metric);
        assert_int_equal(a[i].detected, b[i].detected);
        assert_int_equal(a[i].winner, b[i].winner);
        for (k = 0; k < 16; k++)
            assert_true(a[i].freq[k] == b[i].freq[k]);
    }
}

static void default_sc(const crpfb_config *cfg, crpfb_stream_config *sc, int normalise)
{
    crpfb_stream_config_default(sc, cfg);
    sc->normalise = normalise;
    sc->threshold = 30.0; /* detects the chirp, P_fa ~ 0.1 on noise: both branches of the floor */
}

/* ---- tests ------------------------------------------------------------------ */

static void test_chunk_invariance(void **state)
{
    const size_t n = 3000; /* 5.9 windows: the flush window is needed */
    static const size_t chunks[] = {1, 7, 4096};
    static const int modes[] = {CRPFB_NORM_NONE, CRPFB_NORM_ENERGY, CRPFB_NORM_FLOOR};
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real *z = recording(n, 11, 20.0, 0.6);
    const crpfb_real *zp[1];
    ref_window ref[64], got[64];
    size_t nr, i, m;
    (void)state;
    small_config(&cfg);
    zp[0] = z;
    for (m = 0; m < 3; m++) {
        default_sc(&cfg, &sc, modes[m]);
        nr = reference(&cfg, &sc, z, n, ref, 64);
        assert_int_equal(nr, (n - 512) / 128 + 1 + 1);
        assert_int_equal(ref[nr - 1].start, n - 512);
        for (i = 0; i < 3; i++) {
            collected c = {got, 0, 64, 0};
            run_stream(&cfg, &sc, zp, n, chunks[i], &c);
            assert_same(ref, nr, got, c.count);
        }
    }
    free(z);
}

static void test_hops(void **state)
{
    static const size_t hops[] = {1, 100, 512};
    const size_t n = 700;
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real *z = recording(n, 3, -10.0, 0.5);
    const crpfb_real *zp[1];
    static ref_window ref[256], got[256];
    size_t i;
    (void)state;
    small_config(&cfg);
    zp[0] = z;
    for (i = 0; i < 3; i++) {
        collected c = {got, 0, 256, 0};
        size_t nr;
        default_sc(&cfg, &sc, CRPFB_NORM_FLOOR);
        sc.hop = hops[i];
        nr = reference(&cfg, &sc, z, n, ref, 256);
        run_stream(&cfg, &sc, zp, n, 33, &c);
        assert_same(ref, nr, got, c.count);
    }
    free(z);
}

static void test_poll_mode(void **state)
{
    const size_t n = 1500;
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real *z = recording(n, 5, 0.0, 0.6);
    ref_window ref[64], got[64];
    collected c = {got, 0, 64, 0};
    crpfb_window_result w;
    stream_box b;
    size_t nr, done = 0, used;
    (void)state;
    small_config(&cfg);
    default_sc(&cfg, &sc, CRPFB_NORM_FLOOR);
    nr = reference(&cfg, &sc, z, n, ref, 64);
    box_init(&b, &cfg, &sc, NULL, NULL);
    assert_int_equal(crpfb_stream_result(&b.s, 0, &w), CRPFB_E_NO_RESULT);
    while (done < n) {
        const crpfb_real *p[1];
        size_t m = n - done < 1000 ? n - done : 1000;
        p[0] = z + 2 * done;
        assert_int_equal(crpfb_stream_push(&b.s, p, m, &used), CRPFB_OK);
        assert_true(used <= m);
        done += used;
        if (crpfb_stream_ready(&b.s)) {
            assert_int_equal(crpfb_stream_result(&b.s, 1, &w), CRPFB_E_ARGUMENT);
            assert_int_equal(crpfb_stream_result(&b.s, 0, &w), CRPFB_OK);
            keep(&c, &w, 16);
        } else {
            assert_int_equal(used, m);
        }
    }
    assert_int_equal(crpfb_stream_flush(&b.s), CRPFB_OK);
    assert_true(crpfb_stream_ready(&b.s));
    assert_int_equal(crpfb_stream_result(&b.s, 0, &w), CRPFB_OK);
    keep(&c, &w, 16);
    assert_same(ref, nr, got, c.count);
    /* after the flush the stream starts again at sample 0 */
    {
        const crpfb_real *p[1];
        p[0] = z;
        assert_int_equal(crpfb_stream_push(&b.s, p, 512, &used), CRPFB_OK);
        assert_true(crpfb_stream_ready(&b.s));
        assert_int_equal(crpfb_stream_result(&b.s, 0, &w), CRPFB_OK);
        assert_int_equal(w.start, 0);
        assert_true(w.psi == ref[0].psi);
    }
    free(b.ws);
    free(z);
}

static void test_channels_equal_single(void **state)
{
    enum { C = 5 };
    const size_t n = 1400;
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real *z[C];
    ref_window ref[64], got[64];
    uint32_t ch;
    unsigned t;
    (void)state;
    small_config(&cfg);
    for (ch = 0; ch < C; ch++) /* channel 2 is noise only, channel 4 ten times louder */
        z[ch] = recording(n, 100 + ch, -40.0 + 15.0 * ch, ch == 2 ? 0.0 : 0.7);
    for (ch = 0; ch < 2 * n; ch++)
        z[4][ch] *= 10.0f;
    for (t = 1; t <= (CRPFB_MAX_THREADS < 2 ? 1u : 2u); t++) {
        default_sc(&cfg, &sc, CRPFB_NORM_FLOOR);
        sc.channels = C;
        sc.threads = t;
        for (ch = 0; ch < C; ch++) {
            crpfb_stream_config one = sc;
            collected c = {got, 0, 64, ch};
            size_t nr;
            one.channels = 1;
            one.threads = 1;
            nr = reference(&cfg, &one, z[ch], n, ref, 64);
            run_stream(&cfg, &sc, (const crpfb_real *const *)z, n, 250, &c);
            assert_same(ref, nr, got, c.count);
        }
    }
    for (ch = 0; ch < C; ch++)
        free(z[ch]);
}

static void test_refused_mid_stream(void **state)
{
    const size_t n = 2000, bad = 1000;
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real *z = recording(n, 9, 30.0, 0.6);
    const crpfb_real *zp[1];
    ref_window ref[64], got[64];
    collected c = {got, 0, 64, 0};
    size_t nr, i, refused = 0;
    (void)state;
    small_config(&cfg);
    default_sc(&cfg, &sc, CRPFB_NORM_FLOOR);
    z[2 * bad + 1] = (crpfb_real)NAN;
    z[2 * (bad + 300)] = (crpfb_real)(10.0 * CRPFB_SAMPLE_MAX); /* finite, too large */
    nr = reference(&cfg, &sc, z, n, ref, 64);
    zp[0] = z;
    run_stream(&cfg, &sc, zp, n, 7, &c);
    assert_same(ref, nr, got, c.count);
    for (i = 0; i < c.count; i++) {
        int covers = got[i].start <= bad && bad < got[i].start + 512;
        int covers2 = got[i].start <= bad + 300 && bad + 300 < got[i].start + 512;
        if (covers)
            assert_int_equal(got[i].status, CRPFB_E_NONFINITE_INPUT);
        else if (covers2)
            assert_int_equal(got[i].status, CRPFB_E_INPUT_RANGE);
        else
            assert_int_equal(got[i].status, CRPFB_OK);
        refused += got[i].status != CRPFB_OK;
    }
    assert_true(refused >= 4 && got[c.count - 1].status == CRPFB_OK);
    free(z);
}

/* Unit complex Gaussian noise (LCG + Box-Muller, as test_common.h) times gain(t). */
static crpfb_real *noise(size_t n, uint64_t seed, double db_start, double db_end)
{
    crpfb_real *z = recording(n, seed, 0.0, 0.0);
    size_t i;
    for (i = 0; i < n; i++) {
        double db = db_start + (db_end - db_start) * (double)i / (double)(n - 1);
        double g = pow(10.0, db / 20.0);
        z[2 * i] = (crpfb_real)(z[2 * i] * g);
        z[2 * i + 1] = (crpfb_real)(z[2 * i + 1] * g);
    }
    return z;
}

static size_t false_alarms(const crpfb_config *cfg, const crpfb_stream_config *sc,
                           const crpfb_real *z, size_t n, size_t *windows)
{
    static ref_window got[2048];
    collected c = {got, 0, 2048, 0};
    const crpfb_real *zp[1];
    size_t i, fa = 0;
    zp[0] = z;
    run_stream(cfg, sc, zp, n, 4096, &c);
    for (i = 0; i < c.count; i++)
        fa += got[i].detected;
    *windows = c.count;
    return fa;
}

/* The noise power scaled by 10^-3 .. 10^3: the normalised metric does not move. */
static void test_normalise_scaling(void **state)
{
    const size_t n = 4 * 512;
    static const double power_db[] = {-30.0, 30.0};
    static const int modes[] = {CRPFB_NORM_ENERGY, CRPFB_NORM_FLOOR};
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real *z = recording(n, 21, 10.0, 0.6), *y = recording(n, 21, 10.0, 0.6);
    ref_window a[64], b[64];
    size_t i, j, m, na, nb;
    (void)state;
    small_config(&cfg);
    for (m = 0; m < 2; m++)
        for (j = 0; j < 2; j++) {
            double g = pow(10.0, power_db[j] / 20.0);
            const crpfb_real *zp[1], *yp[1];
            collected ca = {a, 0, 64, 0}, cb = {b, 0, 64, 0};
            for (i = 0; i < 2 * n; i++)
                y[i] = (crpfb_real)(z[i] * g);
            default_sc(&cfg, &sc, modes[m]);
            zp[0] = z;
            yp[0] = y;
            run_stream(&cfg, &sc, zp, n, 4096, &ca);
            run_stream(&cfg, &sc, yp, n, 4096, &cb);
            na = ca.count;
            nb = cb.count;
            assert_int_equal(na, nb);
            for (i = 0; i < na; i++) {
                assert_close(b[i].noise_power, a[i].noise_power * g * g, 1e-4);
                assert_close(b[i].metric, a[i].metric, 1e-3);
                assert_int_equal(b[i].winner, a[i].winner);
                assert_int_equal(b[i].detected, a[i].detected);
            }
        }
    free(z);
    free(y);
}

/* Unit noise scaled down to the smallest normal sample of the real type: the
 * normalised metric, the winner and the decision stay those at scale 1 (the
 * window runs rescaled by a power of two); psi and noise_power scale as
 * g^2. */
static void test_normalise_tiny_scales(void **state)
{
    const size_t n = 4 * 512;
    static const double scales[] = {
        1e-15, 1e-19, 1e-20, 1e-30, 16 * FLT_MIN, 0x1p-70,
#ifdef CRPFB_DOUBLE
        1e-160, 1e-300, 16 * DBL_MIN, 0x1p-1000,
#endif
    };
    static const int modes[] = {CRPFB_NORM_ENERGY, CRPFB_NORM_FLOOR};
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real *z = recording(n, 33, 10.0, 0.0), *y = recording(n, 33, 10.0, 0.0);
    ref_window a[64], b[64];
    size_t i, j, m, na, nb;
    double worst = 0;
    (void)state;
    small_config(&cfg);
    for (m = 0; m < 2; m++) {
        const crpfb_real *zp[1] = {z};
        collected ca = {a, 0, 64, 0};
        default_sc(&cfg, &sc, modes[m]);
        run_stream(&cfg, &sc, zp, n, 4096, &ca);
        na = ca.count;
        assert_true(na >= 10);
        for (j = 0; j < sizeof scales / sizeof scales[0]; j++) {
            const double g = scales[j];
            const crpfb_real *yp[1] = {y};
            collected cb = {b, 0, 64, 0};
            /* subnormal samples (16 x the smallest normal) keep fewer bits */
            const double tol = g < 1e3 * FLT_MIN && sizeof(crpfb_real) == 4 ? 1e-3
                               : g < 1e3 * DBL_MIN ? 1e-3 : 1e-4;
            for (i = 0; i < 2 * n; i++)
                y[i] = (crpfb_real)(z[i] * g);
            run_stream(&cfg, &sc, yp, n, 4096, &cb);
            nb = cb.count;
            assert_int_equal(na, nb);
            for (i = 0; i < na; i++) {
                assert_int_equal(b[i].status, CRPFB_OK);
                worst = fmax(worst, fabs(b[i].metric / a[i].metric - 1));
                assert_close(b[i].metric, a[i].metric, tol * a[i].metric);
                assert_int_equal(b[i].winner, a[i].winner);
                assert_int_equal(b[i].detected, a[i].detected);
                if (g * g > 1e3 * DBL_MIN) { /* in the samples' units, where double holds them */
                    assert_close(b[i].noise_power / (g * g), a[i].noise_power,
                                 1e-4 * a[i].noise_power);
                    assert_close(b[i].psi / (g * g), a[i].psi, 1e-3 * a[i].psi);
                }
            }
        }
    }
    print_message("largest relative change of the metric: %.2e\n", worst);
    free(z);
    free(y);
}

/* Without a normaliser the stream reports the detector's own Psi, also for
 * tiny samples: noise_power 1, metric == psi == crpfb_process's metric on the
 * same window, and the decision Psi > V_T. */
static void test_no_normaliser_tiny_scales(void **state)
{
    const size_t n = 4 * 512;
    static const double scales[] = {1e-15, 1e-20, 16 * FLT_MIN};
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real *z = recording(n, 29, 10.0, 0.6);
    ref_window a[64];
    size_t i, j, bytes;
    void *ws;
    crpfb_detector det;
    (void)state;
    small_config(&cfg);
    bytes = crpfb_workspace_size(&cfg);
    ws = malloc(bytes);
    assert_non_null(ws);
    assert_int_equal(crpfb_test_init(&det, &cfg, ws, bytes, NULL), CRPFB_OK);
    for (j = 0; j < sizeof scales / sizeof scales[0]; j++) {
        const crpfb_real *zp[1];
        collected ca = {a, 0, 64, 0};
        for (i = 0; i < 2 * n; i++)
            z[i] = (crpfb_real)(z[i] * scales[j]);
        default_sc(&cfg, &sc, CRPFB_NORM_NONE);
        sc.threshold = 1e-3 * scales[j] * scales[j]; /* some windows each side */
        zp[0] = z;
        run_stream(&cfg, &sc, zp, n, 700, &ca);
        assert_true(ca.count > 4);
        for (i = 0; i < ca.count; i++) {
            crpfb_result res;
            assert_int_equal(crpfb_set_threshold(&det, sc.threshold), CRPFB_OK);
            assert_int_equal(crpfb_process(&det, z + 2 * a[i].start, 512, &res), CRPFB_OK);
            assert_true(a[i].noise_power == 1.0);
            assert_true(a[i].metric == res.metric && a[i].psi == res.metric);
            assert_int_equal(a[i].detected, res.metric > sc.threshold);
        }
        for (i = 0; i < 2 * n; i++)
            z[i] = (crpfb_real)(z[i] / scales[j]);
    }
    free(ws);
    free(z);
}

/* A front end scales each window to unit power itself: whatever the
 * normalisation mode and the input's power, the stream's metric is the
 * detector's own, with noise_power 1. */
static void test_front_end_not_renormalised(void **state)
{
    const size_t n = 4 * 512;
    static const int modes[] = {CRPFB_NORM_NONE, CRPFB_NORM_ENERGY, CRPFB_NORM_FLOOR};
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real *z = recording(n, 23, 10.0, 0.6);
    ref_window a[64];
    size_t i, m, bytes;
    void *ws;
    crpfb_detector det;
    (void)state;
    small_config(&cfg);
    cfg.front_end.shape = 0.5;
    for (i = 0; i < 2 * n; i++)
        z[i] = (crpfb_real)(z[i] * 1e3); /* 60 dB above unit power */
    bytes = crpfb_workspace_size(&cfg);
    ws = malloc(bytes);
    assert_non_null(ws);
    assert_int_equal(crpfb_test_init(&det, &cfg, ws, bytes, NULL), CRPFB_OK);
    for (m = 0; m < 3; m++) {
        const crpfb_real *zp[1];
        collected ca = {a, 0, 64, 0};
        default_sc(&cfg, &sc, modes[m]);
        zp[0] = z;
        run_stream(&cfg, &sc, zp, n, 700, &ca);
        assert_true(ca.count > 4);
        for (i = 0; i < ca.count; i++) {
            crpfb_result res;
            assert_int_equal(crpfb_process(&det, z + 2 * a[i].start, 512, &res), CRPFB_OK);
            assert_true(a[i].noise_power == 1.0);
            assert_true(a[i].metric == res.metric && a[i].psi == res.metric);
            assert_int_equal(a[i].detected, res.metric > sc.threshold);
        }
    }
    free(ws);
    free(z);
}

/* H0 streams at the table's threshold for P_fa = 1e-2: scaled by 10^+-3 and
 * drifting by 10 dB, the normalised streams keep the false-alarm rate near
 * 1e-2 while the unnormalised one does not. */
static void test_normalise_pfa(void **state)
{
    const size_t n = 512 * 600;
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real thr, *z;
    size_t windows, fa;
    (void)state;
    small_config(&cfg);
    if (sizeof(crpfb_real) != 4) /* the table's entries are the float build's */
        skip();
    assert_int_equal(crpfb_threshold_lookup(&cfg, 1.0, 1e-2, CRPFB_THRESHOLD_GEV, &thr), CRPFB_OK);
    crpfb_stream_config_default(&sc, &cfg);
    sc.hop = 512;
    sc.threshold = thr;

    z = noise(n, 77, -30.0, -30.0); /* power 1e-3 */
    sc.normalise = CRPFB_NORM_NONE;
    fa = false_alarms(&cfg, &sc, z, n, &windows);
    assert_int_equal(fa, 0);
    sc.normalise = CRPFB_NORM_FLOOR;
    fa = false_alarms(&cfg, &sc, z, n, &windows);
    assert_true(windows >= 600 && fa <= 18); /* 1e-2: 6 expected, 18 is p < 1e-4 */
    sc.normalise = CRPFB_NORM_ENERGY;
    fa = false_alarms(&cfg, &sc, z, n, &windows);
    assert_true(fa <= 18);
    free(z);

    z = noise(n, 78, 25.0, 35.0); /* power 10^3 with a 10 dB drift */
    sc.normalise = CRPFB_NORM_NONE;
    fa = false_alarms(&cfg, &sc, z, n, &windows);
    assert_int_equal(fa, windows);
    sc.normalise = CRPFB_NORM_FLOOR;
    fa = false_alarms(&cfg, &sc, z, n, &windows);
    assert_true(fa <= 18);
    sc.normalise = CRPFB_NORM_ENERGY;
    fa = false_alarms(&cfg, &sc, z, n, &windows);
    assert_true(fa <= 18);
    free(z);
}

static void test_bad_arguments(void **state)
{
    crpfb_config cfg, bad_cfg;
    crpfb_stream_config sc, bad;
    crpfb_stream s;
    size_t bytes;
    void *ws;
    const crpfb_real *zp[1] = {NULL};
    size_t used;
    (void)state;
    small_config(&cfg);
    crpfb_stream_config_default(&sc, &cfg);
    assert_int_equal(sc.hop, 128);
    assert_int_equal(sc.normalise, CRPFB_NORM_FLOOR);
    assert_int_equal(crpfb_stream_config_check(&cfg, &sc), CRPFB_OK);
    bad = sc; bad.hop = 0;
    assert_int_equal(crpfb_stream_config_check(&cfg, &bad), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_stream_workspace_size(&cfg, &bad), 0);
    bad = sc; bad.hop = 513;
    assert_int_equal(crpfb_stream_config_check(&cfg, &bad), CRPFB_E_ARGUMENT);
    bad = sc; bad.channels = 0;
    assert_int_equal(crpfb_stream_config_check(&cfg, &bad), CRPFB_E_ARGUMENT);
    bad = sc; bad.normalise = 7;
    assert_int_equal(crpfb_stream_config_check(&cfg, &bad), CRPFB_E_ARGUMENT);
    bad = sc; bad.threshold = NAN;
    assert_int_equal(crpfb_stream_config_check(&cfg, &bad), CRPFB_E_ARGUMENT);
    bad = sc; bad.floor_alpha = 0;
    assert_int_equal(crpfb_stream_config_check(&cfg, &bad), CRPFB_E_ARGUMENT);
    bad = sc; bad.floor_clip = 0.5;
    assert_int_equal(crpfb_stream_config_check(&cfg, &bad), CRPFB_E_ARGUMENT);
    bad = sc; bad.floor_hold = 0;
    assert_int_equal(crpfb_stream_config_check(&cfg, &bad), CRPFB_E_ARGUMENT);
    bad = sc; bad.threads = CRPFB_MAX_THREADS + 1;
    assert_int_equal(crpfb_stream_config_check(&cfg, &bad), CRPFB_E_THREADS);
    bad_cfg = cfg; bad_cfg.filters = 0;
    assert_int_equal(crpfb_stream_config_check(&bad_cfg, &sc), CRPFB_E_FILTERS);
    assert_int_equal(crpfb_stream_config_check(NULL, &sc), CRPFB_E_NULL);

    bytes = crpfb_stream_workspace_size(&cfg, &sc);
    assert_true(bytes >= crpfb_workspace_size(&cfg) + 4 * 512 * sizeof(crpfb_real));
    bad = sc; bad.channels = 3;
    assert_true(crpfb_stream_workspace_size(&cfg, &bad) > 2 * bytes);
    ws = malloc(bytes + 8);
    assert_non_null(ws);
    memset(&s, 0x5a, sizeof s);
    assert_int_equal(crpfb_stream_push(&s, zp, 1, &used), CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_stream_flush(&s), CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_stream_set_kernel(&s, CRPFB_KERNEL_SCALAR), CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_stream_init(&s, &cfg, &sc, ws, bytes - 1, NULL, NULL),
                     CRPFB_E_WORKSPACE_SMALL);
    assert_int_equal(crpfb_stream_init(&s, &cfg, &sc, (char *)ws + 1, bytes, NULL, NULL),
                     CRPFB_E_WORKSPACE_ALIGN);
    assert_int_equal(crpfb_stream_init(&s, &cfg, &sc, NULL, bytes, NULL, NULL), CRPFB_E_NULL);
    assert_int_equal(crpfb_stream_init(&s, &cfg, &sc, ws, bytes, NULL, NULL), CRPFB_OK);
    assert_int_equal(crpfb_stream_push(&s, zp, 1, &used), CRPFB_E_NULL); /* channel 0 NULL */
    assert_int_equal(crpfb_stream_push(&s, NULL, 1, &used), CRPFB_E_NULL);
    assert_int_equal(crpfb_stream_push(&s, zp, 0, NULL), CRPFB_E_NULL); /* poll mode needs consumed */
    assert_int_equal(crpfb_stream_push(&s, zp, 0, &used), CRPFB_OK);
    assert_int_equal(used, 0);
    assert_int_equal(crpfb_stream_set_kernel(&s, (crpfb_kernel)99), CRPFB_E_KERNEL);
    assert_int_equal(crpfb_stream_set_kernel(&s, CRPFB_KERNEL_SCALAR), CRPFB_OK);
    assert_int_equal(crpfb_stream_flush(&s), CRPFB_OK); /* shorter than a window: nothing */
    assert_false(crpfb_stream_ready(&s));
    assert_true(crpfb_stream_sizeof() == sizeof(crpfb_stream));
    free(ws);
}

static int stop_at_second(void *ctx, const crpfb_window_result *w)
{
    (void)w;
    return ++*(int *)ctx == 2;
}

static void test_callback_stops(void **state)
{
    const size_t n = 1000;
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_real *z = recording(n, 2, 0.0, 0.5);
    const crpfb_real *zp[1];
    stream_box b;
    int calls = 0;
    size_t used;
    (void)state;
    small_config(&cfg);
    default_sc(&cfg, &sc, CRPFB_NORM_NONE);
    box_init(&b, &cfg, &sc, stop_at_second, &calls);
    zp[0] = z;
    assert_int_equal(crpfb_stream_push(&b.s, zp, n, &used), CRPFB_E_CALLBACK);
    assert_int_equal(calls, 2);
    assert_int_equal(used, 512 + 128); /* the second window's samples are consumed */
    free(b.ws);
    free(z);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_chunk_invariance),
        cmocka_unit_test(test_hops),
        cmocka_unit_test(test_poll_mode),
        cmocka_unit_test(test_channels_equal_single),
        cmocka_unit_test(test_refused_mid_stream),
        cmocka_unit_test(test_normalise_scaling),
        cmocka_unit_test(test_normalise_tiny_scales),
        cmocka_unit_test(test_no_normaliser_tiny_scales),
        cmocka_unit_test(test_front_end_not_renormalised),
        cmocka_unit_test(test_normalise_pfa),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_callback_stops),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
