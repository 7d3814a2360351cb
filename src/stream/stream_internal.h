/* stream_internal.h - what the stream's parts share; not installed. */
#ifndef CRPFB_STREAM_INTERNAL_H
#define CRPFB_STREAM_INTERNAL_H

#define CRPFB_ALLOW_PRIVATE_ACCESS

#include "crpfb/crpfb_stream.h"

#define CRPFB__STREAM_MAGIC 0x5354524du /* "STRM" */

/* The running noise floor of one channel (CRPFB_NORM_FLOOR). */
typedef struct crpfb__floor {
    double power;  /* current floor, energy per complex sample, times 2^-exp2 */
    int exp2;      /* the floor is power 2^exp2 (a level below double's range) */
    uint32_t run;  /* detections in a row */
    int set;       /* power holds a value */
} crpfb__floor;

struct crpfb_stream_channel {
    crpfb_detector det;
    crpfb_result res;
    crpfb_window_result out; /* the last window's result */
    crpfb__floor floor;
    /* the whitening's learning (channels.c): the start of the current run of
     * detections and of its last detection (when active is 1), of the last
     * window without one, and of the last window learned (when learned is 1) */
    uint64_t busy, last_detection, last_miss, learned_at;
    int active, learned;
    crpfb_real *ring;        /* 2 x window complex samples: sample j at j mod W and W + j mod W */
    void *ws;                /* the detector's workspace */
};

/* Samples below this magnitude are rescaled before the detector runs. */
#define CRPFB__SHIFT_BELOW 0x1p-32

/* The shift s >= 0 that brings a window of n samples whose largest
 * component is below CRPFB__SHIFT_BELOW to [0.5, 1) by a factor 2^s; 0 for
 * any other window (larger, all zero, or holding a NaN or Inf). */
int crpfb__window_shift(const crpfb_real *z, size_t n);

/* z times 2^shift, in place: exact both ways (a power of two only moves the
 * exponent, and scaling back returns to values the type holds). */
void crpfb__scale_window(crpfb_real *z, size_t n, int shift);

/* The normaliser of a window run at 2^shift times its samples, of energy
 * per sample e at that scale, in the same scale, under the stream's mode. */
double crpfb__noise_power(const crpfb_stream_config *sc, const crpfb__floor *fl, double e,
                          int shift);

/* Update the floor with an accepted window (energy per sample e at 2^shift
 * times its samples). */
void crpfb__floor_update(const crpfb_stream_config *sc, crpfb__floor *fl, double e, int shift,
                         int detected);

/* Run the window starting at stream index start on every channel (threads
 * across channels); fills each channel's out (channels.c). */
void crpfb__stream_run_window(crpfb_stream *s, uint64_t start);

#endif /* CRPFB_STREAM_INTERNAL_H */
