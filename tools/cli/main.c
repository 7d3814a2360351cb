/*
 * crpfb-detect - detect weak chirps in recordings and streams with crpfb.
 *
 *   crpfb-detect [options] INPUT      (INPUT: .sigmf-meta/.sigmf-data, .wav, .cf32, - for stdin)
 *
 * Prints JSON Lines on stdout: a header with the settings, one line per
 * window and channel, one per event (crpfb_events.h). Uses the library's
 * public API only.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "crpfb/crpfb.h"
#include "crpfb/crpfb_events.h"
#include "crpfb/crpfb_stream.h"

#include "input.h"
#include "options.h"
#include "output.h"

#define CHUNK 4096

/* The threshold: given, calibrated on noise of the shape (the tail
 * threshold of crpfb_calibrate at --pfa over windows 0..N-1 of
 * crpfb_noise_cgg(0x5eedc0de, w, shape); no GEV fit), or from the table. */
static int find_threshold(const options *o, const crpfb_config *cfg, double *thr)
{
    crpfb_status st;
    if (!isnan(o->threshold)) {
        *thr = o->threshold;
        return 0;
    }
    if (o->calibrate > 0) {
        size_t n = o->calibrate, W = crpfb_window_length(cfg);
        size_t wsb = crpfb_workspace_size(cfg), workb = crpfb_calibrate_work_bytes(n);
        crpfb_cgg_noise src = {0x5eedc0deu, o->noise_shape};
        crpfb_calibration cal;
        crpfb_detector det;
        crpfb_real tail = (crpfb_real)NAN;
        void *ws = NULL, *work = malloc(workb);
        crpfb_real *window = malloc(2 * W * sizeof(crpfb_real));
        crpfb_real *metrics = malloc(n * sizeof(crpfb_real));
        if (posix_memalign(&ws, 64, wsb) != 0 || work == NULL || window == NULL ||
            metrics == NULL) {
            fprintf(stderr, "crpfb-detect: out of memory for the calibration\n");
            return 1;
        }
        memset(&cal, 0, sizeof cal);
        cal.noise = crpfb_noise_cgg_source;
        cal.noise_ctx = &src;
        cal.windows = n;
        cal.pfa = &o->pfa;
        cal.n_pfa = 1;
        cal.tail_thr = &tail;
        cal.tail_fraction = 0; /* CRPFB_TAIL_FRACTION */
        st = crpfb_init(&det, cfg, ws, wsb, NULL);
        if (st == CRPFB_OK)
            st = crpfb_calibrate(&det, &cal, window, W, metrics, work, workb, NULL, NULL, NULL);
        free(ws);
        free(work);
        free(window);
        free(metrics);
        if (st != CRPFB_OK) {
            fprintf(stderr, "crpfb-detect: calibration failed: %s\n", crpfb_status_str(st));
            return 1;
        }
        if (isnan(tail)) {
            fprintf(stderr, "crpfb-detect: --calibrate %zu: no tail threshold at --pfa %g "
                    "from so few windows: give more\n", n, o->pfa);
            return 2;
        }
        *thr = (double)tail;
        return 0;
    }
    {
        crpfb_real t;
        st = crpfb_threshold_lookup(cfg, o->noise_shape, o->pfa, CRPFB_THRESHOLD_AUTO, &t);
        if (st != CRPFB_OK) {
            fprintf(stderr,
                    "crpfb-detect: no table threshold for this configuration at noise shape %g "
                    "(%s): give --threshold V or --calibrate N\n",
                    o->noise_shape, crpfb_status_str(st));
            return 2;
        }
        *thr = t;
    }
    return 0;
}

typedef struct run {
    output out;
    uint64_t windows, refused, first_refused;
    crpfb_status first_status;
} run;

static int on_window(void *ctx, const crpfb_window_result *w)
{
    run *r = (run *)ctx;
    r->windows++;
    if (w->status != CRPFB_OK && r->refused++ == 0) {
        r->first_refused = w->start;
        r->first_status = w->status;
    }
    return output_window(&r->out, w);
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Channel c's n frames into ch, shifted down by step cycles per sample
 * (|step| <= 1/2: the options' check) counted from sample n0. */
static void take_channel(const float *frames, unsigned channels, unsigned c, long n, double step,
                         uint64_t n0, crpfb_real *ch)
{
    long i;
    for (i = 0; i < n; i++) {
        double re = frames[2 * ((size_t)i * channels + c)];
        double im = frames[2 * ((size_t)i * channels + c) + 1];
        if (step != 0) {
            double cyc = step * (double)(n0 + (uint64_t)i);
            double ph = -6.283185307179586 * (cyc - floor(cyc));
            double cs = cos(ph), sn = sin(ph);
            double t = re * cs - im * sn;
            im = re * sn + im * cs;
            re = t;
        }
        ch[2 * i] = (crpfb_real)re;
        ch[2 * i + 1] = (crpfb_real)im;
    }
}

/* One line for a failed push or flush: a write error is the output's. */
static int stream_failed(const run *r, crpfb_status st)
{
    if (st == CRPFB_E_CALLBACK && r->out.failed)
        fprintf(stderr, "crpfb-detect: cannot write the output: %s\n", strerror(r->out.err));
    else
        fprintf(stderr, "crpfb-detect: %s\n", crpfb_status_str(st));
    return 1;
}

/* Windows of one channel the stream gives for n samples (the last one ending
 * at the last sample included). */
static uint64_t windows_of(uint64_t n, size_t W, size_t hop)
{
    uint64_t k;
    if (n < W)
        return 0;
    k = (n - W) / hop + 1;
    return k + ((k - 1) * hop + W < n ? 1 : 0);
}

/* Whether path names the same file as other (which exists). */
static int same_file(const char *path, const char *other)
{
    struct stat a, b;
    return other != NULL && other[0] != 0 && stat(path, &a) == 0 && stat(other, &b) == 0 &&
           a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

/* An output file that would overwrite the input: refused before anything
 * is written. */
static int refuse_overwrite(const options *o, const input *in)
{
    const char *opt[3] = {"--annotate", "--audacity", "--raven"};
    const char *out[3] = {o->annotate, o->audacity, o->raven};
    int i;
    for (i = 0; i < 3; i++) {
        const char *hit = NULL;
        if (out[i] == NULL)
            continue;
        if (same_file(out[i], in->meta_path))
            hit = in->meta_path;
        else if (same_file(out[i], in->path))
            hit = in->path;
        if (hit != NULL) {
            fprintf(stderr, "crpfb-detect: %s %s: that is the input's own %s %s; it is not "
                    "overwritten: give another file\n", opt[i], out[i],
                    hit == in->meta_path ? "metadata file" : "data file", hit);
            return 1;
        }
    }
    return 0;
}

static void show_progress(uint64_t samples, uint64_t done, uint64_t total, int end)
{
    if (total > 0)
        fprintf(stderr, "\r%llu samples, %llu / %llu windows (%.0f %%)%s",
                (unsigned long long)samples, (unsigned long long)done,
                (unsigned long long)total, 100.0 * (double)done / (double)total,
                end ? "\n" : "");
    else
        fprintf(stderr, "\r%llu samples, %llu windows%s", (unsigned long long)samples,
                (unsigned long long)done, end ? "\n" : "");
}

int main(int argc, char **argv)
{
    options o;
    crpfb_config cfg;
    crpfb_stream_config sc;
    crpfb_stream s;
    input in;
    run r;
    char err[8192];
    double thr, file_rate, step;
    unsigned nch, c, first;
    float *frames;
    crpfb_real **ch;
    void *ws = NULL;
    size_t bytes;
    uint64_t n_in = 0, total = 0;
    long got;
    int rc = options_parse(&o, argc, argv, err, sizeof err), progress;
    double last_progress = now();
    crpfb_status st;
    if (rc == OPTIONS_HELP) {
        options_usage(stdout);
        return fflush(stdout) == 0 ? 0 : 1;
    }
    if (rc == OPTIONS_VERSION) {
        uint32_t v = crpfb_version();
        printf("crpfb-detect %u.%u.%u\n", (unsigned)(v >> 16), (unsigned)(v >> 8 & 0xff),
               (unsigned)(v & 0xff));
        return fflush(stdout) == 0 ? 0 : 1;
    }
    if (rc != OPTIONS_OK) {
        fprintf(stderr, "crpfb-detect: %s (see --help)\n", err);
        return 2;
    }
    progress = isatty(2) && !o.quiet;

    options_config(&o, &cfg);
    if (input_open(&in, o.input, o.format, err, sizeof err) != 0) {
        fprintf(stderr, "crpfb-detect: %s\n", err);
        input_close(&in);
        return 1;
    }
    if (refuse_overwrite(&o, &in)) {
        input_close(&in);
        return 1;
    }
    /* real samples (audio, SigMF r*): mixed, their amplitudes stay a real
     * variate's, which the adaptive front end must know to read the noise */
    cfg.front_end.real_input = in.type == SAMPLE_REAL;
    file_rate = in.rate > 0 ? in.rate : (o.rate > 0 ? o.rate : cfg.sample_rate);
    if (o.rate == 0 && file_rate != cfg.sample_rate) {
        fprintf(stderr,
                "crpfb-detect: %s is at %g Hz and the %s detector at %g Hz: give --rate %g to "
                "read the samples as taken at %g Hz\n",
                in.path, file_rate, o.preset, cfg.sample_rate, cfg.sample_rate, cfg.sample_rate);
        input_close(&in);
        return 2;
    }
    if (o.channel >= (long)in.channels) {
        fprintf(stderr, "crpfb-detect: --channel %ld: %s has %u channel(s)\n", o.channel,
                in.path, in.channels);
        input_close(&in);
        return 2;
    }
    if (options_check_mix(&o, file_rate, err, sizeof err) != OPTIONS_OK) {
        fprintf(stderr, "crpfb-detect: %s\n", err);
        input_close(&in);
        return 2;
    }
    rc = find_threshold(&o, &cfg, &thr);
    if (rc != 0) {
        input_close(&in);
        return rc;
    }

    nch = o.channel >= 0 ? 1u : in.channels;
    first = o.channel >= 0 ? (unsigned)o.channel : 0u;
    crpfb_stream_config_default(&sc, &cfg);
    if (o.hop > 0)
        sc.hop = o.hop;
    sc.channels = nch;
    sc.normalise = o.normalise;
    sc.threshold = thr;
    sc.threads = o.threads;
    st = crpfb_stream_config_check(&cfg, &sc);
    if (st != CRPFB_OK) {
        fprintf(stderr, "crpfb-detect: stream settings refused (%s): --hop is 1..%zu, "
                "--threads 1..%d\n", crpfb_status_str(st), crpfb_window_length(&cfg),
                CRPFB_MAX_THREADS);
        input_close(&in);
        return 2;
    }
    if (in.frames_known)
        total = windows_of(in.frames, crpfb_window_length(&cfg), sc.hop) * nch;
    bytes = crpfb_stream_workspace_size(&cfg, &sc);
    frames = malloc((size_t)CHUNK * in.channels * 2 * sizeof(float) * 2);
    ch = calloc(nch, sizeof *ch);
    if (bytes == 0 || posix_memalign(&ws, 64, bytes) != 0 || frames == NULL || ch == NULL) {
        fprintf(stderr, "crpfb-detect: out of memory for the stream (%zu bytes of workspace)\n",
                bytes);
        return 1;
    }
    for (c = 0; c < nch; c++)
        if ((ch[c] = malloc(2 * CHUNK * sizeof(crpfb_real))) == NULL) {
            fprintf(stderr, "crpfb-detect: out of memory\n");
            return 1;
        }
    memset(&r, 0, sizeof r);
    /* the stream numbers its channels from 0 */
    if (output_init(&r.out, stdout, &in, &cfg, file_rate, o.mix, first, nch, o.events_only)) {
        fprintf(stderr, "crpfb-detect: out of memory for the events\n");
        return 1;
    }
    st = crpfb_stream_init(&s, &cfg, &sc, ws, bytes, on_window, &r);
    if (st != CRPFB_OK) {
        fprintf(stderr, "crpfb-detect: %s\n", crpfb_status_str(st));
        return 1;
    }
    output_header(&r.out, &o, &cfg, sc.hop, thr);

    /* mixing in the file's own time: sample n turns by -mix n / rate cycles */
    step = o.mix / file_rate;
    rc = 0;
    while ((got = input_read(&in, frames, CHUNK, err, sizeof err)) > 0) {
        for (c = 0; c < nch; c++)
            take_channel(frames, in.channels, first + c, got, step, n_in, ch[c]);
        st = crpfb_stream_push(&s, (const crpfb_real *const *)ch, (size_t)got, NULL);
        if (st != CRPFB_OK) {
            rc = stream_failed(&r, st);
            break;
        }
        n_in += (uint64_t)got;
        if (progress && now() - last_progress > 0.5) {
            show_progress(n_in, r.windows, total, 0);
            last_progress = now();
        }
    }
    if (got < 0) {
        fprintf(stderr, "%scrpfb-detect: %s\n", progress ? "\n" : "", err);
        rc = 1;
    }
    if (rc == 0 && (st = crpfb_stream_flush(&s)) != CRPFB_OK)
        rc = stream_failed(&r, st);
    if (rc == 0 && output_flush(&r.out) != 0)
        rc = stream_failed(&r, CRPFB_E_CALLBACK);
    if (progress)
        show_progress(n_in, r.windows, total, 1);
    if (rc == 0 && n_in < crpfb_window_length(&cfg)) {
        fprintf(stderr, "crpfb-detect: %s: %llu samples, fewer than one window (%zu)\n",
                in.path, (unsigned long long)n_in, crpfb_window_length(&cfg));
        rc = 1;
    }
    if (!r.out.failed && (fflush(stdout) != 0 || ferror(stdout))) {
        fprintf(stderr, "crpfb-detect: cannot write the output: %s\n", strerror(errno));
        rc = 1;
    }
    if (rc == 0 && r.refused > 0) {
        fprintf(stderr,
                "crpfb-detect: %llu of %llu windows refused (the first at sample %llu: %s); "
                "their lines carry \"error\"\n",
                (unsigned long long)r.refused, (unsigned long long)r.windows,
                (unsigned long long)r.first_refused, crpfb_status_str(r.first_status));
        rc = 3;
    }
    if ((rc == 0 || rc == 3) && o.annotate != NULL &&
        output_annotations(&r.out, o.annotate, err, sizeof err) != 0) {
        fprintf(stderr, "crpfb-detect: %s\n", err);
        rc = 1;
    }
    if ((rc == 0 || rc == 3) && o.audacity != NULL &&
        output_audacity(&r.out, o.audacity, err, sizeof err) != 0) {
        fprintf(stderr, "crpfb-detect: %s\n", err);
        rc = 1;
    }
    if ((rc == 0 || rc == 3) && o.raven != NULL &&
        output_raven(&r.out, o.raven, err, sizeof err) != 0) {
        fprintf(stderr, "crpfb-detect: %s\n", err);
        rc = 1;
    }
    output_free(&r.out);
    input_close(&in);
    for (c = 0; c < nch; c++)
        free(ch[c]);
    free(ch);
    free(frames);
    free(ws);
    return rc;
}
