/*
 * fuzz_stream.c - libFuzzer target for the stream layer (crpfb_stream.h):
 * small configurations, any hop, 1-3 channels, every normaliser, samples
 * with NaN/Inf bursts, huge or tiny scales, cut into chunks by the input.
 *
 * The first bytes pick a small configuration (as fuzz_process), the stream
 * settings (hop, channels, normaliser, threshold, floor parameters), the
 * samples (noise at a scale with bursts of interesting floats, or raw float
 * bits) and the chunk lengths. Each input runs four streams on the same
 * samples: chunks from the input, one push of everything, one sample at a
 * time in poll mode, and two segments separated by a flush.
 *
 * Properties (a violation aborts):
 *   - results do not depend on the chunking: every stream reports the same
 *     windows bit for bit (start, channel, status, metric, psi, noise_power,
 *     decision, track), callback or poll mode;
 *   - windows start at 0, hop, 2 hop ... while they fit, then the flush adds
 *     one ending at the last sample, for every channel in order;
 *   - a window is refused with CRPFB_E_NONFINITE_INPUT exactly when it holds
 *     a NaN or Inf, else with CRPFB_E_INPUT_RANGE exactly when a sample is
 *     beyond CRPFB_SAMPLE_MAX, with metric 0 and no track; an OK window has a finite metric, psi,
 *     noise power > 0 and track, detected == (metric > threshold), and with
 *     CRPFB_NORM_NONE (or a front end) noise_power 1 and metric == psi;
 *   - after a flush the stream starts again at 0: the second segment gives
 *     what a fresh stream gives on it.
 */
#include "fuzz_common.h"
#include "crpfb/crpfb_noise.h"
#include "crpfb/crpfb_stream.h"

#define MAX_N 512u   /* samples per channel */
#define MAX_CH 3u
#define MAX_WINDOWS 4096u
#define MAX_TRACK 64u

static unsigned char ws[1u << 20] __attribute__((aligned(64)));
static crpfb_real z[MAX_CH][2 * MAX_N];

typedef struct rec {
    uint64_t start;
    uint32_t channel;
    crpfb_status status;
    double metric, psi, noise_power, threshold;
    int detected, has_res;
    size_t n_track;
    crpfb_real freq[MAX_TRACK], chirp[MAX_TRACK];
} rec;

typedef struct log_ {
    rec *r;
    size_t n;
} log_;

static rec logs[5][MAX_WINDOWS];

static void make_config(fz_reader *r, crpfb_config *c)
{
    static const double rates[] = {512.0, 1.0, 1000.0, 8000.0, 44100.0, 1e6};
    static const double sig[] = {0.0, 5.0, 1.0, 50.0, 1e-3};
    uint8_t a = fz_u8(r), b = fz_u8(r), d = fz_u8(r), e;
    memset(c, 0, sizeof *c);
    crpfb_config_sim2(c);
    /* smaller than fuzz_process's (the detector is that target's): windows
     * of at most 64 samples, at most 4 filters of 2 particles */
    c->samples_per_sub = 1u + (a & 7u);              /* 1..8 */
    c->subs_per_block = 1u + ((a >> 4) & 3u);        /* 1..4 */
    c->blocks = 1u + (b & 1u);                       /* 1..2 */
    c->filters = 1u + ((b >> 2) & 3u);               /* 1..4 */
    c->particles = (d & 1u) ? 1u + ((d >> 1) & 1u) : 1u;
    c->prior = (int32_t)((d >> 4) & 3u);
    if (c->blocks > 1 && (d & 0x40u)) c->prior = CRPFB_PRIOR_COND3;
    c->sample_rate = rates[(a ^ b) % 6u];
    c->sigma_v = sig[d % 5u];
    c->q = 1u + (b >> 7) * 9u;
    c->seed = fz_u8(r);
    { /* the whitening stage from the seed's top bits: order 0..7, at most half the window */
        const uint32_t n = c->samples_per_sub * c->subs_per_block * c->blocks;
        c->whiten.order = (uint32_t)(c->seed >> 5) <= n / 2 ? (uint32_t)(c->seed >> 5) : n / 2;
        c->whiten.memory = (uint32_t)(c->seed & 3u); /* 0 (64) or 1..3: lines learned fast */
    }
    e = fz_u8(r); /* the front end and the follow-up */
    if (e & 1u)
        c->front_end.shape = (e & 2u) ? 0.5 : 0.5 + (double)(e >> 2) / 128.0;
    if ((e & 0x80u) && c->particles == 1) {
        c->followup.candidates = 1u + ((e >> 3) & 1u) < c->filters ? 1u + ((e >> 3) & 1u) : c->filters;
        c->followup.spans = 1;
        c->followup.levels = 1u + (c->subs_per_block % 2u == 0 ? (e >> 4) & 1u : 0u);
        c->followup.whole = (e >> 5) & 1u;
        c->followup.freq_cells = 2;
        c->followup.chirp_cells = 1;
        c->followup.bank_weight = (e & 0x40u) ? 1.0 : 0.0;
    }
}

static void make_stream_config(fz_reader *r, const crpfb_config *cfg, crpfb_stream_config *sc)
{
    static const double thr[] = {HUGE_VAL, 0.0, 1.0, 5.0, 30.0, -1.0, 1e30, -HUGE_VAL};
    static const double alpha[] = {1.0 / 16, 1.0, 0.5, 1e-3};
    static const double clip[] = {2.0, 1.0, 1e30, 1.5};
    static const uint32_t hold[] = {16, 1, 2, 1000};
    const size_t W = crpfb_window_length(cfg);
    uint8_t a = fz_u8(r), b = fz_u8(r);
    crpfb_stream_config_default(sc, cfg);
    sc->hop = 1u + (size_t)fz_u8(r) % W;
    sc->channels = 1u + a % MAX_CH;
    sc->normalise = (int32_t)((a >> 2) % 3u);
    sc->threshold = thr[(a >> 4) & 7u];
    sc->floor_alpha = alpha[b & 3u];
    sc->floor_clip = clip[(b >> 2) & 3u];
    sc->floor_hold = hold[(b >> 4) & 3u];
}

/* Samples of every channel: noise at a scale with bursts, or raw bits. */
static size_t make_samples(fz_reader *r, unsigned channels, size_t most)
{
    static const double scales[] = {1.0, 1e-20, 1e-40, 1e18, 1e30, 3e38, 1e-3, 0.0};
    static crpfb_real noise[2 * MAX_N];
    static int have_noise = 0;
    uint8_t mode = fz_u8(r);
    size_t n = 1u + (((size_t)fz_u8(r) << 8 | fz_u8(r)) % most), i;
    unsigned c;
    if (!have_noise) {
        (void)crpfb_noise_gaussian(99u, 0, noise, MAX_N);
        have_noise = 1;
    }
    for (c = 0; c < channels; c++) {
        const double sc = scales[(mode >> 1) & 7u] * (1.0 + c);
        for (i = 0; i < 2 * n; i++) z[c][i] = (crpfb_real)(noise[(i + 37u * c) % (2 * MAX_N)] * sc);
    }
    if (mode & 1u) { /* raw float bits for one channel */
        c = (mode >> 4) % channels;
        for (i = 0; i < 2 * n && r->n >= 4 + 8; i++) z[c][i] = fz_f32_raw(r);
    }
    /* bursts: (channel, position, length, value) */
    while (r->n > 8 + 5) {
        uint8_t cb = fz_u8(r), len = fz_u8(r);
        size_t at = ((size_t)fz_u8(r) << 8 | fz_u8(r)) % (2 * n), k;
        float v = fz_interesting_float(fz_u8(r));
        c = cb % channels;
        for (k = 0; k < (size_t)(len & 31u) + 1u && at + k < 2 * n; k++) z[c][at + k] = v;
        if (cb & 0x80u) break;
    }
    return n;
}

static void put(log_ *lg, const crpfb_window_result *w)
{
    rec *x;
    FZ_CHECK(lg->n < MAX_WINDOWS, "too many windows");
    x = &lg->r[lg->n++];
    memset(x, 0, sizeof *x);
    x->start = w->start;
    x->channel = w->channel;
    x->status = w->status;
    x->metric = w->metric;
    x->psi = w->psi;
    x->noise_power = w->noise_power;
    x->threshold = w->threshold;
    x->detected = w->detected;
    x->has_res = w->res != NULL;
    if (w->res != NULL) {
        x->n_track = (size_t)w->res->blocks * w->res->subs_per_block;
        FZ_CHECK(x->n_track <= MAX_TRACK, "track %zu", x->n_track);
        memcpy(x->freq, w->res->freq, x->n_track * sizeof(crpfb_real));
        memcpy(x->chirp, w->res->chirp, x->n_track * sizeof(crpfb_real));
    }
}

static int on_window(void *ctx, const crpfb_window_result *w)
{
    put((log_ *)ctx, w);
    return 0;
}

static int same(const rec *a, const rec *b)
{
    return a->start == b->start && a->channel == b->channel && a->status == b->status &&
           memcmp(&a->metric, &b->metric, sizeof a->metric) == 0 &&
           memcmp(&a->psi, &b->psi, sizeof a->psi) == 0 &&
           memcmp(&a->noise_power, &b->noise_power, sizeof a->noise_power) == 0 &&
           a->detected == b->detected && a->has_res == b->has_res && a->n_track == b->n_track &&
           memcmp(a->freq, b->freq, a->n_track * sizeof(crpfb_real)) == 0 &&
           memcmp(a->chirp, b->chirp, a->n_track * sizeof(crpfb_real)) == 0;
}

static void compare(const log_ *a, const log_ *b, const char *what)
{
    size_t i;
    FZ_CHECK(a->n == b->n, "%s: %zu windows vs %zu", what, a->n, b->n);
    for (i = 0; i < a->n; i++)
        FZ_CHECK(same(&a->r[i], &b->r[i]),
                 "%s: window %zu (start %llu channel %u) differs: status %d/%d metric %.17g/%.17g "
                 "noise %.17g/%.17g", what, i, (unsigned long long)a->r[i].start,
                 (unsigned)a->r[i].channel, (int)a->r[i].status, (int)b->r[i].status,
                 a->r[i].metric, b->r[i].metric, a->r[i].noise_power, b->r[i].noise_power);
}

static const crpfb_real *ptrs[MAX_CH];

static void set_ptrs(unsigned channels, size_t off)
{
    unsigned c;
    for (c = 0; c < channels; c++) ptrs[c] = z[c] + 2 * off;
}

static void start(crpfb_stream *s, const crpfb_config *cfg, const crpfb_stream_config *sc,
                  log_ *lg, int poll)
{
    size_t need = crpfb_stream_workspace_size(cfg, sc);
    crpfb_status st;
    FZ_CHECK(need > 0 && need <= sizeof ws, "stream workspace %zu", need);
    st = crpfb_stream_init(s, cfg, sc, ws, need, poll ? NULL : on_window, lg);
    FZ_CHECK(st == CRPFB_OK, "stream init %s", crpfb_status_str(st));
}

static void poll_all(crpfb_stream *s, unsigned channels, log_ *lg)
{
    unsigned c;
    if (!crpfb_stream_ready(s)) return;
    for (c = 0; c < channels; c++) {
        crpfb_window_result w;
        crpfb_status st = crpfb_stream_result(s, c, &w);
        FZ_CHECK(st == CRPFB_OK, "stream_result %s", crpfb_status_str(st));
        put(lg, &w);
    }
}

/* Push samples [from, to) in chunks (lengths from the reader, or len1 each). */
static void push(crpfb_stream *s, unsigned channels, size_t from, size_t to, fz_reader *chunks,
                 size_t len1, int poll, log_ *lg)
{
    size_t at = from;
    while (at < to) {
        size_t len = len1 ? len1 : 1u + (size_t)fz_u8(chunks) % 97u, used = 0;
        crpfb_status st;
        if (len > to - at) len = to - at;
        set_ptrs(channels, at);
        st = crpfb_stream_push(s, ptrs, len, poll ? &used : NULL);
        FZ_CHECK(st == CRPFB_OK, "push %s", crpfb_status_str(st));
        if (poll) {
            FZ_CHECK(used <= len, "consumed %zu of %zu", used, len);
            poll_all(s, channels, lg);
            at += used;
        } else {
            at += len;
        }
    }
}

static void finish(crpfb_stream *s, unsigned channels, int poll, log_ *lg)
{
    crpfb_status st = crpfb_stream_flush(s);
    FZ_CHECK(st == CRPFB_OK, "flush %s", crpfb_status_str(st));
    if (poll) poll_all(s, channels, lg);
}

/* The windows' starts, statuses and values against the samples. */
static void check_windows(const log_ *lg, const crpfb_config *cfg, const crpfb_stream_config *sc,
                          size_t from, size_t to)
{
    const size_t W = crpfb_window_length(cfg), n = to - from;
    const int fe = cfg->front_end.shape != 0.0;
    size_t i = 0, expect = 0, k;
    int last = 0;
    while (i < lg->n) {
        unsigned c;
        if (expect + W > n) { /* the flush's window, ending at the last sample */
            FZ_CHECK(!last && n >= W && expect > 0 && expect - sc->hop + W < n,
                     "extra window at %zu of %zu", expect, n);
            expect = n - W;
            last = 1;
        }
        for (c = 0; c < sc->channels; c++, i++) {
            const rec *x = &lg->r[i];
            int finite = 1, bounded = 1;
            FZ_CHECK(i < lg->n, "channel %u of window %zu missing", c, expect);
            FZ_CHECK(x->start == expect && x->channel == c, "window %zu: start %llu channel %u, "
                     "expected %zu, %u", i, (unsigned long long)x->start, (unsigned)x->channel,
                     expect, c);
            for (k = 2 * (from + expect); k < 2 * (from + expect + W); k++)
                if (!isfinite(z[c][k])) finite = 0;
                else if (fabs((double)z[c][k]) > (double)CRPFB_SAMPLE_MAX) bounded = 0;
            if (!finite) {
                FZ_CHECK(x->status == CRPFB_E_NONFINITE_INPUT && !x->has_res && x->metric == 0 &&
                         !x->detected, "window at %zu with a NaN/Inf: status %s",
                         expect, crpfb_status_str(x->status));
                continue;
            }
            if (!bounded) {
                FZ_CHECK(x->status == CRPFB_E_INPUT_RANGE && !x->has_res && x->metric == 0 &&
                         !x->detected, "window at %zu beyond CRPFB_SAMPLE_MAX: status %s",
                         expect, crpfb_status_str(x->status));
                continue;
            }
            FZ_CHECK(x->status == CRPFB_OK && x->has_res, "finite window at %zu: %s", expect,
                     crpfb_status_str(x->status));
            FZ_CHECK(isfinite(x->metric) && isfinite(x->psi) && isfinite(x->noise_power) &&
                     x->noise_power > 0, "window at %zu: metric %g psi %g noise %g", expect,
                     x->metric, x->psi, x->noise_power);
            for (k = 0; k < x->n_track; k++)
                FZ_CHECK(isfinite(x->freq[k]) && isfinite(x->chirp[k]), "track %zu not finite", k);
            FZ_CHECK(x->detected == (x->metric > sc->threshold), "decision %d at metric %.17g "
                     "threshold %.17g", x->detected, x->metric, sc->threshold);
            if (sc->normalise == CRPFB_NORM_NONE || fe)
                FZ_CHECK(x->noise_power == 1.0 && x->metric == x->psi,
                         "no normaliser: noise %.17g metric %.17g psi %.17g", x->noise_power,
                         x->metric, x->psi);
        }
        if (last) break;
        expect += sc->hop;
    }
    FZ_CHECK(i == lg->n, "%zu windows after the last", lg->n - i);
    if (n >= W) { /* every sample covered */
        FZ_CHECK(lg->n > 0 && lg->r[lg->n - 1].start + W == n, "last window ends at %llu of %zu",
                 lg->n ? (unsigned long long)(lg->r[lg->n - 1].start + W) : 0ull, n);
    } else {
        FZ_CHECK(lg->n == 0, "%zu windows from %zu samples", lg->n, n);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r = {data, size}, chunks;
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_stream s;
    log_ lg[5];
    size_t n, cut, i;
    unsigned k;

    /* the chunk lengths: the last 8 bytes (cycled) */
    chunks.p = size >= 8 ? data + size - 8 : data;
    chunks.n = size >= 8 ? 8 : size;
    if (size >= 8) r.n -= 8;
    make_config(&r, &cfg);
    if (crpfb_config_check(&cfg) != CRPFB_OK) return 0;
    make_stream_config(&r, &cfg, &sc);
    FZ_CHECK(crpfb_stream_config_check(&cfg, &sc) == CRPFB_OK, "stream config refused");
    /* at most about 24 windows per stream (speed) */
    {
        const size_t W = crpfb_window_length(&cfg), most = W + 24 * sc.hop;
        n = make_samples(&r, sc.channels, most < MAX_N ? most : MAX_N);
    }
    cut = n / 2 + (size > 0 ? data[0] % (n / 2 + 1) : 0);
    if (cut > n) cut = n;
    for (k = 0; k < 5; k++) {
        lg[k].r = logs[k];
        lg[k].n = 0;
    }

    /* 0: chunks from the input */
    start(&s, &cfg, &sc, &lg[0], 0);
    {
        fz_reader cyc = chunks;
        size_t at = 0;
        while (at < n) {
            size_t len;
            if (cyc.n == 0) cyc = chunks;
            len = 1u + (size_t)fz_u8(&cyc) % 97u; /* (0 bytes: 1 sample at a time) */
            if (len > n - at) len = n - at;
            set_ptrs(sc.channels, at);
            FZ_CHECK(crpfb_stream_push(&s, ptrs, len, NULL) == CRPFB_OK, "push");
            at += len;
        }
    }
    finish(&s, sc.channels, 0, &lg[0]);
    /* 1: everything at once */
    start(&s, &cfg, &sc, &lg[1], 0);
    push(&s, sc.channels, 0, n, &chunks, n, 0, &lg[1]);
    finish(&s, sc.channels, 0, &lg[1]);
    compare(&lg[0], &lg[1], "chunks vs one push");
    check_windows(&lg[1], &cfg, &sc, 0, n);
    /* 2: poll mode, 1 sample per push up to the cut, then the rest at once */
    start(&s, &cfg, &sc, &lg[2], 1);
    push(&s, sc.channels, 0, cut, &chunks, 1, 1, &lg[2]);
    push(&s, sc.channels, cut, n, &chunks, n, 1, &lg[2]);
    finish(&s, sc.channels, 1, &lg[2]);
    compare(&lg[1], &lg[2], "callback vs poll");
    /* 3: [0, cut), flush, [cut, n) on one stream = two fresh streams (4) */
    start(&s, &cfg, &sc, &lg[3], 0);
    push(&s, sc.channels, 0, cut, &chunks, cut ? cut : 1, 0, &lg[3]);
    finish(&s, sc.channels, 0, &lg[3]);
    i = lg[3].n;
    push(&s, sc.channels, cut, n, &chunks, n, 0, &lg[3]);
    finish(&s, sc.channels, 0, &lg[3]);
    start(&s, &cfg, &sc, &lg[4], 0);
    push(&s, sc.channels, cut, n, &chunks, n, 0, &lg[4]);
    finish(&s, sc.channels, 0, &lg[4]);
    {
        log_ second = {lg[3].r + i, lg[3].n - i};
        log_ first = {lg[3].r, i};
        compare(&second, &lg[4], "after a flush vs a fresh stream");
        check_windows(&first, &cfg, &sc, 0, cut);
        check_windows(&second, &cfg, &sc, cut, n);
    }
    return 0;
}
