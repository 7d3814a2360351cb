/*
 * options.c - crpfb-detect's options: every value checked before it is
 * converted, so nothing is cut to a narrower type, and every refusal says
 * what is accepted.
 */
#include "options.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "crpfb/crpfb_noise.h"
#include "crpfb/crpfb_stream.h"

void options_usage(FILE *f)
{
    fprintf(f,
        "usage: crpfb-detect [options] INPUT\n"
        "Detect weak chirps in a recording or stream: JSON Lines on stdout, a header,\n"
        "one line per window and channel, and one per event (detected windows of a\n"
        "channel that overlap or touch, merged).\n"
        "\n"
        "INPUT  a SigMF recording (NAME.sigmf-meta or NAME.sigmf-data; cf32_le or ci16_le),\n"
        "       an audio file (.wav, .flac, ...: real samples, mixed to complex baseband),\n"
        "       raw interleaved complex float32 (.cf32, .raw), or - for raw cf32 on stdin\n"
        "\n"
        "  --preset NAME        detector configuration (default best-sim2): sim1, sim2,\n"
        "                       sim3 (the paper's); best-sim1, best-sim2, best-sim3 (the\n"
        "                       best detectors, needing no noise model: adaptive front\n"
        "                       end and follow-up; best = best-sim2); beyond\n"
        "                       (crpfb_config_beyond_paper, front end for CGG(0.5):\n"
        "                       give --threshold or --calibrate, the table has no entry)\n"
        "  --rate HZ            read the samples as if taken at HZ (time stretching of\n"
        "                       ultrasonic or RF recordings); must then equal the preset's\n"
        "                       rate (512 Hz). Default: the file's rate (raw: the preset's)\n"
        "  --mix HZ             shift the spectrum down by HZ first, in the file's own\n"
        "                       time (its sample rate; raw input: --rate); |HZ| at most\n"
        "                       half that rate\n"
        "  --hop N              samples between window starts, 1..window length (default\n"
        "                       a quarter window)\n"
        "  --channel N          only channel N, 0..%u (default every channel)\n"
        "  --pfa P              threshold for false-alarm probability P in (0, 1) from the\n"
        "                       table (default 1e-3)\n"
        "  --noise-shape S      noise of the table entry or the calibration, %g..%g:\n"
        "                       1 Gaussian (default), 0.5 CGG\n"
        "  --threshold V        threshold V on the normalised metric (instead of --pfa);\n"
        "                       inf: never detect (the metrics only)\n"
        "  --calibrate N        threshold from N noise-only windows of the noise shape,\n"
        "                       %u..%u (the tail threshold at --pfa; for configurations\n"
        "                       without a table entry)\n"
        "  --normalise MODE     floor (default): running noise floor per channel;\n"
        "                       energy: the window's energy per sample; none\n"
        "  --no-normalise       same as --normalise none\n"
        "  --filters M          filters of the bank, 1..4294967295 (default the preset's)\n"
        "  --whiten ORDER       whiten each channel by a prediction-error filter of ORDER\n"
        "                       0..%u learned from its own windows (default 0: off)\n"
        "  --known-power        tell the adaptive front end (best presets) the running\n"
        "                       noise floor: windows read as Gaussian go linear at it\n"
        "                       (needs --normalise floor)\n"
        "  --threads T          threads across channels, 1..%d (default 1)\n"
        "  --format FMT         sigmf, audio or cf32 when the name does not tell\n"
        "  --events-only        the header and the event lines only\n"
        "  --annotate OUT       write the events as a SigMF metadata file OUT\n"
        "                       (OUT.sigmf-meta: the input's global and capture fields,\n"
        "                       one annotation per event; never the input's own file)\n"
        "  --audacity FILE      write the events as an Audacity label track (with their\n"
        "                       frequency ranges)\n"
        "  --raven FILE         write the events as a Raven selection table\n"
        "  --quiet              no progress on stderr (shown only when it is a terminal)\n"
        "  --version            the version\n"
        "  -h, --help           this text\n"
        "\n"
        "Numbers are plain decimals (no spaces, no '+'; a '-' only for --mix and\n"
        "--threshold).\n"
        "\n"
        "Lines, each with \"type\": header (tool, version, input, sample_rate,\n"
        "center_frequency, settings), window (start, end: its samples in the input;\n"
        "time, time_end (s); channel; metric (Psi / noise_power), psi, noise_power,\n"
        "threshold, detected; freq, the track per subinterval in the input's own\n"
        "frequencies (Hz: --mix and core:frequency added back); chirp, Hz/s at the\n"
        "detector's rate), event (channel, start, end, time_start, time_end, freq_low,\n"
        "freq_high, peak_metric, peak_start, windows, track: [time, Hz] of the best\n"
        "window). A window the library refuses (a NaN or Inf sample, one beyond %g)\n"
        "gives {type, start, end, time, time_end, channel, error} and no result.\n"
        "Exit status: 0 done, every window processed; 1 unreadable or malformed input,\n"
        "an output file that would overwrite the input, or the output cannot be\n"
        "written; 2 bad options; 3 done, but some windows were refused (their lines\n"
        "carry \"error\"; stderr says how many).\n",
        CRPFB_STREAM_MAX_CHANNELS - 1u, CRPFB_NOISE_SHAPE_MIN, CRPFB_NOISE_SHAPE_MAX,
        OPTIONS_CALIBRATE_MIN, OPTIONS_CALIBRATE_MAX, CRPFB_WHITEN_MAX, CRPFB_MAX_THREADS,
        (double)CRPFB_SAMPLE_MAX);
}

/* One line in err; control characters of the values shown as '?'. */
static int bad(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    char *p;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    for (p = err; errlen > 0 && *p; p++)
        if ((unsigned char)*p < 0x20 || *p == 0x7f)
            *p = '?';
    return OPTIONS_BAD;
}

/* A whole number in lo..hi, digits only; 0 or -1 (not one), -2 (out of range). */
static int whole(const char *s, uint64_t lo, uint64_t hi, uint64_t *out)
{
    uint64_t v = 0;
    int over = 0;
    const char *p = s;
    if (*p == 0)
        return -1;
    for (; *p; p++) {
        unsigned d = (unsigned)(unsigned char)*p - '0';
        if (d > 9)
            return -1;
        if (v > (UINT64_MAX - d) / 10)
            over = 1;
        else
            v = 10 * v + d;
    }
    if (over || v < lo || v > hi)
        return -2;
    *out = v;
    return 0;
}

/* A finite decimal number (no spaces, no '+', '-' when negative_ok, no
 * hexadecimal, inf or nan); 0 or -1. */
static int decimal(const char *s, int negative_ok, double *out)
{
    const char *p = s;
    char *end;
    double v;
    if (*p == '-' && negative_ok)
        p++;
    if (!((*p >= '0' && *p <= '9') || (*p == '.' && p[1] >= '0' && p[1] <= '9')))
        return -1;
    for (; *p; p++)
        if (!((*p >= '0' && *p <= '9') || *p == '.' || *p == 'e' || *p == 'E' || *p == '-' ||
              *p == '+'))
            return -1;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end != 0 || !isfinite(v))
        return -1;
    *out = v;
    return 0;
}

static int bad_whole(char *err, size_t errlen, const char *opt, const char *value, int why,
                     uint64_t lo, uint64_t hi)
{
    return bad(err, errlen, "%s '%s': %s: %s is %llu..%llu", opt, value,
               why == -2 ? "out of range" : "not a whole number", opt, (unsigned long long)lo,
               (unsigned long long)hi);
}

void options_config(const options *o, crpfb_config *cfg)
{
    if (strcmp(o->preset, "sim1") == 0)
        crpfb_config_sim1(cfg);
    else if (strcmp(o->preset, "sim3") == 0)
        crpfb_config_sim3(cfg);
    else if (strcmp(o->preset, "beyond") == 0)
        crpfb_config_beyond_paper(cfg);
    else if (strcmp(o->preset, "best-sim1") == 0)
        crpfb_config_best_sim1(cfg);
    else if (strcmp(o->preset, "best-sim2") == 0 || strcmp(o->preset, "best") == 0)
        crpfb_config_best_sim2(cfg);
    else if (strcmp(o->preset, "best-sim3") == 0)
        crpfb_config_best_sim3(cfg);
    else
        crpfb_config_sim2(cfg);
    if (o->filters > 0)
        cfg->filters = o->filters;
    cfg->whiten.order = o->whiten;
    if (o->known_power)
        cfg->front_end.known_power = 1;
}

int options_parse(options *o, int argc, char **argv, char *err, size_t errlen)
{
    enum { O_PRESET = 256, O_RATE, O_MIX, O_HOP, O_CHANNEL, O_PFA, O_SHAPE, O_THRESHOLD,
           O_CALIBRATE, O_NORMALISE, O_NO_NORMALISE, O_FILTERS, O_THREADS, O_FORMAT, O_ANNOTATE,
           O_AUDACITY, O_RAVEN, O_EVENTS_ONLY, O_QUIET, O_VERSION, O_WHITEN, O_KNOWN_POWER };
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
        {"whiten", required_argument, 0, O_WHITEN},
        {"known-power", no_argument, 0, O_KNOWN_POWER},
        {"threads", required_argument, 0, O_THREADS},
        {"format", required_argument, 0, O_FORMAT},
        {"annotate", required_argument, 0, O_ANNOTATE},
        {"audacity", required_argument, 0, O_AUDACITY},
        {"raven", required_argument, 0, O_RAVEN},
        {"events-only", no_argument, 0, O_EVENTS_ONLY},
        {"quiet", no_argument, 0, O_QUIET},
        {"version", no_argument, 0, O_VERSION},
        {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    const char *hop_arg = NULL;
    crpfb_config cfg;
    crpfb_status st;
    uint64_t v = 0;
    size_t window;
    int c, w;
    memset(o, 0, sizeof *o);
    o->preset = "best-sim2";
    o->channel = -1;
    o->pfa = 1e-3;
    o->noise_shape = 1.0;
    o->threshold = NAN;
    o->normalise = CRPFB_NORM_FLOOR;
    o->threads = 1;
    if (errlen > 0)
        err[0] = 0;
    opterr = 0;
    optind = 0; /* glibc: start afresh */
    while ((c = getopt_long(argc, argv, "h", longopts, NULL)) != -1) {
        switch (c) {
        case 'h':
            return OPTIONS_HELP;
        case O_PRESET:
            if (strcmp(optarg, "sim1") && strcmp(optarg, "sim2") && strcmp(optarg, "sim3") &&
                strcmp(optarg, "beyond") && strcmp(optarg, "best") &&
                strcmp(optarg, "best-sim1") && strcmp(optarg, "best-sim2") &&
                strcmp(optarg, "best-sim3"))
                return bad(err, errlen,
                           "--preset '%s': must be sim1, sim2, sim3, best, best-sim1, best-sim2, "
                           "best-sim3 or beyond", optarg);
            o->preset = optarg;
            break;
        case O_RATE:
            if (decimal(optarg, 0, &o->rate) || !(o->rate > 0))
                return bad(err, errlen, "--rate '%s': needs a positive rate in Hz", optarg);
            break;
        case O_MIX:
            if (decimal(optarg, 1, &o->mix))
                return bad(err, errlen, "--mix '%s': needs a frequency in Hz", optarg);
            break;
        case O_HOP: /* its range depends on the preset: checked below */
            hop_arg = optarg;
            break;
        case O_CHANNEL:
            w = whole(optarg, 0, CRPFB_STREAM_MAX_CHANNELS - 1u, &v);
            if (w)
                return bad_whole(err, errlen, "--channel", optarg, w, 0,
                                 CRPFB_STREAM_MAX_CHANNELS - 1u);
            o->channel = (long)v;
            break;
        case O_PFA:
            if (decimal(optarg, 0, &o->pfa) || !(o->pfa > 0 && o->pfa < 1))
                return bad(err, errlen, "--pfa '%s': needs a probability in (0, 1)", optarg);
            break;
        case O_SHAPE:
            if (decimal(optarg, 0, &o->noise_shape) ||
                !(o->noise_shape >= CRPFB_NOISE_SHAPE_MIN && o->noise_shape <= CRPFB_NOISE_SHAPE_MAX))
                return bad(err, errlen, "--noise-shape '%s': needs a shape, --noise-shape is %g..%g",
                           optarg, CRPFB_NOISE_SHAPE_MIN, CRPFB_NOISE_SHAPE_MAX);
            break;
        case O_THRESHOLD:
            if (strcmp(optarg, "inf") == 0) { /* never detect: the metrics only */
                o->threshold = HUGE_VAL;
                break;
            }
            if (decimal(optarg, 1, &o->threshold))
                return bad(err, errlen, "--threshold '%s': needs a finite number, or inf (never detect)",
                           optarg);
            break;
        case O_CALIBRATE:
            w = whole(optarg, OPTIONS_CALIBRATE_MIN, OPTIONS_CALIBRATE_MAX, &v);
            if (w)
                return bad_whole(err, errlen, "--calibrate", optarg, w, OPTIONS_CALIBRATE_MIN,
                                 OPTIONS_CALIBRATE_MAX);
            o->calibrate = (size_t)v;
            break;
        case O_NORMALISE:
            if (strcmp(optarg, "floor") == 0)
                o->normalise = CRPFB_NORM_FLOOR;
            else if (strcmp(optarg, "energy") == 0)
                o->normalise = CRPFB_NORM_ENERGY;
            else if (strcmp(optarg, "none") == 0)
                o->normalise = CRPFB_NORM_NONE;
            else
                return bad(err, errlen, "--normalise '%s': must be floor, energy or none",
                           optarg);
            break;
        case O_NO_NORMALISE:
            o->normalise = CRPFB_NORM_NONE;
            break;
        case O_FILTERS:
            w = whole(optarg, 1, UINT32_MAX, &v);
            if (w)
                return bad_whole(err, errlen, "--filters", optarg, w, 1, UINT32_MAX);
            o->filters = (uint32_t)v;
            break;
        case O_WHITEN:
            w = whole(optarg, 0, CRPFB_WHITEN_MAX, &v);
            if (w)
                return bad_whole(err, errlen, "--whiten", optarg, w, 0, CRPFB_WHITEN_MAX);
            o->whiten = (uint32_t)v;
            break;
        case O_KNOWN_POWER:
            o->known_power = 1;
            break;
        case O_THREADS:
            w = whole(optarg, 1, CRPFB_MAX_THREADS, &v);
            if (w)
                return bad_whole(err, errlen, "--threads", optarg, w, 1, CRPFB_MAX_THREADS);
            o->threads = (unsigned)v;
            break;
        case O_FORMAT:
            if (strcmp(optarg, "sigmf") == 0)
                o->format = FORMAT_SIGMF;
            else if (strcmp(optarg, "audio") == 0 || strcmp(optarg, "wav") == 0)
                o->format = FORMAT_AUDIO;
            else if (strcmp(optarg, "cf32") == 0)
                o->format = FORMAT_CF32;
            else
                return bad(err, errlen, "--format '%s': must be sigmf, audio or cf32", optarg);
            break;
        case O_ANNOTATE:
            o->annotate = optarg;
            break;
        case O_AUDACITY:
            o->audacity = optarg;
            break;
        case O_RAVEN:
            o->raven = optarg;
            break;
        case O_EVENTS_ONLY:
            o->events_only = 1;
            break;
        case O_QUIET:
            o->quiet = 1;
            break;
        case O_VERSION:
            return OPTIONS_VERSION;
        default:
            return bad(err, errlen, "unknown option or missing value: '%s'",
                       optind > 0 && optind <= argc ? argv[optind - 1] : "?");
        }
    }
    if (optind + 1 != argc)
        return bad(err, errlen, "give exactly one INPUT (%s)",
                   optind < argc ? "more were given" : "none was given");
    o->input = argv[optind];
    options_config(o, &cfg);
    st = crpfb_config_check(&cfg);
    if (st == CRPFB_E_FRONT_END && o->known_power)
        return bad(err, errlen, "--known-power: the %s detector has no adaptive front end to "
                   "tell (a best preset has)", o->preset);
    if (o->known_power && o->normalise != CRPFB_NORM_FLOOR)
        return bad(err, errlen, "--known-power needs --normalise floor: only the running floor "
                   "is a noise power to tell");
    if (st == CRPFB_E_WHITEN) /* --filters and --whiten are the fields the options change */
        return bad(err, errlen, "--whiten %lu: the %s detector refuses it (%s)",
                   (unsigned long)o->whiten, o->preset, crpfb_status_str(st));
    if (st != CRPFB_OK)
        return bad(err, errlen, "--filters %lu: the %s detector refuses it (%s)",
                   (unsigned long)o->filters, o->preset, crpfb_status_str(st));
    if (o->rate > 0 && o->rate != cfg.sample_rate)
        return bad(err, errlen,
                   "--rate %g: the %s detector runs at %g Hz: give --rate %g to read the "
                   "samples as taken at %g Hz", o->rate, o->preset, cfg.sample_rate,
                   cfg.sample_rate, cfg.sample_rate);
    window = crpfb_window_length(&cfg);
    if (hop_arg != NULL) {
        w = whole(hop_arg, 1, window, &v);
        if (w)
            return bad_whole(err, errlen, "--hop", hop_arg, w, 1, window);
        o->hop = (size_t)v;
    }
    return OPTIONS_OK;
}

int options_check_mix(const options *o, double file_rate, char *err, size_t errlen)
{
    /* beyond it the shift aliases, and n * mix / rate soon leaves double */
    if (!(fabs(o->mix) <= 0.5 * file_rate))
        return bad(err, errlen,
                   "--mix %g: out of range: --mix is -%g..%g Hz here (half the input's rate, "
                   "%g Hz)", o->mix, 0.5 * file_rate, 0.5 * file_rate, file_rate);
    return OPTIONS_OK;
}
