/*
 * output.c - JSON Lines: a header with the settings, every window, and the
 * events (crpfb_events: the detected windows of a channel that overlap or
 * touch, merged) when they close. Times are seconds from the input's first
 * sample at its own rate; frequencies are the input's own (the detector's
 * baseband Hz stretched back to the input's rate, plus --mix, plus the
 * SigMF core:frequency). The events are kept for the SigMF annotations,
 * the Audacity label track and the Raven selection table.
 */
#include "output.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

int output_init(output *o, FILE *f, const input *in, const crpfb_config *cfg, double rate_file,
                double mix, unsigned first_channel, unsigned channels, int events_only)
{
    size_t reals = crpfb_events_track_reals(cfg);
    unsigned c;
    memset(o, 0, sizeof *o);
    o->f = f;
    o->in = in;
    o->rate_det = cfg->sample_rate;
    o->rate_file = rate_file;
    o->mix = mix;
    o->window = crpfb_window_length(cfg);
    o->samples_per_sub = cfg->samples_per_sub;
    o->events_only = events_only;
    o->first_channel = first_channel;
    o->channels = channels;
    o->ev = (crpfb_events *)calloc(channels, sizeof *o->ev);
    o->tracks = (crpfb_real *)calloc((size_t)channels * reals, sizeof *o->tracks);
    if (reals == 0 || o->ev == NULL || o->tracks == NULL)
        return -1;
    for (c = 0; c < channels; c++)
        if (crpfb_events_init(&o->ev[c], cfg, c, o->tracks + (size_t)c * reals, reals) !=
            CRPFB_OK)
            return -1;
    return 0;
}

/* JSON has no inf or NaN: null */
static void number(FILE *f, const char *key, const char *fmt, double v)
{
    fprintf(f, ",\"%s\":", key);
    if (isfinite(v))
        fprintf(f, fmt, v);
    else
        fputs("null", f);
}

static void string(FILE *f, const char *key, const char *s)
{
    fprintf(f, ",\"%s\":\"", key);
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\')
            fprintf(f, "\\%c", ch);
        else if (ch < 0x20 || ch == 0x7f)
            fprintf(f, "\\u%04x", ch);
        else
            fputc(ch, f);
    }
    fputc('"', f);
}

/* Hz of the detector at sample n of the input, in the input's own frame. */
static double absolute(const output *o, double f, uint64_t n)
{
    return f * (o->rate_file / o->rate_det) + o->mix + input_frequency(o->in, n);
}

/* v as "%.12g" prints it */
static double printed(double v)
{
    char s[40];
    snprintf(s, sizeof s, "%.12g", v);
    return strtod(s, NULL);
}

static int check(output *o)
{
    if (ferror(o->f) && !o->failed) {
        o->failed = 1;
        o->err = errno != 0 ? errno : EIO;
    }
    return o->failed;
}

int output_header(output *o, const options *opt, const crpfb_config *cfg, size_t hop,
                  double threshold)
{
    FILE *f = o->f;
    uint32_t v = crpfb_version();
    char version[32];
    static const char *norm[] = {"none", "energy", "floor"};
    snprintf(version, sizeof version, "%u.%u.%u", (unsigned)(v >> 16), (unsigned)(v >> 8 & 0xff),
             (unsigned)(v & 0xff));
    fputs("{\"type\":\"header\"", f);
    string(f, "tool", "crpfb-detect");
    string(f, "version", version);
    string(f, "input", opt->input);
    number(f, "sample_rate", "%.17g", o->rate_file);
    number(f, "center_frequency", "%.17g", input_frequency(o->in, 0));
    fputs(",\"settings\":{", f);
    fprintf(f, "\"preset\":\"%s\"", opt->preset);
    fprintf(f, ",\"filters\":%lu", (unsigned long)cfg->filters);
    fprintf(f, ",\"whiten\":%lu", (unsigned long)cfg->whiten.order);
    fprintf(f, ",\"known_power\":%u", (unsigned)cfg->front_end.known_power);
    fprintf(f, ",\"hop\":%zu", hop);
    number(f, "threshold", "%.17g", threshold);
    number(f, "pfa", "%.17g", opt->pfa);
    string(f, "normalise", norm[opt->normalise]);
    number(f, "mix", "%.17g", opt->mix);
    number(f, "rate", "%.17g", cfg->sample_rate);
    if (opt->channel >= 0)
        fprintf(f, ",\"channel\":%ld", opt->channel);
    else
        fputs(",\"channel\":null", f);
    if (opt->calibrate > 0)
        fprintf(f, ",\"calibrate\":%zu", opt->calibrate);
    else
        fputs(",\"calibrate\":null", f);
    number(f, "noise_shape", "%.17g", opt->noise_shape);
    fputs("}}\n", f);
    return check(o);
}

static int keep(output *o, const crpfb_event *e)
{
    output_event *k;
    if (o->n_events == o->cap_events) {
        size_t cap = o->cap_events ? 2 * o->cap_events : 64;
        output_event *p = (output_event *)realloc(o->events, cap * sizeof *p);
        if (p == NULL) {
            o->failed = 1;
            o->err = ENOMEM;
            return -1;
        }
        o->events = p;
        o->cap_events = cap;
    }
    k = &o->events[o->n_events++];
    k->channel = o->first_channel + e->channel;
    k->start = e->start;
    k->end = e->end;
    /* as the event line prints them, so that every file of the events agrees */
    k->freq_low = printed(absolute(o, e->freq_low, e->start));
    k->freq_high = printed(absolute(o, e->freq_high, e->start));
    k->peak_metric = e->peak_metric;
    k->peak_start = e->peak_start;
    k->windows = e->windows;
    return 0;
}

static int event_line(output *o, const crpfb_event *e)
{
    FILE *f = o->f;
    const output_event *k;
    size_t i, sub = o->window / e->track_len;
    if (keep(o, e) != 0)
        return o->failed;
    k = &o->events[o->n_events - 1];
    fprintf(f, "{\"type\":\"event\",\"channel\":%u", k->channel);
    fprintf(f, ",\"start\":%llu,\"end\":%llu", (unsigned long long)k->start,
            (unsigned long long)k->end);
    number(f, "time_start", "%.12g", (double)k->start / o->rate_file);
    number(f, "time_end", "%.12g", (double)k->end / o->rate_file);
    number(f, "freq_low", "%.12g", k->freq_low);
    number(f, "freq_high", "%.12g", k->freq_high);
    number(f, "peak_metric", "%.9g", k->peak_metric);
    fprintf(f, ",\"peak_start\":%llu,\"windows\":%llu", (unsigned long long)k->peak_start,
            (unsigned long long)k->windows);
    fputs(",\"track\":[", f);
    for (i = 0; i < e->track_len; i++) {
        uint64_t n = e->peak_start + (uint64_t)(i * sub);
        fprintf(f, "%s[%.12g,%.12g]", i ? "," : "", (double)n / o->rate_file,
                absolute(o, (double)e->track[i], e->peak_start));
    }
    fputs("]}\n", f);
    return check(o);
}

int output_window(output *o, const crpfb_window_result *w)
{
    FILE *f = o->f;
    crpfb_event e;
    int closed = 0;
    if (crpfb_events_push(&o->ev[w->channel], w, &e, &closed) != CRPFB_OK) {
        o->failed = 1; /* cannot happen: the stream's windows come in order */
        o->err = EINVAL;
        return 1;
    }
    if (closed && event_line(o, &e) != 0)
        return 1;
    if (o->events_only)
        return 0;
    fprintf(f, "{\"type\":\"window\",\"start\":%llu,\"end\":%llu", (unsigned long long)w->start,
            (unsigned long long)(w->start + o->window));
    number(f, "time", "%.12g", (double)w->start / o->rate_file);
    number(f, "time_end", "%.12g", (double)(w->start + o->window) / o->rate_file);
    fprintf(f, ",\"channel\":%u", o->first_channel + w->channel);
    if (w->status != CRPFB_OK) {
        fprintf(f, ",\"error\":\"%s\"}\n", crpfb_status_str(w->status));
    } else {
        const size_t n = (size_t)w->res->blocks * w->res->subs_per_block;
        size_t i;
        number(f, "metric", "%.9g", w->metric);
        number(f, "psi", "%.9g", w->psi);
        number(f, "noise_power", "%.9g", w->noise_power);
        number(f, "threshold", "%.9g", w->threshold);
        fprintf(f, ",\"detected\":%s", w->detected ? "true" : "false");
        fputs(",\"freq\":[", f);
        for (i = 0; i < n; i++)
            fprintf(f, i ? ",%.12g" : "%.12g", absolute(o, (double)w->res->freq[i], w->start));
        fputs("],\"chirp\":[", f);
        for (i = 0; i < n; i++)
            fprintf(f, i ? ",%.7g" : "%.7g", (double)w->res->chirp[i]);
        fputs("]}\n", f);
    }
    return check(o);
}

int output_flush(output *o)
{
    unsigned c;
    for (c = 0; c < o->channels; c++) {
        crpfb_event e;
        int closed = 0;
        if (crpfb_events_flush(&o->ev[c], &e, &closed) == CRPFB_OK && closed &&
            event_line(o, &e) != 0)
            return 1;
    }
    return check(o);
}

/* ---- files of the events ---------------------------------------------------- */

/* In order of start (then channel): SigMF's order of annotations. */
static int by_start(const void *a, const void *b)
{
    const output_event *x = (const output_event *)a, *y = (const output_event *)b;
    if (x->start != y->start)
        return x->start < y->start ? -1 : 1;
    return x->channel < y->channel ? -1 : x->channel > y->channel;
}

static output_event *sorted(const output *o)
{
    output_event *s = (output_event *)malloc((o->n_events + 1) * sizeof *s);
    if (s != NULL && o->n_events > 0) {
        memcpy(s, o->events, o->n_events * sizeof *s);
        qsort(s, o->n_events, sizeof *s, by_start);
    }
    return s;
}

static int write_text(const char *path, const char *text, char *err, size_t errlen)
{
    FILE *f = fopen(path, "w");
    int rc = 0;
    if (f == NULL || text == NULL || fputs(text, f) < 0) {
        snprintf(err, errlen, "%s: cannot write: %s", path,
                 text == NULL ? "out of memory" : strerror(errno));
        rc = -1;
    }
    if (f != NULL && fclose(f) != 0 && rc == 0) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
        rc = -1;
    }
    return rc;
}

static const char *base_name(const char *path)
{
    const char *s = strrchr(path, '/');
    return s != NULL ? s + 1 : path;
}

/* A SigMF input's global and captures, or a metadata-only description of
 * an audio or raw input. */
static cJSON *meta_of(const output *o)
{
    const input *in = o->in;
    cJSON *root, *global, *captures, *cap;
    char text[4200];
    if (in->meta != NULL) {
        root = cJSON_CreateObject();
        cJSON_AddItemToObject(root, "global",
            cJSON_Duplicate(cJSON_GetObjectItemCaseSensitive(in->meta, "global"), 1));
        captures = cJSON_GetObjectItemCaseSensitive(in->meta, "captures");
        cJSON_AddItemToObject(root, "captures", captures != NULL ? cJSON_Duplicate(captures, 1)
                                                                 : cJSON_CreateArray());
        return root;
    }
    root = cJSON_CreateObject();
    global = cJSON_CreateObject();
    captures = cJSON_CreateArray();
    cap = cJSON_CreateObject();
    cJSON_AddStringToObject(global, "core:datatype", in->file_datatype);
    cJSON_AddNumberToObject(global, "core:sample_rate", o->rate_file);
    cJSON_AddStringToObject(global, "core:version", "1.2.0");
    if (in->channels > 1)
        cJSON_AddNumberToObject(global, "core:num_channels", in->channels);
    snprintf(text, sizeof text, "events of crpfb-detect in %s", base_name(in->path));
    cJSON_AddStringToObject(global, "core:description", text);
    cJSON_AddBoolToObject(global, "core:metadata_only", 1); /* the samples stay in their file */
    cJSON_AddItemToObject(root, "global", global);
    cJSON_AddNumberToObject(cap, "core:sample_start", 0);
    cJSON_AddItemToArray(captures, cap);
    cJSON_AddItemToObject(root, "captures", captures);
    return root;
}

int output_annotations(const output *o, const char *path, char *err, size_t errlen)
{
    cJSON *root = meta_of(o), *anns = cJSON_CreateArray();
    output_event *s = sorted(o);
    char *text;
    size_t i;
    int rc;
    for (i = 0; s != NULL && i < o->n_events; i++) {
        const output_event *e = &s[i];
        cJSON *a = cJSON_CreateObject();
        char label[64], comment[160];
        snprintf(label, sizeof label, "crpfb channel %u", e->channel);
        snprintf(comment, sizeof comment, "peak metric %.6g at sample %llu, %llu windows",
                 e->peak_metric, (unsigned long long)e->peak_start,
                 (unsigned long long)e->windows);
        cJSON_AddNumberToObject(a, "core:sample_start", (double)e->start);
        cJSON_AddNumberToObject(a, "core:sample_count", (double)(e->end - e->start));
        cJSON_AddNumberToObject(a, "core:freq_lower_edge", e->freq_low);
        cJSON_AddNumberToObject(a, "core:freq_upper_edge", e->freq_high);
        cJSON_AddStringToObject(a, "core:label", label);
        cJSON_AddStringToObject(a, "core:comment", comment);
        cJSON_AddItemToArray(anns, a);
    }
    cJSON_AddItemToObject(root, "annotations", anns);
    text = s != NULL ? cJSON_Print(root) : NULL;
    if (text != NULL) {
        size_t n = strlen(text);
        char *t = (char *)realloc(text, n + 2);
        if (t != NULL) {
            t[n] = '\n';
            t[n + 1] = 0;
        }
        text = t;
    }
    rc = write_text(path, text, err, errlen);
    cJSON_free(text);
    cJSON_Delete(root);
    free(s);
    return rc;
}

/* A growing text buffer for the tables. */
typedef struct text {
    char *s;
    size_t n, cap;
    int bad;
} text;

static void add(text *t, const char *fmt, ...)
{
    va_list ap;
    int k;
    if (t->bad)
        return;
    for (;;) {
        va_start(ap, fmt);
        k = vsnprintf(t->s != NULL ? t->s + t->n : NULL, t->cap - t->n, fmt, ap);
        va_end(ap);
        if (k < 0) {
            t->bad = 1;
            return;
        }
        if ((size_t)k < t->cap - t->n) {
            t->n += (size_t)k;
            return;
        }
        {
            size_t cap = 2 * t->cap + (size_t)k + 256;
            char *p = (char *)realloc(t->s, cap);
            if (p == NULL) {
                t->bad = 1;
                return;
            }
            t->s = p;
            t->cap = cap;
        }
    }
}

int output_audacity(const output *o, const char *path, char *err, size_t errlen)
{
    output_event *s = sorted(o);
    text t = {NULL, 0, 0, 0};
    size_t i;
    int rc;
    add(&t, "%s", "");
    for (i = 0; s != NULL && i < o->n_events; i++) {
        const output_event *e = &s[i];
        add(&t, "%.12g\t%.12g\tcrpfb channel %u metric %.6g\n", (double)e->start / o->rate_file,
            (double)e->end / o->rate_file, e->channel, e->peak_metric);
        add(&t, "\\\t%.12g\t%.12g\n", e->freq_low, e->freq_high);
    }
    rc = write_text(path, s != NULL && !t.bad ? t.s : NULL, err, errlen);
    free(t.s);
    free(s);
    return rc;
}

int output_raven(const output *o, const char *path, char *err, size_t errlen)
{
    output_event *s = sorted(o);
    text t = {NULL, 0, 0, 0};
    size_t i;
    int rc;
    add(&t, "Selection\tView\tChannel\tBegin Time (s)\tEnd Time (s)\tLow Freq (Hz)\t"
            "High Freq (Hz)\tPeak Metric\n");
    for (i = 0; s != NULL && i < o->n_events; i++) {
        const output_event *e = &s[i];
        add(&t, "%zu\tSpectrogram 1\t%u\t%.12g\t%.12g\t%.12g\t%.12g\t%.9g\n", i + 1,
            e->channel + 1, (double)e->start / o->rate_file, (double)e->end / o->rate_file,
            e->freq_low, e->freq_high, e->peak_metric);
    }
    rc = write_text(path, s != NULL && !t.bad ? t.s : NULL, err, errlen);
    free(t.s);
    free(s);
    return rc;
}

void output_free(output *o)
{
    free(o->ev);
    free(o->tracks);
    free(o->events);
    o->ev = NULL;
    o->tracks = NULL;
    o->events = NULL;
}
