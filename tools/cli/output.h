/* output.h - what crpfb-detect writes: JSON Lines (a header, windows,
 * events), and the events as SigMF annotations, an Audacity label track and
 * a Raven selection table. */
#ifndef CRPFB_CLI_OUTPUT_H
#define CRPFB_CLI_OUTPUT_H

#include <stdio.h>

#include <cJSON.h>

#include "crpfb/crpfb.h"
#include "crpfb/crpfb_events.h"

#include "input.h"
#include "options.h"

/* An event as written: samples of the input, the input's own Hz. */
typedef struct output_event {
    unsigned channel;          /* the input's channel */
    uint64_t start, end;       /* first sample, one past the last */
    double freq_low, freq_high;
    double peak_metric;
    uint64_t peak_start;
    uint64_t windows;
} output_event;

typedef struct output {
    FILE *f;
    const input *in;
    double rate_det;  /* the detector's sample rate */
    double rate_file; /* the input's own rate */
    double mix;       /* Hz in the input's frequencies */
    size_t window;
    size_t samples_per_sub;
    int events_only;
    unsigned first_channel; /* the input's channel of the stream's channel 0 */
    unsigned channels;      /* the stream's */
    crpfb_events *ev;       /* per channel */
    crpfb_real *tracks;     /* their track buffers */
    output_event *events;   /* every event closed, in closing order */
    size_t n_events, cap_events;
    int failed;             /* a write to f failed (or memory ran out) ... */
    int err;                /* ... with this errno */
} output;

/* Set up for the stream's channels; nonzero when out of memory. */
int output_init(output *o, FILE *f, const input *in, const crpfb_config *cfg, double rate_file,
                double mix, unsigned first_channel, unsigned channels, int events_only);

/* The header line: the tool, its version, the input and the settings. */
int output_header(output *o, const options *opt, const crpfb_config *cfg, size_t hop,
                  double threshold);

/* One window as a JSON line (unless events_only), after the line of the event
 * it closes. Returns nonzero when f fails (the stream stops; failed and err
 * say why). */
int output_window(output *o, const crpfb_window_result *w);

/* The end of the input: the open events' lines. */
int output_flush(output *o);

/* The events as a SigMF metadata file: the input's global and capture
 * fields (a SigMF input's), one annotation per event. */
int output_annotations(const output *o, const char *path, char *err, size_t errlen);

/* The events as an Audacity label track (start, end, label; then
 * "\ f_low f_high", the spectral selection) */
int output_audacity(const output *o, const char *path, char *err, size_t errlen);

/* The events as a Raven selection table. */
int output_raven(const output *o, const char *path, char *err, size_t errlen);

void output_free(output *o);

#endif
