/*
 * test_events.c - detected windows merged into events (crpfb_events.h).
 *
 * Hand-built window sequences whose merges are known: overlapping and
 * touching windows join, a gap of one sample splits, a window that does not
 * detect closes the event only once it starts past the end, the best window
 * is the highest metric (the first of equals) and its track is the one
 * kept, the extent covers every window's track. Then a real stream with
 * chirps, its events against intervals merged here from the detected
 * windows after the whole run (an offline reference).
 */
#include "test_common.h"

#include "crpfb/crpfb_events.h"

#define N 16   /* sim2: 4 blocks x 4 subintervals */
#define W 512  /* sim2's window */

typedef struct fake {
    crpfb_result res;
    crpfb_real freq[N];
    crpfb_window_result w;
} fake;

/* A window at start, its track a line from f0 by df per subinterval. */
static const crpfb_window_result *win(fake *f, uint64_t start, int detected, double metric,
                                      double f0, double df)
{
    size_t i;
    memset(f, 0, sizeof *f);
    for (i = 0; i < N; i++)
        f->freq[i] = (crpfb_real)(f0 + df * (double)i);
    f->res.blocks = 4;
    f->res.subs_per_block = 4;
    f->res.freq = f->freq;
    f->res.metric = metric;
    f->res.detected = detected;
    f->w.start = start;
    f->w.channel = 3;
    f->w.status = CRPFB_OK;
    f->w.metric = metric;
    f->w.threshold = 10;
    f->w.detected = detected;
    f->w.res = &f->res;
    return &f->w;
}

typedef struct fixture {
    crpfb_config cfg;
    crpfb_events e;
    crpfb_real track[2 * N];
} fixture;

static void setup(fixture *x)
{
    crpfb_config_sim2(&x->cfg);
    assert_int_equal(crpfb_events_track_reals(&x->cfg), 2 * N);
    assert_int_equal(crpfb_window_length(&x->cfg), W);
    assert_int_equal(crpfb_events_init(&x->e, &x->cfg, 3, x->track, 2 * N), CRPFB_OK);
}

/* Push, expecting no event to close. */
static void push_open(fixture *x, const crpfb_window_result *w)
{
    crpfb_event ev;
    int closed = -1;
    assert_int_equal(crpfb_events_push(&x->e, w, &ev, &closed), CRPFB_OK);
    assert_int_equal(closed, 0);
}

static crpfb_event push_close(fixture *x, const crpfb_window_result *w)
{
    crpfb_event ev;
    int closed = -1;
    assert_int_equal(crpfb_events_push(&x->e, w, &ev, &closed), CRPFB_OK);
    assert_int_equal(closed, 1);
    return ev;
}

static crpfb_event flush_close(fixture *x)
{
    crpfb_event ev;
    int closed = -1;
    assert_int_equal(crpfb_events_flush(&x->e, &ev, &closed), CRPFB_OK);
    assert_int_equal(closed, 1);
    return ev;
}

static void check_track(const crpfb_event *ev, double f0, double df)
{
    size_t i;
    assert_int_equal(ev->track_len, N);
    for (i = 0; i < N; i++)
        assert_true(ev->track[i] == (crpfb_real)(f0 + df * (double)i));
}

/* Hop 128: three detected windows overlap into [0, 768); the quiet windows
 * at 384..768 keep it open (768 touches), 896 closes it. */
static void test_overlap_closes_after_gap(void **state)
{
    fixture x;
    fake f;
    crpfb_event ev;
    (void)state;
    setup(&x);
    push_open(&x, win(&f, 0, 1, 20, 10, 1));      /* track 10..25 */
    push_open(&x, win(&f, 128, 1, 35, -5, 2));    /* -5..25, the best */
    push_open(&x, win(&f, 256, 1, 30, 0, 3));     /* 0..45 */
    push_open(&x, win(&f, 384, 0, 3, -70, 0));    /* quiet: its track is not the event's */
    push_open(&x, win(&f, 512, 0, 3, 70, 0));
    push_open(&x, win(&f, 640, 0, 3, 70, 0));
    push_open(&x, win(&f, 768, 0, 3, 70, 0));     /* starts at the end: could still touch */
    ev = push_close(&x, win(&f, 896, 0, 3, 70, 0));
    assert_int_equal(ev.channel, 3);
    assert_int_equal(ev.start, 0);
    assert_int_equal(ev.end, 256 + W);
    assert_int_equal(ev.windows, 3);
    assert_true(ev.peak_metric == 35);
    assert_int_equal(ev.peak_start, 128);
    assert_true(ev.freq_low == -5);
    assert_true(ev.freq_high == 45);
    check_track(&ev, -5, 2);
    assert_int_equal(crpfb_events_flush(&x.e, &ev, &(int){0}), CRPFB_OK);
}

/* Hop 512: touching windows join, one sample apart they do not. */
static void test_touching_joins_gap_splits(void **state)
{
    fixture x;
    fake f;
    crpfb_event ev;
    (void)state;
    setup(&x);
    push_open(&x, win(&f, 0, 1, 20, 1, 0));
    push_open(&x, win(&f, 512, 1, 20, 2, 0));     /* touches [0, 512): joins */
    ev = push_close(&x, win(&f, 1025, 1, 50, 3, 0)); /* one sample after 1024 */
    assert_int_equal(ev.start, 0);
    assert_int_equal(ev.end, 1024);
    assert_int_equal(ev.windows, 2);
    assert_int_equal(ev.peak_start, 0);           /* equal metrics: the first */
    assert_true(ev.freq_low == 1 && ev.freq_high == 2);
    check_track(&ev, 1, 0);
    ev = flush_close(&x);
    assert_int_equal(ev.start, 1025);
    assert_int_equal(ev.end, 1025 + W);
    assert_int_equal(ev.windows, 1);
    assert_true(ev.peak_metric == 50);
    check_track(&ev, 3, 0);
}

/* The push that closes one event opens the next: the closed event's track
 * is still its own, not the new window's. */
static void test_closed_track_survives_next_event(void **state)
{
    fixture x;
    fake f;
    crpfb_event ev, ev2;
    (void)state;
    setup(&x);
    push_open(&x, win(&f, 0, 1, 40, 7, -1));
    push_open(&x, win(&f, 100, 1, 60, 8, 1));
    ev = push_close(&x, win(&f, 2000, 1, 90, -30, 0.5));
    check_track(&ev, 8, 1);
    assert_true(ev.freq_low == -8 && ev.freq_high == 23);
    push_open(&x, win(&f, 2100, 1, 95, 50, 0));   /* better: the new event's track changes */
    check_track(&ev, 8, 1);
    ev2 = flush_close(&x);
    assert_int_equal(ev2.start, 2000);
    assert_int_equal(ev2.end, 2100 + W);
    assert_int_equal(ev2.peak_start, 2100);
    check_track(&ev2, 50, 0);
    assert_true(ev2.freq_low == -30 && ev2.freq_high == 50);
    /* after the flush the starts begin again */
    push_open(&x, win(&f, 0, 1, 12, 0, 0));
    ev = flush_close(&x);
    assert_int_equal(ev.start, 0);
    assert_int_equal(ev.windows, 1);
    assert_int_equal(crpfb_events_flush(&x.e, &ev, &(int){1}), CRPFB_OK);
}

/* Refused windows never join; a detected one after them starts anew. */
static void test_refused_windows(void **state)
{
    fixture x;
    fake f;
    crpfb_window_result bad;
    crpfb_event ev;
    int closed = -1;
    (void)state;
    setup(&x);
    push_open(&x, win(&f, 0, 1, 20, 0, 0));
    memset(&bad, 0, sizeof bad);
    bad.channel = 3;
    bad.status = CRPFB_E_NONFINITE_INPUT;
    bad.start = 128;
    push_open(&x, &bad);
    bad.start = 600;
    ev = push_close(&x, &bad);
    assert_int_equal(ev.end, W);
    assert_int_equal(crpfb_events_flush(&x.e, &ev, &closed), CRPFB_OK);
    assert_int_equal(closed, 0);
}

static void test_bad_arguments(void **state)
{
    fixture x;
    fake f;
    crpfb_events fresh;
    crpfb_event ev;
    crpfb_config bad;
    int closed = -1;
    (void)state;
    setup(&x);
    assert_int_equal(crpfb_events_init(NULL, &x.cfg, 0, x.track, 2 * N), CRPFB_E_NULL);
    assert_int_equal(crpfb_events_init(&fresh, NULL, 0, x.track, 2 * N), CRPFB_E_NULL);
    assert_int_equal(crpfb_events_init(&fresh, &x.cfg, 0, NULL, 2 * N), CRPFB_E_NULL);
    assert_int_equal(crpfb_events_init(&fresh, &x.cfg, 0, x.track, 2 * N - 1),
                     CRPFB_E_WORK_SMALL);
    bad = x.cfg;
    bad.blocks = 0;
    assert_int_equal(crpfb_events_init(&fresh, &bad, 0, x.track, 2 * N), CRPFB_E_BLOCKS);
    assert_int_equal(crpfb_events_track_reals(&bad), 0);
    assert_int_equal(crpfb_events_track_reals(NULL), 0);
    memset(&fresh, 0, sizeof fresh);
    assert_int_equal(crpfb_events_push(&fresh, win(&f, 0, 1, 20, 0, 0), &ev, &closed),
                     CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_events_flush(&fresh, &ev, &closed), CRPFB_E_NOT_INIT);
    assert_int_equal(crpfb_events_push(&x.e, NULL, &ev, &closed), CRPFB_E_NULL);
    assert_int_equal(crpfb_events_push(&x.e, win(&f, 0, 1, 20, 0, 0), NULL, &closed),
                     CRPFB_E_NULL);
    assert_int_equal(crpfb_events_push(&x.e, win(&f, 0, 1, 20, 0, 0), &ev, NULL),
                     CRPFB_E_NULL);
    assert_int_equal(crpfb_events_flush(NULL, &ev, &closed), CRPFB_E_NULL);

    push_open(&x, win(&f, 1000, 1, 20, 0, 0));
    /* each refused with nothing changed: the event is still [1000, 1512) */
    closed = -1;
    assert_int_equal(crpfb_events_push(&x.e, win(&f, 999, 1, 20, 0, 0), &ev, &closed),
                     CRPFB_E_ARGUMENT);                       /* before the previous start */
    assert_int_equal(closed, 0);
    win(&f, 1100, 1, 20, 0, 0);
    f.w.channel = 2;                                          /* another channel */
    assert_int_equal(crpfb_events_push(&x.e, &f.w, &ev, &closed), CRPFB_E_ARGUMENT);
    win(&f, 1100, 1, 99, 0, 0);
    f.w.res = NULL;                                           /* detected without a track */
    assert_int_equal(crpfb_events_push(&x.e, &f.w, &ev, &closed), CRPFB_E_ARGUMENT);
    win(&f, 1100, 1, 99, 0, 0);
    f.res.blocks = 2;                                         /* another track length */
    assert_int_equal(crpfb_events_push(&x.e, &f.w, &ev, &closed), CRPFB_E_ARGUMENT);
    win(&f, 1100, 1, 99, 0, 0);
    f.w.status = CRPFB_E_NONFINITE_INPUT;                     /* detected and refused */
    assert_int_equal(crpfb_events_push(&x.e, &f.w, &ev, &closed), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_events_push(&x.e, win(&f, UINT64_MAX - W + 1, 0, 1, 0, 0), &ev,
                                       &closed), CRPFB_E_ARGUMENT);  /* leaves uint64_t */
    ev = flush_close(&x);
    assert_int_equal(ev.start, 1000);
    assert_int_equal(ev.end, 1000 + W);
    assert_int_equal(ev.windows, 1);
    assert_true(ev.peak_metric == 20);
}

/* ---- a stream with chirps against an offline merge -------------------------- */

#define NS 12000
#define MAXWIN 256

typedef struct record {
    crpfb_events e;
    crpfb_real track[2 * N];
    uint64_t n;                 /* windows seen */
    uint64_t start[MAXWIN];
    int detected[MAXWIN];
    double metric[MAXWIN], lo[MAXWIN], hi[MAXWIN];
    crpfb_real freq[MAXWIN][N];
    crpfb_event ev[MAXWIN];
    crpfb_real ev_track[MAXWIN][N];
    size_t events;
} record;

static void keep(record *r, const crpfb_event *ev)
{
    assert_true(r->events < MAXWIN);
    r->ev[r->events] = *ev;
    memcpy(r->ev_track[r->events], ev->track, N * sizeof(crpfb_real));
    r->events++;
}

static int on_window(void *ctx, const crpfb_window_result *w)
{
    record *r = (record *)ctx;
    crpfb_event ev;
    int closed = 0;
    size_t i, k = (size_t)r->n++;
    assert_true(k < MAXWIN);
    r->start[k] = w->start;
    r->detected[k] = w->detected;
    r->metric[k] = w->metric;
    r->lo[k] = HUGE_VAL;
    r->hi[k] = -HUGE_VAL;
    for (i = 0; i < N; i++) {
        r->freq[k][i] = w->res->freq[i];
        r->lo[k] = fmin(r->lo[k], (double)w->res->freq[i]);
        r->hi[k] = fmax(r->hi[k], (double)w->res->freq[i]);
    }
    assert_int_equal(crpfb_events_push(&r->e, w, &ev, &closed), CRPFB_OK);
    if (closed)
        keep(r, &ev);
    return 0;
}

static void test_stream_against_offline_merge(void **state)
{
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_stream s;
    record *r = (record *)calloc(1, sizeof *r);
    crpfb_real *z = (crpfb_real *)malloc(2 * NS * sizeof(crpfb_real));
    const crpfb_real *zz[1];
    crpfb_event ev;
    void *ws = NULL;
    size_t bytes, i, k, m;
    int closed = 0;
    (void)state;
    assert_non_null(r);
    assert_non_null(z);
    crpfb_config_sim2(&cfg);
    cfg.filters = 64;
    /* noise with three chirp bursts: 1000..2600, 3000..3700, 8000..9500 */
    crpfb_test_chirp_window(z, NS, 512.0, 7, 0.0, 0.0, 0.0);
    {
        static const size_t a[3] = {1000, 3000, 8000}, b[3] = {2600, 3700, 9500};
        for (k = 0; k < 3; k++)
            for (i = a[k]; i < b[k]; i++) {
                double t = (double)(i - a[k]) / 512.0, ph = 6.283185307179586 *
                           ((20.0 - 10.0 * (double)k) * t + 0.5 * 8.0 * t * t);
                z[2 * i] += (crpfb_real)(1.2 * cos(ph));
                z[2 * i + 1] += (crpfb_real)(1.2 * sin(ph));
            }
    }
    crpfb_stream_config_default(&sc, &cfg);
    sc.hop = 100;
    sc.threshold = 30;
    sc.normalise = CRPFB_NORM_NONE;
    bytes = crpfb_stream_workspace_size(&cfg, &sc);
    ws = malloc(bytes + CRPFB_ALIGN);
    assert_non_null(ws);
    assert_int_equal(crpfb_events_init(&r->e, &cfg, 0, r->track, 2 * N), CRPFB_OK);
    assert_int_equal(crpfb_stream_init(&s, &cfg, &sc,
                                       (char *)ws + (CRPFB_ALIGN - (uintptr_t)ws % CRPFB_ALIGN),
                                       bytes, on_window, r), CRPFB_OK);
    zz[0] = z;
    for (i = 0; i < NS; i += 777) {
        size_t n = NS - i < 777 ? NS - i : 777;
        zz[0] = z + 2 * i;
        assert_int_equal(crpfb_stream_push(&s, zz, n, NULL), CRPFB_OK);
    }
    assert_int_equal(crpfb_stream_flush(&s), CRPFB_OK);
    assert_int_equal(crpfb_events_flush(&r->e, &ev, &closed), CRPFB_OK);
    if (closed)
        keep(r, &ev);

    /* offline: runs of detected windows, each within a window of the last */
    m = 0;
    for (k = 0; k < r->n; k++) {
        size_t j, best;
        uint64_t end;
        double lo, hi;
        if (!r->detected[k])
            continue;
        best = k;
        end = r->start[k] + W;
        lo = r->lo[k];
        hi = r->hi[k];
        for (j = k + 1; j < r->n && r->start[j] <= end; j++)
            if (r->detected[j]) {
                end = r->start[j] + W;
                best = r->metric[j] > r->metric[best] ? j : best;
                lo = fmin(lo, r->lo[j]);
                hi = fmax(hi, r->hi[j]);
            }
        assert_true(m < r->events);
        assert_int_equal(r->ev[m].start, r->start[k]);
        assert_int_equal(r->ev[m].end, end);
        assert_int_equal(r->ev[m].peak_start, r->start[best]);
        assert_true(r->ev[m].peak_metric == r->metric[best]);
        assert_true(r->ev[m].freq_low == lo && r->ev[m].freq_high == hi);
        assert_memory_equal(r->ev_track[m], r->freq[best], N * sizeof(crpfb_real));
        m++;
        /* the next run starts after this one's last window */
        while (k + 1 < r->n && r->start[k + 1] <= end)
            k++;
    }
    assert_int_equal(m, r->events);
    /* the bursts are found, as separate events */
    assert_true(m >= 3);
    for (k = 0; k < 3; k++) {
        static const uint64_t mid[3] = {1800, 3350, 8750};
        int inside = 0;
        for (i = 0; i < m; i++)
            inside += r->ev[i].start <= mid[k] && mid[k] < r->ev[i].end;
        assert_int_equal(inside, 1);
    }
    free(ws);
    free(z);
    free(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_overlap_closes_after_gap),
        cmocka_unit_test(test_touching_joins_gap_splits),
        cmocka_unit_test(test_closed_track_survives_next_event),
        cmocka_unit_test(test_refused_windows),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_stream_against_offline_merge),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
