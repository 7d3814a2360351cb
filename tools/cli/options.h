/* options.h - the command line of crpfb-detect, parsed without exiting. */
#ifndef CRPFB_CLI_OPTIONS_H
#define CRPFB_CLI_OPTIONS_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "crpfb/crpfb.h"

#include "input.h"

/* --calibrate: at most this many windows (12 bytes of scratch each), and at
 * least enough that the top CRPFB_TAIL_FRACTION (5 %) of their metrics holds
 * CRPFB_TAIL_MIN (10), which the tail threshold needs */
#define OPTIONS_CALIBRATE_MIN 200u
#define OPTIONS_CALIBRATE_MAX 10000000u

typedef struct options {
    const char *preset;
    const char *input;
    enum input_format format;
    double rate;        /* 0: the file's */
    double mix;         /* checked against the input's rate by options_check_mix */
    size_t hop;         /* 0: a quarter window */
    long channel;       /* -1: every channel */
    double pfa;
    double noise_shape;
    double threshold;   /* NaN: from the table or a calibration */
    size_t calibrate;   /* 0: no calibration */
    int normalise;      /* a crpfb_normalise */
    uint32_t filters;   /* 0: the preset's */
    uint32_t whiten;    /* whitening order, 0: off (crpfb_config.whiten) */
    int known_power;    /* 1: the adaptive front end told the floor (front_end.known_power) */
    unsigned threads;
    const char *annotate; /* SigMF metadata of the events */
    const char *audacity; /* Audacity label track of the events */
    const char *raven;    /* Raven selection table of the events */
    int events_only;      /* header and event lines only */
    int quiet;            /* no progress on stderr */
} options;

enum { OPTIONS_OK = 0, OPTIONS_HELP = 1, OPTIONS_BAD = 2, OPTIONS_VERSION = 3 };

/*
 * Parse argv (getopt_long: argv may be permuted; optind is reset, so it can
 * be called again). OPTIONS_BAD leaves one line in err naming the option, the
 * value and what is accepted. Numbers are plain decimals: no spaces, no '+',
 * a '-' only where negative values make sense, nothing non-finite, integers
 * checked against their range before any conversion.
 */
int options_parse(options *o, int argc, char **argv, char *err, size_t errlen);

/* The preset's configuration with --filters applied. */
void options_config(const options *o, crpfb_config *cfg);

/* OPTIONS_BAD (with err) when |--mix| is beyond half the input's rate. */
int options_check_mix(const options *o, double file_rate, char *err, size_t errlen);

void options_usage(FILE *f);

#endif
