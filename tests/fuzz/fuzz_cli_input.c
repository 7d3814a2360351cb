/*
 * fuzz_cli_input.c - libFuzzer target for crpfb-detect's input readers
 * (tools/cli/input.c): SigMF metadata (cJSON) and data, WAV through
 * libsndfile, raw cf32 from a file and from standard input.
 *
 * The first byte picks what the rest becomes, written to files in a fresh
 * temporary folder (under /dev/shm or /tmp, removed after each input):
 *   0: SigMF, metadata and data as given (2 bytes of metadata length)
 *   1: SigMF, metadata built from fields picked by the bytes (datatypes,
 *      sample rates such as 1e999 or "512", channel counts), then data
 *   2: a WAV file as given
 *   3: a WAV file with a header built from fields (format tag, channels,
 *      rate, bits, chunk sizes), then data
 *   4: raw cf32 file; 5: raw cf32 on standard input (frames in pieces)
 * and the next bytes the read sizes.
 *
 * Properties (a violation aborts):
 *   - input_open returns 0 or -1; -1 leaves one non-empty line in err;
 *   - an open input has 1..65536 channels, a rate that is 0 (raw) or
 *     positive and finite, the datatype cf32_le or ci16_le;
 *   - reads return -1..n frames; -1 leaves one line; for SigMF data and raw
 *     files every frame is read and equals the bytes decoded here
 *     (cf32 bit for bit, ci16 as v / 32768); on standard input a
 *     trailing partial frame, and only that, is refused as truncated;
 *   - audio: channels and rate as libsndfile reports them, samples equal to
 *     libsndfile's own whole-file read, imaginary parts 0;
 *   - input_close after any outcome (ASan: nothing leaks or is freed twice).
 */
#include <fcntl.h>
#include <unistd.h>

#include "fuzz_common.h"
#include "input.h"

static char dir[256], meta_path[300], data_path[300], wav_path[300], raw_path[300];

static void cleanup(void)
{
    unlink(meta_path);
    unlink(data_path);
    unlink(wav_path);
    unlink(raw_path);
    rmdir(dir);
}

/* A fresh folder per input, removed after it: nothing is left behind when
 * the run is stopped. */
static void make_dir(void)
{
    const char *base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    snprintf(dir, sizeof dir, "%s/fuzz_cli_input.XXXXXX", base);
    FZ_CHECK(mkdtemp(dir) != NULL, "mkdtemp in %s", base);
    snprintf(meta_path, sizeof meta_path, "%s/r.sigmf-meta", dir);
    snprintf(data_path, sizeof data_path, "%s/r.sigmf-data", dir);
    snprintf(wav_path, sizeof wav_path, "%s/r.wav", dir);
    snprintf(raw_path, sizeof raw_path, "%s/r.cf32", dir);
}

static void put_file(const char *path, const void *p, size_t n)
{
    FILE *f = fopen(path, "wb");
    FZ_CHECK(f != NULL, "cannot write %s", path);
    FZ_CHECK(n == 0 || fwrite(p, 1, n, f) == n, "short write");
    fclose(f);
}

static void one_line(const char *err, const char *what)
{
    size_t n = strlen(err), i;
    FZ_CHECK(n > 0, "%s: empty message", what);
    for (i = 0; i < n; i++)
        FZ_CHECK(err[i] != '\n' && err[i] != '\r', "%s: message of more than one line: '%s'", what,
                 err);
}

/* Metadata from fields picked by the bytes. */
static size_t build_meta(fz_reader *r, char *out, size_t cap)
{
    static const char *types[] = {"cf32_le", "ci16_le", "ri8", "cf32_be", "", "cf32_le\\n",
                                  "ci16_le\\u0000x", "a\\nb\\rc"};
    static const char *rates[] = {"512", "1e999", "-1e999", "0", "-0", "NaN", "null", "\"512\"",
                                  "1e-320", "5e-324", "1.7976931348623157e308", "true", "[1]",
                                  "300000", "1e308"};
    static const char *chans[] = {"1", "2", "3", "65536", "65537", "1.5", "0", "-1", "1e999",
                                  "\"2\"", "4294967297", "1e-300"};
    uint8_t a = fz_u8(r), b = fz_u8(r), c = fz_u8(r);
    char rate[64], ch[32];
    size_t n;
    if ((b & 0x80u) != 0)
        snprintf(rate, sizeof rate, "%.17g", fz_interesting_double(fz_u8(r)));
    else
        snprintf(rate, sizeof rate, "%s", rates[b % (sizeof rates / sizeof rates[0])]);
    if (c & 0x40u)
        snprintf(ch, sizeof ch, "%u", (unsigned)(c & 0x3fu));
    else
        snprintf(ch, sizeof ch, "%s", chans[c % (sizeof chans / sizeof chans[0])]);
    n = (size_t)snprintf(out, cap,
                         "{\"global\": {\"core:datatype\": \"%s\"%s%s%s%s, \"core:version\": "
                         "\"1.0.0\"}, \"captures\": [{\"core:sample_start\": 0}], "
                         "\"annotations\": []}",
                         types[a % (sizeof types / sizeof types[0])],
                         (a & 0x10u) ? "" : ", \"core:sample_rate\": ", (a & 0x10u) ? "" : rate,
                         (a & 0x20u) ? ", \"core:num_channels\": " : "", (a & 0x20u) ? ch : "");
    return n < cap ? n : cap - 1;
}

static void le16(uint8_t *p, unsigned v) { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); }
static void le32(uint8_t *p, uint32_t v) { le16(p, v & 0xffffu); le16(p + 2, v >> 16); }

/* A WAV header from fields, then the data. */
static size_t build_wav(fz_reader *r, uint8_t *out, size_t cap)
{
    static const unsigned tags[] = {1, 3, 0xfffe, 2, 6, 7, 0};
    static const unsigned bits[] = {16, 8, 24, 32, 64, 0, 12};
    static const uint32_t rates[] = {512, 300000, 44100, 1, 0, 0x7fffffffu, 0xffffffffu};
    uint8_t a = fz_u8(r), b = fz_u8(r);
    unsigned tag = tags[a % 7u], nb = bits[(a >> 3) % 7u], ch = 1u + (b & 3u);
    uint32_t rate = rates[(b >> 2) % 7u];
    size_t data = r->n < cap - 44 ? r->n : cap - 44;
    if (b & 0x80u) ch = fz_u8(r);
    memcpy(out, "RIFF", 4);
    le32(out + 4, (uint32_t)(36 + data));
    memcpy(out + 8, "WAVEfmt ", 8);
    le32(out + 16, 16);
    le16(out + 20, tag);
    le16(out + 22, ch);
    le32(out + 24, rate);
    le32(out + 28, rate * ch * (nb / 8u));
    le16(out + 32, ch * (nb / 8u));
    le16(out + 34, nb);
    memcpy(out + 36, "data", 4);
    data = r->n < cap - 44 ? r->n : cap - 44;
    le32(out + 40, (b & 0x40u) ? 0xffffffffu : (uint32_t)data);
    memcpy(out + 44, r->p, data);
    return 44 + data;
}

static void check_audio(input *in, const float *got, size_t frames)
{
    SF_INFO info;
    SNDFILE *f;
    float *ref;
    size_t i;
    memset(&info, 0, sizeof info);
    f = sf_open(in->path, SFM_READ, &info);
    FZ_CHECK(f != NULL, "libsndfile opens the file a second time");
    FZ_CHECK((unsigned)info.channels == in->channels && (double)info.samplerate == in->rate,
             "channels %u rate %g vs %d %d", in->channels, in->rate, info.channels, info.samplerate);
    ref = (float *)malloc((frames + 1) * in->channels * sizeof(float));
    FZ_CHECK(ref != NULL, "memory");
    FZ_CHECK(sf_readf_float(f, ref, (sf_count_t)frames + 1) == (sf_count_t)frames,
             "libsndfile reads a different number of frames than %zu", frames);
    for (i = 0; i < frames * in->channels; i++)
        FZ_CHECK(memcmp(&got[2 * i], &ref[i], sizeof(float)) == 0 && got[2 * i + 1] == 0.0f,
                 "audio sample %zu: %g%+gi vs %g", i, got[2 * i], got[2 * i + 1], ref[i]);
    free(ref);
    sf_close(f);
}

/* Frames of the raw bytes as the reader must give them. */
static void check_raw(const input *in, const uint8_t *bytes, const float *got, size_t frames)
{
    size_t i;
    for (i = 0; i < frames * in->channels; i++) {
        float ref[2];
        if (in->type == SAMPLE_CI16) {
            int16_t v[2];
            memcpy(v, bytes + 4 * i, 4);
            ref[0] = (float)v[0] / 32768.0f;
            ref[1] = (float)v[1] / 32768.0f;
        } else {
            memcpy(ref, bytes + 8 * i, 8);
        }
        FZ_CHECK(memcmp(ref, &got[2 * i], sizeof ref) == 0, "sample %zu differs", i);
    }
}

static void run_one(const uint8_t *data, size_t size)
{
    static uint8_t buf[1u << 17];
    static char meta[4096];
    fz_reader r = {data, size};
    const uint8_t *bytes = NULL; /* the samples' bytes (SigMF data, raw) */
    size_t nbytes = 0, total = 0, fb, cap = 0;
    float *out = NULL, *all = NULL;
    uint8_t mode, sizes;
    const char *path;
    char err[8192];
    input in;
    int rc, use_stdin = 0;
    long got = 0;

    mode = fz_u8(&r);
    sizes = fz_u8(&r);
    switch (mode % 6u) {
    case 0: {
        size_t m = ((size_t)fz_u8(&r) | (size_t)fz_u8(&r) << 8) % 4096u;
        if (m > r.n) m = r.n;
        put_file(meta_path, r.p, m);
        r.p += m;
        r.n -= m;
        bytes = r.p;
        nbytes = r.n;
        if (!(mode & 0x10u)) put_file(data_path, bytes, nbytes);
        path = (mode & 0x08u) ? data_path : meta_path;
        break;
    }
    case 1: {
        size_t m = build_meta(&r, meta, sizeof meta);
        put_file(meta_path, meta, m);
        bytes = r.p;
        nbytes = r.n;
        if (!(mode & 0x10u)) put_file(data_path, bytes, nbytes);
        path = (mode & 0x08u) ? data_path : meta_path;
        break;
    }
    case 2:
        put_file(wav_path, r.p, r.n);
        path = wav_path;
        break;
    case 3:
        put_file(wav_path, buf, build_wav(&r, buf, sizeof buf));
        path = wav_path;
        break;
    default:
        bytes = r.p;
        nbytes = r.n;
        put_file(raw_path, bytes, nbytes);
        path = raw_path;
        if (mode % 6u == 5u) {
            FZ_CHECK(freopen(raw_path, "rb", stdin) != NULL, "stdin");
            path = "-";
            use_stdin = 1;
        }
        break;
    }

    memset(err, 0, sizeof err);
    rc = input_open(&in, path, FORMAT_AUTO, err, sizeof err);
    FZ_CHECK(rc == 0 || rc == -1, "input_open returned %d", rc);
    if (rc != 0) {
        one_line(err, "input_open");
        input_close(&in);
        return;
    }
    FZ_CHECK(in.channels >= 1 && in.channels <= 65536, "channels %u", in.channels);
    FZ_CHECK(in.rate == 0 || (isfinite(in.rate) && in.rate > 0), "rate %.17g", in.rate);
    FZ_CHECK(in.datatype != NULL && (strcmp(in.datatype, "cf32_le") == 0 ||
                                     strcmp(in.datatype, "ci16_le") == 0), "datatype");
    fb = (in.type == SAMPLE_CI16 ? 4u : 8u) * in.channels;
    if (in.type != SAMPLE_REAL)
        FZ_CHECK(nbytes % fb == 0 || use_stdin, "opened %zu bytes of %zu-byte frames", nbytes, fb);
    for (;;) {
        size_t n = 1u + (size_t)(sizes = (uint8_t)(sizes * 73u + 41u)) % 300u;
        float *grow;
        /* exactly the 2 n channels floats input_read may use */
        free(out);
        out = (float *)malloc(2 * n * in.channels * sizeof(float));
        FZ_CHECK(out != NULL, "memory");
        got = input_read(&in, out, n, err, sizeof err);
        FZ_CHECK(got >= -1 && got <= (long)n, "read %ld of %zu", got, n);
        if (got <= 0) break;
        if (total + (size_t)got > cap) {
            cap = 2 * (total + (size_t)got);
            grow = (float *)realloc(all, cap * 2 * in.channels * sizeof(float));
            FZ_CHECK(grow != NULL, "memory");
            all = grow;
        }
        memcpy(all + 2 * total * in.channels, out, (size_t)got * 2 * in.channels * sizeof(float));
        total += (size_t)got;
        FZ_CHECK(total <= 1u << 20, "%zu frames from %zu bytes", total, size);
    }
    if (got < 0) one_line(err, "input_read");
    if (in.type == SAMPLE_REAL) {
        FZ_CHECK(in.format == FORMAT_AUDIO, "real samples from a raw input");
        if (got == 0) check_audio(&in, all, total);
    } else {
        FZ_CHECK(total == nbytes / fb, "%zu frames of %zu bytes", total, nbytes);
        FZ_CHECK((got < 0) == (nbytes % fb != 0), "read ended %ld with %zu bytes of %zu-byte "
                 "frames", got, nbytes, fb);
        check_raw(&in, bytes, all, total);
    }
    free(out);
    free(all);
    input_close(&in);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 60000) return 0;
    make_dir();
    run_one(data, size);
    cleanup();
    return 0;
}
