/*
 * crpfb_events.h - detected windows of a channel merged into events.
 *
 * A stream reports every window (crpfb_stream.h); with windows overlapping
 * (the default hop is a quarter window) one chirp gives several detected
 * windows in a row. Per channel, detected windows whose sample ranges
 * [start, start + window) overlap or touch merge into one event: its first
 * sample, one past its last, the lowest and highest track frequency over
 * its windows, and the best window (the highest metric; the first of
 * equals) with that window's track.
 *
 * Windows are pushed in order of start, as a stream gives them (refused
 * windows too, or not: only detected windows join events). An event closes
 * when a window starts after its end (nothing later can touch it then),
 * and at crpfb_events_flush, the end of the input.
 *
 * Frequencies are the detector's: Hz at cfg.sample_rate, at baseband. A
 * caller that mixed or stretched the input maps them back itself.
 *
 * Memory: the caller owns the state and a track buffer of
 * crpfb_events_track_reals(cfg) reals (the open event's best track and the
 * track of the event just closed). Nothing is allocated.
 */
#ifndef CRPFB_EVENTS_H
#define CRPFB_EVENTS_H

#include "crpfb_types.h"
#include "crpfb_detector.h"
#include "crpfb_stream.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct crpfb_event {
    uint32_t channel;
    uint64_t start;          /* first sample of the first window */
    uint64_t end;            /* one past the last sample of the last window */
    uint64_t windows;        /* detected windows merged */
    double freq_low;         /* Hz: lowest track frequency of the windows */
    double freq_high;        /* Hz: highest */
    double peak_metric;      /* the best window's metric */
    uint64_t peak_start;     /* the best window's start */
    size_t track_len;        /* subintervals of a window (blocks x subs_per_block) */
    const crpfb_real *track; /* the best window's freq per subinterval (Hz at the start of
                                each); valid until the next push or flush */
} crpfb_event;

/* The fields are private (CRPFB_PRIVATE, crpfb_detector.h). */
typedef struct crpfb_events {
    uint32_t CRPFB_PRIVATE(magic);
    uint32_t CRPFB_PRIVATE(channel);
    uint64_t CRPFB_PRIVATE(window);      /* samples per window */
    size_t CRPFB_PRIVATE(track_len);
    crpfb_real *CRPFB_PRIVATE(buf);      /* two tracks of track_len reals */
    unsigned CRPFB_PRIVATE(half);        /* the open event's track: buf + half * track_len */
    int CRPFB_PRIVATE(open);             /* ev holds an open event */
    int CRPFB_PRIVATE(seen);             /* a window was pushed (last_start holds its start) */
    uint64_t CRPFB_PRIVATE(last_start);
    crpfb_event CRPFB_PRIVATE(ev);
} crpfb_events;

/* sizeof(crpfb_events), for a binding that holds the state as bytes. */
size_t crpfb_events_sizeof(void);

/* Reals of track buffer for cfg: 2 x blocks x subs_per_block (0 when cfg
 * is invalid or the size overflows). */
size_t crpfb_events_track_reals(const crpfb_config *cfg);

/*
 * Set up the events of one channel (the crpfb_window_result channel number
 * its windows carry) for windows of cfg. track: track_reals reals, at least
 * crpfb_events_track_reals(cfg), owned by the caller while e is used.
 * Errors: CRPFB_E_NULL, any crpfb_config_check status, CRPFB_E_WORK_SMALL
 * (track_reals too small). On error e is unchanged.
 */
crpfb_status crpfb_events_init(crpfb_events *e, const crpfb_config *cfg, uint32_t channel,
                               crpfb_real *track, size_t track_reals);

/*
 * Push the next window of the channel. *closed is set to 1 when an event
 * closed (then *out holds it), else 0. Errors: CRPFB_E_NULL,
 * CRPFB_E_NOT_INIT, CRPFB_E_ARGUMENT (a window of another channel, one
 * starting before the previous window, one whose range leaves uint64_t, a
 * detected window without a result or with another track length); on
 * error nothing changes and *closed is 0.
 */
crpfb_status crpfb_events_push(crpfb_events *e, const crpfb_window_result *w, crpfb_event *out,
                               int *closed);

/*
 * End of the input: the open event, if any, closes (*closed 1, *out holds
 * it). Then e starts afresh, as after crpfb_events_init (the order of
 * starts begins again, as a flushed stream's does). Errors: CRPFB_E_NULL,
 * CRPFB_E_NOT_INIT.
 */
crpfb_status crpfb_events_flush(crpfb_events *e, crpfb_event *out, int *closed);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_EVENTS_H */
