/*
 * events.c - detected windows of a channel merged into events
 * (crpfb_events.h). Two tracks in the caller's buffer: the open event's
 * best track, and the closed event's, which the caller reads after the
 * push that closed it while the next event may already have opened.
 */
#define CRPFB_ALLOW_PRIVATE_ACCESS

#include <math.h>
#include <string.h>

#include "crpfb/crpfb_events.h"

#define CRPFB__EVENTS_MAGIC 0x45564e54u /* "EVNT" */

size_t crpfb_events_sizeof(void)
{
    return sizeof(crpfb_events);
}

size_t crpfb_events_track_reals(const crpfb_config *cfg)
{
    size_t n;
    if (cfg == NULL || crpfb_config_check(cfg) != CRPFB_OK)
        return 0;
    n = (size_t)cfg->blocks * cfg->subs_per_block;
    if (n == 0 || n > ((size_t)-1) / 2 / sizeof(crpfb_real))
        return 0;
    return 2 * n;
}

crpfb_status crpfb_events_init(crpfb_events *e, const crpfb_config *cfg, uint32_t channel,
                               crpfb_real *track, size_t track_reals)
{
    crpfb_status st;
    size_t need;
    if (e == NULL || cfg == NULL || track == NULL)
        return CRPFB_E_NULL;
    st = crpfb_config_check(cfg);
    if (st != CRPFB_OK)
        return st;
    need = crpfb_events_track_reals(cfg);
    if (need == 0)
        return CRPFB_E_SIZE_OVERFLOW;
    if (track_reals < need)
        return CRPFB_E_WORK_SMALL;
    memset(e, 0, sizeof *e);
    e->magic = CRPFB__EVENTS_MAGIC;
    e->channel = channel;
    e->window = crpfb_window_length(cfg);
    e->track_len = need / 2;
    e->buf = track;
    return CRPFB_OK;
}

static int ready(const crpfb_events *e)
{
    return e->magic == CRPFB__EVENTS_MAGIC;
}

/* Hand the open event to the caller; the next one writes the other track. */
static void close_event(crpfb_events *e, crpfb_event *out, int *closed)
{
    *out = e->ev;
    *closed = 1;
    e->open = 0;
    e->half ^= 1u;
}

/* The window's track extent, and its track kept when it is the best. */
static void take(crpfb_events *e, const crpfb_window_result *w)
{
    const crpfb_real *f = w->res->freq;
    crpfb_real *keep = e->buf + (size_t)e->half * e->track_len;
    size_t i;
    for (i = 0; i < e->track_len; i++) {
        double v = (double)f[i];
        e->ev.freq_low = v < e->ev.freq_low ? v : e->ev.freq_low;
        e->ev.freq_high = v > e->ev.freq_high ? v : e->ev.freq_high;
    }
    if (e->ev.windows == 0 || w->metric > e->ev.peak_metric) {
        e->ev.peak_metric = w->metric;
        e->ev.peak_start = w->start;
        memcpy(keep, f, e->track_len * sizeof *keep);
    }
    e->ev.windows++;
    e->ev.end = w->start + e->window;
}

crpfb_status crpfb_events_push(crpfb_events *e, const crpfb_window_result *w, crpfb_event *out,
                               int *closed)
{
    if (closed != NULL)
        *closed = 0;
    if (e == NULL || w == NULL || out == NULL || closed == NULL)
        return CRPFB_E_NULL;
    if (!ready(e))
        return CRPFB_E_NOT_INIT;
    if (w->channel != e->channel || (e->seen && w->start < e->last_start) ||
        w->start > UINT64_MAX - e->window)
        return CRPFB_E_ARGUMENT;
    if (w->detected && (w->status != CRPFB_OK || w->res == NULL || w->res->freq == NULL ||
                        (size_t)w->res->blocks * w->res->subs_per_block != e->track_len))
        return CRPFB_E_ARGUMENT;
    e->seen = 1;
    e->last_start = w->start;
    if (e->open && w->start > e->ev.end)
        close_event(e, out, closed);
    if (!w->detected)
        return CRPFB_OK;
    if (!e->open) {
        memset(&e->ev, 0, sizeof e->ev);
        e->ev.channel = e->channel;
        e->ev.start = w->start;
        e->ev.freq_low = HUGE_VAL;
        e->ev.freq_high = -HUGE_VAL;
        e->ev.track_len = e->track_len;
        e->ev.track = e->buf + (size_t)e->half * e->track_len;
        e->open = 1;
    }
    take(e, w);
    return CRPFB_OK;
}

crpfb_status crpfb_events_flush(crpfb_events *e, crpfb_event *out, int *closed)
{
    if (closed != NULL)
        *closed = 0;
    if (e == NULL || out == NULL || closed == NULL)
        return CRPFB_E_NULL;
    if (!ready(e))
        return CRPFB_E_NOT_INIT;
    if (e->open)
        close_event(e, out, closed);
    e->seen = 0;
    e->last_start = 0;
    return CRPFB_OK;
}
