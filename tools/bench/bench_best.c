/*
 * bench_best.c - the best detector's cost against the paper's bank on the
 * grid evaluation, key=value lines.
 *
 *   bench_best [--speed-only] [--pd-signals N] [--h0 N] [--candidates R] [--keep P] [--cells C] [--levels N] [--evaluation exact|grid]
 *
 * Speed (sim2, one thread, Gaussian noise windows): the best detector
 * (crpfb_config_best_sim2) and the paper's bank on the grid evaluation
 * (crpfb_config_sim2 with CRPFB_EVAL_GRID) timed alternately, in batches of
 * windows long enough for the clock; ms per window are medians over REPS
 * rounds, and best.sim2.vs_grid_bank is the median of the per-round ratios
 * of thread CPU time (what the window cost the core, without the time other
 * processes of a shared machine held it), measured side by side. The exact
 * bank is timed in the same rounds for reference.
 *
 * Detection (a small fixed sample, a few seconds): the best detector's Pd
 * on s1 (b = 0.6) at -12 and -14 dB in CGG(0.5) and in Gaussian noise, the
 * threshold for P_fa = 1e-3 the (1 - P_fa) order statistic of H0_WINDOWS
 * noise-only windows of that noise; PD_SIGNALS signal windows per point
 * (standard error <= 0.5 / sqrt(PD_SIGNALS)).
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
#define BENCH_PROGRAM "bench_best"
#include "bench_detector.h"
#include "bench_signal.h"
#define H0_WINDOWS 4000 /* default of --h0 */
#define H0_MAX 50000
#define PD_SIGNALS 400
#define PFA 1e-3
#define NOISE_SEED 0xbe57ull

enum { DET_BEST, DET_GRID, DET_EXACT, DET_COUNT };

static double ws[DET_COUNT][(1u << 20) / sizeof(double)];
static crpfb_real win[2 * MAX_LEN], sig[2 * MAX_LEN];
static crpfb_real h0[H0_MAX];
static int h0_windows = H0_WINDOWS;

/* overrides of the best preset (--candidates, --evaluation), for comparing variants */
static int opt_candidates = -1, opt_evaluation = -1, opt_cells = -1, opt_levels = -1, opt_keep = -1;

static void best_config(crpfb_config *cfg)
{
    crpfb_config_best_sim2(cfg);
    if (opt_candidates >= 0)
        cfg->followup.candidates = (uint32_t)opt_candidates;
    if (opt_evaluation >= 0)
        cfg->evaluation = opt_evaluation;
    if (opt_cells >= 0)
        cfg->followup.freq_cells = cfg->followup.chirp_cells = (uint32_t)opt_cells;
    if (opt_levels >= 0)
        cfg->followup.levels = (uint32_t)opt_levels;
    if (opt_keep >= 0)
        cfg->followup.keep = (uint32_t)opt_keep;
}

/* seconds per window of det on win (wall clock; thread CPU time into
 * *cpu), from a batch of at least 20 ms */
static double per_window(crpfb_detector *det, size_t n, double *cpu)
{
    crpfb_result res;
    double t0 = now(), c0 = clock_of(CLOCK_THREAD_CPUTIME_ID), t;
    int windows = 0;
    do {
        check(crpfb_process(det, win, n, &res), "process");
        windows++;
        t = now() - t0;
    } while (t < 0.02);
    *cpu = (clock_of(CLOCK_THREAD_CPUTIME_ID) - c0) / windows;
    return t / windows;
}

static void speed(void)
{
    static crpfb_detector det[DET_COUNT];
    static const char *const name[DET_COUNT] = {"best", "grid_bank", "exact_bank"};
    crpfb_config cfg[DET_COUNT];
    double wall[DET_COUNT][REPS], cpu[DET_COUNT][REPS], ratio[REPS], wratio[REPS], unused;
    size_t n;
    int r, d;
    best_config(&cfg[DET_BEST]);
    crpfb_config_sim2(&cfg[DET_GRID]);
    cfg[DET_GRID].evaluation = CRPFB_EVAL_GRID;
    crpfb_config_sim2(&cfg[DET_EXACT]);
    for (d = 0; d < DET_COUNT; d++)
        setup(&det[d], &cfg[d], ws[d], sizeof ws[d]);
    n = crpfb_window_length(&cfg[DET_BEST]);
    check(crpfb_noise_gaussian(7, 0, win, n), "noise");
    for (d = 0; d < DET_COUNT; d++) /* warm up */
        (void)per_window(&det[d], n, &unused);
    for (r = 0; r < REPS; r++) {
        for (d = 0; d < DET_COUNT; d++)
            wall[d][r] = per_window(&det[d], n, &cpu[d][r]);
        ratio[r] = cpu[DET_BEST][r] / cpu[DET_GRID][r];
        wratio[r] = wall[DET_BEST][r] / wall[DET_GRID][r];
    }
    for (d = 0; d < DET_COUNT; d++) {
        printf("%s.sim2.ms_per_window.t1=%.4f\n", name[d], 1e3 * median(wall[d], REPS));
        printf("%s.sim2.cpu_ms_per_window.t1=%.4f\n", name[d], 1e3 * median(cpu[d], REPS));
    }
    printf("best.sim2.vs_grid_bank=%.3f\n", median(ratio, REPS));
    printf("best.sim2.vs_grid_bank.wall=%.3f\n", median(wratio, REPS));
}

/* noise window w of the given shape (1: Gaussian) */
static void noise(double shape, uint32_t w, size_t n)
{
    if (shape == 1.0)
        check(crpfb_noise_gaussian(NOISE_SEED, w, win, n), "noise");
    else
        check(crpfb_noise_cgg(NOISE_SEED, w, shape, win, n), "noise");
}

static void detection(int signals)
{
    static crpfb_detector det;
    static const double shapes[2] = {0.5, 1.0}, snrs[2] = {-12.0, -14.0};
    static const char *const noise_name[2] = {"cgg0.5", "gauss"}, *const snr_name[2] = {"m12db", "m14db"};
    crpfb_config cfg;
    crpfb_result res;
    crpfb_real vt;
    size_t n;
    int e, s;
    uint32_t w;
    double t0 = now();
    best_config(&cfg);
    setup(&det, &cfg, ws[DET_BEST], sizeof ws[DET_BEST]);
    n = crpfb_window_length(&cfg);
    for (e = 0; e < 2; e++) {
        for (w = 0; w < (uint32_t)h0_windows; w++) {
            noise(shapes[e], w, n);
            check(crpfb_process(&det, win, n, &res), "process");
            h0[w] = (crpfb_real)res.metric;
        }
        check(crpfb_threshold_empirical(h0, (size_t)h0_windows, PFA, &vt), "threshold");
        check(crpfb_set_threshold(&det, vt), "set threshold");
        printf("best.sim2.%s.threshold_pfa1e-3=%.4f\n", noise_name[e], (double)vt);
        for (s = 0; s < 2; s++) {
            int hits = 0;
            for (w = 0; w < (uint32_t)signals; w++) {
                bench_s1(sig, w, n, cfg.sample_rate, snrs[s]);
                noise(shapes[e], 1000000u + w, n);
                check(crpfb_noise_add_signal(win, sig, 1.0, n), "signal");
                check(crpfb_process(&det, win, n, &res), "process");
                hits += res.detected;
            }
            printf("best.sim2.%s.pd_%s=%.4f\n", noise_name[e], snr_name[s], (double)hits / signals);
        }
    }
    printf("best.sim2.pd_signals=%d\nbest.sim2.pd_h0_windows=%d\n", signals, h0_windows);
    fprintf(stderr, "bench_best: detection in %.1f s\n", now() - t0);
}

int main(int argc, char **argv)
{
    int speed_only = 0, signals = PD_SIGNALS, i;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--speed-only"))
            speed_only = 1;
        else if (!strcmp(argv[i], "--pd-signals") && i + 1 < argc && atoi(argv[i + 1]) > 0)
            signals = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--h0") && i + 1 < argc && atoi(argv[i + 1]) >= 1000 &&
                 atoi(argv[i + 1]) <= H0_MAX)
            h0_windows = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--cells") && i + 1 < argc)
            opt_cells = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--levels") && i + 1 < argc)
            opt_levels = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--keep") && i + 1 < argc)
            opt_keep = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--candidates") && i + 1 < argc)
            opt_candidates = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--evaluation") && i + 1 < argc) {
            i++;
            opt_evaluation = !strcmp(argv[i], "grid") ? CRPFB_EVAL_GRID : CRPFB_EVAL_EXACT;
        }
        else {
            fprintf(stderr, "usage: bench_best [--speed-only] [--pd-signals N] [--h0 N] [--candidates R] [--keep P] [--cells C] [--levels N] [--evaluation exact|grid]\n");
            return 2;
        }
    }
    speed();
    if (!speed_only)
        detection(signals);
    return 0;
}
