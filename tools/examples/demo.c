/*
 * demo.c - detect a weak chirp at -11 dB per sample in heavy-tailed noise.
 *
 * The paper's sim2 setting: s1 (a cubic-phase chirp with amplitude ripple
 * b = 0.6) over T = 1 s at 512 Hz, 16 subintervals of 32 samples, in
 * circular complex generalized Gaussian noise of shape 0.5. The threshold
 * for P_fa = 1e-3 comes from the library's precomputed table (10^5
 * noise-only windows; the GEV value is shown beside it); without a table
 * entry it is calibrated here from noise-only windows. Then one window with
 * the signal and one without are processed. All memory is static.
 *
 * The bank is evaluated on the power-map grid (CRPFB_EVAL_GRID): about a
 * fifth of the exact evaluation's time at the same detection probability
 * (sim2 at -12 dB: Pd 0.706 against 0.712, make bench-grid). Its workspace
 * is larger than CRPFB_WORKSPACE_BYTES (which counts the exact evaluation
 * only), so the static buffer has a bound checked against
 * crpfb_workspace_size.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "crpfb/crpfb.h"
#include "crpfb/crpfb_noise.h"
#include "crpfb/crpfb_threshold.h"

#define M 2000
#define N 1
#define K 16
#define L 32
#define LEN (K * L)
#define CAL_WINDOWS 2000
#define PFA 1e-3
#define SNR_DB -11.0
#define NOISE_SHAPE 0.5

#define WS_BOUND (256u * 1024u)
static double ws[WS_BOUND / sizeof(double)];
static crpfb_real window[2 * LEN], signal[2 * LEN], if_true[LEN], if_est[LEN];
static double h0[CAL_WINDOWS];

static void check(crpfb_status st, const char *what)
{
    if (st != CRPFB_OK) {
        fprintf(stderr, "demo: %s: %s\n", what, crpfb_status_str(st));
        exit(1);
    }
}

static int cmp_desc(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x < y) - (x > y);
}

/* s1(t) = a (1 + b cos 12 pi t) exp(j 2 pi (a1 t + a2 t^2/2 + a3 t^3/3 + a4 t^4/4)),
 * SNR = 10 log10(a^2 (1 + b^2/2)); IF = a1 + a2 t + a3 t^2 + a4 t^3. */
static void make_s1(double snr_db, double b, const double coef[4], double fs)
{
    const double pi = 3.14159265358979323846;
    double a = sqrt(pow(10.0, snr_db / 10.0) / (1.0 + b * b / 2.0));
    int n;
    for (n = 0; n < LEN; n++) {
        double t = n / fs;
        double ph = 2 * pi * (coef[0] * t + coef[1] * t * t / 2 + coef[2] * t * t * t / 3 +
                              coef[3] * t * t * t * t / 4);
        double amp = a * (1 + b * cos(12 * pi * t));
        signal[2 * n] = (crpfb_real)(amp * cos(ph));
        signal[2 * n + 1] = (crpfb_real)(amp * sin(ph));
        if_true[n] = (crpfb_real)(coef[0] + coef[1] * t + coef[2] * t * t + coef[3] * t * t * t);
    }
}

static void report(const char *name, const crpfb_detector *det, const crpfb_result *res,
                   int with_truth)
{
    printf("%-12s metric=%8.3f threshold=%8.3f decision=%s winner=%u",
           name, res->metric, res->threshold, res->detected ? "TARGET" : "noise", res->winner[0]);
    if (with_truth) {
        double se = 0;
        int n;
        check(crpfb_track_ifreq(det, res, if_est, LEN), "if curve");
        for (n = 0; n < LEN; n++)
            se += (double)(if_est[n] - if_true[n]) * (if_est[n] - if_true[n]);
        printf(" if_rmse_hz=%.2f", sqrt(se / LEN));
    }
    printf("\n");
}

int main(void)
{
    /* IF coefficients a1..a4 of the test chirp (drawn once from U[-20, 20]) */
    const double coef[4] = {12.5, -17.3, 9.1, 14.6};
    const uint64_t noise_seed = 2026;
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    crpfb_real vt, vt_gev;
    int w;

    crpfb_config_sim2(&cfg);
    cfg.evaluation = CRPFB_EVAL_GRID;
    if (crpfb_workspace_size(&cfg) > sizeof ws)
        check(CRPFB_E_WORKSPACE_SMALL, "static workspace");
    check(crpfb_init(&det, &cfg, ws, sizeof ws, NULL), "init");
    printf("crpfb demo: sim2, M=%u filters of N=%u particle, K=%u x L=%u samples at %.0f Hz, "
           "grid evaluation, noise CGG(%.1f), SNR %.0f dB\n", cfg.filters, cfg.particles,
           cfg.subs_per_block, cfg.samples_per_sub, cfg.sample_rate, NOISE_SHAPE, SNR_DB);
    printf("workspace: %lu bytes (static)\n", (unsigned long)crpfb_workspace_size(&cfg));

    if (crpfb_threshold_lookup(&cfg, NOISE_SHAPE, PFA, CRPFB_THRESHOLD_EMPIRICAL, &vt) == CRPFB_OK &&
        crpfb_threshold_lookup(&cfg, NOISE_SHAPE, PFA, CRPFB_THRESHOLD_GEV, &vt_gev) == CRPFB_OK) {
        printf("threshold for P_fa=%g from the precomputed table: empirical %.3f (GEV fit %.3f)\n",
               PFA, (double)vt, (double)vt_gev);
    } else {
        /* no entry for this build: the (1 - P_fa) quantile of noise-only windows */
        for (w = 0; w < CAL_WINDOWS; w++) {
            check(crpfb_noise_cgg(noise_seed, (uint64_t)w, NOISE_SHAPE, window, LEN), "noise");
            check(crpfb_process(&det, window, LEN, &res), "process");
            h0[w] = res.metric;
        }
        qsort(h0, CAL_WINDOWS, sizeof h0[0], cmp_desc);
        vt = (crpfb_real)h0[(int)(PFA * CAL_WINDOWS) - 1];
        printf("threshold for P_fa=%g from %d noise-only windows: %.3f\n", PFA, CAL_WINDOWS,
               (double)vt);
    }
    check(crpfb_set_threshold(&det, vt), "threshold");

    make_s1(SNR_DB, 0.6, coef, cfg.sample_rate);
    check(crpfb_noise_cgg(noise_seed, 1000000u, NOISE_SHAPE, window, LEN), "noise");
    check(crpfb_noise_add_signal(window, signal, 1.0, LEN), "signal");
    check(crpfb_process(&det, window, LEN, &res), "process");
    report("signal", &det, &res, 1);

    check(crpfb_noise_cgg(noise_seed, 1000001u, NOISE_SHAPE, window, LEN), "noise");
    check(crpfb_process(&det, window, LEN, &res), "process");
    report("noise only", &det, &res, 0);
    return 0;
}
