/* stream_internal.h - what the stream's parts share; not installed. */
#ifndef CRPFB_STREAM_INTERNAL_H
#define CRPFB_STREAM_INTERNAL_H

#define CRPFB_ALLOW_PRIVATE_ACCESS

#include "crpfb/crpfb_stream.h"

#define CRPFB__STREAM_MAGIC 0x5354524du /* "STRM" */

/* The running noise floor of one channel (CRPFB_NORM_FLOOR). */
typedef struct crpfb__floor {
    double power;  /* current floor, energy per complex sample */
    uint32_t run;  /* detections in a row */
    int set;       /* power holds a value */
} crpfb__floor;

struct crpfb_stream_channel {
    crpfb_detector det;
    crpfb_result res;
    crpfb_window_result out; /* the last window's result */
    crpfb__floor floor;
    crpfb_real *ring;        /* 2 x window complex samples: sample j at j mod W and W + j mod W */
    void *ws;                /* the detector's workspace */
};

/* Energy per complex sample of n samples (2n reals), in double; not finite
 * when a sample is not. */
double crpfb__energy_per_sample(const crpfb_real *z, size_t n);

/* The normaliser of a window of energy per sample e under the stream's mode. */
double crpfb__noise_power(const crpfb_stream_config *sc, const crpfb__floor *fl, double e);

/* Update the floor with an accepted window of energy per sample e. */
void crpfb__floor_update(const crpfb_stream_config *sc, crpfb__floor *fl, double e, int detected);

/* Run the window starting at stream index start on every channel (threads
 * across channels); fills each channel's out (channels.c). */
void crpfb__stream_run_window(crpfb_stream *s, uint64_t start);

#endif /* CRPFB_STREAM_INTERNAL_H */
