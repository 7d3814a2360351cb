/*
 * input.c - samples for crpfb-detect: SigMF recordings (cJSON for the
 * metadata; cf32_le and ci16_le data, any number of channels), audio files
 * through libsndfile (WAV, FLAC, ...: real samples), raw cf32 from a file or
 * standard input. Every malformed file is refused with one line saying why.
 */
#include "input.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cJSON.h>

/* One line in err: control characters of names from the file (a JSON
 * "\n" in core:datatype) or of paths shown as '?'. */
static int fail(char *err, size_t errlen, const char *fmt, const char *a, const char *b)
{
    char *p;
    snprintf(err, errlen, fmt, a, b);
    for (p = err; errlen > 0 && *p; p++)
        if ((unsigned char)*p < 0x20 || *p == 0x7f)
            *p = '?';
    return -1;
}

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    return n >= m && strcmp(s + n - m, tail) == 0;
}

static enum input_format guess(const char *path)
{
    static const char *audio[] = {".wav", ".WAV", ".flac", ".aif", ".aiff", ".ogg"};
    size_t i;
    if (strcmp(path, "-") == 0 || ends_with(path, ".cf32") || ends_with(path, ".raw"))
        return FORMAT_CF32;
    if (ends_with(path, ".sigmf-meta") || ends_with(path, ".sigmf-data"))
        return FORMAT_SIGMF;
    for (i = 0; i < sizeof audio / sizeof audio[0]; i++)
        if (ends_with(path, audio[i]))
            return FORMAT_AUDIO;
    return FORMAT_AUTO;
}

static char *read_text(const char *path, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    struct stat st;
    char *text;
    long n;
    if (f == NULL) {
        fail(err, errlen, "%s: %s", path, strerror(errno));
        return NULL;
    }
    if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        fail(err, errlen, "%s: %s", path, strerror(EISDIR));
        return NULL;
    }
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        fail(err, errlen, "%s: cannot read: %s", path, strerror(errno));
        return NULL;
    }
    text = (char *)malloc((size_t)n + 1);
    if (text == NULL || fread(text, 1, (size_t)n, f) != (size_t)n) {
        free(text);
        fclose(f);
        fail(err, errlen, "%s: cannot read: %s", path, "short read");
        return NULL;
    }
    text[n] = 0;
    fclose(f);
    return text;
}

static size_t frame_bytes(const input *in)
{
    return in->channels * (in->type == SAMPLE_CI16 ? 4u : 8u);
}

/* Open the data file and check it holds whole frames. */
static int open_data(input *in, char *err, size_t errlen)
{
    struct stat st;
    in->f = fopen(in->path, "rb");
    if (in->f == NULL)
        return fail(err, errlen, "%s: %s", in->path, strerror(errno));
    if (fstat(fileno(in->f), &st) == 0 && S_ISDIR(st.st_mode))
        return fail(err, errlen, "%s: %s", in->path, strerror(EISDIR));
    if (fstat(fileno(in->f), &st) == 0 && S_ISREG(st.st_mode) &&
        (size_t)st.st_size % frame_bytes(in) != 0) {
        char size[64];
        snprintf(size, sizeof size, "%lld bytes", (long long)st.st_size);
        return fail(err, errlen, "%s: truncated: %s is not a whole number of frames", in->path,
                    size);
    }
    if (fstat(fileno(in->f), &st) == 0 && S_ISREG(st.st_mode)) {
        in->frames = (uint64_t)st.st_size / frame_bytes(in);
        in->frames_known = 1;
    }
    return 0;
}

/* A whole number of samples (SigMF's core:sample_start). */
static int sample_index(const cJSON *item, uint64_t *out)
{
    if (!cJSON_IsNumber(item) || !(item->valuedouble >= 0) || item->valuedouble >= 0x1p63 ||
        item->valuedouble != floor(item->valuedouble))
        return -1;
    *out = (uint64_t)item->valuedouble;
    return 0;
}

/* core:frequency of an object: 0 found, 1 absent, -1 not a finite number. */
static int frequency_of(const cJSON *obj, double *out)
{
    const cJSON *item = cJSON_GetObjectItemCaseSensitive(obj, "core:frequency");
    if (item == NULL)
        return 1;
    if (!cJSON_IsNumber(item) || !isfinite(item->valuedouble))
        return -1;
    *out = item->valuedouble;
    return 0;
}

/* The capture segments and their frequencies (the global core:frequency
 * where a capture has none). */
static int read_captures(input *in, const char *meta, const cJSON *global, char *err,
                         size_t errlen)
{
    const cJSON *captures = cJSON_GetObjectItemCaseSensitive(in->meta, "captures"), *cap;
    double gf = 0;
    size_t n = 0;
    if (frequency_of(global, &gf) < 0)
        return fail(err, errlen, "%s: core:frequency in \"global\" is not a finite number%s",
                    meta, "");
    if (captures != NULL && !cJSON_IsArray(captures))
        return fail(err, errlen, "%s: \"captures\" is not an array%s", meta, "");
    in->n_captures = captures != NULL ? (size_t)cJSON_GetArraySize(captures) : 0;
    in->captures = (input_capture *)calloc(in->n_captures + 1, sizeof *in->captures);
    if (in->captures == NULL)
        return fail(err, errlen, "%s: %s", meta, "out of memory");
    in->captures[0].frequency = gf; /* no capture: the global frequency from sample 0 */
    cJSON_ArrayForEach(cap, captures) {
        input_capture *c = &in->captures[n];
        const cJSON *start = cJSON_IsObject(cap)
                                 ? cJSON_GetObjectItemCaseSensitive(cap, "core:sample_start")
                                 : NULL;
        if (!cJSON_IsObject(cap) || sample_index(start, &c->start) != 0)
            return fail(err, errlen, "%s: a capture without a whole core:sample_start%s", meta,
                        "");
        if (n > 0 && c->start <= in->captures[n - 1].start)
            return fail(err, errlen, "%s: captures not in increasing core:sample_start%s", meta,
                        "");
        c->frequency = gf;
        if (frequency_of(cap, &c->frequency) < 0)
            return fail(err, errlen, "%s: core:frequency of a capture is not a finite number%s",
                        meta, "");
        n++;
    }
    if (in->n_captures == 0)
        in->n_captures = 1;
    return 0;
}

double input_frequency(const input *in, uint64_t n)
{
    size_t lo = 0, hi = in->n_captures;
    if (hi == 0)
        return 0;
    /* the last capture starting at or before n (the first when none does) */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (in->captures[mid].start <= n)
            lo = mid;
        else
            hi = mid;
    }
    return in->captures[lo].frequency;
}

static int open_sigmf(input *in, const char *path, char *err, size_t errlen)
{
    char meta[4096];
    char *text;
    cJSON *root, *global, *item;
    size_t n = strlen(path);
    if (n + 1 > sizeof meta)
        return fail(err, errlen, "%s: %s", path, "path too long");
    strcpy(meta, path);
    if (ends_with(meta, ".sigmf-data"))
        strcpy(meta + n - 4, "meta");
    text = read_text(meta, err, errlen);
    if (text == NULL)
        return -1;
    root = cJSON_Parse(text);
    free(text);
    if (root == NULL)
        return fail(err, errlen, "%s: malformed JSON%s", meta, "");
    global = cJSON_GetObjectItemCaseSensitive(root, "global");
    if (!cJSON_IsObject(global)) {
        cJSON_Delete(root);
        return fail(err, errlen, "%s: no \"global\" object%s", meta, "");
    }
    item = cJSON_GetObjectItemCaseSensitive(global, "core:datatype");
    if (!cJSON_IsString(item)) {
        cJSON_Delete(root);
        return fail(err, errlen, "%s: no \"core:datatype\" in \"global\"%s", meta, "");
    }
    if (strcmp(item->valuestring, "cf32_le") == 0) {
        in->type = SAMPLE_CF32;
        in->datatype = "cf32_le";
    } else if (strcmp(item->valuestring, "ci16_le") == 0) {
        in->type = SAMPLE_CI16;
        in->datatype = "ci16_le";
    } else {
        char name[64];
        snprintf(name, sizeof name, "%s", item->valuestring);
        cJSON_Delete(root);
        return fail(err, errlen, "%s: unsupported core:datatype \"%s\" (cf32_le and ci16_le are read)",
                    meta, name);
    }
    item = cJSON_GetObjectItemCaseSensitive(global, "core:sample_rate");
    if (item != NULL) {
        /* (cJSON reads 1e999 as inf) */
        if (!cJSON_IsNumber(item) || !(item->valuedouble > 0) || !isfinite(item->valuedouble)) {
            cJSON_Delete(root);
            return fail(err, errlen, "%s: core:sample_rate is not a positive finite number%s",
                        meta, "");
        }
        in->rate = item->valuedouble;
    }
    item = cJSON_GetObjectItemCaseSensitive(global, "core:num_channels");
    in->channels = 1;
    if (item != NULL) {
        if (!cJSON_IsNumber(item) || item->valuedouble < 1 || item->valuedouble > 65536 ||
            item->valuedouble != (double)(unsigned)item->valuedouble) {
            cJSON_Delete(root);
            return fail(err, errlen, "%s: core:num_channels is not a whole number in 1..65536%s",
                        meta, "");
        }
        in->channels = (unsigned)item->valuedouble;
    }
    in->meta = root; /* kept for the annotations */
    in->file_datatype = in->datatype;
    strcpy(in->meta_path, meta);
    if (read_captures(in, meta, global, err, errlen) != 0)
        return -1;
    strcpy(in->path, meta);
    strcpy(in->path + strlen(meta) - 4, "data");
    return open_data(in, err, errlen);
}

static int open_audio(input *in, const char *path, char *err, size_t errlen)
{
    SF_INFO info;
    memset(&info, 0, sizeof info);
    in->snd = sf_open(path, SFM_READ, &info);
    if (in->snd == NULL)
        return fail(err, errlen, "%s: %s", path, sf_strerror(NULL));
    if (info.channels < 1 || info.samplerate <= 0)
        return fail(err, errlen, "%s: %s", path, "no channels or no sample rate");
    in->type = SAMPLE_REAL;
    in->datatype = "cf32_le"; /* mixed to complex baseband */
    switch (info.format & SF_FORMAT_SUBMASK) {
    case SF_FORMAT_PCM_S8:
        in->file_datatype = "ri8";
        break;
    case SF_FORMAT_PCM_U8:
        in->file_datatype = "ru8";
        break;
    case SF_FORMAT_PCM_16:
        in->file_datatype = "ri16_le";
        break;
    case SF_FORMAT_PCM_32:
        in->file_datatype = "ri32_le";
        break;
    case SF_FORMAT_DOUBLE:
        in->file_datatype = "rf64_le";
        break;
    default: /* float, 24-bit, compressed: as libsndfile's floats */
        in->file_datatype = "rf32_le";
    }
    in->channels = (unsigned)info.channels;
    in->rate = info.samplerate;
    in->frames = info.frames > 0 ? (uint64_t)info.frames : 0;
    in->frames_known = info.frames >= 0;
    snprintf(in->path, sizeof in->path, "%s", path);
    return 0;
}

int input_open(input *in, const char *path, enum input_format format, char *err, size_t errlen)
{
    memset(in, 0, sizeof *in);
    if (format == FORMAT_AUTO)
        format = guess(path);
    in->format = format;
    if (strlen(path) + 1 > sizeof in->path)
        return fail(err, errlen, "%s: %s", path, "path too long");
    switch (format) {
    case FORMAT_SIGMF:
        return open_sigmf(in, path, err, errlen);
    case FORMAT_AUDIO:
        return open_audio(in, path, err, errlen);
    case FORMAT_CF32:
        in->type = SAMPLE_CF32;
        in->datatype = "cf32_le";
        in->file_datatype = "cf32_le";
        in->channels = 1;
        strcpy(in->path, path);
        if (strcmp(path, "-") == 0) {
            in->f = stdin;
            return 0;
        }
        return open_data(in, err, errlen);
    default:
        return fail(err, errlen, "%s: cannot tell the format from the name%s (give --format)",
                    path, "");
    }
}

long input_read(input *in, float *out, size_t n, char *err, size_t errlen)
{
    const size_t fb = in->type == SAMPLE_REAL ? 0 : frame_bytes(in);
    size_t got, i;
    if (in->type == SAMPLE_REAL) {
        /* audio: read into the second half of out, spread to {re, 0} */
        float *tmp = out + n * in->channels;
        sf_count_t r = sf_readf_float(in->snd, tmp, (sf_count_t)n);
        if (r < 0 || sf_error(in->snd) != SF_ERR_NO_ERROR) {
            fail(err, errlen, "%s: %s", in->path, sf_strerror(in->snd));
            return -1;
        }
        for (i = 0; i < (size_t)r * in->channels; i++) {
            out[2 * i] = tmp[i];
            out[2 * i + 1] = 0;
        }
        return (long)r;
    }
    if (in->raw_bytes < n * fb) {
        free(in->raw);
        in->raw = (char *)malloc(n * fb);
        if (in->raw == NULL) {
            fail(err, errlen, "%s: %s", in->path, "out of memory");
            return -1;
        }
        in->raw_bytes = n * fb;
    }
    /* frames may arrive in pieces from a pipe: keep the incomplete one */
    got = in->partial;
    do
        got += fread(in->raw + got, 1, n * fb - got, in->f);
    while (got < fb && !feof(in->f) && !ferror(in->f));
    if (ferror(in->f)) {
        fail(err, errlen, "%s: read error: %s", in->path, strerror(errno));
        return -1;
    }
    if (got < fb && feof(in->f)) {
        if (got > 0) {
            fail(err, errlen, "%s: truncated: the last frame is incomplete%s", in->path, "");
            return -1;
        }
        return 0;
    }
    in->partial = got % fb;
    got /= fb;
    for (i = 0; i < got * in->channels; i++) {
        if (in->type == SAMPLE_CI16) {
            int16_t v[2];
            memcpy(v, in->raw + 4 * i, 4);
            out[2 * i] = (float)v[0] / 32768.0f;
            out[2 * i + 1] = (float)v[1] / 32768.0f;
        } else {
            memcpy(out + 2 * i, in->raw + 8 * i, 8);
        }
    }
    if (in->partial > 0)
        memmove(in->raw, in->raw + got * fb, in->partial);
    return (long)got;
}

void input_close(input *in)
{
    if (in->f != NULL && in->f != stdin)
        fclose(in->f);
    if (in->snd != NULL)
        sf_close(in->snd);
    free(in->raw);
    free(in->captures);
    cJSON_Delete(in->meta);
    in->meta = NULL;
    in->captures = NULL;
    in->f = NULL;
    in->snd = NULL;
    in->raw = NULL;
}
