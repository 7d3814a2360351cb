/* output.h - what crpfb-detect writes: JSON Lines, SigMF annotations. */
#ifndef CRPFB_CLI_OUTPUT_H
#define CRPFB_CLI_OUTPUT_H

#include <stdio.h>

#include <cJSON.h>

#include "crpfb/crpfb.h"

typedef struct output {
    FILE *f;
    double rate_det;  /* the detector's sample rate */
    double rate_file; /* the input's own rate */
    double mix;       /* Hz in the input's frequencies */
    size_t window;
    unsigned first_channel; /* the input's channel of the stream's channel 0 */
    cJSON *annotations;
    int failed;             /* a write to f failed ... */
    int err;                /* ... with this errno */
} output;

void output_init(output *o, FILE *f, const crpfb_config *cfg, double rate_file, double mix,
                 size_t window);

/* One window as a JSON line; detections are kept for the annotations.
 * Returns nonzero when f fails (the stream stops; failed and err say why). */
int output_window(output *o, const crpfb_window_result *w);

/* The detections as a SigMF metadata file. */
int output_annotations(const output *o, const char *path, const char *datatype, char *err,
                       size_t errlen);

void output_free(output *o);

#endif
