/*
 * bench_grid.c - the grid evaluation against the exact one, key=value lines.
 *
 *   bench_grid [--label NAME] [--speed-only]
 *
 * Speed: crpfb_process on noise windows of sim1/2/3, exact and grid timed
 * alternately (batches of windows long enough for the clock), one thread;
 * ms per window are medians over REPS rounds, the ratio grid / exact is the
 * median of the per-round ratios (measured side by side). With --label the
 * keys carry the build's name (e.g. sim2.grid.ms_per_window.t1.default).
 * The same windows' thread CPU time (cpu_ms_per_window: what the window
 * cost the core, without the time other processes of a shared machine held
 * it) is printed beside the wall-clock time.
 *
 * Detection (sim2, s1 with b = 0.6 at -12 dB in CGG(0.5) noise): thresholds
 * for P_fa = 1e-3 from the (1 - P_fa) order statistic of 10^4 noise-only
 * windows, each evaluation its own; Pd over 2,000 signal windows (the same
 * windows for both); sim2.grid.pd_loss_m12db = Pd exact - Pd grid.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "crpfb/crpfb.h"
#include "crpfb/crpfb_noise.h"
#include "crpfb/crpfb_threshold.h"

#include "bench_common.h"

#define REPS 15
#define MAX_LEN 1024
#define BENCH_PROGRAM "bench_grid"
#include "bench_detector.h"
#include "bench_signal.h"
#define H0_WINDOWS 10000
#define H1_WINDOWS 2000
#define PFA 1e-3
#define SNR_DB -12.0
#define SHAPE 0.5
#define NOISE_SEED 0xb3ac4ull

static double ws_exact[(1u << 19) / sizeof(double)];
static double ws_grid[(1u << 19) / sizeof(double)];
static crpfb_real win[2 * MAX_LEN], sig[2 * MAX_LEN];
static crpfb_real h0[2][H0_WINDOWS];

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* seconds per window of det on win (wall clock; thread CPU time into
 * *cpu), from a batch of at least 20 ms */
static double per_window(crpfb_detector *det, size_t n, double *cpu)
{
    crpfb_result res;
    double t0 = now(), c0 = cpu_now(), t;
    int windows = 0;
    do {
        check(crpfb_process(det, win, n, &res), "process");
        windows++;
        t = now() - t0;
    } while (t < 0.02);
    *cpu = (cpu_now() - c0) / windows;
    return t / windows;
}

static void speed(const char *name, void (*preset)(crpfb_config *), const char *label)
{
    static crpfb_detector de, dg;
    crpfb_config ce, cg;
    double te[REPS], tg[REPS], ratio[REPS], cpu_e[REPS], cpu_g[REPS], cratio[REPS], unused;
    size_t n;
    int r;
    preset(&ce);
    cg = ce;
    cg.evaluation = CRPFB_EVAL_GRID;
    setup(&de, &ce, ws_exact, sizeof ws_exact);
    setup(&dg, &cg, ws_grid, sizeof ws_grid);
    n = crpfb_window_length(&ce);
    check(crpfb_noise_gaussian(7, 0, win, n), "noise");
    (void)per_window(&de, n, &unused); /* warm up */
    (void)per_window(&dg, n, &unused);
    for (r = 0; r < REPS; r++) {
        te[r] = per_window(&de, n, &cpu_e[r]);
        tg[r] = per_window(&dg, n, &cpu_g[r]);
        ratio[r] = tg[r] / te[r];
        cratio[r] = cpu_g[r] / cpu_e[r];
    }
    printf("%s.grid.ms_per_window.t1%s=%.4f\n", name, label, 1e3 * median(tg, REPS));
    printf("%s.exact.ms_per_window.t1%s=%.4f\n", name, label, 1e3 * median(te, REPS));
    printf("%s.grid_vs_exact.t1%s=%.3f\n", name, label, median(ratio, REPS));
    printf("%s.grid.cpu_ms_per_window.t1%s=%.4f\n", name, label, 1e3 * median(cpu_g, REPS));
    printf("%s.exact.cpu_ms_per_window.t1%s=%.4f\n", name, label, 1e3 * median(cpu_e, REPS));
    printf("%s.grid_vs_exact.cpu.t1%s=%.3f\n", name, label, median(cratio, REPS));
}

static void detection(void)
{
    static crpfb_detector det[2];
    crpfb_config cfg[2];
    crpfb_real vt[2];
    crpfb_result res;
    int hits[2] = {0, 0}, only[2] = {0, 0}, e;
    size_t n;
    uint32_t w;
    double t0 = now();
    crpfb_config_sim2(&cfg[0]);
    cfg[1] = cfg[0];
    cfg[1].evaluation = CRPFB_EVAL_GRID;
    setup(&det[0], &cfg[0], ws_exact, sizeof ws_exact);
    setup(&det[1], &cfg[1], ws_grid, sizeof ws_grid);
    n = crpfb_window_length(&cfg[0]);
    for (w = 0; w < H0_WINDOWS; w++) {
        check(crpfb_noise_cgg(NOISE_SEED, w, SHAPE, win, n), "noise");
        for (e = 0; e < 2; e++) {
            check(crpfb_process(&det[e], win, n, &res), "process");
            h0[e][w] = (crpfb_real)res.metric;
        }
    }
    for (e = 0; e < 2; e++) {
        check(crpfb_threshold_empirical(h0[e], H0_WINDOWS, PFA, &vt[e]), "threshold");
        check(crpfb_set_threshold(&det[e], vt[e]), "set threshold");
    }
    for (w = 0; w < H1_WINDOWS; w++) {
        int d[2];
        bench_s1(sig, w, n, cfg[0].sample_rate, SNR_DB);
        check(crpfb_noise_cgg(NOISE_SEED, 1000000u + w, SHAPE, win, n), "noise");
        check(crpfb_noise_add_signal(win, sig, 1.0, n), "signal");
        for (e = 0; e < 2; e++) {
            check(crpfb_process(&det[e], win, n, &res), "process");
            d[e] = res.detected;
            hits[e] += d[e];
        }
        only[0] += d[0] && !d[1];
        only[1] += d[1] && !d[0];
    }
    printf("sim2.exact.threshold_pfa1e-3=%.4f\n", (double)vt[0]);
    printf("sim2.grid.threshold_pfa1e-3=%.4f\n", (double)vt[1]);
    printf("sim2.exact.pd_m12db=%.4f\n", (double)hits[0] / H1_WINDOWS);
    printf("sim2.grid.pd_m12db=%.4f\n", (double)hits[1] / H1_WINDOWS);
    printf("sim2.grid.pd_loss_m12db=%.4f\n", (double)(hits[0] - hits[1]) / H1_WINDOWS);
    /* the windows only one of the two detects (the loss's paired spread) */
    printf("sim2.grid.pd_only_exact=%d\nsim2.grid.pd_only_grid=%d\n", only[0], only[1]);
    printf("sim2.grid.pd_windows=%d\nsim2.grid.pd_h0_windows=%d\n", H1_WINDOWS, H0_WINDOWS);
    fprintf(stderr, "bench_grid: detection in %.1f s\n", now() - t0);
}

int main(int argc, char **argv)
{
    const char *label = "";
    char suffix[64] = "";
    int speed_only = 0, i;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--label") && i + 1 < argc)
            label = argv[++i];
        else if (!strcmp(argv[i], "--speed-only"))
            speed_only = 1;
        else {
            fprintf(stderr, "usage: bench_grid [--label NAME] [--speed-only]\n");
            return 2;
        }
    }
    if (*label)
        snprintf(suffix, sizeof suffix, ".%s", label);
    speed("sim2", crpfb_config_sim2, suffix);
    speed("sim1", crpfb_config_sim1, suffix);
    speed("sim3", crpfb_config_sim3, suffix);
    if (!speed_only)
        detection();
    return 0;
}
