/*
 * crpfb-detect - detect weak chirps in recordings and streams with crpfb.
 *
 *   crpfb-detect [options] INPUT      (INPUT: .sigmf-meta/.sigmf-data, .wav, .cf32, - for stdin)
 *
 * Prints one JSON object per window and channel on stdout (JSON Lines).
 * Uses the library's public API only.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "crpfb/crpfb.h"
#include "crpfb/crpfb_stream.h"

#include "input.h"
#include "output.h"

#define CHUNK 4096

typedef struct options {
    const char *preset;
    const char *input;
    enum input_format format;
    double rate;        /* 0: the file's */
    double mix;
    long hop;           /* 0: a quarter window */
    long channel;       /* -1: every channel */
    double pfa;
    double noise_shape;
    double threshold;   /* NaN: from the table or a calibration */
    long calibrate;     /* 0: no calibration */
    int normalise;
    long filters;       /* 0: the preset's */
    long threads;
    const char *annotate;
} options;

static void usage(FILE *f)
{
    fputs(
        "usage: crpfb-detect [options] INPUT\n"
        "Detect weak chirps in a recording or stream; one JSON object per window on stdout.\n"
        "\n"
        "INPUT  a SigMF recording (NAME.sigmf-meta or NAME.sigmf-data; cf32_le or ci16_le),\n"
        "       an audio file (.wav, .flac, ...: real samples, mixed to complex baseband),\n"
        "       raw interleaved complex float32 (.cf32, .raw), or - for raw cf32 on stdin\n"
        "\n"
        "  --preset sim1|sim2|sim3|beyond  detector configuration (default sim2; beyond:\n"
        "                       crpfb_config_beyond_paper, sim2 with the front end for\n"
        "                       CGG(0.5) noise and the follow-up: give --threshold or\n"
        "                       --calibrate, the table has no entry for it)\n"
        "  --rate HZ            read the samples as if taken at HZ (time stretching of\n"
        "                       ultrasonic or RF recordings); must then equal the preset's\n"
        "                       rate (512 Hz). Default: the file's rate (raw: the preset's)\n"
        "  --mix HZ             shift the spectrum down by HZ first, in the file's own\n"
        "                       time (its sample rate; raw input: --rate)\n"
        "  --hop N              samples between window starts (default a quarter window)\n"
        "  --channel N          only channel N (default every channel)\n"
        "  --pfa P              threshold for false-alarm probability P from the table\n"
        "                       (default 1e-3)\n"
        "  --noise-shape S      noise of the table entry: 1 Gaussian (default), 0.5 CGG\n"
        "  --threshold V        threshold V on the normalised metric (instead of --pfa)\n"
        "  --calibrate N        threshold from N noise-only windows of the noise shape\n"
        "                       (GEV fit; for configurations without a table entry)\n"
        "  --normalise MODE     floor (default): running noise floor per channel;\n"
        "                       energy: the window's energy per sample; none\n"
        "  --no-normalise       same as --normalise none\n"
        "  --filters M          filters of the bank (default the preset's)\n"
        "  --threads T          threads across channels (default 1)\n"
        "  --format FMT         sigmf, audio or cf32 when the name does not tell\n"
        "  --annotate OUT       write the detections as a SigMF metadata file OUT\n"
        "                       (OUT.sigmf-meta)\n"
        "  -h, --help           this text\n"
        "\n"
        "Output fields: start (index of the window's first sample in the input), time (s),\n"
        "channel, metric (Psi / noise_power), psi, noise_power, threshold, detected, freq\n"
        "and chirp (the track per subinterval, Hz and Hz/s at the detector's rate); a\n"
        "window the library refuses gives {start, channel, error}. Exit status: 0 done,\n"
        "1 unreadable or malformed input, 2 bad options.\n",
        f);
}

static int bad_option(const char *what, const char *value)
{
    fprintf(stderr, "crpfb-detect: %s: %s (see --help)\n", what, value);
    return 2;
}

static int parse_double(const char *s, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end != 0 || v != v)
        return -1;
    *out = v;
    return 0;
}

static int parse_long(const char *s, long lo, long *out)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (end == s || *end != 0 || v < lo)
        return -1;
    *out = v;
    return 0;
}

static int parse(int argc, char **argv, options *o)
{
    enum { O_PRESET = 256, O_RATE, O_MIX, O_HOP, O_CHANNEL, O_PFA, O_SHAPE, O_THRESHOLD,
           O_CALIBRATE, O_NORMALISE, O_NO_NORMALISE, O_FILTERS, O_THREADS, O_FORMAT, O_ANNOTATE };
    static const struct option longopts[] = {
        {"preset", required_argument, 0, O_PRESET},
        {"rate", required_argument, 0, O_RATE},
        {"mix", required_argument, 0, O_MIX},
        {"hop", required_argument, 0, O_HOP},
        {"channel", required_argument, 0, O_CHANNEL},
        {"pfa", required_argument, 0, O_PFA},
        {"noise-shape", required_argument, 0, O_SHAPE},
        {"threshold", required_argument, 0, O_THRESHOLD},
        {"calibrate", required_argument, 0, O_CALIBRATE},
        {"normalise", required_argument, 0, O_NORMALISE},
        {"no-normalise", no_argument, 0, O_NO_NORMALISE},
        {"filters", required_argument, 0, O_FILTERS},
        {"threads", required_argument, 0, O_THREADS},
        {"format", required_argument, 0, O_FORMAT},
        {"annotate", required_argument, 0, O_ANNOTATE},
        {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    int c;
    memset(o, 0, sizeof *o);
    o->preset = "sim2";
    o->channel = -1;
    o->pfa = 1e-3;
    o->noise_shape = 1.0;
    o->threshold = NAN;
    o->normalise = CRPFB_NORM_FLOOR;
    o->threads = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, "h", longopts, NULL)) != -1) {
        switch (c) {
        case 'h':
            usage(stdout);
            exit(0);
        case O_PRESET:
            if (strcmp(optarg, "sim1") && strcmp(optarg, "sim2") && strcmp(optarg, "sim3") &&
                strcmp(optarg, "beyond"))
                return bad_option("--preset must be sim1, sim2, sim3 or beyond", optarg);
            o->preset = optarg;
            break;
        case O_RATE:
            if (parse_double(optarg, &o->rate) || !(o->rate > 0) || isinf(o->rate))
                return bad_option("--rate needs a positive rate in Hz", optarg);
            break;
        case O_MIX:
            if (parse_double(optarg, &o->mix) || isinf(o->mix))
                return bad_option("--mix needs a frequency in Hz", optarg);
            break;
        case O_HOP:
            if (parse_long(optarg, 1, &o->hop))
                return bad_option("--hop needs a positive number of samples", optarg);
            break;
        case O_CHANNEL:
            if (parse_long(optarg, 0, &o->channel))
                return bad_option("--channel needs a channel number from 0", optarg);
            break;
        case O_PFA:
            if (parse_double(optarg, &o->pfa) || !(o->pfa > 0 && o->pfa < 1))
                return bad_option("--pfa needs a probability in (0, 1)", optarg);
            break;
        case O_SHAPE:
            if (parse_double(optarg, &o->noise_shape) || !(o->noise_shape > 0))
                return bad_option("--noise-shape needs a positive shape", optarg);
            break;
        case O_THRESHOLD:
            if (parse_double(optarg, &o->threshold))
                return bad_option("--threshold needs a number", optarg);
            break;
        case O_CALIBRATE:
            if (parse_long(optarg, 100, &o->calibrate))
                return bad_option("--calibrate needs at least 100 windows", optarg);
            break;
        case O_NORMALISE:
            if (strcmp(optarg, "floor") == 0)
                o->normalise = CRPFB_NORM_FLOOR;
            else if (strcmp(optarg, "energy") == 0)
                o->normalise = CRPFB_NORM_ENERGY;
            else if (strcmp(optarg, "none") == 0)
                o->normalise = CRPFB_NORM_NONE;
            else
                return bad_option("--normalise must be floor, energy or none", optarg);
            break;
        case O_NO_NORMALISE:
            o->normalise = CRPFB_NORM_NONE;
            break;
        case O_FILTERS:
            if (parse_long(optarg, 1, &o->filters))
                return bad_option("--filters needs a positive number", optarg);
            break;
        case O_THREADS:
            if (parse_long(optarg, 1, &o->threads))
                return bad_option("--threads needs a positive number", optarg);
            break;
        case O_FORMAT:
            if (strcmp(optarg, "sigmf") == 0)
                o->format = FORMAT_SIGMF;
            else if (strcmp(optarg, "audio") == 0 || strcmp(optarg, "wav") == 0)
                o->format = FORMAT_AUDIO;
            else if (strcmp(optarg, "cf32") == 0)
                o->format = FORMAT_CF32;
            else
                return bad_option("--format must be sigmf, audio or cf32", optarg);
            break;
        case O_ANNOTATE:
            o->annotate = optarg;
            break;
        default:
            return bad_option("unknown option or missing value", argv[optind - 1]);
        }
    }
    if (optind + 1 != argc)
        return bad_option("give exactly one INPUT", optind < argc ? argv[optind + 1] : "none");
    o->input = argv[optind];
    return 0;
}

static void preset(const char *name, crpfb_config *cfg)
{
    if (strcmp(name, "sim1") == 0)
        crpfb_config_sim1(cfg);
    else if (strcmp(name, "sim3") == 0)
        crpfb_config_sim3(cfg);
    else if (strcmp(name, "beyond") == 0)
        crpfb_config_beyond_paper(cfg);
    else
        crpfb_config_sim2(cfg);
}

/* The threshold: given, calibrated on noise of the shape, or from the table. */
static int find_threshold(const options *o, const crpfb_config *cfg, double *thr)
{
    crpfb_status st;
    if (!isnan(o->threshold)) {
        *thr = o->threshold;
        return 0;
    }
    if (o->calibrate > 0) {
        size_t n = (size_t)o->calibrate, W = crpfb_window_length(cfg);
        size_t wsb = crpfb_workspace_size(cfg), workb = crpfb_calibrate_work_bytes(n);
        crpfb_cgg_noise src = {0x5eedc0deu, o->noise_shape};
        crpfb_calibration cal;
        crpfb_detector det;
        crpfb_gev gev;
        crpfb_real g;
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
        st = crpfb_init(&det, cfg, ws, wsb, NULL);
        if (st == CRPFB_OK)
            st = crpfb_calibrate(&det, &cal, window, W, metrics, work, workb, &gev, &g, NULL);
        free(ws);
        free(work);
        free(window);
        free(metrics);
        if (st != CRPFB_OK) {
            fprintf(stderr, "crpfb-detect: calibration failed: %s\n", crpfb_status_str(st));
            return 1;
        }
        *thr = g;
        return 0;
    }
    {
        crpfb_real t;
        st = crpfb_threshold_lookup(cfg, o->noise_shape, o->pfa, CRPFB_THRESHOLD_GEV, &t);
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
    uint64_t windows;
} run;

static int on_window(void *ctx, const crpfb_window_result *w)
{
    run *r = (run *)ctx;
    r->windows++;
    return output_window(&r->out, w);
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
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
    uint64_t n_in = 0;
    long got;
    int rc = parse(argc, argv, &o), progress = isatty(2);
    double last_progress = now();
    crpfb_status st;
    if (rc != 0)
        return rc;

    preset(o.preset, &cfg);
    if (o.filters > 0)
        cfg.filters = (uint32_t)o.filters;
    if (input_open(&in, o.input, o.format, err, sizeof err) != 0) {
        fprintf(stderr, "crpfb-detect: %s\n", err);
        return 1;
    }
    file_rate = in.rate > 0 ? in.rate : (o.rate > 0 ? o.rate : cfg.sample_rate);
    if ((o.rate > 0 ? o.rate : file_rate) != cfg.sample_rate) {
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
    rc = find_threshold(&o, &cfg, &thr);
    if (rc != 0) {
        input_close(&in);
        return rc;
    }

    nch = o.channel >= 0 ? 1u : in.channels;
    first = o.channel >= 0 ? (unsigned)o.channel : 0u;
    crpfb_stream_config_default(&sc, &cfg);
    if (o.hop > 0)
        sc.hop = (size_t)o.hop;
    sc.channels = nch;
    sc.normalise = o.normalise;
    sc.threshold = thr;
    sc.threads = (unsigned)o.threads;
    st = crpfb_stream_config_check(&cfg, &sc);
    if (st != CRPFB_OK) {
        fprintf(stderr, "crpfb-detect: stream settings refused (%s): --hop is 1..%zu, "
                "--threads 1..%d\n", crpfb_status_str(st), crpfb_window_length(&cfg),
                CRPFB_MAX_THREADS);
        input_close(&in);
        return 2;
    }
    bytes = crpfb_stream_workspace_size(&cfg, &sc);
    frames = malloc((size_t)CHUNK * in.channels * 2 * sizeof(float) * 2);
    ch = calloc(nch, sizeof *ch);
    if (bytes == 0 || posix_memalign(&ws, 64, bytes) != 0 || frames == NULL || ch == NULL) {
        fprintf(stderr, "crpfb-detect: out of memory\n");
        return 1;
    }
    for (c = 0; c < nch; c++)
        if ((ch[c] = malloc(2 * CHUNK * sizeof(crpfb_real))) == NULL) {
            fprintf(stderr, "crpfb-detect: out of memory\n");
            return 1;
        }
    memset(&r, 0, sizeof r);
    output_init(&r.out, stdout, &cfg, file_rate, o.mix, crpfb_window_length(&cfg));
    r.out.first_channel = first; /* the stream numbers its channels from 0 */
    st = crpfb_stream_init(&s, &cfg, &sc, ws, bytes, on_window, &r);
    if (st != CRPFB_OK) {
        fprintf(stderr, "crpfb-detect: %s\n", crpfb_status_str(st));
        return 1;
    }

    /* mixing in the file's own time: sample n turns by -mix n / rate cycles */
    step = o.mix / file_rate;
    rc = 0;
    while ((got = input_read(&in, frames, CHUNK, err, sizeof err)) > 0) {
        long i;
        for (c = 0; c < nch; c++) {
            const float *src = frames + 2 * (first + c);
            for (i = 0; i < got; i++) {
                double re = src[2 * (size_t)i * in.channels], im = src[2 * (size_t)i * in.channels + 1];
                if (step != 0) {
                    double cyc = step * (double)(n_in + (uint64_t)i);
                    double ph = -6.283185307179586 * (cyc - floor(cyc));
                    double cs = cos(ph), sn = sin(ph);
                    double t = re * cs - im * sn;
                    im = re * sn + im * cs;
                    re = t;
                }
                ch[c][2 * i] = (crpfb_real)re;
                ch[c][2 * i + 1] = (crpfb_real)im;
            }
        }
        st = crpfb_stream_push(&s, (const crpfb_real *const *)ch, (size_t)got, NULL);
        if (st != CRPFB_OK) {
            fprintf(stderr, "crpfb-detect: %s\n", crpfb_status_str(st));
            rc = 1;
            break;
        }
        n_in += (uint64_t)got;
        if (progress && now() - last_progress > 0.5) {
            fprintf(stderr, "\r%llu samples, %llu windows", (unsigned long long)n_in,
                    (unsigned long long)r.windows);
            last_progress = now();
        }
    }
    if (got < 0) {
        if (progress)
            fputc('\n', stderr);
        fprintf(stderr, "crpfb-detect: %s\n", err);
        rc = 1;
    }
    if (rc == 0 && crpfb_stream_flush(&s) != CRPFB_OK)
        rc = 1;
    if (progress)
        fprintf(stderr, "\r%llu samples, %llu windows\n", (unsigned long long)n_in,
                (unsigned long long)r.windows);
    if (rc == 0 && n_in < crpfb_window_length(&cfg)) {
        fprintf(stderr, "crpfb-detect: %s: %llu samples, fewer than one window (%zu)\n",
                in.path, (unsigned long long)n_in, crpfb_window_length(&cfg));
        rc = 1;
    }
    if (fflush(stdout) != 0) {
        fprintf(stderr, "crpfb-detect: cannot write the output\n");
        rc = 1;
    }
    if (rc == 0 && o.annotate != NULL &&
        output_annotations(&r.out, o.annotate, in.datatype, err, sizeof err) != 0) {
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
