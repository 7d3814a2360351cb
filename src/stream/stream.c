/*
 * stream.c - windows at a hop over continuous multi-channel streams
 * (crpfb_stream.h): the workspace, pushing chunks, poll and callback
 * delivery, flush.
 *
 * Each channel keeps the last W samples in a mirrored ring of 2W samples
 * (sample j at j mod W and at W + j mod W), so every window is contiguous
 * in memory whatever the chunking, and no sample is moved twice.
 */
#include <math.h>
#include <string.h>

#include "stream/stream_internal.h"

static size_t rup(size_t x)
{
    return CRPFB__RUP(x);
}

void crpfb_stream_config_default(crpfb_stream_config *sc, const crpfb_config *cfg)
{
    size_t W;
    if (sc == NULL)
        return;
    W = cfg != NULL ? crpfb_window_length(cfg) : 0;
    memset(sc, 0, sizeof *sc);
    sc->hop = W >= 4 ? W / 4 : 1;
    sc->channels = 1;
    sc->normalise = CRPFB_NORM_FLOOR;
    sc->threshold = HUGE_VAL;
    sc->floor_alpha = 1.0 / 16;
    sc->floor_clip = 2.0;
    sc->floor_hold = 16;
    sc->threads = 1;
}

crpfb_status crpfb_stream_config_check(const crpfb_config *cfg, const crpfb_stream_config *sc)
{
    crpfb_status st;
    size_t W;
    if (cfg == NULL || sc == NULL)
        return CRPFB_E_NULL;
    st = crpfb_config_check(cfg);
    if (st != CRPFB_OK)
        return st;
    W = crpfb_window_length(cfg);
    if (sc->hop < 1 || sc->hop > W)
        return CRPFB_E_ARGUMENT;
    if (sc->channels < 1 || sc->channels > CRPFB_STREAM_MAX_CHANNELS)
        return CRPFB_E_ARGUMENT;
    if (sc->normalise != CRPFB_NORM_NONE && sc->normalise != CRPFB_NORM_ENERGY &&
        sc->normalise != CRPFB_NORM_FLOOR)
        return CRPFB_E_ARGUMENT;
    if (sc->threshold != sc->threshold)
        return CRPFB_E_ARGUMENT;
    if (!(sc->floor_alpha > 0 && sc->floor_alpha <= 1))
        return CRPFB_E_ARGUMENT;
    if (!(sc->floor_clip >= 1 && sc->floor_clip <= 1e30) || sc->floor_hold < 1)
        return CRPFB_E_ARGUMENT;
    if (sc->threads < 1 || sc->threads > CRPFB_MAX_THREADS)
        return CRPFB_E_THREADS;
    return CRPFB_OK;
}

/* Bytes of one channel's ring and detector workspace. */
static size_t channel_bytes(const crpfb_config *cfg)
{
    return rup(4 * crpfb_window_length(cfg) * sizeof(crpfb_real)) + rup(crpfb_workspace_size(cfg));
}

size_t crpfb_stream_workspace_size(const crpfb_config *cfg, const crpfb_stream_config *sc)
{
    size_t head, per;
    if (crpfb_stream_config_check(cfg, sc) != CRPFB_OK)
        return 0;
    head = rup((size_t)sc->channels * sizeof(crpfb_stream_channel));
    per = channel_bytes(cfg);
    if (per > ((size_t)-1 - head) / sc->channels)
        return 0;
    return head + per * sc->channels;
}

size_t crpfb_stream_sizeof(void)
{
    return sizeof(crpfb_stream);
}

crpfb_status crpfb_stream_init(crpfb_stream *s, const crpfb_config *cfg,
                               const crpfb_stream_config *sc, void *ws, size_t ws_bytes,
                               crpfb_window_fn fn, void *ctx)
{
    unsigned char *base = (unsigned char *)ws;
    size_t need, off, W, det_bytes;
    crpfb_stream_channel *ch;
    crpfb_status st;
    uint32_t c;
    if (s == NULL || cfg == NULL || sc == NULL || ws == NULL)
        return CRPFB_E_NULL;
    st = crpfb_stream_config_check(cfg, sc);
    if (st != CRPFB_OK)
        return st;
    if (((uintptr_t)ws & (CRPFB_ALIGN - 1)) != 0)
        return CRPFB_E_WORKSPACE_ALIGN;
    need = crpfb_stream_workspace_size(cfg, sc);
    if (need == 0)
        return CRPFB_E_SIZE_OVERFLOW;
    if (ws_bytes < need)
        return CRPFB_E_WORKSPACE_SMALL;

    W = crpfb_window_length(cfg);
    det_bytes = crpfb_workspace_size(cfg);
    ch = (crpfb_stream_channel *)ws;
    memset(ch, 0, (size_t)sc->channels * sizeof *ch);
    off = rup((size_t)sc->channels * sizeof *ch);
    for (c = 0; c < sc->channels; c++) {
        ch[c].ring = (crpfb_real *)(void *)(base + off);
        off += rup(4 * W * sizeof(crpfb_real));
        ch[c].ws = base + off;
        off += rup(det_bytes);
        /* cannot fail: the configuration, size and alignment are checked */
        st = crpfb_init(&ch[c].det, cfg, ch[c].ws, det_bytes, NULL);
        if (st != CRPFB_OK)
            return st;
    }
    memset(s, 0, sizeof *s);
    s->magic = CRPFB__STREAM_MAGIC;
    s->cfg = *cfg;
    s->sc = *sc;
    s->window = W;
    s->fn = fn;
    s->ctx = ctx;
    s->ch = ch;
    return CRPFB_OK;
}

static int ready(const crpfb_stream *s)
{
    return s != NULL && s->magic == CRPFB__STREAM_MAGIC;
}

/* Back to sample index 0 with fresh floors and backgrounds (after a flush). */
static void restart(crpfb_stream *s)
{
    uint32_t c;
    s->total = 0;
    s->next_start = 0;
    s->covered = 0;
    s->restart = 0;
    for (c = 0; c < s->sc.channels; c++) {
        memset(&s->ch[c].floor, 0, sizeof s->ch[c].floor);
        s->ch[c].busy = 0; /* and a fresh whitening background */
        s->ch[c].active = 0;
        s->ch[c].last_miss = 0;
        s->ch[c].learned = 0;
        (void)crpfb_background_reset(&s->ch[c].det);
    }
}

/* Process the window at start and deliver it: to the callback, channel by
 * channel, or to the poll slot. */
static crpfb_status emit(crpfb_stream *s, uint64_t start)
{
    uint32_t c;
    crpfb__stream_run_window(s, start);
    s->covered = start + s->window;
    if (s->fn == NULL) {
        s->ready = 1;
        return CRPFB_OK;
    }
    for (c = 0; c < s->sc.channels; c++)
        if (s->fn(s->ctx, &s->ch[c].out) != 0)
            return CRPFB_E_CALLBACK;
    return CRPFB_OK;
}

crpfb_status crpfb_stream_push(crpfb_stream *s, const crpfb_real *const *z, size_t n,
                               size_t *consumed)
{
    const size_t W = s != NULL ? s->window : 0;
    size_t done = 0;
    uint32_t c;
    if (s == NULL || z == NULL || (consumed == NULL && s->fn == NULL))
        return CRPFB_E_NULL;
    if (!ready(s))
        return CRPFB_E_NOT_INIT;
    for (c = 0; c < s->sc.channels; c++)
        if (z[c] == NULL && n > 0)
            return CRPFB_E_NULL;
    s->ready = 0;
    if (s->restart)
        restart(s);
    while (done < n) {
        /* copy up to the end of the next window */
        uint64_t end = s->next_start + W;
        size_t m = n - done, j;
        crpfb_status st;
        if (end - s->total < m)
            m = (size_t)(end - s->total);
        for (c = 0; c < s->sc.channels; c++) {
            crpfb_real *ring = s->ch[c].ring;
            const crpfb_real *src = z[c] + 2 * done;
            size_t pos = (size_t)(s->total % W);
            for (j = 0; j < m; j++) {
                ring[2 * pos] = ring[2 * (pos + W)] = src[2 * j];
                ring[2 * pos + 1] = ring[2 * (pos + W) + 1] = src[2 * j + 1];
                if (++pos == W)
                    pos = 0;
            }
        }
        s->total += m;
        done += m;
        if (s->total < end)
            break;
        st = emit(s, s->next_start);
        s->next_start += s->sc.hop;
        if (st != CRPFB_OK) {
            if (consumed != NULL)
                *consumed = done;
            return st;
        }
        if (s->fn == NULL)
            break;
    }
    if (consumed != NULL)
        *consumed = done;
    return CRPFB_OK;
}

crpfb_status crpfb_stream_set_kernel(crpfb_stream *s, crpfb_kernel k)
{
    crpfb_status st;
    uint32_t c;
    if (s == NULL)
        return CRPFB_E_NULL;
    if (!ready(s))
        return CRPFB_E_NOT_INIT;
    if (!crpfb_kernel_available(k))
        return CRPFB_E_KERNEL;
    for (c = 0; c < s->sc.channels; c++) {
        st = crpfb_set_kernel(&s->ch[c].det, k);
        if (st != CRPFB_OK)
            return st;
    }
    return CRPFB_OK;
}

int crpfb_stream_ready(const crpfb_stream *s)
{
    return ready(s) && s->ready;
}

crpfb_status crpfb_stream_result(const crpfb_stream *s, uint32_t channel,
                                 crpfb_window_result *out)
{
    if (s == NULL || out == NULL)
        return CRPFB_E_NULL;
    if (!ready(s))
        return CRPFB_E_NOT_INIT;
    if (!s->ready)
        return CRPFB_E_NO_RESULT;
    if (channel >= s->sc.channels)
        return CRPFB_E_ARGUMENT;
    *out = s->ch[channel].out;
    return CRPFB_OK;
}

crpfb_status crpfb_stream_flush(crpfb_stream *s)
{
    crpfb_status st = CRPFB_OK;
    if (s == NULL)
        return CRPFB_E_NULL;
    if (!ready(s))
        return CRPFB_E_NOT_INIT;
    s->ready = 0;
    if (s->restart)
        restart(s);
    if (s->total > s->covered && s->total >= s->window)
        st = emit(s, s->total - s->window);
    /* in poll mode the last window must stay readable: restart at the next push */
    s->restart = 1;
    if (s->fn != NULL)
        restart(s);
    return st;
}
