/* input.h - readers of crpfb-detect: SigMF, audio files, raw cf32. */
#ifndef CRPFB_CLI_INPUT_H
#define CRPFB_CLI_INPUT_H

#include <stdint.h>
#include <stdio.h>

#include <cJSON.h>
#include <sndfile.h>

enum input_format { FORMAT_AUTO = 0, FORMAT_SIGMF, FORMAT_AUDIO, FORMAT_CF32 };
enum sample_type { SAMPLE_CF32, SAMPLE_CI16, SAMPLE_REAL };

/* A SigMF capture segment: its first sample and its core:frequency. */
typedef struct input_capture {
    uint64_t start;
    double frequency;
} input_capture;

typedef struct input {
    enum input_format format;
    enum sample_type type;
    unsigned channels;
    double rate;          /* Hz, 0 when the file does not say */
    const char *datatype; /* SigMF name of the samples as read ("cf32_le", ...) */
    const char *file_datatype; /* SigMF name of the samples as stored (audio: "ri16_le", ...) */
    uint64_t frames;      /* frames in the input, when known */
    int frames_known;     /* 0: a pipe */
    cJSON *meta;          /* SigMF: the metadata file as read */
    input_capture *captures; /* SigMF: the capture segments, by start (none: frequency 0) */
    size_t n_captures;
    FILE *f;              /* SigMF data, raw cf32 */
    SNDFILE *snd;         /* audio */
    char *raw;            /* read buffer */
    size_t raw_bytes;
    size_t partial;       /* bytes of an incomplete frame left at the end */
    char path[4096];      /* the file the samples come from */
    char meta_path[4096]; /* SigMF: the metadata file ("" otherwise) */
} input;

/* Open path ("-": standard input, raw cf32). On failure returns -1 with one
 * line of explanation in err. */
int input_open(input *in, const char *path, enum input_format format, char *err, size_t errlen);

/* Read up to n frames as complex floats, frame-major:
 * out[(i * channels + c) * 2 + {0, 1}]; real audio has im = 0.
 * Returns the frames read, 0 at the end, -1 with err on a read error or a
 * truncated last frame. */
long input_read(input *in, float *out, size_t n, char *err, size_t errlen);

/* The input's frequency at sample n (Hz): the core:frequency of the capture
 * segment holding it (the global one when the capture has none), else 0. */
double input_frequency(const input *in, uint64_t n);

void input_close(input *in);

#endif
