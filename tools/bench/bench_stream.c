/*
 * bench_stream.c - speed of the stream layer, printed as key=value lines.
 *
 *   stream.sim2.realtime_factor.t1   seconds of signal per second of CPU, one
 *                                    channel at sim2 with a quarter-window hop
 *                                    (4 windows per second of signal)
 *   channels64.ms_per_window.t1/t2   one window of 64 channels, 1 and 2 threads
 *   channels64.speedup.t2            median of t1/t2 ratios measured side by side
 *   stream.sim2.channel_windows_per_s.t1/t2, stream.sim2.realtime_channels.t1/t2
 *                                    channel-windows per second, and the channels
 *                                    kept in real time at the quarter-window hop
 *
 * Noise windows from crpfb_noise_gaussian; medians of REPS runs. The
 * machine's load average is printed with them: the 2-thread figure is wall
 * time and means nothing while other processes hold the cores.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "crpfb/crpfb.h"
#include "crpfb/crpfb_noise.h"
#include "crpfb/crpfb_stream.h"

#include "bench_common.h"

#define REPS 11
#define CHANNELS 64
#define SECONDS 16 /* of signal per single-channel run */

static void check(const char *what, crpfb_status st)
{
    if (st != CRPFB_OK) {
        fprintf(stderr, "bench_stream: %s: %s\n", what, crpfb_status_str(st));
        exit(1);
    }
}

static int count_window(void *ctx, const crpfb_window_result *w)
{
    (void)w;
    ++*(long *)ctx;
    return 0;
}

typedef struct bench_stream {
    crpfb_stream s;
    void *ws;
    long windows;
} bench_stream;

static void open_stream(bench_stream *b, const crpfb_config *cfg, uint32_t channels,
                        unsigned threads)
{
    crpfb_stream_config sc;
    size_t bytes;
    crpfb_stream_config_default(&sc, cfg); /* quarter-window hop, noise floor */
    sc.channels = channels;
    sc.threads = threads;
    sc.threshold = 40.7;
    bytes = crpfb_stream_workspace_size(cfg, &sc);
    b->ws = NULL;
    if (bytes == 0 || posix_memalign(&b->ws, 64, bytes) != 0)
        check("workspace", CRPFB_E_WORKSPACE_SMALL);
    b->windows = 0;
    check("init", crpfb_stream_init(&b->s, cfg, &sc, b->ws, bytes, count_window, &b->windows));
}

/* Push n samples of every channel in chunks of 4096. */
static void push(bench_stream *b, crpfb_real *const *z, uint32_t channels, size_t n)
{
    const crpfb_real *p[CHANNELS];
    size_t done = 0;
    uint32_t c;
    while (done < n) {
        size_t m = n - done < 4096 ? n - done : 4096;
        for (c = 0; c < channels; c++)
            p[c] = z[c] + 2 * done;
        check("push", crpfb_stream_push(&b->s, p, m, NULL));
        done += m;
    }
}

int main(void)
{
    crpfb_config cfg;
    const size_t W = 512, hop = 128;
    const size_t n1 = (size_t)SECONDS * 512;
    const size_t nch = 4 * hop; /* 4 windows per push once the stream runs */
    crpfb_real *one, *chan[CHANNELS];
    double rt[REPS], t1[REPS], t2[REPS], ratio[REPS];
    bench_stream b1, bc1, bc2;
    uint32_t c;
    int r;

    crpfb_config_sim2(&cfg);
    one = malloc(2 * n1 * sizeof *one);
    if (one == NULL)
        return 1;
    for (c = 0; c < n1 / W; c++)
        crpfb_noise_gaussian(11, c, one + 2 * c * W, W);
    for (c = 0; c < CHANNELS; c++) {
        chan[c] = malloc(2 * 4 * W * sizeof(crpfb_real));
        if (chan[c] == NULL)
            return 1;
        crpfb_noise_gaussian(100 + c, 0, chan[c], 4 * W);
    }

    open_stream(&b1, &cfg, 1, 1);
    open_stream(&bc1, &cfg, CHANNELS, 1);
    open_stream(&bc2, &cfg, CHANNELS, CRPFB_MAX_THREADS >= 2 ? 2 : 1);
    push(&bc1, chan, CHANNELS, nch); /* warm up (and start the thread pool) */
    push(&bc2, chan, CHANNELS, nch);

    for (r = 0; r < REPS; r++) {
        double c0 = clock_of(CLOCK_PROCESS_CPUTIME_ID), w0, w1;
        push(&b1, &one, 1, n1);
        rt[r] = (double)SECONDS / (clock_of(CLOCK_PROCESS_CPUTIME_ID) - c0);
        /* 64 channels on 1 and 2 threads, side by side */
        long k1 = bc1.windows, k2 = bc2.windows;
        w0 = clock_of(CLOCK_MONOTONIC);
        push(&bc1, chan, CHANNELS, nch);
        w1 = clock_of(CLOCK_MONOTONIC);
        t1[r] = (w1 - w0) / ((double)(bc1.windows - k1) / CHANNELS);
        push(&bc2, chan, CHANNELS, nch);
        t2[r] = (clock_of(CLOCK_MONOTONIC) - w1) / ((double)(bc2.windows - k2) / CHANNELS);
        ratio[r] = t1[r] / t2[r];
    }
    {
        double m1 = median(t1, REPS), m2 = median(t2, REPS);
        FILE *f = fopen("/proc/loadavg", "r");
        double load = -1;
        if (f != NULL) {
            if (fscanf(f, "%lf", &load) != 1)
                load = -1;
            fclose(f);
        }
        printf("machine.load_average=%.2f\n", load);
        printf("stream.sim2.hop=%zu\n", hop);
        printf("stream.sim2.realtime_factor.t1=%.1f\n", median(rt, REPS));
        printf("channels64.ms_per_window.t1=%.3f\n", 1e3 * m1);
        printf("channels64.ms_per_window.t2=%.3f\n", 1e3 * m2);
        printf("channels64.speedup.t2=%.3f\n", median(ratio, REPS));
        printf("stream.sim2.channel_windows_per_s.t1=%.0f\n", CHANNELS / m1);
        printf("stream.sim2.channel_windows_per_s.t2=%.0f\n", CHANNELS / m2);
        printf("stream.sim2.realtime_channels.t1=%.0f\n", CHANNELS / m1 / 4);
        printf("stream.sim2.realtime_channels.t2=%.0f\n", CHANNELS / m2 / 4);
    }
    free(one);
    for (c = 0; c < CHANNELS; c++)
        free(chan[c]);
    free(b1.ws);
    free(bc1.ws);
    free(bc2.ws);
    return 0;
}
