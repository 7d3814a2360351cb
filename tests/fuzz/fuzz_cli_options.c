/*
 * fuzz_cli_options.c - libFuzzer target for crpfb-detect's option parser
 * (tools/cli/options.c, included to reach its number readers).
 *
 * The input is a command line: arguments separated by 0 bytes; an argument
 * whose first byte is below 0x20 names an option of the table (so the
 * fuzzer need not find the names) and the rest of it, if any, becomes the
 * next argument. Then the number readers get the input as one string.
 *
 * Properties (a violation aborts):
 *   - options_parse returns OK, HELP or BAD; BAD leaves one non-empty line;
 *     a second parse of a fresh copy gives the same result (optind reset);
 *   - an accepted command line has every field in its range: hop 1..window
 *     of the preset (or 0), channel -1..65535, threads 1..CRPFB_MAX_THREADS,
 *     calibrate 0 or 100..OPTIONS_CALIBRATE_MAX, a configuration the library
 *     accepts, rate 0 or the preset's, mix finite, threshold finite, inf or unset,
 *     pfa in (0, 1), noise shape in the noise generator's range, INPUT one
 *     of the arguments;
 *   - whole() accepts exactly the digit strings whose value (compared as
 *     digit strings, no conversion) lies in the range, and returns it;
 *   - decimal() accepts only strings that start with a digit, '.' or an
 *     allowed '-', hold only decimal-number characters, and whose strtod
 *     value is finite and uses every character.
 */
#include "../../tools/cli/options.c"

#include "fuzz_common.h"

#define MAX_ARGS 40

static const char *const names[] = {
    "--preset", "--rate", "--mix", "--hop", "--channel", "--pfa", "--noise-shape", "--threshold",
    "--calibrate", "--normalise", "--no-normalise", "--filters", "--threads", "--format",
    "--annotate", "--help", "-h", "--", "-", "sim1", "sim3", "beyond", "energy", "none", "x.cf32",
    "--hop=", "--filters=", "--pre", "--th", "-x", "4294967297", "1e999"};

/* Digit string s (leading zeros allowed) compared with the decimal of v. */
static int digits_cmp(const char *s, uint64_t v)
{
    char buf[32];
    size_t n, m;
    while (*s == '0' && s[1] != 0) s++;
    snprintf(buf, sizeof buf, "%llu", (unsigned long long)v);
    n = strlen(s);
    m = strlen(buf);
    if (n != m) return n < m ? -1 : 1;
    return strcmp(s, buf);
}

static void check_whole(const char *s)
{
    static const uint64_t ranges[][2] = {
        {1, 512}, {0, 65535}, {100, OPTIONS_CALIBRATE_MAX}, {1, UINT32_MAX}, {0, UINT64_MAX},
        {1, 1}, {5, 4}};
    size_t k, i, len = strlen(s);
    int digits = len > 0;
    for (i = 0; i < len; i++)
        if (s[i] < '0' || s[i] > '9') digits = 0;
    for (k = 0; k < sizeof ranges / sizeof ranges[0]; k++) {
        uint64_t v = 12345, lo = ranges[k][0], hi = ranges[k][1];
        int w = whole(s, lo, hi, &v);
        int in = digits && digits_cmp(s, lo) >= 0 && digits_cmp(s, hi) <= 0;
        FZ_CHECK(w == 0 || w == -1 || w == -2, "whole returned %d", w);
        FZ_CHECK((w == -1) == !digits, "whole('%s') %d: digits %d", s, w, digits);
        FZ_CHECK((w == 0) == in, "whole('%s') in %llu..%llu: %d", s, (unsigned long long)lo,
                 (unsigned long long)hi, w);
        if (w == 0) FZ_CHECK(digits_cmp(s, v) == 0, "whole('%s') = %llu", s, (unsigned long long)v);
        else FZ_CHECK(v == 12345, "whole('%s') wrote %llu when refusing", s, (unsigned long long)v);
    }
}

static void check_decimal(const char *s)
{
    int neg;
    for (neg = 0; neg < 2; neg++) {
        double v = -7.25;
        int d = decimal(s, neg, &v);
        FZ_CHECK(d == 0 || d == -1, "decimal returned %d", d);
        if (d == 0) {
            const char *p = s;
            char *end;
            double ref = strtod(s, &end);
            FZ_CHECK(*end == 0 && memcmp(&ref, &v, sizeof v) == 0 && isfinite(v),
                     "decimal('%s') = %.17g, strtod %.17g", s, v, ref);
            if (*p == '-') {
                FZ_CHECK(neg, "decimal('%s') accepted a '-'", s);
                p++;
            }
            FZ_CHECK((*p >= '0' && *p <= '9') || *p == '.', "decimal('%s') starts badly", s);
            for (; *p; p++)
                FZ_CHECK(strchr("0123456789.eE+-", *p) != NULL, "decimal('%s') char %d", s, *p);
        } else {
            FZ_CHECK(v == -7.25, "decimal('%s') wrote %.17g when refusing", s, v);
        }
    }
}

static int build_argv(const uint8_t *data, size_t size, char **argv, char *store)
{
    size_t i = 0, o = 0;
    int argc = 0;
    argv[argc++] = strcpy(store, "crpfb-detect");
    o = strlen(store) + 1;
    while (i < size && argc < MAX_ARGS - 1) {
        size_t j = i;
        while (j < size && data[j] != 0) j++;
        if (j > i && data[i] < 0x20) {
            const char *nm = names[data[i] % (sizeof names / sizeof names[0])];
            argv[argc++] = strcpy(store + o, nm);
            o += strlen(nm) + 1;
            i++;
        }
        if (j > i && argc < MAX_ARGS - 1) {
            argv[argc++] = store + o;
            memcpy(store + o, data + i, j - i);
            o += j - i;
            store[o++] = 0;
        } else if (j == i && j < size && argc < MAX_ARGS - 1) {
            argv[argc++] = store + o; /* an empty argument */
            store[o++] = 0;
        }
        i = j + 1;
    }
    argv[argc] = NULL;
    return argc;
}

static void check_accepted(const options *o, int argc, char **argv)
{
    crpfb_config cfg;
    size_t W;
    int i, found = 0;
    options_config(o, &cfg);
    FZ_CHECK(crpfb_config_check(&cfg) == CRPFB_OK, "accepted a configuration the library refuses");
    W = crpfb_window_length(&cfg);
    FZ_CHECK(o->hop <= W, "hop %zu of %zu", o->hop, W);
    FZ_CHECK(o->channel >= -1 && o->channel < (long)CRPFB_STREAM_MAX_CHANNELS, "channel %ld",
             o->channel);
    FZ_CHECK(o->threads >= 1 && o->threads <= CRPFB_MAX_THREADS, "threads %u", o->threads);
    FZ_CHECK(o->calibrate == 0 || (o->calibrate >= 100 && o->calibrate <= OPTIONS_CALIBRATE_MAX),
             "calibrate %zu", o->calibrate);
    FZ_CHECK(o->rate == 0 || o->rate == cfg.sample_rate, "rate %.17g", o->rate);
    FZ_CHECK(isfinite(o->mix), "mix %.17g", o->mix);
    FZ_CHECK(isnan(o->threshold) || isfinite(o->threshold) || o->threshold == HUGE_VAL, "threshold %.17g",
             o->threshold); /* unset, a number, or inf: never detect */
    FZ_CHECK(o->pfa > 0 && o->pfa < 1, "pfa %.17g", o->pfa);
    FZ_CHECK(o->noise_shape >= CRPFB_NOISE_SHAPE_MIN && o->noise_shape <= CRPFB_NOISE_SHAPE_MAX,
             "shape %.17g", o->noise_shape);
    FZ_CHECK(o->normalise >= CRPFB_NORM_NONE && o->normalise <= CRPFB_NORM_FLOOR, "normalise");
    FZ_CHECK(o->format >= FORMAT_AUTO && o->format <= FORMAT_CF32, "format");
    for (i = 1; i < argc; i++)
        if (o->input == argv[i]) found = 1;
    FZ_CHECK(found, "INPUT is no argument");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char store[2][1u << 17];
    char *argv[2][MAX_ARGS + 1];
    char err[2][512];
    options o[2];
    int argc, rc[2], k;
    char *s;
    if (size > 60000) return 0;
    for (k = 0; k < 2; k++) {
        argc = build_argv(data, size, argv[k], store[k]);
        memset(err[k], 'x', sizeof err[k]);
        rc[k] = options_parse(&o[k], argc, argv[k], err[k], sizeof err[k]);
        FZ_CHECK(rc[k] == OPTIONS_OK || rc[k] == OPTIONS_HELP || rc[k] == OPTIONS_BAD ||
                     rc[k] == OPTIONS_VERSION, "rc %d", rc[k]);
        if (rc[k] == OPTIONS_BAD) {
            size_t i, n = strlen(err[k]);
            FZ_CHECK(n > 0, "empty message");
            for (i = 0; i < n; i++)
                FZ_CHECK((unsigned char)err[k][i] >= 0x20 && err[k][i] != 0x7f,
                         "control character in '%s'", err[k]);
        }
        if (rc[k] == OPTIONS_OK) check_accepted(&o[k], argc, argv[k]);
    }
    FZ_CHECK(rc[0] == rc[1] && strcmp(err[0], err[1]) == 0, "second parse: %d '%s' vs %d '%s'",
             rc[0], err[0], rc[1], err[1]);
    /* the number readers on the whole input as one string */
    s = (char *)malloc(size + 1);
    if (s == NULL) return 0;
    memcpy(s, data, size);
    s[size] = 0;
    check_whole(s);
    check_decimal(s);
    free(s);
    return 0;
}
