/*
 * output.c - JSON Lines for every window, and the detections as SigMF
 * annotations (cJSON): each detected window of each channel becomes one
 * annotation over the window's samples, its frequency edges the track's
 * extent in the input's own frequencies.
 */
#include "output.h"

#include <errno.h>
#include <math.h>
#include <string.h>

void output_init(output *o, FILE *f, const crpfb_config *cfg, double rate_file, double mix,
                 size_t window)
{
    memset(o, 0, sizeof *o);
    o->f = f;
    o->rate_det = cfg->sample_rate;
    o->rate_file = rate_file;
    o->mix = mix;
    o->window = window;
    o->annotations = cJSON_CreateArray();
}

/* JSON has no inf or NaN: null */
static void number(FILE *f, const char *key, double v)
{
    if (isfinite(v))
        fprintf(f, ",\"%s\":%.9g", key, v);
    else
        fprintf(f, ",\"%s\":null", key);
}

static void array(FILE *f, const char *key, const crpfb_real *v, size_t n)
{
    size_t i;
    fprintf(f, ",\"%s\":[", key);
    for (i = 0; i < n; i++)
        fprintf(f, i ? ",%.7g" : "%.7g", (double)v[i]);
    fputc(']', f);
}

static void annotate(output *o, const crpfb_window_result *w)
{
    const size_t n = (size_t)w->res->blocks * w->res->subs_per_block;
    const double scale = o->rate_file / o->rate_det;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    char label[64], comment[128];
    cJSON *a = cJSON_CreateObject();
    size_t i;
    for (i = 0; i < n; i++) {
        double f = w->res->freq[i] * scale + o->mix;
        lo = f < lo ? f : lo;
        hi = f > hi ? f : hi;
    }
    snprintf(label, sizeof label, "crpfb channel %u", o->first_channel + w->channel);
    snprintf(comment, sizeof comment, "metric %.6g threshold %.6g", w->metric, w->threshold);
    cJSON_AddNumberToObject(a, "core:sample_start", (double)w->start);
    cJSON_AddNumberToObject(a, "core:sample_count", (double)o->window);
    cJSON_AddNumberToObject(a, "core:freq_lower_edge", lo);
    cJSON_AddNumberToObject(a, "core:freq_upper_edge", hi);
    cJSON_AddStringToObject(a, "core:label", label);
    cJSON_AddStringToObject(a, "core:comment", comment);
    cJSON_AddItemToArray(o->annotations, a);
}

int output_window(output *o, const crpfb_window_result *w)
{
    FILE *f = o->f;
    fprintf(f, "{\"start\":%llu", (unsigned long long)w->start);
    number(f, "time", (double)w->start / o->rate_file);
    fprintf(f, ",\"channel\":%u", o->first_channel + w->channel);
    if (w->status != CRPFB_OK) {
        fprintf(f, ",\"error\":\"%s\"}\n", crpfb_status_str(w->status));
    } else {
        const size_t n = (size_t)w->res->blocks * w->res->subs_per_block;
        number(f, "metric", w->metric);
        number(f, "psi", w->psi);
        number(f, "noise_power", w->noise_power);
        number(f, "threshold", w->threshold);
        fprintf(f, ",\"detected\":%s", w->detected ? "true" : "false");
        array(f, "freq", w->res->freq, n);
        array(f, "chirp", w->res->chirp, n);
        fputs("}\n", f);
        if (w->detected)
            annotate(o, w);
    }
    if (ferror(f) && !o->failed) {
        o->failed = 1;
        o->err = errno != 0 ? errno : EIO;
    }
    return o->failed;
}

int output_annotations(const output *o, const char *path, const char *datatype, char *err,
                       size_t errlen)
{
    cJSON *root = cJSON_CreateObject(), *global = cJSON_CreateObject();
    cJSON *captures = cJSON_CreateArray(), *cap = cJSON_CreateObject();
    char *text;
    FILE *f;
    int rc = 0;
    cJSON_AddStringToObject(global, "core:datatype", datatype);
    cJSON_AddNumberToObject(global, "core:sample_rate", o->rate_file);
    cJSON_AddStringToObject(global, "core:version", "1.0.0");
    cJSON_AddStringToObject(global, "core:description", "detections of crpfb-detect");
    cJSON_AddItemToObject(root, "global", global);
    cJSON_AddNumberToObject(cap, "core:sample_start", 0);
    cJSON_AddItemToArray(captures, cap);
    cJSON_AddItemToObject(root, "captures", captures);
    cJSON_AddItemReferenceToObject(root, "annotations", o->annotations);
    text = cJSON_Print(root);
    f = fopen(path, "w");
    if (f == NULL || text == NULL || fputs(text, f) < 0 || fputc('\n', f) < 0) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
        rc = -1;
    }
    if (f != NULL && fclose(f) != 0 && rc == 0) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
        rc = -1;
    }
    cJSON_free(text);
    cJSON_Delete(root);
    return rc;
}

void output_free(output *o)
{
    cJSON_Delete(o->annotations);
    o->annotations = NULL;
}
