/*
 * bench.c - speed of the detector, printed as key=value lines.
 *
 * Times crpfb_process on noise windows of the paper's three settings (medians
 * of repeated runs), on 1 and 2 threads, and a register-resident FMA loop
 * built with the same flags as the peak to compare against. The ratios
 * (fraction of peak, 2-thread speedup) are medians of ratios of measurements
 * taken side by side. Flop model: 20
 * flop per filter-sample (the LFM kernel: 8 for the complex multiply-add, 6 +
 * 6 for the two phase recurrences).
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "crpfb/crpfb.h"
#include "crpfb/crpfb_noise.h"

#include "bench_common.h"

#define REPS 21
#define MAX_LEN 4096

static double ws[(1u << 20) / sizeof(double)]; /* 1 MiB, enough for every setting below */
static crpfb_real win[2 * MAX_LEN];

static void die(const char *what, crpfb_status st)
{
    fprintf(stderr, "bench: %s: %s\n", what, crpfb_status_str(st));
    exit(1);
}

/* A detector set up for timing: cfg on `threads` threads, warmed up. */
typedef struct timed {
    crpfb_detector det;
    size_t n;
} timed;

static void timed_init(timed *t, const crpfb_config *cfg, unsigned threads, double *ws_)
{
    crpfb_result res;
    crpfb_status st;
    t->n = crpfb_window_length(cfg);
    if (crpfb_workspace_size(cfg) > sizeof ws / 2 || t->n > MAX_LEN)
        die("setting too large for the bench buffers", CRPFB_E_ARGUMENT);
    if ((st = crpfb_init(&t->det, cfg, ws_, sizeof ws / 2, NULL)) != CRPFB_OK)
        die("init", st);
    if ((st = crpfb_set_threads(&t->det, threads)) != CRPFB_OK)
        die("threads", st);
    crpfb_noise_gaussian(7, 0, win, t->n);
    crpfb_process(&t->det, win, t->n, &res); /* warm up */
}

/* seconds per window, from a batch long enough for the clock */
static double timed_once(timed *t)
{
    crpfb_result res;
    double t0 = now();
    int windows = 0;
    do {
        crpfb_process(&t->det, win, t->n, &res);
        windows++;
    } while (now() - t0 < 0.02);
    return (now() - t0) / windows;
}

/* median seconds per window of cfg on `threads` threads */
static double time_window(const crpfb_config *cfg, unsigned threads)
{
    static timed t;
    double v[REPS];
    int r;
    timed_init(&t, cfg, threads, ws);
    for (r = 0; r < REPS; r++)
        v[r] = timed_once(&t);
    return median(v, REPS);
}

/* Peak: independent FMA chains held in registers, widest vector the flags allow. */
#if defined(__AVX512F__)
#define VBYTES 64
#elif defined(__AVX__)
#define VBYTES 32
#else
#define VBYTES 16
#endif
typedef float vf __attribute__((vector_size(VBYTES)));
#define CHAINS 16

static double peak_once(void)
{
    static volatile float sink;
    vf acc[CHAINS], x, y;
    long it, iters = 400000;
    int c, j;
    double t0, dt;
    for (j = 0; j < (int)(VBYTES / sizeof(float)); j++) {
        x[j] = 0.999999f;
        y[j] = 1e-7f * (float)j;
    }
    for (c = 0; c < CHAINS; c++)
        acc[c] = x * (float)(c + 1);
    t0 = now();
    for (it = 0; it < iters; it++)
        for (c = 0; c < CHAINS; c++)
            acc[c] = acc[c] * x + y;
    dt = now() - t0;
    for (c = 0; c < CHAINS; c++)
        sink += acc[c][0];
    return 2.0 * (VBYTES / sizeof(float)) * CHAINS * (double)iters / dt * 1e-9;
}

static double flops_per_window(const crpfb_config *c)
{
    return 20.0 * c->filters * c->particles * (double)crpfb_window_length(c);
}

/* `bench --sim2 R`: median ms per sim2 window over R batches on one thread,
 * one line (the default-build comparison runs two builds of this program in
 * turn: tools/bench/default_vs_native.py). */
static int sim2_only(int reps)
{
    static timed t;
    static double v[101];
    crpfb_config s2;
    int r;
    if (reps < 1 || reps > 101)
        reps = 5;
    crpfb_config_sim2(&s2);
    timed_init(&t, &s2, 1, ws);
    for (r = 0; r < reps; r++)
        v[r] = timed_once(&t);
    printf("%.6f %s\n", median(v, reps) * 1e3, crpfb_kernel_name(crpfb_get_kernel(&t.det)));
    return 0;
}

/* Noise scaled into the subnormal range against unit noise, interleaved:
 * the worst case a real-time loop sees must not be set by the data. */
static double subnormal_ratio(const crpfb_config *s2)
{
    static timed t;
    static crpfb_real tiny[2 * MAX_LEN], unit[2 * MAX_LEN];
    double v[REPS];
    size_t i;
    int r;
    timed_init(&t, s2, 1, ws);
    crpfb_noise_gaussian(11, 0, unit, t.n);
    for (i = 0; i < 2 * t.n; i++)
        tiny[i] = unit[i] * (crpfb_real)1e-20 * (crpfb_real)1e-20; /* ~1e-40 */
    for (r = 0; r < REPS; r++) {
        double a, b;
        memcpy(win, tiny, 2 * t.n * sizeof *win);
        a = timed_once(&t);
        memcpy(win, unit, 2 * t.n * sizeof *win);
        b = timed_once(&t);
        v[r] = a / b;
    }
    return median(v, REPS);
}

int main(int argc, char **argv)
{
    static timed a, b;
    crpfb_config s1, s2, s3, crpf;
    double t1, t3, tc, peak[REPS], g1[REPS], g2[REPS], frac[REPS], speed[REPS];
    double fl;
    int r;
    if (argc == 3 && strcmp(argv[1], "--sim2") == 0)
        return sim2_only(atoi(argv[2]));
    crpfb_config_sim1(&s1);
    crpfb_config_sim2(&s2);
    crpfb_config_sim3(&s3);
    crpfb_config_sim2(&crpf); /* the CRPF-detector: one filter of 400 particles */
    crpf.filters = 1;
    crpf.particles = 400;
    crpf.prior = CRPFB_PRIOR_FULL;

    t1 = time_window(&s1, 1);
    t3 = time_window(&s3, 1);
    tc = time_window(&crpf, 1);

    /* sim2 on 1 and 2 threads and the peak loop, interleaved rep by rep so
     * that the ratios compare measurements taken moments apart on a shared
     * machine; the figures are medians over the reps */
    fl = flops_per_window(&s2);
    timed_init(&a, &s2, 1, ws);
    timed_init(&b, &s2, CRPFB_MAX_THREADS >= 2 ? 2u : 1u, ws + sizeof ws / sizeof ws[0] / 2);
    for (r = 0; r < REPS; r++) {
        peak[r] = peak_once();
        g1[r] = timed_once(&a);
        g2[r] = timed_once(&b);
        frac[r] = fl / g1[r] * 1e-9 / peak[r];
        speed[r] = g1[r] / g2[r];
    }

    printf("sim1.ms_per_window.t1=%.4f\n", t1 * 1e3);
    printf("sim2.ms_per_window.t1=%.4f\n", median(g1, REPS) * 1e3);
    printf("sim3.ms_per_window.t1=%.4f\n", t3 * 1e3);
    printf("sim2.ms_per_window.t2=%.4f\n", median(g2, REPS) * 1e3);
    printf("sim2.speedup.t2=%.3f\n", median(speed, REPS));
    printf("sim2.us_per_crpf.t1=%.4f\n", median(g1, REPS) / s2.filters * 1e6);
    printf("crpf_detector.sim2.ms_per_window.t1=%.4f\n", tc * 1e3);
    printf("peak_gflops=%.2f\n", median(peak, REPS));
    printf("sim2.gflops.t1=%.2f\n", fl / median(g1, REPS) * 1e-9);
    printf("sim2.fraction_of_peak.t1=%.3f\n", median(frac, REPS));
    printf("sim2.workspace_bytes=%lu\n", (unsigned long)crpfb_workspace_size(&s2));
    printf("sim2.subnormal_vs_normal=%.3f\n", subnormal_ratio(&s2));
    printf("kernel=%s\n", crpfb_kernel_name(crpfb_get_kernel(&a.det)));
    return 0;
}
